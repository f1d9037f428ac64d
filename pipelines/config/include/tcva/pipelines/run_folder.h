#pragma once
// where everything lives in a run folder runs/<name>/ (private to pipelines):
// the one place that spells the layout docs/cli.md documents
#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tcva/pipelines/config.h"

namespace tcva::pipelines {

struct RunFolder {
  std::filesystem::path dir;
  std::filesystem::path models_dir;  // models/, or another run's (experiment.models_from: drive its models, train none)
  explicit RunFolder(std::filesystem::path d) : dir(std::move(d)), models_dir(dir / "models") {}
  // the run folder of a config under `runs`
  static RunFolder of(const TcvaConfig& c, const std::filesystem::path& runs) {
    RunFolder rf(runs / c.name);
    if (!c.experiment.models_from.empty()) rf.models_dir = runs / c.experiment.models_from / "models";
    return rf;
  }
  std::filesystem::path worlds() const { return dir / "worlds"; }
  std::filesystem::path data() const { return dir / "data"; }
  std::filesystem::path data(const std::string& world) const { return dir / "data" / world; }
  // lock_data/<world>/: the lock networks' own data (lock_data.samples > 0)
  std::filesystem::path lock_data() const { return dir / "lock_data"; }
  // models/<type>_seed<s>/: checkpoints/, best/, metrics.csv, {train,validation,test}/evaluation.json
  // (a smaller training set of fig. 6: models/<type>_seed<s>_frac<percent>/)
  // (plan.lock two_stage: its lock network beside it, models/lock_<type>_seed<s>[_frac<percent>]/)
  std::filesystem::path model(const std::string& type, std::uint64_t seed, double fraction = 1.0, bool lock = false) const {
    return models_dir / ((lock ? "lock_" : "") + model_name(type, seed, fraction));
  }
  // the lock network a planner of a type, seed and share plans its lock with:
  // its own, or (experiment.lock_networks shared) the shared type's on the whole split
  std::filesystem::path lock_model(const ExperimentConfig& ex, const std::string& type, std::uint64_t seed, double fraction) const {
    if (ex.lock_networks == LockNetworks::shared && !ex.models.empty()) return model(shared_lock_type(ex), seed, 1.0, true);
    return model(type, seed, fraction, true);
  }
  // experiment.lock_networks shared: experiment.lock_network_type, or the first model type
  static std::string shared_lock_type(const ExperimentConfig& ex) {
    return ex.lock_network_type.empty() ? ex.models.front() : ex.lock_network_type;
  }
  static std::string model_name(const std::string& type, std::uint64_t seed, double fraction) {
    if (fraction >= 1.0) return fmt::format("{}_seed{}", type, seed);
    return fmt::format("{}_seed{}_frac{}", type, seed, fraction_percent(fraction));
  }
  // drive/<world>/<who>[_tuned]/: tcva drive's output (who: a reference policy, or <type>_seed<s>)
  std::filesystem::path drive(const std::string& world, const std::string& who, bool tuned = false) const {
    return dir / "drive" / world / (who + (tuned ? "_tuned" : ""));
  }
  // tune/<type>_seed<s>/: trace.csv, best.yaml, tune.json
  std::filesystem::path tune(const std::string& who) const { return dir / "tune" / who; }
  static std::string fraction_percent(double f) { return fmt::format("{:g}", f * 100); }
  std::filesystem::path overlays() const { return dir / "overlays"; }
  std::filesystem::path plots() const { return dir / "plots"; }
};

// who drives: a model of a seed (of a smaller training set; with a lock rule
// other than its planner's), as drive/ and tune/ name it
inline std::string driver_name(const std::string& type, std::uint64_t seed, double fraction = 1.0,
                               DriveLock lock = DriveLock::policy) {
  return RunFolder::model_name(type, seed, fraction) + (lock == DriveLock::policy ? "" : "_lock_" + schema::name_of(lock));
}

// a friction-sweep copy of a drive world: <world>_<terrain><mu>
inline std::string friction_world(const std::string& world, const std::string& terrain, double mu) {
  return fmt::format("{}_{}{:g}", world, terrain, mu);
}

// a model type (or reference policy) as the paper's tables name it
inline std::string model_label(const std::string& type) {
  for (const auto& t : learn::model_types())
    if (type == t.name) return t.label;
  if (type == "random") return "random exploration";
  if (type == "straight") return "straight ahead";
  if (type == "never_lock") return "to the goal, never lock";
  if (type == "always_lock") return "to the goal, always lock";
  if (type == "expert_lock") return "to the goal, expert lock";
  return type;
}

// the worlds the drive stages drive in: experiment.drive_worlds, each followed
// by its friction-sweep copies
inline std::vector<std::string> drive_world_names(const TcvaConfig& c) {
  std::vector<std::string> out;
  const FrictionSweep& fs = c.experiment.friction_sweep;
  for (const auto& w : c.experiment.drive_worlds) {
    out.push_back(w);
    for (double mu : fs.values) out.push_back(friction_world(w, fs.terrain, mu));
  }
  return out;
}

}  // namespace tcva::pipelines
