#include "tcva/pipelines/experiment_plan.h"

#include <fmt/format.h>

#include <algorithm>

#include "tcva/base/error.h"
#include "tcva/learn/model_type.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {

namespace {

// what trains a network of a type: settings the type does not use at their defaults
learn::ModelConfig model_of(const TcvaConfig& c, const std::string& type, bool lock) {
  learn::ModelConfig mc = lock ? c.lock_model : c.model;
  mc.type = type;
  const learn::ModelConfig defaults;
  if (learn::model_type(type).trajectory_settings) {
    mc.upper_init_from_image = defaults.upper_init_from_image;
    mc.max_sky_fraction = defaults.max_sky_fraction;
  } else {
    mc.trajectory = defaults.trajectory;
    mc.sigma_max = defaults.sigma_max;
    mc.attention_weight = defaults.attention_weight;
  }
  return mc;
}

bool has(const ExperimentPlan& p, const std::string& id) {
  auto same = [&](const PlannedTraining& t) { return t.id == id; };
  return std::any_of(p.trainings.begin(), p.trainings.end(), same) || std::any_of(p.sweep.begin(), p.sweep.end(), same);
}

// one network, evaluated on its training split (train_sets), its validation split and the test world
void add_network(ExperimentPlan& p, std::vector<PlannedTraining>& to, const TcvaConfig& c, const RunFolder& rf, const std::string& type,
                 std::uint64_t seed, double share, bool train_sets, bool lock) {
  PlannedTraining t;
  t.folder = rf.model(type, seed, share, lock);
  const std::string item = t.folder.filename().string();
  t.id = "train_" + item;
  if (has(p, t.id)) return;  // e.g. a shared lock network of a type no planner has, planned once
  t.type = type;
  t.seed = seed;
  t.share = share;
  t.lock = lock;
  t.model = model_of(c, type, lock);
  t.train = c.train;
  t.train.seed = seed;
  t.train.fraction = share;
  t.train_world = c.train.world;
  t.test_world = share < 1.0 ? "" : c.train.test_world;
  const bool own_data = lock && c.lock_data.samples > 0;
  t.data = own_data ? rf.lock_data() : rf.data();
  t.collect_job = own_data ? PlannedTraining::kLockDataJob : "collect";
  struct Set {
    const char* name;
    learn::Subset subset;
    std::string world;
  };
  for (const Set& set : {Set{"train", learn::Subset::train, c.train.world}, Set{"validation", learn::Subset::validation, c.train.world},
                         Set{"test", learn::Subset::all, c.train.test_world}}) {
    if (set.world.empty() || (!train_sets && std::string(set.name) == "train")) continue;
    t.evaluations.push_back({fmt::format("evaluate_{}_{}", item, set.name), set.name, set.subset, set.world, t.folder / set.name});
  }
  to.push_back(std::move(t));
}

// a model of a type, seed and share, and with plan.lock two_stage and
// experiment.lock_networks each its own lock network (paper IV-F: two networks)
void add_model(ExperimentPlan& p, std::vector<PlannedTraining>& to, const TcvaConfig& c, const RunFolder& rf, const std::string& type,
               std::uint64_t seed, double share, bool train_sets) {
  add_network(p, to, c, rf, type, seed, share, train_sets, false);
  if (c.plan.lock == plan::PlanLock::two_stage && c.experiment.lock_networks == LockNetworks::each)
    add_network(p, to, c, rf, type, seed, share, train_sets, true);
}

void plan_trainings(ExperimentPlan& p, const TcvaConfig& c, const RunFolder& rf) {
  const auto& ex = c.experiment;
  if (ex.models.empty() || !ex.models_from.empty()) return;  // data and models only for models this run trains
  if (ex.seeds.empty()) throw Error("experiment.models names models but experiment.seeds is empty");
  // seed by seed, every model of a seed before the next seed, so that a serial
  // run cut short still compares all models (over fewer seeds)
  for (auto seed : ex.seeds) {
    for (const auto& type : ex.models) add_model(p, p.trainings, c, rf, type, seed, 1.0, true);
    // experiment.lock_networks shared: the seed's one lock network, on the whole split, for all its planners
    if (c.plan.lock == plan::PlanLock::two_stage && ex.lock_networks == LockNetworks::shared)
      add_network(p, p.trainings, c, rf, RunFolder::shared_lock_type(ex), seed, 1.0, true, true);
  }
  if (ex.overlays > 0)
    for (const auto& type : ex.models) {
      const fs::path m = rf.model(type, ex.seeds.front());
      p.overlays.push_back({model_label(type), "train_" + m.filename().string(), m / "best"});
    }
  // fig. 6: every model again on smaller shares, smallest first within a seed
  if (ex.fractions.empty()) return;
  std::vector<double> shares = ex.fractions;
  std::sort(shares.begin(), shares.end());
  for (auto seed : ex.fraction_seeds)
    for (double f : shares)
      for (const auto& type : ex.models) {
        // the whole split is the main run's model (when that seed is one of the main seeds)
        if (f >= 1.0 && std::find(ex.seeds.begin(), ex.seeds.end(), seed) != ex.seeds.end()) continue;
        add_model(p, p.sweep, c, rf, type, seed, f, false);
      }
  p.sweep_before_drives = !ex.drive_fractions.empty();
}

// the trainings of this run that make a checkpoint (none for another run's models)
std::vector<std::string> makers(const ExperimentPlan& p, const std::string& checkpoint) {
  const std::string id = "train_" + fs::path(checkpoint).parent_path().filename().string();
  return has(p, id) ? std::vector<std::string>{id} : std::vector<std::string>{};
}

void plan_drives(ExperimentPlan& p, const TcvaConfig& c, const RunFolder& rf) {
  const auto& ex = c.experiment;
  if (ex.drive_worlds.empty()) return;
  const std::vector<std::string> worlds = drive_world_names(c);
  auto model_drive = [&](const Driver& d) {
    PlannedDrive j;
    j.driver = d;
    j.policy = DrivePolicy::planner;
    j.lock = d.lock;
    j.checkpoint = (rf.model(d.type, d.seed, d.share) / "best").string();
    if (c.plan.lock == plan::PlanLock::two_stage) j.lock_checkpoint = (rf.lock_model(ex, d.type, d.seed, d.share) / "best").string();
    for (const auto& ckpt : {j.checkpoint, j.lock_checkpoint})
      if (!ckpt.empty())
        for (const auto& id : makers(p, ckpt)) j.trainings.push_back(id);
    return j;
  };
  // tuning: the main models only (the whole data, the first lock rule)
  auto tuned_too = [&](const Driver& d) { return d.share >= 1.0 && d.lock == ex.model_locks.front(); };
  auto add_models = [&](bool tuned) {
    for (const auto& world : worlds)
      for (const Driver& d : model_drivers(ex)) {
        if (tuned && !tuned_too(d)) continue;
        PlannedDrive j = model_drive(d);
        j.id = fmt::format("drive_{}_{}{}", d.who, world, tuned ? "_tuned" : "");
        j.world = world;
        j.tuned = tuned;
        j.out = rf.drive(world, d.who, tuned);
        p.drives.push_back(std::move(j));
      }
  };
  for (const auto& world : worlds)
    for (Reference r : ex.references) {
      const ReferencePolicy ref = reference_policy(r);
      PlannedDrive j;
      j.driver = reference_driver(r);
      j.id = fmt::format("drive_{}_{}", j.driver.who, world);
      j.world = world;
      j.policy = ref.policy;
      j.lock = ref.lock;
      j.out = rf.drive(world, j.driver.who);
      p.drives.push_back(std::move(j));
    }
  add_models(false);
  if (!ex.tune) return;
  for (const Driver& d : model_drivers(ex)) {
    if (!tuned_too(d)) continue;
    PlannedDrive j = model_drive(d);
    j.id = "tune_" + d.who;
    j.world = c.tune.world;
    j.tune = true;
    j.out = rf.tune(d.who);
    p.drives.push_back(std::move(j));
  }
  add_models(true);
}

}  // namespace

