// `tcva run`'s drive and tune stages (table II): see run_stages.h
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "run_stages.h"
#include "tcva/pipelines/drive.h"
#include "tcva/schema/yaml_archive.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {

namespace {

// one stage of the drive phase: who drives where, and how much simulated time it is
struct DriveJob {
  std::string stage, who, world;  // world: empty for a tune job
  std::string policy;             // planner | random | straight | goal
  std::string lock = "policy";    // drive.lock of the job
  std::string checkpoint;         // planner: best/ of the model
  std::string lock_checkpoint;    // planner with plan.lock two_stage: best/ of its lock network
  bool tuned = false;             // with the CEM parameters tune found for `who`
  bool tune = false;              // a tune job (on tune.world)
  double sim_seconds = 0;         // episodes x episode length
};

// what a drive or tune stage depends on: the vehicle, the loop, the camera,
// the exploration (the references' policy, and the planner's throttle), the
// planner and model (for the planner), the world, and the episodes: drive's
// (who drives is the job's, not drive.policy) or, for a tune job, tune's alone
std::string drive_key(const TcvaConfig& c, const DriveJob& j, const std::string& world_key) {
  std::string k = schema::to_yaml_string(c.vehicle) + schema::to_yaml_string(c.sim) + schema::to_yaml_string(c.camera) +
                  schema::to_yaml_string(c.render) + schema::to_yaml_string(c.collect.exploration) + j.policy + j.world + world_key;
  if (j.policy == "planner") k += schema::to_yaml_string(c.plan) + files::read(j.checkpoint + "/state.json");
  if (!j.lock_checkpoint.empty()) k += files::read(j.lock_checkpoint + "/state.json");
  if (j.tune) {
    k += schema::to_yaml_string(c.tune);
  } else {
    DriveConfig d = c.drive;
    d.policy.clear();
    d.lock = j.lock;
    k += schema::to_yaml_string(d);
  }
  return files::digest(k);
}

// the run's ETA over the drive phase: wall seconds per simulated second,
// measured apart for the planner and for the cheap reference policies
class DriveClock {
 public:
  explicit DriveClock(double planner_left, double reference_left) : left_{reference_left, planner_left} {}
  void started(const DriveJob& j) {
    job_ = j.policy == "planner";
    job_t0_ = std::chrono::steady_clock::now();
  }
  // after each finished episode of the current job
  void episode(double sim_seconds) {
    left_[job_] -= sim_seconds;
    sim_[job_] += sim_seconds;
    wall_[job_] = wall_before_[job_] + elapsed();
  }
  void finished() { wall_before_[job_] = wall_[job_]; }
  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - job_t0_).count(); }
  double eta() const {
    // until the planner has a rate, guess it at 20x the reference's (a plan costs ~45 ms per 167 ms step)
    const double planner = sim_[1] > 0 ? wall_[1] / sim_[1] : sim_[0] > 0 ? 20 * wall_[0] / sim_[0] : 0.5;
    const double reference = sim_[0] > 0 ? wall_[0] / sim_[0] : planner / 20;
    return std::max(0.0, left_[1]) * planner + std::max(0.0, left_[0]) * reference;
  }

 private:
  double left_[2], sim_[2] = {0, 0}, wall_[2] = {0, 0}, wall_before_[2] = {0, 0};
  int job_ = 0;
  std::chrono::steady_clock::time_point job_t0_;
};

const worldgen::World& find_world(const std::vector<NamedWorld>& worlds, const std::string& name, const char* key) {
  for (const auto& w : worlds)
    if (w.name == name) return w.world;
  throw std::invalid_argument(fmt::format("{} names world '{}', which the run does not define", key, name));
}

// the config a job drives with: the run's, or the run's with tune's best.yaml merged in
TcvaConfig job_config(const LoadedConfig& lc, const RunFolder& rf, const DriveJob& j) {
  if (!j.tuned) return lc.config;
  return load_config(lc.file, lc.overrides, {(rf.tune(j.who) / "best.yaml").string()}).config;
}

