#pragma once
// An experiment as plain data: the config expanded once into every training
// (with its evaluations), fig. 5's models, and every drive and tune. The job
// graph (pipelines/run) adds one job per entry, keyed by the digest of what
// the entry's work receives; the reports (pipelines/report) read the same
// entries to find who drove where and how to name them. Nothing else spells
// out who trains or drives what: adding a table is a plan entry and a report
// section.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tcva/learn/config.h"
#include "tcva/learn/train.h"
#include "tcva/pipelines/config.h"
#include "tcva/pipelines/drivers.h"
#include "tcva/pipelines/run_folder.h"

namespace tcva::pipelines {

// a trained network's best checkpoint on one set
struct PlannedEvaluation {
  std::string id;      // its job: evaluate_<model>_<set>
  std::string set;     // train, validation or test
  learn::Subset subset;
  std::string world;   // the world whose collected data it reads
  std::filesystem::path out;  // models/<model>/<set>/
};

// one network of a type, seed and share of the training split. learn::train
// receives exactly `model` and `train`: settings the type does not use are
// left at their defaults, so changing them retrains only the models that use them
struct PlannedTraining {
  std::string id;  // its job: train_<model>
  std::string type;
  std::uint64_t seed = 0;
  double share = 1.0;
  bool lock = false;  // a lock network (plan.lock two_stage)
  learn::ModelConfig model;
  learn::TrainConfig train;
  std::string train_world;
  std::string test_world;  // tested every epoch; empty for the sweep's smaller shares (their evaluation tests them once)
  // the folder of world datasets it trains and is evaluated on, and the job
  // that completes them: data/ and collect, or for a lock network with
  // lock_data.samples > 0 lock_data/ and collect_lock
  std::filesystem::path data;
  std::string collect_job = "collect";
  bool reads_lock_data() const { return collect_job == kLockDataJob; }
  static constexpr const char* kLockDataJob = "collect_lock";
  std::filesystem::path folder;  // models/<model>/
  std::vector<PlannedEvaluation> evaluations;
  std::filesystem::path best() const { return folder / "best"; }
};

// a model of fig. 5, drawn side by side with the others on the same images
struct PlannedOverlayModel {
  std::string label, training;  // as the figure names it; the training that makes it
  std::filesystem::path checkpoint;
};

// one drive of a driver on a world, or (tune) the tuning of a model's CEM on tune.world
struct PlannedDrive {
  std::string id;  // its job: drive_<who>_<world>[_tuned], or tune_<who>
  Driver driver;
  std::string world;  // tune: tune.world
  DrivePolicy policy = DrivePolicy::planner;
  DriveLock lock = DriveLock::policy;
  bool tuned = false;  // with the CEM parameters its tuning found
  bool tune = false;   // a tuning, not a drive
  std::string checkpoint, lock_checkpoint;  // planner: best/ of the model and (plan.lock two_stage) of its lock network
  std::vector<std::string> trainings;       // the trainings of this run that make them (none for experiment.models_from's)
  std::filesystem::path out;                // drive/<world>/<who>[_tuned]/, or tune/<who>/
};

struct ExperimentPlan {
  // seed by seed, each type (then its lock network) before the next type; a
  // seed's shared lock network after its types
  std::vector<PlannedTraining> trainings;
  // fig. 6's smaller shares: seed by seed, smallest share first, type by type
  std::vector<PlannedTraining> sweep;
  // the sweep's models drive (experiment.drive_fractions): trained before the drives, else after them
  bool sweep_before_drives = false;
  std::vector<PlannedOverlayModel> overlays;  // fig. 5: the first seed's models (empty with experiment.overlays 0)
  // per world the references then the models; then the tunings; then the tuned drives per world
  std::vector<PlannedDrive> drives;

  // the untuned drivers of the drives, each once in plan order: the references,
  // or the models of a seed at a share and lock rule
  std::vector<Driver> references() const;
  std::vector<Driver> models(std::uint64_t seed, double share, DriveLock lock) const;
  // every model driver of a seed, labelled with its share and lock rule when they are not the defaults
  std::vector<Driver> models(std::uint64_t seed) const;
};

// the plan of a config run in its folder; throws tcva::Error for a plan the
// config cannot make (models without seeds)
ExperimentPlan plan_experiment(const TcvaConfig& config, const RunFolder& run);

// what a drive or tune receives of the run's config: the vehicle, the loop,
// the camera and the renderer, the exploration (the references' policy and
// the planner's throttle), the model's ground height (rollouts drawn in the
// frames), the planner (the planner's drives), the drive settings with the
// drive's policy and lock rule (goal_gain for the goal policy only; for a
// tuning, which drives tune's episodes without pictures, the lock rule alone),
// and tune's (a tuning). Everything else is left
// at its default, so that a drive's key, the digest of this config, holds
// every input of the drive and no other.
TcvaConfig drive_inputs(const TcvaConfig& config, const PlannedDrive& drive);

}  // namespace tcva::pipelines
