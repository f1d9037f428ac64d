#include "tcva/pipelines/loop/collect.h"
#include "tcva/base/error.h"
#include "tcva/pipelines/build_info.h"

#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include "tcva/base/files.h"
#include "tcva/base/interrupt.h"
#include "tcva/dataset/dataset.h"
#include "tcva/dataset/shard.h"
#include "tcva/pipelines/loop/episode.h"
#include "tcva/pipelines/loop/exploration.h"
#include "tcva/pipelines/loop/progress.h"
#include "tcva/render/renderer.h"
#include "tcva/schema/errors.h"
#include "tcva/schema/yaml_archive.h"


namespace fs = std::filesystem;

namespace tcva::pipelines {

namespace {

struct Job {
  std::size_t world;   // index into the worlds
  int shard;           // shard index within the world
  int shard_count;     // shards of the world
  int samples;
  std::string path;    // final shard file
};

std::string shard_name(int k) { return fmt::format("shard_{:05d}", k); }

// a shard's random stream: the run's seed, the world's name and the shard.
// The name is the world's own (world.id() less its "<run>/" prefix), so that a
// run and its matched ablations, which define the same worlds under other run
// names, explore them with the same streams: the same samples
std::uint64_t job_seed(std::uint64_t seed, const std::string& world_id, int shard) {
  const std::string world = world_id.substr(world_id.rfind('/') + 1);
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : world) h = (h ^ c) * 1099511628211ULL;
  return derive_seed(derive_seed(seed, h), static_cast<std::uint64_t>(shard));
}

dataset::ShardAttributes attributes_for(const TcvaConfig& c, const worldgen::World& w, const Job& job, const std::string& hash) {
  dataset::ShardAttributes a;
  a.world_id = w.id();
  a.world_seed = w.data().seed;
  a.shard_index = job.shard;
  a.shard_count = job.shard_count;
  a.control_rate = c.sim.control_rate;
  a.physics_rate = c.sim.physics_rate;
  render::Camera cam(c.camera);
  a.camera_K = cam.K_row_major();
  a.camera_T_robot_camera = cam.T_robot_camera_row_major();
  a.image_height = c.camera.height;
  a.image_width = c.camera.width;
  for (const auto& cls : w.classes()) a.class_names.push_back(cls.name);
  a.turbulence_bins = c.sim.sensors.turbulence_bins;
  a.config_hash = hash;
  a.tcva_version = build::version();
  a.git_commit = build::git_commit();
  return a;
}

// the class the scenery around (x, y) announces: the nearest scenery object
// within 15 m, through the terrain classes' `scenery` tags; -1 when none does.
// This is what a model that read only the scenery would predict (the
// scenery-only baseline), and it is wrong wherever terrain was swapped.
std::int32_t scenery_class_at(const worldgen::World& w, double x, double y) {
  const worldgen::SceneryObject* best = nullptr;
  double best_d = 15.0;
  for (const auto& s : w.scenery()) {
    double d = std::hypot(s.x - x, s.y - y);
    if (d < best_d) {
      best_d = d;
      best = &s;
    }
  }
  if (!best) return -1;
  const worldgen::ClassScenery tag = best->kind == worldgen::SceneryKind::outcrop ? worldgen::ClassScenery::rocky : worldgen::ClassScenery::forest;
  for (std::size_t k = 0; k < w.classes().size(); ++k)
    if (w.classes()[k].scenery == tag) return static_cast<std::int32_t>(k);
  return -1;
}

// a worker's simulator and renderer for one world, kept across that world's
// shards (building a renderer compiles shaders; reset() makes reuse exact)
struct WorldRig {
  std::size_t world = static_cast<std::size_t>(-1);
  std::unique_ptr<physics::VehicleSim> sim;
  std::unique_ptr<render::Renderer> renderer;
};

// one shard, start to finish; `progress(samples)` after every episode
dataset::ShardRecord make_shard(const TcvaConfig& c, const worldgen::World& world, const Job& job, const std::string& hash,
                                WorldRig& rig, const std::function<void(int)>& progress) {
  if (rig.world != job.world) {
    rig.renderer.reset();
    rig.sim = std::make_unique<physics::VehicleSim>(world, c.vehicle, c.sim);
    rig.renderer = std::make_unique<render::Renderer>(world, c.camera, c.render);
    rig.world = job.world;
  }
  physics::VehicleSim& sim = *rig.sim;
  render::Renderer& renderer = *rig.renderer;
  Rng rng(job_seed(c.seed, world.id(), job.shard));
  dataset::ShardWriter writer(job.path, attributes_for(c, world, job, hash), c.collect.compression);
  const int episode_steps = std::max(1, static_cast<int>(std::lround(c.collect.episode_seconds * c.sim.control_rate)));
  const std::size_t frame = static_cast<std::size_t>(c.camera.width) * c.camera.height * 3;
  int remaining = job.samples;
  std::int64_t index = 0;
  while (remaining > 0) {
    worldgen::Pose2 start = world.sample_spawn(rng);
    sim.reset(start);
    Explorer explorer(c.collect.exploration, c.sim.control_rate, c.vehicle.no_load_speed, rng.next());
    const int budget = std::min(episode_steps, remaining);
    dataset::Episode e;
    e.height = c.camera.height;
    e.width = c.camera.width;
    e.index = index++;
    e.start_x = start.x;
    e.start_y = start.y;
    e.start_yaw = start.yaw;
    e.image.reserve(frame * budget);
    std::string reason;
    run_episode(sim, &renderer, std::ref(explorer), budget, [&](const Observation& obs, const StepRecord& rec) {
      // the image and the labels come from the same tick: the frame rendered
      // right before this step, and the step's own result
      e.image.insert(e.image.end(), obs.image->rgb.begin(), obs.image->rgb.end());
      e.action.insert(e.action.end(), {static_cast<float>(rec.action.steer), static_cast<float>(rec.action.throttle),
                                       rec.action.lock ? 1.f : 0.f});
      const physics::Pose& p = obs.pose;
      const physics::Pose& q = rec.result.pose;
      e.pose.insert(e.pose.end(), {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z),
                                   static_cast<float>(p.roll), static_cast<float>(p.pitch), static_cast<float>(p.yaw)});
      e.pose_after.insert(e.pose_after.end(), {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z),
                                               static_cast<float>(q.roll), static_cast<float>(q.pitch), static_cast<float>(q.yaw)});
      const physics::StepResult& r = rec.result;
      e.speed.push_back(static_cast<float>(r.speed));
      e.terrain.push_back(r.terrain);
      e.terrain_now.push_back(world.class_at(p.x, p.y));
      e.scenery_class.push_back(scenery_class_at(world, p.x, p.y));
      e.turbulence.push_back(static_cast<float>(r.turbulence));
      e.turbulence_class.push_back(r.turbulence_class);
      e.collision.push_back(r.collision);
      e.stuck.push_back(r.stuck);
      e.slip.push_back(r.slip);
      e.slip_fraction.push_back(static_cast<float>(r.slip_fraction));
      e.traction_deficit.push_back(static_cast<float>(r.traction_deficit));
      e.out_of_bounds.push_back(r.out_of_bounds);
      e.flipped.push_back(r.flipped);
      e.done.push_back(0);
      if (auto end = episode_end(r)) reason = dataset::end_name(*end);
      return reason.empty();
    });
    if (!reason.empty()) e.done.back() = 1;
    e.end_reason = !reason.empty() ? reason : e.steps() == episode_steps ? dataset::kTimeLimit : dataset::kBudget;
    writer.add(e);
    remaining -= e.steps();
    progress(e.steps());
  }
  return writer.finish();
}

}  // namespace

