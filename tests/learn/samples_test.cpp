#include "tcva/learn/samples.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "tcva/dataset/episode_end.h"
#include "tcva/dataset/shard.h"
#include "tcva/learn/loss.h"

namespace fs = std::filesystem;

namespace tcva::learn {
namespace {

// `episodes` episodes of T steps driving straight at 1 m per step, ending
// with `end` (a collision on the last step when end is "collision"); frame t
// is a flat image of brightness 40 t
fs::path straight_dataset(const std::string& name, int T = 5, int episodes = 1, const std::string& end = "collision", int height = 4,
                          int width = 4, bool deficit = false) {
  fs::path dir = fs::temp_directory_path() / ("tcva_samples_" + name);
  fs::remove_all(dir);
  dataset::ShardAttributes a;
  a.world_id = "w";
  a.camera_K = {48, 0, 48, 0, 48, 36, 0, 0, 1};
  a.camera_T_robot_camera.assign(16, 0.0);
  for (int k = 0; k < 4; ++k) a.camera_T_robot_camera[k * 5] = 1;
  a.image_height = height;
  a.image_width = width;
  a.class_names = {"smooth", "rough"};
  a.turbulence_bins = {1.0};
  dataset::ShardWriter w((dir / "shard_00000.h5").string(), a, 0);
  for (int n = 0; n < episodes; ++n) {
  dataset::Episode e;
  e.index = n;
  e.height = height;
  e.width = width;
  const double yaw = 0.5;  // heading, so that the robot-frame conversion matters
  for (int t = 0; t < T; ++t) {
    e.image.insert(e.image.end(), static_cast<std::size_t>(height) * width * 3, static_cast<std::uint8_t>(height == 4 ? t : 40 * t));
    e.action.insert(e.action.end(), {0.1f * t, 1.f, 0.f});
    auto pose = [&](int k) {
      return std::vector<float>{static_cast<float>(k * std::cos(yaw)), static_cast<float>(k * std::sin(yaw)), 0, 0, 0,
                                static_cast<float>(yaw)};
    };
    auto p = pose(t), q = pose(t + 1);
    e.pose.insert(e.pose.end(), p.begin(), p.end());
    e.pose_after.insert(e.pose_after.end(), q.begin(), q.end());
    e.speed.push_back(6.f);
    e.terrain.push_back(t >= 2 ? 1 : 0);
    e.terrain_now.push_back(t >= 3 ? 1 : 0);
    e.scenery_class.push_back(0);
    e.turbulence.push_back(0.5f);
    e.turbulence_class.push_back(0);
    e.collision.push_back(end == "collision" && t == T - 1);
    e.stuck.push_back(0);
    e.slip.push_back(0);
    e.slip_fraction.push_back(0);
    if (deficit) e.traction_deficit.push_back(0.1f * static_cast<float>(t));
    e.out_of_bounds.push_back(end == "out_of_bounds" && t == T - 1);
    e.flipped.push_back(0);
    e.done.push_back(dataset::is_crash(end) && t == T - 1);
  }
  e.end_reason = end;
  w.add(e);
  }
  dataset::write_sidecar(dir.string(), w.finish(), "");
  dataset::Manifest m = dataset::scan_manifest(dir.string());
  m.expected_shards = 1;
  dataset::write_manifest(dir.string(), m);
  return dir;
}

// a no-attention model's config predicting collision alone, and its samples of a dataset folder
struct CollisionSet {
  ModelConfig mc;
  SampleSet s;
};
CollisionSet collision_set(const fs::path& dir, int horizon = 3, double positive_weight = 1) {
  CollisionSet c;
  c.mc.type = "no_attention";
  c.mc.horizon = horizon;
  c.mc.events = {EventConfig{"collision", 1, positive_weight}};
  Rng rng(1);
  c.s = build_samples(dataset::Dataset::open(dir.string()), c.mc, rng);
  return c;
}
SampleSet collision_samples(const fs::path& dir) { return collision_set(dir).s; }

// the lock label: a continuous event read step by step (the last step's past
// the end); shards collected before it was recorded are refused for it, naming the episode
TEST(Samples, TheTractionDeficitIsAContinuousLabelAndOlderShardsAreRefusedForIt) {
  ModelConfig mc;
  mc.horizon = 2;
  mc.events = {EventConfig{"traction_deficit", 1}};
  Rng rng(1);
  const fs::path dir = straight_dataset("deficit", 5, 1, "time_limit", 4, 4, true);
  SampleSet s = build_samples(dataset::Dataset::open(dir.string()), mc, rng);
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_FALSE(s.events[0].discrete);
  EXPECT_EQ(s.events[0].dims, 1);
  EXPECT_FLOAT_EQ(s.labels[0][3 * 2 + 0], 0.3f);
  EXPECT_FLOAT_EQ(s.labels[0][3 * 2 + 1], 0.4f);
  EXPECT_FLOAT_EQ(s.labels[0][4 * 2 + 1], 0.4f);  // past the end: the last step's
  const fs::path old = straight_dataset("no_deficit", 5, 1, "time_limit");
  try {
    build_samples(dataset::Dataset::open(old.string()), mc, rng);
    ADD_FAILURE() << "trained on a deficit the shards do not have";
  } catch (const dataset::DatasetError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("shard_00000.h5:episode_00000"), std::string::npos) << what;
    EXPECT_NE(what.find("no 'traction_deficit'"), std::string::npos) << what;
  }
  fs::remove_all(dir);
  fs::remove_all(old);
}

TEST(Samples, FuturePositionsLabelsAndBadgrPadding) {
  fs::path dir = straight_dataset("pad");
  dataset::Dataset d = dataset::Dataset::open(dir.string());
  ModelConfig mc;
  mc.horizon = 3;
  mc.events = {EventConfig{"terrain", 1}, EventConfig{"collision", 1}, EventConfig{"delta_position", 1}};
  Rng rng(1);
  SampleSet s = build_samples(d, mc, rng);
  ASSERT_EQ(s.size(), 5u);
  // sample t = 3: steps 3, 4 are real, then one padded step
  const std::size_t i = 3;
  EXPECT_EQ(s.mask[i * 3 + 0], 1.f);
  EXPECT_EQ(s.mask[i * 3 + 1], 1.f);
  EXPECT_EQ(s.mask[i * 3 + 2], 0.f);
  // positions in the robot frame at t: 1 m, 2 m straight ahead
  EXPECT_NEAR(s.positions[(i * 3 + 0) * 2], 1.0, 1e-5);
  EXPECT_NEAR(s.positions[(i * 3 + 0) * 2 + 1], 0.0, 1e-5);
  EXPECT_NEAR(s.positions[(i * 3 + 1) * 2], 2.0, 1e-5);
  // terrain labels are the steps' own (e_{t+1}); the collision stays 1 past the end
  EXPECT_EQ(s.labels[0][i * 3 + 0], 1.f);
  EXPECT_EQ(s.labels[1][i * 3 + 1], 1.f);
  EXPECT_EQ(s.labels[1][i * 3 + 2], 1.f);
  EXPECT_EQ(s.labels[1][0 * 3 + 0], 0.f);
  // and counts in the collision loss there (crash_mask), while the other events stay masked
  EXPECT_EQ(s.crash_mask[i * 3 + 1], 1.f);
  EXPECT_EQ(s.crash_mask[i * 3 + 2], 1.f);
  // delta position, robot frame: 1 m forward per step
  EXPECT_NEAR(s.labels[2][(i * 3 + 0) * 2], 1.0, 1e-5);
  EXPECT_NEAR(s.labels[2][(i * 3 + 0) * 2 + 1], 0.0, 1e-5);
  // padded actions are random, real ones recorded
  EXPECT_FLOAT_EQ(s.actions[(i * 3 + 0) * 3], 0.3f);
  EXPECT_EQ(s.terrain_now[i], 1);
  EXPECT_EQ(s.frame[4], 4);
  EXPECT_EQ(s.images[s.frame[4] * 48], 4);
  fs::remove_all(dir);
}

TEST(Samples, AfterATimeLimitThePaddedStepsTeachNothing) {
  fs::path dir = straight_dataset("time", 5, 1, "time_limit");
  SampleSet s = collision_samples(dir);
  // sample t = 3: steps 3, 4 real, step 5 padded and unknown
  EXPECT_EQ(s.crash_mask[3 * 3 + 1], 1.f);
  EXPECT_EQ(s.crash_mask[3 * 3 + 2], 0.f);
  EXPECT_EQ(s.labels[0][3 * 3 + 2], 0.f);
  fs::remove_all(dir);
}

// leaving the world is a crash on the step that left it, as a collision is on
// the step that hit: its collision label is 1 there, not from the next step on
TEST(Samples, LeavingTheWorldIsACollisionFromTheStepThatLeft) {
  for (const std::string end : {"collision", "out_of_bounds"}) {
    fs::path dir = straight_dataset("leave_" + end, 5, 1, end);
    SampleSet s = collision_samples(dir);
    // sample t = 3: steps 3 and 4 (the last, where it crashed) are real, step 5 padded
    EXPECT_EQ(s.labels[0][3 * 3 + 0], 0.f) << end;
    EXPECT_EQ(s.labels[0][3 * 3 + 1], 1.f) << end;
    EXPECT_EQ(s.labels[0][3 * 3 + 2], 1.f) << end;
    EXPECT_EQ(s.crash_kind[3], end == "collision" ? 1 : 2);
    fs::remove_all(dir);
  }
  fs::path dir = straight_dataset("leave_time", 5, 1, "time_limit");
  EXPECT_EQ(collision_samples(dir).crash_kind[3], 0);
  fs::remove_all(dir);
}

// the effect of the crash padding on learning: the collision loss pulls the
// prediction towards "collision" on the padded steps after a crash (a model
// trained on crashes learns the vehicle stays crashed), and leaves the padded
// steps after a time limit, and every other event's padded steps, alone
TEST(Samples, TheCollisionLossTeachesThatACrashedVehicleStaysCrashed) {
  const int T = 3, H = 4;
  fs::path crash = straight_dataset("loss_crash", T, 1, "collision"), timeout = straight_dataset("loss_time", T, 1, "time_limit");
  ModelConfig mc;
  mc.type = "no_attention";  // no attention term
  mc.horizon = H;
  mc.events = {EventConfig{"collision", 1}, EventConfig{"terrain", 1}};
  // d(loss)/d(logits) at every step of sample t = 2 (step 0 real, steps 1..3 padded)
  auto gradients = [&](const fs::path& dir) {
    dataset::Dataset d = dataset::Dataset::open(dir.string());
    Rng rng(1);
    SampleSet s = build_samples(d, mc, rng);
    Batch b = make_batch(s, {2});
    Prediction p;
    for (int k = 0; k < 2; ++k) p.events.push_back(torch::zeros({1, H, 2}, torch::requires_grad()));
    compute_loss(p, b, mc, s.events).total.backward();
    return std::vector<torch::Tensor>{p.events[0].grad()[0], p.events[1].grad()[0]};
  };
  const auto after_crash = gradients(crash), after_time = gradients(timeout);
  for (int k = 1; k < H; ++k) {
    // after the crash: raising the collision logit lowers the loss
    EXPECT_LT(after_crash[0][k][1].item<double>(), 0) << "step " << k;
    // nothing is known after a time limit, and terrain stays masked after a crash
    EXPECT_EQ(after_time[0][k].abs().sum().item<double>(), 0) << "step " << k;
    EXPECT_EQ(after_crash[1][k].abs().sum().item<double>(), 0) << "step " << k;
  }
  fs::remove_all(crash);
  fs::remove_all(timeout);
}

// rebalancing (model.events[].positive_weight): a positive step's gradient is
// that many times an unweighted one's, a negative step's is unchanged
TEST(Samples, APositiveWeightScalesThePositiveStepsOfItsEvent) {
  const int T = 3, H = 4;
  fs::path crash = straight_dataset("loss_weight", T, 1, "collision");
  auto gradient = [&](double w, int sample) {
    const CollisionSet c = collision_set(crash, H, w);
    Batch b = make_batch(c.s, {sample});
    Prediction p;
    p.events.push_back(torch::zeros({1, H, 2}, torch::requires_grad()));
    compute_loss(p, b, c.mc, c.s.events).total.backward();
    return p.events[0].grad()[0].clone();
  };
  // sample 0: steps 0, 1 negative, step 2 the crash, step 3 padded after it
  const torch::Tensor plain = gradient(1, 0), weighted = gradient(10, 0);
  for (int k : {0, 1}) EXPECT_TRUE(torch::allclose(weighted[k], plain[k])) << "step " << k;
  for (int k : {2, 3}) EXPECT_TRUE(torch::allclose(weighted[k], 10 * plain[k])) << "step " << k;
  EXPECT_LT(plain[2][1].item<double>(), 0);
  fs::remove_all(crash);
}

// rebalancing's effect on what is learned: a stand-in collision head (a free
// pair of logits per horizon step, for every sample) fit to a dataset with a
// few crash windows predicts a higher collision probability on the crash steps
// with positive_weight 10 than without
TEST(Samples, RebalancingRaisesThePredictedProbabilityOfRareCrashes) {
  const int T = 20, H = 4;
  fs::path crash = straight_dataset("rebalance", T, 1, "collision");
  auto fitted_probability = [&](double w) {
    const CollisionSet c = collision_set(crash, H, w);
    const SampleSet& s = c.s;
    const ModelConfig& mc = c.mc;
    std::vector<std::int64_t> all(s.size());
    for (std::size_t k = 0; k < s.size(); ++k) all[k] = static_cast<std::int64_t>(k);
    Batch b = make_batch(s, all);
    torch::Tensor logits = torch::zeros({1, H, 2}, torch::requires_grad());
    torch::optim::Adam opt({logits}, torch::optim::AdamOptions(0.1));
    for (int step = 0; step < 300; ++step) {
      Prediction p;
      p.events.push_back(logits.expand({b.mask.size(0), H, 2}));
      Loss l = compute_loss(p, b, mc, s.events);
      opt.zero_grad();
      l.total.backward();
      opt.step();
    }
    // the mean probability of a collision on the steps labelled one
    const torch::Tensor prob = torch::softmax(logits.detach().expand({b.mask.size(0), H, 2}), -1).select(-1, 1);
    const torch::Tensor positive = (b.labels[0] > 0.5).to(torch::kFloat32) * b.crash_mask;
    return (prob * positive).sum().item<double>() / positive.sum().item<double>();
  };
  const double plain = fitted_probability(1), rebalanced = fitted_probability(10);
  // a crash is 1 to 4 of the 20 samples' steps: unweighted, the head learns a low rate
  EXPECT_LT(plain, 0.5);
  EXPECT_GT(rebalanced, plain + 0.2) << "plain " << plain << ", rebalanced " << rebalanced;
  fs::remove_all(crash);
}

TEST(Samples, ADatasetThatDoesNotMatchTheModelIsRejected) {
  fs::path dir = straight_dataset("mismatch");
  dataset::Dataset d = dataset::Dataset::open(dir.string());
  ModelConfig mc;
  Rng rng(1);
  SampleSet s = build_samples(d, mc, rng);
  std::vector<double> T(16, 0.0);
  for (int k = 0; k < 4; ++k) T[k * 5] = 1;
  EXPECT_NO_THROW(check_compatible(s, {48, 0, 48, 0, 48, 36, 0, 0, 1}, T, {"smooth", "rough"}));
  try {
    check_compatible(s, {48, 0, 48, 0, 48, 36, 0, 0, 1}, T, {"ice", "dirt"});
    FAIL();
  } catch (const dataset::DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("class names [smooth, rough] differ from the model's [ice, dirt]"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(check_compatible(s, {50, 0, 48, 0, 48, 36, 0, 0, 1}, T, {"smooth", "rough"}), dataset::DatasetError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tcva::learn
