#include "tcva/pipelines/experiment_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "tcva/base/files.h"
#include "tcva/pipelines/config.h"

namespace tcva::pipelines {
namespace {

const std::string kSource = TCVA_SOURCE_DIR;

TcvaConfig config_of(const std::string& file, const std::vector<std::string>& overrides = {}) {
  return load_config(kSource + "/configs/" + file, overrides).config;
}

std::vector<std::string> ids(const ExperimentPlan& p) {
  std::vector<std::string> out;
  for (const auto& t : p.trainings) out.push_back(t.id);
  for (const auto& t : p.sweep) out.push_back(t.id);
  return out;
}

// the plan spells the experiment once: every model of every seed, its lock
// network, the sweep's shares, and each drive reading checkpoints the plan
// trains (or none, for another run's models)
TEST(ExperimentPlan, EveryDriveReadsCheckpointsThePlanTrains) {
  const TcvaConfig c = config_of("icy_hill_tiny.yaml");
  const RunFolder rf("/runs/icy_hill_tiny");
  const ExperimentPlan p = plan_experiment(c, rf);
  const auto& ex = c.experiment;
  // a model and its own lock network per type and seed; the sweep's the same per share
  EXPECT_EQ(p.trainings.size(), 2 * ex.models.size() * ex.seeds.size());
  EXPECT_EQ(p.sweep.size(), 2 * ex.models.size() * ex.fraction_seeds.size() * ex.fractions.size());
  EXPECT_TRUE(p.sweep_before_drives);  // its smaller shares drive (table III)
  const std::vector<std::string> trained = ids(p);
  EXPECT_EQ(std::set<std::string>(trained.begin(), trained.end()).size(), trained.size()) << "a network planned twice";
  ASSERT_EQ(p.overlays.size(), ex.models.size());
  std::size_t references = 0, models = 0;
  for (const PlannedDrive& d : p.drives) {
    if (!d.driver.model) {
      ++references;
      EXPECT_TRUE(d.checkpoint.empty() && d.trainings.empty()) << d.id;
      continue;
    }
    ++models;
    EXPECT_EQ(d.policy, DrivePolicy::planner) << d.id;
    ASSERT_EQ(d.trainings.size(), 2u) << d.id << ": its model and its lock network";
    for (const auto& t : d.trainings) EXPECT_NE(std::find(trained.begin(), trained.end(), t), trained.end()) << d.id << " reads " << t;
    EXPECT_EQ(d.out, rf.drive(d.world, d.driver.who, d.tuned));
  }
  // every world of the friction sweep too; references before models
  const std::size_t worlds = drive_world_names(c).size();
  EXPECT_EQ(references, worlds * ex.references.size());
  EXPECT_EQ(models, worlds * ex.models.size() * ex.model_locks.size() * (1 + ex.drive_fractions.size()));
  EXPECT_FALSE(p.drives.front().driver.model);
  // the tables' drivers: the first seed's models at a share and lock rule, in the config's type order
  const std::vector<Driver> table = p.models(ex.drive_seeds.front(), 1.0, ex.model_locks.back());
  ASSERT_EQ(table.size(), ex.models.size());
  for (std::size_t k = 0; k < table.size(); ++k) EXPECT_EQ(table[k].type, ex.models[k]);
  EXPECT_EQ(p.references().size(), ex.references.size());

  // a re-drive of another run's models trains nothing, and its drives wait for no training
  const ExperimentPlan redrive = plan_experiment(config_of("icy_hill_tiny.yaml", {"experiment.models_from=another_run"}), rf);
  EXPECT_TRUE(redrive.trainings.empty() && redrive.sweep.empty());
  for (const PlannedDrive& d : redrive.drives) EXPECT_TRUE(d.trainings.empty()) << d.id;
}

// drives per world, then the tunings, then the tuned drives, each tuned drive after its tuning
TEST(ExperimentPlan, TuningsComeBetweenTheDrivesAndTheTunedDrives) {
  const TcvaConfig c = config_of("offroad_tiny.yaml");
  const ExperimentPlan p = plan_experiment(c, RunFolder("/runs/offroad_tiny"));
  std::size_t first_tune = p.drives.size(), last_tune = 0, first_tuned = p.drives.size(), last_untuned = 0;
  for (std::size_t k = 0; k < p.drives.size(); ++k) {
    const PlannedDrive& d = p.drives[k];
    if (d.tune) {
      first_tune = std::min(first_tune, k);
      last_tune = k;
      EXPECT_EQ(d.world, c.tune.world);
      EXPECT_EQ(d.id, "tune_" + d.driver.who);
    } else if (d.tuned) {
      first_tuned = std::min(first_tuned, k);
    } else {
      last_untuned = k;
    }
  }
  ASSERT_LT(first_tune, p.drives.size()) << "offroad_tiny tunes";
  EXPECT_LT(last_untuned, first_tune);
  EXPECT_LT(last_tune, first_tuned);
  EXPECT_FALSE(p.sweep_before_drives);  // table II: fig. 6's sweep after the drives
}

// a drive's key is the digest of drive_inputs: what a drive reads changes it, what it does not read leaves it alone
TEST(ExperimentPlan, ADrivesInputsHoldWhatItReadsAndNothingElse) {
  const TcvaConfig base = config_of("offroad_tiny.yaml");
  const ExperimentPlan p = plan_experiment(base, RunFolder("/runs/offroad_tiny"));
  const auto find = [&](auto pred) {
    const auto it = std::find_if(p.drives.begin(), p.drives.end(), pred);
    EXPECT_NE(it, p.drives.end());
    return *it;
  };
  const PlannedDrive planner = find([](const PlannedDrive& d) { return d.driver.model && !d.tune && !d.tuned; });
  const PlannedDrive reference = find([](const PlannedDrive& d) { return !d.driver.model; });
  const PlannedDrive tuning = find([](const PlannedDrive& d) { return d.tune; });
  // the digest a drive's key is made of (compared, not printed)
  auto inputs = [&](const PlannedDrive& d, const std::vector<std::string>& set) {
    return files::digest(dump(drive_inputs(config_of("offroad_tiny.yaml", set), d)));
  };
  for (const PlannedDrive& d : {planner, reference, tuning}) {
    const std::string same = inputs(d, {});
    // not read by any drive: the training, the report, the cluster, the thread count, the worlds' settings (the world key has those)
    for (const std::string& s : {"train.epochs=7", "experiment.overlays=5", "cluster.drive_episodes=2", "threads=1", "collect.samples=100"})
      EXPECT_EQ(inputs(d, {s}), same) << d.id << " with " << s;
    // read by every drive: the vehicle, the loop, the camera, the model's ground height (the frames' rollouts)
    for (const std::string& s : {"vehicle.mass=300", "sim.control_rate=5", "camera.width=64", "model.ground_z=-0.3"})
      EXPECT_NE(inputs(d, {s}), same) << d.id << " with " << s;
  }
  // the episodes and the pictures by the drives; a tuning drives tune's episodes, without pictures
  for (const std::string& s : {"drive.seconds=4", "drive.frame_strips=0"}) {
    EXPECT_NE(inputs(planner, {s}), inputs(planner, {})) << s;
    EXPECT_NE(inputs(reference, {s}), inputs(reference, {})) << s;
    EXPECT_EQ(inputs(tuning, {s}), inputs(tuning, {})) << s;
  }
  // the goal policy's gain by no drive of these policies
  EXPECT_EQ(inputs(planner, {"drive.goal_gain=2.5"}), inputs(planner, {}));
  // the planner only by the planner's drives, tune's settings only by the tunings
  EXPECT_NE(inputs(planner, {"plan.cem.samples=64"}), inputs(planner, {}));
  EXPECT_EQ(inputs(reference, {"plan.cem.samples=64"}), inputs(reference, {}));
  EXPECT_NE(inputs(tuning, {"tune.seconds=3"}), inputs(tuning, {}));
  EXPECT_EQ(inputs(planner, {"tune.seconds=3"}), inputs(planner, {}));
  // the job's policy and lock rule, not drive.policy's
  EXPECT_EQ(inputs(reference, {"drive.policy=planner"}), inputs(reference, {}));
  EXPECT_EQ(drive_inputs(base, reference).drive.policy, reference.policy);
}

}  // namespace
}  // namespace tcva::pipelines