std::pair<int, int> parse_shard_spec(const std::string& spec) {
  int i = -1, n = -1;
  char slash = 0;
  std::stringstream ss(spec);
  if (!(ss >> i >> slash >> n) || slash != '/' || !ss.eof() || n < 1 || i < 0 || i >= n)
    throw schema::ConfigError("--shard", 0, 0, "", "expected I/N with 0 <= I < N, got '" + spec + "'");
  return {i, n};
}

std::string collect_config_hash(const TcvaConfig& c, const std::string& world) {
  std::string text = world + "\n" + schema::to_yaml_string(generator_settings(c, world));
  for (const auto& w : c.worlds)
    if (w.name == world) text += schema::to_yaml_string(w);
  text += schema::to_yaml_string(c.vehicle) + schema::to_yaml_string(c.sim) + schema::to_yaml_string(c.camera) +
          schema::to_yaml_string(c.render) + schema::to_yaml_string(c.collect) + std::to_string(c.seed) + build::version();
  return files::digest(text);
}

namespace {

// the worlds collect.worlds selects (all when empty), as indices into `worlds`
std::vector<std::size_t> selected_worlds(const TcvaConfig& c, const std::vector<NamedWorld>& worlds) {
  std::vector<std::size_t> selected;
  for (std::size_t w = 0; w < worlds.size(); ++w) {
    bool wanted = c.collect.worlds.empty();
    for (const auto& name : c.collect.worlds) wanted = wanted || name == worlds[w].name;
    if (wanted) selected.push_back(w);
  }
  for (const auto& name : c.collect.worlds) {
    bool found = false;
    for (const auto& w : worlds) found = found || w.name == name;
    if (!found) throw Error("collect.worlds names '" + name + "', which is not a world of the run");
  }
  return selected;
}

}  // namespace