ExperimentPlan plan_experiment(const TcvaConfig& c, const RunFolder& rf) {
  ExperimentPlan p;
  plan_trainings(p, c, rf);
  plan_drives(p, c, rf);
  return p;
}

std::vector<Driver> ExperimentPlan::references() const {
  std::vector<Driver> out;
  for (const auto& d : drives)
    if (!d.driver.model && std::none_of(out.begin(), out.end(), [&](const Driver& o) { return o.who == d.driver.who; }))
      out.push_back(d.driver);
  return out;
}

std::vector<Driver> ExperimentPlan::models(std::uint64_t seed, double share, DriveLock lock) const {
  std::vector<Driver> out;
  for (const Driver& d : models(seed))
    if (d.share == share && d.lock == lock) out.push_back(d);
  for (Driver& d : out) d.label = model_label(d.type);
  return out;
}

std::vector<Driver> ExperimentPlan::models(std::uint64_t seed) const {
  std::vector<Driver> out;
  for (const auto& d : drives)
    if (d.driver.model && !d.tune && !d.tuned && d.driver.seed == seed &&
        std::none_of(out.begin(), out.end(), [&](const Driver& o) { return o.who == d.driver.who; })) {
      out.push_back(d.driver);
      out.back().label = driver_label(d.driver);
    }
  return out;
}

TcvaConfig drive_inputs(const TcvaConfig& c, const PlannedDrive& d) {
  TcvaConfig in;
  in.vehicle = c.vehicle;
  in.sim = c.sim;
  in.camera = c.camera;
  in.render = c.render;
  in.collect.exploration = c.collect.exploration;
  in.model.ground_z = c.model.ground_z;
  if (d.policy == DrivePolicy::planner) in.plan = c.plan;
  in.drive = c.drive;
  in.drive.policy = d.policy;
  in.drive.lock = d.lock;
  if (d.policy != DrivePolicy::goal) in.drive.goal_gain = DriveConfig{}.goal_gain;  // only the goal policy steers by it
  if (d.tune) {
    // a tuning drives tune.seeds for tune.seconds, without pictures: of the drive settings it reads the lock rule alone
    in.drive = DriveConfig{};
    in.drive.policy = d.policy;
    in.drive.lock = d.lock;
    in.tune = c.tune;
  }
  return in;
}

}  // namespace tcva::pipelines
