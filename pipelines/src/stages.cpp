#include "tcva/pipelines/stages.h"

#include <fmt/format.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tcva/pipelines/csv.h"
#include "tcva/pipelines/episode.h"
#include "tcva/pipelines/worlds.h"
#include "tcva/physics/vehicle_sim.h"
#include "tcva/render/renderer.h"
#include "tcva/schema/yaml_archive.h"
#include "tcva/worldgen/rng.h"
#include "tcva/worldgen/world_io.h"

#ifndef TCVA_GIT_COMMIT
#define TCVA_GIT_COMMIT "unknown"
#endif
#ifndef TCVA_VERSION
#define TCVA_VERSION "0"
#endif
#ifndef TCVA_SOURCE_DIR
#define TCVA_SOURCE_DIR ""
#endif

namespace fs = std::filesystem;

namespace tcva::pipelines {

namespace {

constexpr double kPi = 3.14159265358979323846;

cv::Mat to_bgr(const render::Image& img) {
  cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<std::uint8_t*>(img.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

void write_png(const std::string& path, const cv::Mat& m) {
  fs::create_directories(fs::path(path).parent_path());
  // encode in memory, then write atomically
  std::vector<uchar> buf;
  if (!cv::imencode(".png", m, buf)) throw std::runtime_error("cannot encode " + path);
  write_file_atomic(path, std::string(buf.begin(), buf.end()));
}

// pixel of a world point in the world's preview.png
cv::Point preview_px(const worldgen::World& w, const cv::Mat& preview, double x, double y) {
  const auto& g = w.grid();
  double mpp = g.width() / std::max(1, preview.cols - 1);
  return {static_cast<int>(std::lround((x - g.x0) / mpp)), static_cast<int>(std::lround((g.y_max() - y) / mpp))};
}

// a weaving route with a random phase per episode
Policy weaving(const DemoDriveConfig& d, double control_rate, double phase) {
  return [d, control_rate, phase](const Observation& obs) {
    double t = obs.step / control_rate;
    return physics::Action{d.steer_amplitude * std::sin(2 * kPi * t / d.steer_period + phase), d.throttle, false};
  };
}

std::string read_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// stage stamps: a stage is skipped when its stamp holds the digest of its inputs
bool up_to_date(const fs::path& run, const std::string& stage, const std::string& key) {
  return read_file(run / "stages" / (stage + ".done")) == key + "\n";
}
void mark_done(const fs::path& run, const std::string& stage, const std::string& key) {
  write_file_atomic((run / "stages" / (stage + ".done")).string(), key + "\n");
}

std::string shell_output(const std::string& cmd) {
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    ::pclose(p);
  }
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

}  // namespace

worldgen::Pose2 default_start(const worldgen::World& world) {
  const auto& s = world.data().spawn;
  double yaw = s.yaw_deg * kPi / 180;
  if (s.heading == "toward_centre" && s.shape == "ring") return {s.cx + s.r_max, s.cy, kPi};
  return {s.cx, s.cy, yaw};
}

void write_worlds(const TcvaConfig& config, const std::string& out_dir, const std::string& only) {
  bool found = only.empty();
  for (auto& w : build_worlds(config)) {
    if (!only.empty() && w.name != only) continue;
    found = true;
    fs::path dir = fs::path(out_dir) / w.name;
    worldgen::save_world(w.world, dir.string());
    spdlog::info("world {}: {}x{} cells of {} m, {} obstacles, {} scenery objects -> {}", w.name, w.world.grid().nx - 1,
                 w.world.grid().ny - 1, w.world.grid().cell, w.world.obstacles().size(), w.world.scenery().size(), dir.string());
  }
  if (!found) throw std::invalid_argument("no world named '" + only + "' in the config");
}

void simulate(const TcvaConfig& config, const SimOptions& o) {
  worldgen::World world = worldgen::load_world(o.world_dir);
  std::vector<physics::Action> actions = read_actions_csv(o.actions_csv, config.sim.control_rate);
  physics::VehicleSim sim(world, config.vehicle, config.sim);
  sim.reset(o.start ? *o.start : default_start(world));
  std::unique_ptr<render::Renderer> renderer;
  if (!o.frames_dir.empty()) renderer = std::make_unique<render::Renderer>(world, config.camera, config.render);
  auto records = run_episode(sim, renderer.get(), scripted(actions), static_cast<int>(actions.size()),
                             [&](const Observation& obs, const StepRecord&) {
                               if (obs.image)
                                 write_png((fs::path(o.frames_dir) / fmt::format("frame_{:06d}.png", obs.step)).string(),
                                           to_bgr(*obs.image));
                               return true;
                             });
  write_file_atomic(o.out_csv, trajectory_csv(records, config.sim.control_rate, world.classes()));
  spdlog::info("{} control steps in {} -> {}", records.size(), world.id(), o.out_csv);
}

void run(const LoadedConfig& lc, const std::string& runs_dir, bool force) {
  const TcvaConfig& c = lc.config;
  const fs::path run = fs::path(runs_dir) / c.name;
  fs::create_directories(run);
  auto file_log = std::make_shared<spdlog::sinks::basic_file_sink_mt>((run / "run.log").string());
  spdlog::default_logger()->sinks().push_back(file_log);
  spdlog::info("run '{}' from {} -> {}", c.name, lc.file, run.string());

  // provenance: the resolved config, the code version and its uncommitted changes
  const std::string resolved = dump(c);
  write_file_atomic((run / "config.yaml").string(), resolved);
  write_file_atomic((run / "provenance.yaml").string(),
                    fmt::format("tcva_version: {}\ngit_commit: {}\nconfig_file: {}\nconfig_digest: {}\n", TCVA_VERSION,
                                TCVA_GIT_COMMIT, lc.file, digest(resolved)));
  if (fs::exists(fs::path(TCVA_SOURCE_DIR) / ".git"))
    write_file_atomic((run / "git.diff").string(), shell_output(std::string("git -C '") + TCVA_SOURCE_DIR + "' diff HEAD 2>/dev/null"));

  // stage 1: worlds
  YAML::Node worlds_yaml = schema::to_yaml(c.worlds);
  const std::string world_key = digest(std::string(TCVA_VERSION) + c.name + schema::emit(worlds_yaml));
  const fs::path world_dir = run / "worlds";
  if (!force && up_to_date(run, "worldgen", world_key)) {
    spdlog::info("stage worldgen: up to date, skipped");
  } else {
    spdlog::info("stage worldgen: {} worlds", c.worlds.size());
    write_worlds(c, world_dir.string());
    mark_done(run, "worldgen", world_key);
  }

  // stage 2: drive every world along a scripted route (until the collection stage lands)
  const std::string demo_key =
      digest(world_key + schema::to_yaml_string(c.vehicle) + schema::to_yaml_string(c.sim) + schema::to_yaml_string(c.camera) +
             schema::to_yaml_string(c.render) + schema::to_yaml_string(c.demo) + std::to_string(c.seed));
  if (!force && up_to_date(run, "demo", demo_key)) {
    spdlog::info("stage demo: up to date, skipped");
    return;
  }
  std::string report = fmt::format("# {}: scripted drives\n\nConfig `{}`, commit `{}`.\n\n", c.name, lc.file, TCVA_GIT_COMMIT);
  report += "| world | episodes | steps | distance [m] | mean speed [m/s] | collisions | slip steps | mean turbulence per class |\n";
  report += "|---|---|---|---|---|---|---|---|\n";
  for (std::size_t wi = 0; wi < c.worlds.size(); ++wi) {
    const std::string& name = c.worlds[wi].name;
    worldgen::World world = worldgen::load_world((world_dir / name).string());
    physics::VehicleSim sim(world, c.vehicle, c.sim);
    render::Renderer renderer(world, c.camera, c.render);
    Rng rng(derive_seed(c.seed, wi));
    const int steps = static_cast<int>(std::lround(c.demo.seconds * c.sim.control_rate));
    cv::Mat map = cv::imread((world_dir / name / "preview.png").string());
    std::vector<cv::Mat> strip;
    int total_steps = 0, collisions = 0, slips = 0;
    double distance = 0, speed_sum = 0;
    std::vector<double> turb_sum(world.classes().size(), 0.0);
    std::vector<int> turb_n(world.classes().size(), 0);
    for (int e = 0; e < c.demo.episodes; ++e) {
      worldgen::Pose2 start = world.sample_spawn(rng);
      sim.reset(start);
      double phase = rng.uniform(0, 2 * kPi);
      physics::Pose prev = sim.pose();
      cv::Scalar colour(60 + 50 * (e % 4), 40, 255 - 40 * (e % 5));
      auto records = run_episode(sim, &renderer, weaving(c.demo, c.sim.control_rate, phase), steps,
                                 [&](const Observation& obs, const StepRecord& rec) {
                                   if (e == 0 && obs.image && obs.step % c.demo.frame_every == 0 && strip.size() < 16) {
                                     cv::Mat f = to_bgr(*obs.image);
                                     cv::resize(f, f, cv::Size(), 2, 2, cv::INTER_NEAREST);
                                     cv::putText(f, fmt::format("t={:.1f}s {}", obs.step / c.sim.control_rate,
                                                                world.classes()[rec.result.terrain].name),
                                                 {3, 12}, cv::FONT_HERSHEY_SIMPLEX, 0.35, {255, 255, 255}, 1, cv::LINE_AA);
                                     strip.push_back(f);
                                   }
                                   const auto& p = rec.result.pose;
                                   if (!map.empty())
                                     cv::line(map, preview_px(world, map, prev.x, prev.y), preview_px(world, map, p.x, p.y), colour, 2,
                                              cv::LINE_AA);
                                   distance += std::hypot(p.x - prev.x, p.y - prev.y);
                                   prev = p;
                                   return !episode_over(rec.result);
                                 });
      if (!map.empty()) cv::circle(map, preview_px(world, map, start.x, start.y), 4, colour, cv::FILLED, cv::LINE_AA);
      for (const auto& r : records) {
        speed_sum += r.result.speed;
        collisions += r.result.collision;
        slips += r.result.slip;
        turb_sum[r.result.terrain] += r.result.turbulence;
        ++turb_n[r.result.terrain];
      }
      total_steps += static_cast<int>(records.size());
      write_file_atomic((run / "demo" / name / fmt::format("episode_{:03d}.csv", e)).string(),
                        trajectory_csv(records, c.sim.control_rate, world.classes()));
    }
    if (!map.empty()) write_png((run / "demo" / name / "map.png").string(), map);
    if (!strip.empty()) {
      std::vector<cv::Mat> rows;
      for (std::size_t k = 0; k < strip.size(); k += 8) {
        std::vector<cv::Mat> row(strip.begin() + k, strip.begin() + std::min(strip.size(), k + 8));
        while (row.size() < 8 && rows.size() > 0) row.push_back(cv::Mat::zeros(strip[0].size(), strip[0].type()));
        cv::Mat r;
        cv::hconcat(row, r);
        rows.push_back(r);
      }
      cv::Mat s;
      cv::vconcat(rows, s);
      write_png((run / "demo" / name / "frames.png").string(), s);
    }
    std::string turb;
    for (std::size_t k = 0; k < turb_n.size(); ++k)
      if (turb_n[k]) turb += fmt::format("{}{} {:.2f}", turb.empty() ? "" : ", ", world.classes()[k].name, turb_sum[k] / turb_n[k]);
    report += fmt::format("| {} | {} | {} | {:.1f} | {:.2f} | {} | {} | {} |\n", name, c.demo.episodes, total_steps, distance,
                          total_steps ? speed_sum / total_steps : 0.0, collisions, slips, turb);
    spdlog::info("world {}: {} episodes, {} steps, {:.0f} m driven", name, c.demo.episodes, total_steps, distance);
  }
  report += "\nPer world: `demo/<world>/map.png` (paths over the class map), `frames.png` (camera frames of the first episode), "
            "`episode_*.csv` (trajectories with every event).\n";
  write_file_atomic((run / "report.md").string(), report);
  mark_done(run, "demo", demo_key);
  spdlog::info("report: {}", (run / "report.md").string());
}

nlohmann::json bench_sim(const TcvaConfig& config, const std::string& world_name, int blocks, int steps_per_block) {
  std::vector<NamedWorld> worlds = build_worlds(config);
  if (worlds.empty()) throw std::invalid_argument("the config defines no worlds to benchmark on");
  const NamedWorld* nw = &worlds.front();
  for (const auto& w : worlds)
    if (w.name == world_name) nw = &w;
  if (!world_name.empty() && nw->name != world_name) throw std::invalid_argument("no world named '" + world_name + "'");
  const worldgen::World& world = nw->world;
  physics::VehicleSim sim(world, config.vehicle, config.sim);
  render::Renderer renderer(world, config.camera, config.render);
  Rng rng(config.seed);
  DemoDriveConfig weave = config.demo;
  weave.throttle = 1;
  using clock = std::chrono::steady_clock;
  const int episode_steps = static_cast<int>(30 * config.sim.control_rate);

  // drives `steps` control steps, restarting episodes that end; `render` adds a frame per step
  std::vector<Eigen::Isometry3d> poses;
  long triangles = 0;
  auto drive = [&](int steps, bool render) {
    int done = 0;
    while (done < steps) {
      sim.reset(world.sample_spawn(rng));
      double phase = rng.uniform(0, 2 * kPi);
      auto rec = run_episode(sim, render ? &renderer : nullptr, weaving(weave, config.sim.control_rate, phase),
                             std::min(episode_steps, steps - done), [&](const Observation&, const StepRecord& r) {
                               poses.push_back(sim.chassis_pose());
                               if (render) triangles += renderer.last_frame().triangles;
                               return !episode_over(r.result);
                             });
      done += static_cast<int>(rec.size());
    }
  };
  auto seconds = [](clock::time_point a) { return std::chrono::duration<double>(clock::now() - a).count(); };
  std::vector<double> loop, physics_only, frames;
  drive(steps_per_block / 4, true);  // warm-up: shader compilation, caches
  for (int b = 0; b < blocks; ++b) {
    poses.clear();
    auto t0 = clock::now();
    drive(steps_per_block, false);
    physics_only.push_back(steps_per_block / seconds(t0));
    auto t1 = clock::now();
    for (const auto& p : poses) renderer.render(p);
    frames.push_back(poses.size() / seconds(t1));
    auto t2 = clock::now();
    drive(steps_per_block, true);
    loop.push_back(steps_per_block / seconds(t2));
  }
  nlohmann::json j;
  j["control_steps_per_s"] = median(loop);
  j["frames_per_s"] = median(frames);
  j["physics_control_steps_per_s"] = median(physics_only);
  j["physics_steps_per_s"] = median(physics_only) * sim.substeps_per_step();
  j["per_block"] = {{"control_steps_per_s", loop}, {"frames_per_s", frames}, {"physics_control_steps_per_s", physics_only}};
  j["mean_triangles_per_frame"] = static_cast<double>(triangles) / (blocks * steps_per_block + steps_per_block / 4);
  j["world"] = world.id();
  j["obstacles"] = world.obstacles().size();
  j["scenery"] = world.scenery().size();
  j["image"] = fmt::format("{}x{}", config.camera.width, config.camera.height);
  j["physics_rate_hz"] = config.sim.physics_rate;
  j["control_rate_hz"] = config.sim.control_rate;
  j["blocks"] = blocks;
  j["steps_per_block"] = steps_per_block;
  j["statistic"] = "median over blocks";
  return j;
}

}  // namespace tcva::pipelines
