#include "tcva/pipelines/stages.h"

#include <fmt/format.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sys/resource.h>
#include <thread>
#include <unistd.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tcva/pipelines/collect.h"
#include "build_info.h"
#include "images.h"
#include "tcva/files/files.h"
#include "tcva/pipelines/csv.h"
#include "tcva/pipelines/exploration.h"
#include "tcva/pipelines/inspect.h"
#include "tcva/pipelines/overlays.h"
#include "tcva/pipelines/progress.h"
#include "tcva/learn/train.h"
#include "tcva/pipelines/episode.h"
#include "tcva/pipelines/worlds.h"
#include "tcva/physics/vehicle_sim.h"
#include "tcva/render/renderer.h"
#include "tcva/schema/yaml_archive.h"
#include "tcva/worldgen/rng.h"
#include "tcva/worldgen/world_io.h"


namespace fs = std::filesystem;

namespace tcva::pipelines {

namespace {

constexpr double kPi = 3.14159265358979323846;

// stage stamps: a stage is skipped when its stamp holds the digest of its inputs
bool up_to_date(const fs::path& run, const std::string& stage, const std::string& key) {
  return files::read((run / "stages" / (stage + ".done")).string()) == key + "\n";
}
void mark_done(const fs::path& run, const std::string& stage, const std::string& key) {
  files::write_atomic((run / "stages" / (stage + ".done")).string(), key + "\n");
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
  files::write_atomic(o.out_csv, trajectory_csv(records, config.sim.control_rate, world.classes()));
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
  files::write_atomic((run / "config.yaml").string(), resolved);
  // the commit the binary was configured at, and the source tree's now (they differ after an un-reconfigured pull)
  std::string source_commit = shell_output(std::string("git -C '") + build::kSourceDir + "' rev-parse --short=12 HEAD 2>/dev/null");
  if (!source_commit.empty() && source_commit.back() == '\n') source_commit.pop_back();
  files::write_atomic((run / "provenance.yaml").string(),
                    fmt::format("tcva_version: {}\nbuild_commit: {}\nsource_commit: {}\nconfig_file: {}\nconfig_digest: {}\n",
                                build::kVersion, build::kGitCommit, source_commit.empty() ? "unknown" : source_commit, lc.file,
                                files::digest(resolved)));
  if (fs::exists(fs::path(build::kSourceDir) / ".git"))
    files::write_atomic((run / "git.diff").string(), shell_output(std::string("git -C '") + build::kSourceDir + "' diff HEAD 2>/dev/null"));

  // stage 1: worlds
  YAML::Node worlds_yaml = schema::to_yaml(c.worlds);
  const std::string world_key = files::digest(std::string(build::kVersion) + c.name + schema::emit(worlds_yaml));
  const fs::path world_dir = run / "worlds";
  if (!force && up_to_date(run, "worldgen", world_key)) {
    spdlog::info("stage worldgen: up to date, skipped");
  } else {
    spdlog::info("stage worldgen: {} worlds", c.worlds.size());
    write_worlds(c, world_dir.string());
    mark_done(run, "worldgen", world_key);
  }

  // stage 2: collect labelled trajectories in every world
  std::vector<NamedWorld> worlds;
  for (const auto& w : c.worlds) worlds.push_back({w.name, worldgen::load_world((world_dir / w.name).string())});
  std::string collect_key = world_key;
  for (const auto& w : c.worlds) collect_key += collect_config_hash(c, w.name);
  collect_key = files::digest(collect_key);
  const fs::path data_dir = run / "data";
  if (!force && up_to_date(run, "collect", collect_key)) {
    spdlog::info("stage collect: up to date, skipped");
  } else {
    // a run folder holds one config's data: --force replaces data of another config
    if (force && fs::exists(data_dir)) {
      spdlog::info("stage collect: --force, replacing {}", data_dir.string());
      fs::remove_all(data_dir);
    }
    CollectOptions o;
    o.out_dir = data_dir.string();
    o.workers = c.threads;
    CollectResult r = collect(c, worlds, o);
    spdlog::info("stage collect: {} samples in {} new shards ({} already complete), {:.1f} s", r.samples_written,
                 r.shards_written, r.shards_skipped, r.seconds);
    mark_done(run, "collect", collect_key);
  }

  // stage 3: what the data holds
  std::string report = fmt::format("# {}\n\nConfig `{}`, tcva {} (commit `{}`).\n\n## Datasets\n\n", c.name, lc.file,
                                   build::kVersion, build::kGitCommit);
  for (const auto& w : worlds) {
    const fs::path dir = data_dir / w.name;
    if (!fs::exists(dir / "manifest.json")) continue;
    InspectOptions io;
    nlohmann::json j = inspect_dataset(dir.string(), io);
    report += "### " + w.name + "\n\n```\n" + inspect_summary(j) + "```\n\n![contact sheet](data/" + w.name +
              "/contact_sheet.png)\n\n";
  }
  // stage 4: train each model and seed (training resumes or skips by itself), then
  // compare them on validation and on the test world, beside the baselines
  const auto& ex = c.experiment;
  if (force && fs::exists(run / "models")) {
    spdlog::info("stage train: --force, retraining from scratch");
    fs::remove_all(run / "models");
  }
  if (!ex.models.empty()) {
    const fs::path train_dir = data_dir / c.train.world;
    const fs::path test_dir = c.train.test_world.empty() ? fs::path() : data_dir / c.train.test_world;
    if (!fs::exists(train_dir / "manifest.json"))
      throw std::invalid_argument("train.world '" + c.train.world + "' has no dataset in " + data_dir.string());
    report += fmt::format("## Predictive accuracy ({} seeds, {} epochs, horizon {})\n\n", ex.seeds.size(), c.train.epochs,
                          c.model.horizon);
    report += "Accuracy of each discrete event, averaged over the horizon's steps and the samples (mean ± σ over seeds). "
              "Validation is in-distribution; the test world swaps the terrain (see DESIGN.md).\n\n";
    std::string table = "| model | event | validation | test | test: majority class | test: constant class | test: scenery only |\n"
                        "|---|---|---|---|---|---|---|\n";
    nlohmann::json summary;
    for (const auto& type : ex.models) {
      std::map<std::string, std::vector<double>> val, test, major, constant, scenery;
      for (auto seed : ex.seeds) {
        learn::ModelConfig mc = c.model;
        mc.type = type;
        learn::TrainConfig tc = c.train;
        tc.seed = seed;
        learn::TrainOptions o;
        o.train_dir = train_dir.string();
        o.test_dir = test_dir.string();
        o.out_dir = (run / "models" / fmt::format("{}_seed{}", type, seed)).string();
        Progress bar(0, true, fmt::format("train {} seed {}", type, seed));
        o.on_batch = [&bar](long long done, long long total) { bar.update(done, total); };
        learn::TrainResult r = learn::train(mc, tc, o);
        bar.finish();
        for (std::size_t k = 0; k < mc.events.size(); ++k) val[mc.events[k].name].push_back(r.best_validation_metrics.at(k));
        if (!test_dir.empty()) {
          const std::string best = (fs::path(o.out_dir) / "best").string();
          nlohmann::json j = learn::evaluate(best, test_dir.string(), (fs::path(o.out_dir) / "test").string());
          for (auto& [name, ej] : j["events"].items()) {
            if (!ej.contains("accuracy")) continue;
            test[name].push_back(ej["accuracy"].get<double>());
            major[name].push_back(ej["baseline_majority"].get<double>());
            if (ej.contains("baseline_constant_class")) constant[name].push_back(ej["baseline_constant_class"].get<double>());
            if (ej.contains("baseline_scenery_only")) scenery[name].push_back(ej["baseline_scenery_only"].get<double>());
          }
          if (ex.overlays > 0 && seed == ex.seeds.front()) {
            const fs::path dir = run / "models" / fmt::format("{}_seed{}", type, seed) / "overlays";
            write_attention_overlays(best, test_dir.string(), (dir / "test").string(), ex.overlays);
            write_attention_overlays(best, train_dir.string(), (dir / "validation").string(), ex.overlays, true);
          }
        }
      }
      auto stat = [](const std::vector<double>& v) {
        if (v.empty()) return std::string("–");
        double m = 0, q = 0;
        for (double x : v) m += x;
        m /= v.size();
        for (double x : v) q += (x - m) * (x - m);
        return fmt::format("{:.1f} ± {:.1f}", 100 * m, 100 * std::sqrt(q / v.size()));
      };
      for (const auto& [name, v] : val) {
        table += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", type, name, stat(v), stat(test[name]), stat(major[name]),
                             stat(constant[name]), stat(scenery[name]));
        summary[type][name] = {{"validation", v}, {"test", test[name]}};
      }
    }
    report += table + "\nPer model: `models/<type>_seed<s>/metrics.csv` (per epoch, with test accuracy), `best/`, `test/evaluation.json`, "
                      "`overlays/{validation,test}/attention_sheet.png`.\n";
    files::write_atomic((run / "results.json").string(), summary.dump(2) + "\n");
  }
  files::write_atomic((run / "report.md").string(), report);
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
  using clock = std::chrono::steady_clock;
  const int episode_steps = static_cast<int>(30 * config.sim.control_rate);

