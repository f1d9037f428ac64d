#pragma once
// the one YAML file a run is configured from: worlds, vehicle, simulation,
// camera, renderer and, per stage, what that stage does. Every section is a
// plain struct with a visit() function (see tcva/schema/spec.h), so loading,
// `tcva config` (dump) and `tcva config --explain` (documentation) never drift.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tcva/learn/config.h"
#include "tcva/learn/train.h"
#include "tcva/physics/vehicle_config.h"
#include "tcva/pipelines/exploration_config.h"
#include "tcva/plan/config.h"
#include "tcva/plan/tuner.h"
#include "tcva/render/camera.h"
#include "tcva/render/renderer.h"
#include "tcva/schema/spec.h"
#include "tcva/schema/yaml_include.h"
#include "tcva/worldgen/generate.h"

namespace tcva::pipelines {

// a world of the run: generated, or derived from an earlier one
struct WorldSpec {
  std::string name;
  std::string from;                     // an earlier world's name: derive from it
  std::vector<int> swap_classes;        // with `from`: class c becomes swap_classes[c]
  std::optional<std::uint64_t> reseed;  // with `from`: the same generator settings, another seed
  std::optional<worldgen::WorldGenConfig> generate;  // without `from`
  std::optional<worldgen::Palette> palette;          // with `from`: other colours and tree species (a visually distinct twin)
  template <class V>
  void visit(V& v) {
    v("name", name, "world name; also its folder name", schema::Spec().required());
    v("from", from, "derive from this earlier world instead of generating");
    v("swap_classes", swap_classes, "with 'from': permutation of class ids (the generalisation twin)");
    v("reseed", reseed, "with 'from': regenerate with the same settings and this seed");
    v("generate", generate, "generator settings (worlds without 'from')");
    v("palette", palette, "with 'from': the derived world's colours and tree species (a visually distinct twin)");
  }
};

// what `tcva collect` records: per world, `samples` control steps of random
// exploration, cut into shards of `shard_samples` (the last may be shorter)
struct CollectConfig {
  std::vector<std::string> worlds;  // empty: every world of the run
  int samples = 1200;
  int shard_samples = 300;
  double episode_seconds = 30;      // time limit of an episode [s]
  int compression = 1;              // gzip level of the images, 0 = none
  ExplorationConfig exploration;
  template <class V>
  void visit(V& v) {
    v("worlds", worlds, "worlds to collect in (empty: all)");
    v("samples", samples, "samples (control steps) per world", schema::Spec().range(1, 100000000));
    v("shard_samples", shard_samples, "samples per shard file", schema::Spec().range(1, 10000000));
    v("episode_seconds", episode_seconds, "episode time limit [s]", schema::Spec().above(0).max(36000));
    v("compression", compression, "gzip level of the image datasets, 0 = off", schema::Spec().range(0, 9));
    v("exploration", exploration, "the random exploration policy");
  }
};

// rows of the drive tables that pool the episodes of several worlds (table III's "test": three test hills)
struct WorldGroup {
  std::string name;
  std::vector<std::string> worlds;
  template <class V>
  void visit(V& v) {
    v("name", name, "the row's name", schema::Spec().required());
    v("worlds", worlds, "drive worlds whose episodes the row pools");
  }
};

// an ablation over one terrain class's friction: every driver drives every
// drive world once per value, in a copy of the world that differs only there
struct FrictionSweep {
  std::string terrain;         // class name
  std::vector<double> values;  // its friction coefficient mu
  template <class V>
  void visit(V& v) {
    v("terrain", terrain, "terrain class whose friction is varied");
    v("values", values, "its friction coefficients mu (empty: no sweep)", schema::Spec().above(0).max(3));
  }
};

// a key's choices with "" (none) first
inline std::vector<std::string> with_empty(std::vector<std::string> choices) {
  choices.insert(choices.begin(), "");
  return choices;
}

// who drives (drive.policy): the planner over a model, the collection's random
// exploration, straight ahead or towards the world's goal at the exploration's
// throttle, or a scripted action list
enum class DrivePolicy { planner, random, straight, goal, scripted };
inline constexpr schema::EnumName<DrivePolicy> kDrivePolicyNames[] = {{DrivePolicy::planner, "planner"}, {DrivePolicy::random, "random"},
                                                               {DrivePolicy::straight, "straight"}, {DrivePolicy::goal, "goal"},
                                                               {DrivePolicy::scripted, "scripted"}};
constexpr const auto& enum_names(DrivePolicy) { return kDrivePolicyNames; }

// the lock a drive applies (drive.lock, experiment.model_locks): what the policy chose, never, always, or the expert rule
enum class DriveLock { policy, off, on, expert };
inline constexpr schema::EnumName<DriveLock> kDriveLockNames[] = {
    {DriveLock::policy, "policy"}, {DriveLock::off, "off"}, {DriveLock::on, "on"}, {DriveLock::expert, "expert"}};
constexpr const auto& enum_names(DriveLock) { return kDriveLockNames; }

// the reference policies of experiment.references (reference_policy: what each drives with)
enum class Reference { random, straight, never_lock, always_lock, expert_lock };
inline constexpr schema::EnumName<Reference> kReferenceNames[] = {{Reference::random, "random"}, {Reference::straight, "straight"},
                                                           {Reference::never_lock, "never_lock"}, {Reference::always_lock, "always_lock"},
                                                           {Reference::expert_lock, "expert_lock"}};
constexpr const auto& enum_names(Reference) { return kReferenceNames; }

// plan.lock two_stage: a lock network per model type, seed and share, or one per seed shared by all
enum class LockNetworks { each, shared };
inline constexpr schema::EnumName<LockNetworks> kLockNetworksNames[] = {{LockNetworks::each, "each"}, {LockNetworks::shared, "shared"}};
constexpr const auto& enum_names(LockNetworks) { return kLockNetworksNames; }

// the paper's table a report sets beside ours (none: "")
enum class Paper { none, table_I, table_II, table_III };
inline constexpr schema::EnumName<Paper> kPaperNames[] = {
    {Paper::none, ""}, {Paper::table_I, "table_I"}, {Paper::table_II, "table_II"}, {Paper::table_III, "table_III"}};
constexpr const auto& enum_names(Paper) { return kPaperNames; }

// which models `tcva run` trains and compares, over which seeds
struct ExperimentConfig {
  std::vector<std::string> models = learn::model_type_names();
  std::vector<std::uint64_t> seeds{1};
  int overlays = 8;  // fig. 5 rows: validation and test images, every model side by side
  Paper paper = Paper::none;  // the paper's table to set beside ours in the report
  std::string about;  // what the experiment shows and which world served which purpose (the report's opening)
  // fig. 6: every model retrained on these shares of the training split (1.0, the full set, is the main run)
  std::vector<double> fractions;
  std::vector<std::uint64_t> fraction_seeds{1};
  // table II: the models of drive_seeds drive drive.episodes on each of drive_worlds, and so do the references
  std::vector<std::string> drive_worlds;
  std::vector<std::uint64_t> drive_seeds{1};
  std::vector<Reference> references;
  bool tune = false;  // NLopt on tune.world per driven model, then every drive again with the tuned CEM
  std::vector<double> drive_fractions;       // table III: the smaller training sets whose models drive too
  std::vector<DriveLock> model_locks{DriveLock::policy};  // each model drives once per drive.lock rule (the lock-policy ablation)
  LockNetworks lock_networks = LockNetworks::each;        // plan.lock two_stage: a lock network per model, or one shared by all
  std::string lock_network_type;             // lock_networks shared: its model type (empty: the first of models)
  std::vector<WorldGroup> world_groups;      // drive tables' rows pooling worlds (empty: a row per drive world)
  FrictionSweep friction_sweep;
  std::string models_from;  // another run's name: drive its trained models, collect and train nothing (re-drive ablations)
  std::string compare_with;  // another run's name: the report sets this run's test accuracy beside its results.json, seed by seed, and (the hill) its planners' route beside the base's, start by start
  template <class V>
  void visit(V& v) {
    v("models", models, "model types to train and compare (empty: no training)",
      schema::Spec().one_of(learn::model_type_names()));
    v("seeds", seeds, "training seeds; results are reported as mean +- sigma over them");
    v("overlays", overlays, "attention overlay rows (validation and test images, every model side by side)",
      schema::Spec().range(0, 1000));
    v("paper", paper, "the paper's table set beside ours in the report (empty: none)");
    v("about", about, "the report's opening: what the experiment shows, which world served which purpose");
    v("fractions", fractions, "fig. 6: shares of the training split every model is also trained on (the full set is the main run)",
      schema::Spec().above(0).max(1));
    v("fraction_seeds", fraction_seeds, "fig. 6: the seeds of the smaller training sets");
    v("drive_worlds", drive_worlds, "table II: worlds every model and reference policy drives in (empty: no drive stage)");
    v("drive_seeds", drive_seeds, "table II: the training seeds whose models drive");
    v("references", references, "reference policies driven on the same starts: random exploration, straight ahead, "
      "or towards the goal with the lock never, always or by the expert rule (the hill's lock-matters check)");
    v("tune", tune, "NLopt-tune each driven model's CEM on tune.world, then drive again with the tuned parameters");
    v("drive_fractions", drive_fractions, "table III: shares of experiment.fractions whose models also drive",
      schema::Spec().above(0).below(1));
    v("model_locks", model_locks, "each model drives once per lock rule: policy (the planner's plan.lock, e.g. the learned "
      "lock network), off, on, or the expert rule");
    v("lock_networks", lock_networks, "plan.lock two_stage: each model type, seed and share trains its own lock network "
      "(the paper), or shared: the first model type's on the whole training split locks for every planner of its seed "
      "(a third of the training time)");
    v("lock_network_type", lock_network_type, "lock_networks shared: the shared lock network's model type, trained "
      "even when no planner is of that type, so that an ablation driving fewer models keeps the main run's lock "
      "(empty: the first of experiment.models)",
      schema::Spec().one_of(with_empty(learn::model_type_names())));
    v("world_groups", world_groups, "rows of the drive tables that pool several drive worlds' episodes (empty: one row per world)");
    v("friction_sweep", friction_sweep, "ablation: drive every world again with one class's friction at each value");
    v("models_from", models_from, "drive the trained models of this other run (runs/<models_from>/models/) and train "
      "none: an ablation that only re-drives (empty: this run trains its own)");
    v("compare_with", compare_with, "a matched ablation's base run (runs/<compare_with>/results.json, on the same worlds): "
      "the report gives the paired differences over the seeds both finished, and on the hill each planner's route "
      "minus the base's of the same type, seed and share, start by start (empty: none)");
  }
};

// a reference policy of experiment.references: which drive.policy and drive.lock it drives with
struct ReferencePolicy {
  DrivePolicy policy;
  DriveLock lock;
};
inline ReferencePolicy reference_policy(Reference r) {
  switch (r) {
    case Reference::random: return {DrivePolicy::random, DriveLock::policy};
    case Reference::straight: return {DrivePolicy::straight, DriveLock::policy};
    case Reference::never_lock: return {DrivePolicy::goal, DriveLock::off};
    case Reference::always_lock: return {DrivePolicy::goal, DriveLock::on};
    case Reference::expert_lock: return {DrivePolicy::goal, DriveLock::expert};
  }
  throw std::logic_error("reference_policy: an unnamed reference");
}

// what `tcva drive` runs: episodes from shared start poses (a start depends
// only on its seed and the world, so every model sees the same starts)
struct DriveConfig {
  std::string world = "train";       // world of the run (`tcva drive --world DIR` overrides)
  int episodes = 4;                  // episodes when `seeds` is empty (seeds 1..episodes)
  std::vector<std::uint64_t> seeds;  // episode seeds
  double seconds = 30;               // episode length [s]
  DrivePolicy policy = DrivePolicy::planner;
  DriveLock lock = DriveLock::policy;
  double goal_gain = 1.5;            // goal policy: steer per radian of bearing to the goal
  int frame_strips = 2;              // episodes drawn as first-person frame strips
  int strip_frames = 8;              // frames per strip
  int strip_every = 6;               // control steps between strip frames
  template <class V>
  void visit(V& v) {
    v("world", world, "world of the run to drive in");
    v("episodes", episodes, "episodes when seeds is empty", schema::Spec().range(1, 1000000));
    v("seeds", seeds, "episode seeds (start poses and all randomness); empty: 1..episodes");
    v("seconds", seconds, "episode length [s]", schema::Spec().above(0).max(36000));
    v("policy", policy, "who drives: the planner, the collection's random exploration, straight ahead at the "
      "exploration's throttle, towards the world's goal at that throttle, or a scripted action list");
    v("lock", lock, "differential lock: as the policy chose (the planner's plan.lock), never, always, or the expert "
      "rule of collect.exploration.lock (lock while slipping, then expert_hold_steps)");
    v("goal_gain", goal_gain, "goal policy: steering per radian of bearing to the goal", schema::Spec().range(0, 100));
    v("frame_strips", frame_strips, "episodes drawn as frame strips with the best rollouts", schema::Spec().range(0, 1000));
    v("strip_frames", strip_frames, "frames per strip", schema::Spec().range(1, 1000));
    v("strip_every", strip_every, "control steps between strip frames", schema::Spec().range(1, 100000));
  }
};

// what a scheduler gives one job of a phase (`scripts/slurm_submit.sh`)
struct JobResources {
  int cpus = 2;
  int memory_mb = 8000;
  int minutes = 240;  // wall-time limit
  template <class V>
  void visit(V& v) {
    v("cpus", cpus, "cores per job (sbatch --cpus-per-task)", schema::Spec().range(1, 1024));
    v("memory_mb", memory_mb, "memory per job [MB] (sbatch --mem)", schema::Spec().range(100, 4000000));
    v("minutes", minutes, "wall-time limit per job [min] (sbatch --time)", schema::Spec().range(1, 100000));
  }
};

// how `tcva run --list-jobs` cuts a run into independent jobs, and what each
// kind of job asks of a cluster. Nothing here changes a result: the same run
// cut differently gives the same bytes (only the report, which records the
// config, is redone)
struct ClusterConfig {
  int collect_shards = 8;    // shards per collect job
  int drive_episodes = 0;    // episodes per drive job (0: a drive's episodes in one job)
  double stale_after = 120;  // seconds without a heartbeat after which a job's claim is taken over
  std::string partition;     // sbatch --partition (empty: the cluster's default)
  JobResources small{1, 4000, 60};  // worldgen, dataset manifests, merges, report
  JobResources collect{2, 8000, 240};
  JobResources train{2, 8000, 480};
  JobResources evaluate{2, 8000, 60};
  JobResources drive{2, 8000, 240};
  JobResources tune{2, 8000, 480};
  template <class V>
  void visit(V& v) {
    v("collect_shards", collect_shards, "shards per collect job", schema::Spec().range(1, 1000000));
    v("drive_episodes", drive_episodes, "episodes per drive job (0: all of a drive in one job)", schema::Spec().range(0, 1000000));
    v("stale_after", stale_after, "seconds without a heartbeat after which another process takes a job's claim over",
      schema::Spec().above(0).max(86400));
    v("partition", partition, "Slurm partition of every job (empty: the cluster's default)");
    v("small", small, "resources of the small jobs: worldgen, dataset manifests, drive merges, report (a dataset's inspection runs as a train job)");
    v("collect", collect, "resources of a collect job");
    v("train", train, "resources of a training job");
    v("evaluate", evaluate, "resources of an evaluation or overlay job");
    v("drive", drive, "resources of a drive job");
    v("tune", tune, "resources of a tuning job");
  }
};

// the hill's lock network (paper IV-F): H = 2, predicting slip
inline learn::ModelConfig default_lock_model() {
  learn::ModelConfig m;
  m.horizon = 2;
  m.events = {learn::EventConfig{"slip", 1.0}};
  return m;
}

// the lock network's own data (paper IV-F: lock and slip must not be
// confounded): collected like `collect` (its worlds, episodes, steering and
// throttle) with its own random stream and this lock rule; the steering data
// keeps collect's (the expert lock). samples 0: the lock networks train on
// collect's data
struct LockDataConfig {
  int samples = 0;  // per world
  LockConfig lock{ExplorationLock::random, 0.5};
  template <class V>
  void visit(V& v) {
    v("samples", samples, "samples per world of the lock networks' own data (0: they train on collect's)",
      schema::Spec().range(0, 100000000));
    v("lock", lock, "its lock rule (random with switch_prob 0.5: a fresh fair coin every step, whatever the state)");
  }
};

struct TcvaConfig {
  std::string name = "run";
  std::uint64_t seed = 1;
  int threads = 0;  // 0: all cores
  std::vector<WorldSpec> worlds;
  physics::VehicleConfig vehicle;
  physics::SimConfig sim;
  render::CameraConfig camera;
  render::RenderConfig render;
  CollectConfig collect;
  learn::ModelConfig model;
  learn::ModelConfig lock_model = default_lock_model();
  LockDataConfig lock_data;
  learn::TrainConfig train;
  ExperimentConfig experiment;
  plan::PlanConfig plan;
  DriveConfig drive;
  plan::TuneConfig tune;
  ClusterConfig cluster;
  template <class V>
  void visit(V& v) {
    v("name", name, "run name; `tcva run` writes runs/<name>/", schema::Spec().required());
    v("seed", seed, "seed of every random choice a stage makes (worlds have their own)");
    v("threads", threads, "worker threads, 0 = all cores", schema::Spec().range(0, 256));
    v("worlds", worlds, "the run's worlds, in order; a derived world names an earlier one");
    v("vehicle", vehicle, "the buggy");
    v("sim", sim, "simulation rates and event labelling");
    v("camera", camera, "the buggy's camera");
    v("render", render, "the headless renderer");
    v("collect", collect, "data collection (`tcva collect`)");
    v("model", model, "the event-predictive model");
    v("lock_model", lock_model, "plan.lock two_stage: the lock network, trained beside each model with its type "
      "(short horizon, predicting slip given steering and lock)");
    v("lock_data", lock_data, "plan.lock two_stage: the lock networks' own data, the lock drawn independently of the state");
    v("train", train, "training (`tcva train`)");
    v("experiment", experiment, "what `tcva run` trains and compares");
    v("plan", plan, "the CEM planner over a trained model");
    v("drive", drive, "closed-loop driving (`tcva drive`)");
    v("tune", tune, "NLopt tuning of plan.cem (`tcva tune`)");
    v("cluster", cluster, "how `tcva run --list-jobs` cuts the run into jobs, and their resources (docs/cluster.md)");
  }
};

struct LoadedConfig {
  TcvaConfig config;
  std::string file;
  YAML::Node root;  // the merged tree after overrides
  std::vector<schema::YamlLayer> layers;  // every file that went into it, in merge order (for error locations)
  std::vector<std::string> overrides;  // "key=value": included fragments' first, then --set's
  std::vector<std::string> sources;    // where each override came from (for error messages)
};

// loads the file with the files its `include:` names (schema/yaml_include.h),
// merges the extra `includes` over it (e.g. `tcva tune`'s best.yaml, `tcva
// drive --include`; they may include files too), applies "key=value"
// overrides and checks everything a struct field cannot check alone; throws
// schema::ConfigError naming the file, line and key that set a bad value
LoadedConfig load_config(const std::string& path, const std::vector<std::string>& overrides = {},
                         const std::vector<std::string>& includes = {});

// the built-in defaults (named `name`) with "key=value" overrides, checked
// exactly as a file's config is (for commands whose CONFIG is optional)
LoadedConfig load_defaults(const std::string& name, const std::vector<std::string>& overrides = {});

// the resolved config as YAML text (what `tcva config` prints and runs record)
std::string dump(const TcvaConfig& config);

// what collects the lock networks' own data (lock_data): the config with
// collect.samples and collect.exploration.lock from lock_data, and a seed of
// its own so that its episodes are not collect's with another lock
TcvaConfig lock_data_collect(const TcvaConfig& config);

}  // namespace tcva::pipelines
