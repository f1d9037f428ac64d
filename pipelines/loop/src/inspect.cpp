#include "tcva/pipelines/loop/inspect.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tcva/base/files.h"
#include "tcva/dataset/dataset.h"
#include "tcva/pipelines/loop/csv.h"
#include "tcva/pipelines/loop/images.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {

namespace {
std::vector<long long> histogram(const std::vector<float>& v, int dims, int dim, double lo, double hi, int bins) {
  std::vector<long long> h(static_cast<std::size_t>(bins), 0);
  for (std::size_t k = dim; k < v.size(); k += dims) {
    int b = static_cast<int>((v[k] - lo) / (hi - lo) * bins);
    ++h[static_cast<std::size_t>(std::clamp(b, 0, bins - 1))];
  }
  return h;
}
}  // namespace

nlohmann::json inspect_dataset(const std::string& dir, const InspectOptions& o) {
  dataset::ReadOptions ro;
  ro.skip_bad = o.skip_bad;
  dataset::Dataset ds = dataset::Dataset::open(dir, ro);
  for (const auto& w : ds.warnings()) spdlog::warn("{}", w);
  if (ds.shards().empty()) throw dataset::DatasetError(dir, "no readable shards");
  const auto& attrs = ds.shards().front().attributes;
  const auto& classes = attrs.class_names;
  const std::size_t K = classes.size(), TB = attrs.turbulence_bins.size() + 1;
  std::vector<long long> terrain(K, 0), turb(TB, 0);
  // per terrain class: its turbulence values, and how often each turbulence class
  std::vector<std::vector<float>> turb_values(K);
  std::vector<std::vector<long long>> turb_by_terrain(K, std::vector<long long>(TB, 0));
  std::map<std::string, long long> per_world, end_reasons;
  long long samples = 0, episodes = 0, collisions = 0, stuck = 0, slip = 0, lock = 0, oob = 0;
  std::vector<long long> steer_h(10, 0), throttle_h(10, 0);
  double distance = 0;
  // contact sheet: frames spread evenly over the dataset
  const long long total = ds.samples(), every = std::max<long long>(1, total / std::max(1, o.frames));
  std::vector<cv::Mat> tiles;
  long long seen = 0;
  for (std::size_t s = 0; s < ds.shards().size(); ++s) {
    for (std::size_t e = 0; e < ds.shards()[s].episode_names.size(); ++e) {
      const bool need_images = static_cast<int>(tiles.size()) < o.frames;
      dataset::Episode ep = ds.read_episode(s, e, need_images);
      const int T = ep.steps();
      ++episodes;
      samples += T;
      per_world[ds.shards()[s].attributes.world_id] += T;
      ++end_reasons[ep.end_reason];
      for (int t = 0; t < T; ++t) {
        ++terrain[ep.terrain[t]];
        ++turb[ep.turbulence_class[t]];
        turb_values[ep.terrain[t]].push_back(ep.turbulence[t]);
        ++turb_by_terrain[ep.terrain[t]][ep.turbulence_class[t]];
        collisions += ep.collision[t];
        stuck += ep.stuck[t];
        slip += ep.slip[t];
        oob += ep.out_of_bounds[t];
        lock += ep.action[t * 3 + 2] > 0.5f;
        distance += std::hypot(ep.pose_after[t * 6] - ep.pose[t * 6], ep.pose_after[t * 6 + 1] - ep.pose[t * 6 + 1]);
        if (need_images && (seen + t) % every == 0 && static_cast<int>(tiles.size()) < o.frames) {
          cv::Mat rgb(ep.height, ep.width, CV_8UC3, ep.image.data() + static_cast<std::size_t>(t) * ep.height * ep.width * 3);
          cv::Mat tile;
          cv::cvtColor(rgb, tile, cv::COLOR_RGB2BGR);
          cv::resize(tile, tile, cv::Size(), 2, 2, cv::INTER_NEAREST);
          cv::Mat band(30, tile.cols, CV_8UC3, cv::Scalar(20, 20, 20));
          cv::putText(band, fmt::format("{} turb {}{}{}", classes[ep.terrain[t]], ep.turbulence_class[t],
                                        ep.collision[t] ? " COLL" : "", ep.slip[t] ? " SLIP" : ""),
                      {3, 12}, cv::FONT_HERSHEY_SIMPLEX, 0.35, {255, 255, 255}, 1, cv::LINE_AA);
          cv::putText(band, fmt::format("steer {:+.2f} thr {:.2f}{}", ep.action[t * 3], ep.action[t * 3 + 1],
                                        ep.action[t * 3 + 2] > 0.5f ? " LOCK" : ""),
                      {3, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.35, {200, 200, 200}, 1, cv::LINE_AA);
          cv::vconcat(tile, band, tile);
          tiles.push_back(tile);
        }
      }
      seen += T;
      auto sh = histogram(ep.action, 3, 0, -1, 1, 10), th = histogram(ep.action, 3, 1, -1, 1, 10);
      for (int b = 0; b < 10; ++b) {
        steer_h[b] += sh[b];
        throttle_h[b] += th[b];
      }
    }
  }
  nlohmann::json j;
  j["dataset"] = dir;
  j["shards"] = ds.shards().size();
  j["episodes"] = episodes;
  j["samples"] = samples;
  j["samples_per_world"] = per_world;
  j["distance_m"] = distance;
  j["end_reasons"] = end_reasons;
  nlohmann::json balance;
  for (std::size_t k = 0; k < K; ++k) balance[classes[k]] = samples ? static_cast<double>(terrain[k]) / samples : 0.0;
  j["terrain_share"] = balance;
  std::vector<double> tshare;
  for (auto v : turb) tshare.push_back(samples ? static_cast<double>(v) / samples : 0.0);
  j["turbulence_class_share"] = tshare;
  j["turbulence_bins"] = attrs.turbulence_bins;  // the classes' edges
  // does turbulence separate the terrain classes? quantiles of its value, and the turbulence-class shares, per class
  nlohmann::json per_class = nlohmann::json::object();
  for (std::size_t k = 0; k < K; ++k) {
    std::vector<float>& v = turb_values[k];
    std::sort(v.begin(), v.end());
    auto q = [&](double p) { return v.empty() ? 0.0 : static_cast<double>(v[static_cast<std::size_t>(p * (v.size() - 1))]); };
    std::vector<double> share;
    for (auto n : turb_by_terrain[k]) share.push_back(v.empty() ? 0.0 : static_cast<double>(n) / v.size());
    per_class[classes[k]] = {{"samples", v.size()}, {"p10", q(0.1)}, {"p50", q(0.5)}, {"p90", q(0.9)}, {"class_share", share}};
  }
  j["turbulence_by_terrain"] = per_class;
  j["event_rates"] = {{"collision", samples ? double(collisions) / samples : 0.0},
                      {"stuck", samples ? double(stuck) / samples : 0.0},
                      {"slip", samples ? double(slip) / samples : 0.0},
                      {"out_of_bounds", samples ? double(oob) / samples : 0.0},
                      {"lock", samples ? double(lock) / samples : 0.0}};
  j["action_histograms"] = {{"bins", "10 equal bins over [-1, 1]"}, {"steer", steer_h}, {"throttle", throttle_h}};
  j["warnings"] = ds.warnings();
  const fs::path out = o.out_dir.empty() ? fs::path(dir) : fs::path(o.out_dir);
  fs::create_directories(out);
  files::write_atomic((out / "inspect.json").string(), j.dump(2) + "\n");
  if (!tiles.empty()) {
    write_png((out / "contact_sheet.png").string(), tile_sheet(tiles, 6));
  }
  return j;
}

namespace {

// a turbulence class by its range of turbulence (the bins' edges) and a space:
// "< 1.5 ", "1.5-4 ", ">= 4 "; nothing for an inspect.json from before the edges were recorded
std::string turbulence_class_name(const nlohmann::json& bins, std::size_t k) {
  if (!bins.is_array() || bins.empty()) return "";
  if (k == 0) return fmt::format("< {:g} ", bins[0].get<double>());
  if (k >= bins.size()) return fmt::format(">= {:g} ", bins.back().get<double>());
  return fmt::format("{:g}-{:g} ", bins[k - 1].get<double>(), bins[k].get<double>());
}

}  // namespace

std::string inspect_summary(const nlohmann::json& j) {
  std::string s = fmt::format("{}: {} shards, {} episodes, {} samples, {:.0f} m driven\n", j["dataset"].get<std::string>(),
                              j["shards"].get<int>(), j["episodes"].get<long long>(), j["samples"].get<long long>(),
                              j["distance_m"].get<double>());
  for (auto& [world, n] : j["samples_per_world"].items()) s += fmt::format("  world {}: {} samples\n", world, n.get<long long>());
  s += "  terrain:";
  for (auto& [name, v] : j["terrain_share"].items()) s += fmt::format(" {} {:.1f}%", name, 100 * v.get<double>());
  const nlohmann::json bins = j.contains("turbulence_bins") ? j["turbulence_bins"] : nlohmann::json();
  s += bins.is_array() ? "\n  turbulence classes (by turbulence):" : "\n  turbulence classes:";
  for (std::size_t k = 0; k < j["turbulence_class_share"].size(); ++k)
    s += fmt::format(" {}{:.1f}%", turbulence_class_name(bins, k), 100 * j["turbulence_class_share"][k].get<double>());
  for (auto& [name, v] : j["turbulence_by_terrain"].items()) {
    s += fmt::format("\n    on {}: turbulence p10 {:.2f} p50 {:.2f} p90 {:.2f}, classes", name, v["p10"].get<double>(),
                     v["p50"].get<double>(), v["p90"].get<double>());
    for (std::size_t k = 0; k < v["class_share"].size(); ++k)
      s += fmt::format(" {}{:.1f}%", turbulence_class_name(bins, k), 100 * v["class_share"][k].get<double>());
  }
  s += "\n  event rates per sample:";
  for (auto& [name, v] : j["event_rates"].items()) s += fmt::format(" {} {:.3f}", name, v.get<double>());
  s += "\n  episodes ended by:";
  for (auto& [name, v] : j["end_reasons"].items()) s += fmt::format(" {} {}", name, v.get<long long>());
  s += "\n  steer histogram (10 bins over [-1, 1]):";
  for (auto& v : j["action_histograms"]["steer"]) s += fmt::format(" {}", v.get<long long>());
  return s + "\n";
}

}  // namespace tcva::pipelines