  // drives `steps` control steps, restarting episodes that end; `render` adds a frame per step
  std::vector<Eigen::Isometry3d> poses;
  long triangles = 0;
  auto drive = [&](int steps, bool render) {
    int done = 0;
    while (done < steps) {
      sim.reset(world.sample_spawn(rng));
      Explorer explorer(config.collect.exploration, config.sim.control_rate, config.vehicle.no_load_speed, rng.next());
      auto rec = run_episode(sim, render ? &renderer : nullptr, std::ref(explorer),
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

namespace tcva::pipelines {

nlohmann::json bench_collect(const TcvaConfig& config, int samples_per_worker) {
  // the first world, every shard the same size, compression as configured
  TcvaConfig c = config;
  std::vector<NamedWorld> worlds = build_worlds(c);
  if (worlds.empty()) throw std::invalid_argument("the config defines no worlds");
  worlds.erase(worlds.begin() + 1, worlds.end());
  c.collect.worlds = {worlds[0].name};
  c.collect.shard_samples = samples_per_worker;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const fs::path tmp = fs::temp_directory_path() / fmt::format("tcva_bench_collect_{}", ::getpid());
  auto timed = [&](int workers, int samples) {
    fs::remove_all(tmp);
    c.collect.samples = samples;
    CollectOptions o;
    o.out_dir = tmp.string();
    o.workers = workers;
    o.progress = false;
    CollectResult r = collect(c, worlds, o);
    long long bytes = 0;
    for (const auto& e : fs::recursive_directory_iterator(tmp))
      if (e.is_regular_file()) bytes += static_cast<long long>(e.file_size());
    return std::make_pair(r.samples_written / r.seconds, bytes);
  };
  auto one = timed(1, samples_per_worker);
  struct rusage ru {};
  getrusage(RUSAGE_CHILDREN, &ru);
  const double rss_small = ru.ru_maxrss / 1024.0;
  timed(1, 4 * samples_per_worker);  // four shards in one worker: its peak memory must not grow
  getrusage(RUSAGE_CHILDREN, &ru);
  const double rss_large = ru.ru_maxrss / 1024.0;
  auto all = timed(cores, cores * samples_per_worker);
  fs::remove_all(tmp);
  nlohmann::json j;
  j["samples_per_s"] = all.first;
  j["workers"] = cores;
  j["samples_per_s_per_worker"] = one.first;
  j["scaling"] = all.first / one.first;
  j["bytes_per_sample"] = static_cast<double>(one.second) / samples_per_worker;
  j["worker_peak_rss_mb"] = {{"samples", samples_per_worker}, {"rss", rss_small}};
  j["worker_peak_rss_mb_4x"] = {{"samples", 4 * samples_per_worker}, {"rss", rss_large}};
  j["world"] = worlds[0].world.id();
  j["image"] = fmt::format("{}x{}", c.camera.width, c.camera.height);
  j["compression"] = c.collect.compression;
  j["physics_rate_hz"] = c.sim.physics_rate;
  return j;
}

}  // namespace tcva::pipelines