int shard_count(const CollectConfig& c) { return (c.samples + c.shard_samples - 1) / c.shard_samples; }

void collect_manifests(const TcvaConfig& c, const std::vector<NamedWorld>& worlds, const std::string& out_dir, bool complete) {
  for (std::size_t w : selected_worlds(c, worlds)) {
    const std::string dir = (fs::path(out_dir) / worlds[w].name).string();
    fs::create_directories(dir);
    dataset::Manifest m = dataset::scan_manifest(dir);
    if (m.config_hash.empty()) m.config_hash = collect_config_hash(c, worlds[w].name);
    m.expected_shards = shard_count(c.collect);
    if (complete && static_cast<int>(m.shards.size()) != m.expected_shards)
      throw NotReady(fmt::format("{} has {} complete shards of {}: collect the rest first", dir, m.shards.size(),
                                      m.expected_shards));
    dataset::write_manifest(dir, m);
  }
}

namespace {

// how a complete shard differs from its sidecar ("" when it does not): its size, and with verify its SHA-256
std::string shard_damage(const std::string& path, const dataset::ShardRecord& rec, bool verify) {
  if (!fs::exists(path)) return "is missing";
  const auto bytes = static_cast<std::int64_t>(fs::file_size(path));
  if (bytes != rec.bytes) return fmt::format("is {} bytes, its sidecar says {}", bytes, rec.bytes);
  if (verify && dataset::sha256_file(path) != rec.sha256) return "has another SHA-256 than its sidecar says";
  return "";
}

Error another_config(const std::string& sidecar, const std::string& hash, const std::string& ours) {
  return Error(fmt::format("{} belongs to another config (config_hash {}, this config {}): collect into a "
                           "new folder or remove it (`tcva run --force` replaces a run's data)",
                           sidecar, hash, ours));
}

}  // namespace

bool damaged_shards(const std::string& dir, int first, int last) {
  for (int k = first; k <= last; ++k) {
    const fs::path shard = fs::path(dir) / (shard_name(k) + ".h5");
    dataset::ShardRecord rec;
    std::string hash;
    if (dataset::read_sidecar(fs::path(shard).replace_extension(".json").string(), rec, hash) && !shard_damage(shard.string(), rec, false).empty())
      return true;
  }
  return false;
}

void refuse_shards_of_another_config(const TcvaConfig& c, const std::string& world, const std::string& dir) {
  if (!fs::is_directory(dir)) return;
  const std::string ours = collect_config_hash(c, world);
  std::vector<fs::path> sidecars;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind("shard_", 0) == 0 && e.path().extension() == ".json") sidecars.push_back(e.path());
  std::sort(sidecars.begin(), sidecars.end());
  for (const auto& p : sidecars) {
    dataset::ShardRecord rec;
    std::string hash;
    if (dataset::read_sidecar(p.string(), rec, hash) && hash != ours) throw another_config(p.string(), hash, ours);
  }
}