void run_job(const LoadedConfig& lc, const RunFolder& rf, const std::vector<NamedWorld>& worlds, const DriveJob& j,
             DriveClock& clock) {
  TcvaConfig c = job_config(lc, rf, j);
  c.drive.policy = j.policy;
  c.drive.lock = j.lock;
  DriveOptions o;
  o.checkpoint = j.checkpoint;
  o.lock_checkpoint = j.lock_checkpoint;
  o.progress = false;
  const int episodes = static_cast<int>(j.tune ? c.tune.seeds.size() * static_cast<std::size_t>(c.tune.evaluations)
                                               : episode_seeds(c.drive).size());
  const double seconds = j.tune ? c.tune.seconds : c.drive.seconds;
  const int block = std::max(1, episodes / 10);
  int done = 0;
  clock.started(j);
  o.on_episode = [&](int, int) {
    clock.episode(seconds);
    if (++done % block == 0 || done == episodes)
      spdlog::info("{} {}: {} episodes of {}{}, {:.0f} s elapsed, run ETA {:.1f} min", j.stage, j.who, done, episodes,
                   j.tune ? " at most" : "", clock.elapsed(), clock.eta() / 60);
  };
  if (j.tune) {
    o.out_dir = rf.tune(j.who).string();
    tune(c, find_world(worlds, c.tune.world, "tune.world"), o);
  } else {
    o.out_dir = rf.drive(j.world, j.who, j.tuned).string();
    fs::remove_all(o.out_dir);  // a redone drive leaves no episodes of the last one
    drive(c, find_world(worlds, j.world, "experiment.drive_worlds"), o);
  }
  clock.finished();
}

}  // namespace

void run_drive_stages(const LoadedConfig& lc, const RunFolder& rf, const std::vector<NamedWorld>& worlds,
                      const std::string& world_key, Stages& stages) {
  const TcvaConfig& c = lc.config;
  const auto& ex = c.experiment;
  if (ex.drive_worlds.empty()) return;
  const double episode_s = static_cast<double>(episode_seeds(c.drive).size()) * c.drive.seconds;
  const double tune_s = static_cast<double>(c.tune.seeds.size()) * c.tune.evaluations * c.tune.seconds;
  // every job, in order: references and models per world, then tune, then the tuned models per world
  const bool two_stage = c.plan.lock == "two_stage";
  std::vector<double> shares{1.0};
  shares.insert(shares.end(), ex.drive_fractions.begin(), ex.drive_fractions.end());
  const std::vector<std::string> drive_worlds = drive_world_names(c);
  std::vector<DriveJob> jobs;
  auto model_job = [&](const std::string& type, std::uint64_t seed, double share, const std::string& lock) {
    DriveJob j;
    j.who = driver_name(type, seed, share, lock);
    j.policy = "planner";
    j.lock = lock;
    j.checkpoint = (rf.model(type, seed, share) / "best").string();
    if (two_stage) j.lock_checkpoint = (rf.lock_model(ex, type, seed, share) / "best").string();
    return j;
  };
  auto add_models = [&](bool tuned) {
    for (const auto& world : drive_worlds)
      for (auto seed : ex.drive_seeds)
        for (double share : shares)
          for (const auto& lock : ex.model_locks)
            for (const auto& type : ex.models) {
              if (tuned && (share < 1.0 || lock != ex.model_locks.front())) continue;  // tuning: the main models only
              DriveJob j = model_job(type, seed, share, lock);
              j.stage = fmt::format("drive_{}_{}{}", j.who, world, tuned ? "_tuned" : "");
              j.world = world;
              j.tuned = tuned;
              j.sim_seconds = episode_s;
              jobs.push_back(j);
            }
  };
  for (const auto& world : drive_worlds)
    for (const auto& name : ex.references) {
      const ReferencePolicy ref = reference_policy(name);
      DriveJob j;
      j.stage = fmt::format("drive_{}_{}", name, world);
      j.who = name;
      j.world = world;
      j.policy = ref.policy;
      j.lock = ref.lock;
      j.sim_seconds = episode_s;
      jobs.push_back(j);
    }
  add_models(false);
  if (ex.tune) {
    for (auto seed : ex.drive_seeds)
      for (const auto& type : ex.models) {
        DriveJob j = model_job(type, seed, 1.0, ex.model_locks.front());
        j.stage = "tune_" + j.who;
        j.tune = true;
        j.sim_seconds = tune_s;
        jobs.push_back(j);
      }
    add_models(true);
  }
  for (const auto& j : jobs)
    for (const auto& ckpt : {j.checkpoint, j.lock_checkpoint})
      if (!ckpt.empty() && !fs::exists(ckpt + "/state.json"))
        throw std::invalid_argument(fmt::format("stage {}: no trained model at {}", j.stage, ckpt));

  // the ETA counts the work of the jobs not yet stamped (a tuned job's key needs its tune first: counted as to do)
  double planner_left = 0, reference_left = 0;
  for (const auto& j : jobs)
    if (j.tuned || !stages.done(j.stage, drive_key(job_config(lc, rf, j), j, world_key)))
      (j.policy == "planner" ? planner_left : reference_left) += j.sim_seconds;
  DriveClock clock(planner_left, reference_left);
  for (const auto& j : jobs)
    stages.run(j.stage, drive_key(job_config(lc, rf, j), j, world_key), [&] { run_job(lc, rf, worlds, j, clock); });
}

}  // namespace tcva::pipelines
