#include "tcva/pipelines/run/commands.h"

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

#include "tcva/base/error.h"
#include "tcva/base/files.h"
#include "tcva/base/rng.h"
#include "tcva/learn/train.h"
#include "tcva/physics/vehicle_sim.h"
#include "tcva/pipelines/build_info.h"
#include "tcva/pipelines/loop/collect.h"
#include "tcva/pipelines/loop/csv.h"
#include "tcva/pipelines/loop/episode.h"
#include "tcva/pipelines/loop/exploration.h"
#include "tcva/pipelines/loop/images.h"
#include "tcva/pipelines/loop/inspect.h"
#include "tcva/pipelines/loop/progress.h"
#include "tcva/pipelines/loop/worlds.h"
#include "tcva/pipelines/report/overlays.h"
#include "tcva/render/renderer.h"
#include "tcva/schema/yaml_archive.h"
#include "tcva/worldgen/world_io.h"


namespace fs = std::filesystem;

namespace tcva::pipelines {

namespace {

constexpr double kPi = 3.14159265358979323846;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

}  // namespace

worldgen::Pose2 default_start(const worldgen::World& world) {
  const auto& s = world.data().spawn;
  double yaw = s.yaw_deg * kPi / 180;
  if (s.heading == worldgen::SpawnHeading::toward_centre && s.shape == worldgen::SpawnShape::ring) return {s.cx + s.r_max, s.cy, kPi};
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
  if (!found) throw Error("no world named '" + only + "' in the config");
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

nlohmann::json bench_sim(const TcvaConfig& config, const std::string& world_name, int blocks, int steps_per_block) {
  std::vector<NamedWorld> worlds = build_worlds(config);
  if (worlds.empty()) throw Error("the config defines no worlds to benchmark on");
  const NamedWorld* nw = &worlds.front();
  for (const auto& w : worlds)
    if (w.name == world_name) nw = &w;
  if (!world_name.empty() && nw->name != world_name) throw Error("no world named '" + world_name + "'");
  const worldgen::World& world = nw->world;
  physics::VehicleSim sim(world, config.vehicle, config.sim);
  render::Renderer renderer(world, config.camera, config.render);
  Rng rng(config.seed);
  using clock = std::chrono::steady_clock;
  // episodes as long as collection's, restarted when they end earlier
  const int episode_steps = std::max(1, static_cast<int>(std::lround(config.collect.episode_seconds * config.sim.control_rate)));
  long episodes = 0;

  // drives `steps` control steps, restarting episodes that end; `render` adds a frame per step
  std::vector<Eigen::Isometry3d> poses;
  long triangles = 0;
  auto drive = [&](int steps, bool render) {
    int done = 0;
    while (done < steps) {
      sim.reset(world.sample_spawn(rng));
      ++episodes;
      Explorer explorer(config.collect.exploration, config.sim.control_rate, config.vehicle.no_load_speed, rng.next());
      auto rec = run_episode(sim, render ? &renderer : nullptr, std::ref(explorer),
                             std::min(episode_steps, steps - done), [&](const Observation&, const StepRecord& r) {
                               poses.push_back(sim.chassis_pose());
                               if (render) triangles += renderer.last_frame().triangles;
                               return !episode_end(r.result);
                             });
      done += static_cast<int>(rec.size());
    }
  };
  auto seconds = [](clock::time_point a) { return std::chrono::duration<double>(clock::now() - a).count(); };
  std::vector<double> loop, physics_only, frames;
  drive(steps_per_block / 4, true);  // warm-up: shader compilation, caches
  episodes = 0;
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
  j["episode_steps"] = episode_steps;
  j["episodes"] = episodes;  // started in the timed blocks (two drives per block)
  j["statistic"] = "median over blocks";
  return j;
}

}  // namespace tcva::pipelines

namespace tcva::pipelines {

nlohmann::json bench_collect(const TcvaConfig& config, int samples_per_worker) {
  // the first world, every shard the same size, compression as configured
  TcvaConfig c = config;
  std::vector<NamedWorld> worlds = build_worlds(c);
  if (worlds.empty()) throw Error("the config defines no worlds");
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