namespace {

// every shard of every selected world in a fixed order, this job's part of
// them, without the finished ones (counted in result); shards of another config refused
std::vector<Job> shards_to_make(const TcvaConfig& c, const std::vector<NamedWorld>& worlds, const CollectOptions& o,
                                const std::map<std::size_t, std::string>& hashes, CollectResult& result) {
  std::vector<Job> all;
  for (const auto& [w, hash] : hashes) {
    const std::string dir = (fs::path(o.out_dir) / worlds[w].name).string();
    const int n = shard_count(c.collect);
    for (int k = std::max(0, o.first_shard); k < n && (o.last_shard < 0 || k <= o.last_shard); ++k)
      all.push_back({w, k, n, std::min(c.collect.shard_samples, c.collect.samples - k * c.collect.shard_samples),
                     (fs::path(dir) / (shard_name(k) + ".h5")).string()});
  }
  std::vector<Job> todo;
  for (std::size_t g = 0; g < all.size(); ++g) {
    if (static_cast<int>(g % o.shard_count) != o.shard_index) continue;
    const Job& job = all[g];
    fs::path sidecar = fs::path(job.path).replace_extension(".json");
    dataset::ShardRecord rec;
    std::string hash;
    if (dataset::read_sidecar(sidecar.string(), rec, hash)) {
      if (hash != hashes.at(job.world)) throw another_config(sidecar.string(), hash, hashes.at(job.world));
      // a complete shard damaged since (missing, truncated, replaced, corrupted): made again, and said so
      const std::string damage = shard_damage(job.path, rec, o.verify);
      if (damage.empty()) {
        ++result.shards_skipped;
        continue;
      }
      spdlog::warn("collect: {} {}: making it again", job.path, damage);
      fs::remove(job.path);  // (a missing one too: remove is a no-op)
      fs::remove(sidecar);
      ++result.shards_repaired;
    }
    // leftovers of an interrupted attempt at this shard
    fs::create_directories(fs::path(job.path).parent_path());
    for (const auto& e : fs::directory_iterator(fs::path(job.path).parent_path()))
      if (e.path().filename().string().rfind(fs::path(job.path).filename().string() + ".tmp-", 0) == 0) fs::remove(e.path());
    todo.push_back(job);
  }
  return todo;
}

// a worker process: shards first, first + step, ... of todo, reported on fd as
// "p <samples>", "s <shard>" and "e <exit code> <message>" lines; it dies with its parent
[[noreturn]] void worker(const TcvaConfig& c, const std::vector<NamedWorld>& worlds, const std::vector<Job>& todo, std::size_t first,
                         std::size_t step, const std::map<std::size_t, std::string>& hashes, int fd) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  interrupt::install_worker_handlers();
  FILE* out = fdopen(fd, "w");
  int code = 0;
  try {
    WorldRig rig;
    for (std::size_t k = first; k < todo.size(); k += step) {
      const Job& job = todo[k];
      dataset::ShardRecord rec = make_shard(c, worlds[job.world].world, job, hashes.at(job.world), rig, [&](int n) {
        std::fprintf(out, "p %d\n", n);
        std::fflush(out);
      });
      dataset::write_sidecar(fs::path(job.path).parent_path().string(), rec, hashes.at(job.world));
      std::fprintf(out, "s %s\n", job.path.c_str());
      std::fflush(out);
    }
  } catch (const Interrupted& e) {
    // the shard in hand is dropped (its writer removes the temporary file), finished ones stay
    code = e.exit_code();
  } catch (const Error& e) {
    std::fprintf(out, "e %d %s\n", e.exit_code(), e.what());
    code = 1;
  } catch (const std::exception& e) {
    std::fprintf(out, "e %d %s\n", static_cast<int>(kExitBug), e.what());
    code = 1;
  }
  std::fclose(out);
  std::_Exit(code);
}

// a worker as the parent sees it: its process, the read end of its pipe and a partial line
struct Child {
  pid_t pid;
  int fd;
  std::string buffer;
};

// what the workers reported that went wrong: the first error's message and exit code first
struct WorkerErrors {
  std::vector<std::string> messages;
  int exit_code = kExitBug;
};

// reads the workers' lines until every pipe has closed, passing a stop request on to them
void follow_workers(std::vector<Child>& children, Progress& progress, CollectResult& result, WorkerErrors& errors) {
  std::vector<pollfd> fds;
  for (auto& ch : children) fds.push_back({ch.fd, POLLIN, 0});
  std::size_t open = children.size();
  bool passed_on = false;
  while (open > 0) {
    if (poll(fds.data(), fds.size(), 1000) < 0 && errno != EINTR) throw std::runtime_error("poll failed");
    // a stop request reaches the workers too (a `kill` of this process alone)
    if (const int sig = interrupt::requested(); sig && !passed_on) {
      for (auto& ch : children) kill(ch.pid, sig);
      passed_on = true;
    }
    for (std::size_t k = 0; k < fds.size(); ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP))) continue;
      char buf[4096];
      ssize_t n = read(fds[k].fd, buf, sizeof buf);
      if (n <= 0) {
        close(fds[k].fd);
        fds[k].fd = -1;
        --open;
        continue;
      }
      std::string& b = children[k].buffer;
      b.append(buf, static_cast<std::size_t>(n));
      for (auto nl = b.find('\n'); nl != std::string::npos; nl = b.find('\n')) {
        std::string line = b.substr(0, nl);
        b.erase(0, nl + 1);
        if (line.rfind("p ", 0) == 0) {
          long long s = std::stoll(line.substr(2));
          progress.add(s);
          result.samples_written += s;
        } else if (line.rfind("s ", 0) == 0) {
          ++result.shards_written;
        } else if (line.rfind("e ", 0) == 0) {
          // "e <exit code> <message>": a worker's Error keeps its exit code
          const std::size_t sp = line.find(' ', 2);
          errors.messages.push_back(line.substr(sp + 1));
          if (errors.messages.size() == 1) errors.exit_code = std::atoi(line.substr(2, sp - 2).c_str());
        }
      }
    }
  }
  for (auto& ch : children) {
    int status = 0;
    waitpid(ch.pid, &status, 0);
    if ((!WIFEXITED(status) || WEXITSTATUS(status) != 0) && !interrupt::requested())
      if (errors.messages.empty()) errors.messages.push_back(fmt::format("worker {} ended abnormally (status {})", ch.pid, status));
  }
}

}  // namespace

CollectResult collect(const TcvaConfig& c, const std::vector<NamedWorld>& worlds, const CollectOptions& o) {
  auto t0 = std::chrono::steady_clock::now();
  std::map<std::size_t, std::string> hashes;
  for (std::size_t w : selected_worlds(c, worlds)) hashes[w] = collect_config_hash(c, worlds[w].name);
  CollectResult result;
  const std::vector<Job> todo = shards_to_make(c, worlds, o, hashes, result);
  long long total = 0;
  for (const auto& j : todo) total += j.samples;
  spdlog::info("collect: {} shards to make ({} samples), {} already complete", todo.size(), total, result.shards_skipped);

  // worker processes: the renderer and Bullet are not shared across threads
  int workers = o.workers > 0 ? o.workers : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  workers = std::max(1, std::min<int>(workers, static_cast<int>(todo.size())));
  Progress progress(total, o.progress);
  std::vector<Child> children;
  std::fflush(nullptr);
  for (int w = 0; w < workers && !todo.empty(); ++w) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
    pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      close(fds[0]);
      worker(c, worlds, todo, static_cast<std::size_t>(w), static_cast<std::size_t>(workers), hashes, fds[1]);
    }
    close(fds[1]);
    children.push_back({pid, fds[0], ""});
  }
  WorkerErrors errors;
  follow_workers(children, progress, result, errors);
  progress.finish();
  // the manifests list every complete shard in each folder, whoever made it
  if (o.manifests) collect_manifests(c, worlds, o.out_dir);
  if (!errors.messages.empty()) throw Error("collect failed: " + errors.messages.front(), errors.exit_code);
  interrupt::check("collect (the finished shards are kept)");
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tcva::pipelines
