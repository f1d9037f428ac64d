#include "tcva/plan/planner.h"

#include <gtest/gtest.h>

#include "tcva/base/error.h"
#include "tcva/plan/event_model.h"
#include "tcva/plan/rewards.h"

namespace tcva::plan {
namespace {

// a hand-written model: predictions are known functions of the actions
class StandIn : public EventModel {
 public:
  using Fn = std::function<learn::Prediction(const torch::Tensor&)>;
  StandIn(std::vector<learn::EventInfo> events, int horizon, Fn fn) : events_(std::move(events)), H_(horizon), fn_(std::move(fn)) {}
  const std::vector<learn::EventInfo>& events() const override { return events_; }
  int horizon() const override { return H_; }
  void observe(const torch::Tensor& image, const learn::History& = {}) override { observed_ += image.size(0); }
  learn::Prediction rollout(const torch::Tensor& actions) override { return fn_(actions); }
  int observed_ = 0;

 private:
  std::vector<learn::EventInfo> events_;
  int H_;
  Fn fn_;
};

// lateral offset after each step of a sequence: steering integrates to y (left +)
torch::Tensor lateral(const torch::Tensor& actions) { return actions.select(-1, 0).cumsum(1) * 0.5; }

// two-class logits [N, H, 2] with log-odds `z` for class 1
torch::Tensor logits(const torch::Tensor& z) { return torch::stack({torch::zeros_like(z), z}, -1); }

const std::vector<learn::EventInfo> kTerrainCollision{{"terrain", true, 2, 1}, {"collision", true, 2, 1}};

PlanConfig offroad_config() {
  PlanConfig c;
  c.cem.samples = 256;
  c.cem.iterations = 3;
  c.rewards = {RewardTermConfig{RewardTermKind::offroad, 1.0, "terrain", {"collision"}}};
  return c;
}

std::vector<std::uint8_t> blank(72 * 96 * 3, 128);

PlanInput input() {
  PlanInput in;
  in.rgb = blank.data();
  in.height = 72;
  in.width = 96;
  in.throttle = 0.6;
  return in;
}

TEST(Planner, PicksTheSmoothSideWhenTheOtherIsPredictedRough) {
  // rough (class 1) to the left of the start line, smooth to the right; no collisions anywhere
  auto model = std::make_unique<StandIn>(kTerrainCollision, 8, [](const torch::Tensor& a) {
    learn::Prediction p;
    p.events.push_back(logits(lateral(a) * 20));
    p.events.push_back(logits(torch::full_like(lateral(a), -10)));
    return p;
  });
  StandIn* raw = model.get();
  Planner planner(offroad_config(), std::move(model));
  Rng rng(1);
  PlanOutput out = planner.plan(input(), rng);
  EXPECT_LT(out.steer, -0.2) << "steered toward the rough side";
  EXPECT_DOUBLE_EQ(out.throttle, 0.6);
  EXPECT_FALSE(out.lock);
  EXPECT_EQ(raw->observed_, 1);  // encoded once per plan
  EXPECT_GT(out.reward, -1.0);   // almost every step smooth
  // the mirrored world gives the mirrored choice
  auto mirrored = std::make_unique<StandIn>(kTerrainCollision, 8, [](const torch::Tensor& a) {
    learn::Prediction p;
    p.events.push_back(logits(-lateral(a) * 20));
    p.events.push_back(logits(torch::full_like(lateral(a), -10)));
    return p;
  });
  Planner other(offroad_config(), std::move(mirrored));
  Rng rng2(1);
  EXPECT_GT(other.plan(input(), rng2).steer, 0.2);
}

TEST(Planner, AvoidsAPredictedCollision) {
  // an obstacle dead ahead from step 3 on: collision unless |y| > 0.6 by then; smooth ground everywhere
  auto predict = [](const torch::Tensor& a) {
    learn::Prediction p;
    torch::Tensor y = lateral(a);
    torch::Tensor ahead = (torch::arange(y.size(1)) >= 3).to(torch::kFloat32).expand_as(y);
    p.events.push_back(logits(torch::full_like(y, -10)));
    p.events.push_back(logits(ahead * (0.6 - y.abs()) * 40 - (1 - ahead) * 10));
    return p;
  };
  Planner planner(offroad_config(), std::make_unique<StandIn>(kTerrainCollision, 8, predict));
  Rng rng(2);
  PlanOutput out = planner.plan(input(), rng);
  torch::Tensor plan = torch::from_blob(out.plan.data(), {1, 8, 3}, torch::kFloat32).clone();
  const double p_plan = event_probability(predict(plan).events[1]).max().item<double>();
  const double p_straight = event_probability(predict(torch::zeros({1, 8, 3})).events[1]).max().item<double>();
  EXPECT_GT(p_straight, 0.99);
  EXPECT_LT(p_plan, 0.1) << "the plan still collides";
  EXPECT_GT(std::abs(out.steer), 0.2);
}

TEST(Planner, HillRewardSteersTowardTheGoal) {
  // delta_position: 1 m per step along the heading, which the steering turns
  const std::vector<learn::EventInfo> events{{"delta_position", false, 0, 2}, {"collision", true, 2, 1}};
  auto model = std::make_unique<StandIn>(events, 6, [](const torch::Tensor& a) {
    learn::Prediction p;
    torch::Tensor heading = a.select(-1, 0).cumsum(1) * 0.3;
    p.events.push_back(torch::stack({torch::cos(heading), torch::sin(heading)}, -1));
    p.events.push_back(logits(torch::full_like(heading, -10)));
    return p;
  });
  PlanConfig c = offroad_config();
  c.rewards = {RewardTermConfig{RewardTermKind::hill, 1.0, "", {"collision"}}};
  Planner planner(c, std::move(model));
  EXPECT_TRUE(planner.needs_goal());
  Rng rng(3);
  PlanInput in = input();
  EXPECT_THROW(planner.plan(in, rng), tcva::Error);  // no goal given
  in.goal = std::array<double, 2>{0.0, 20.0};  // to the left
  EXPECT_GT(planner.plan(in, rng).steer, 0.3);
  in.goal = std::array<double, 2>{0.0, -20.0};
  planner.reset();
  EXPECT_LT(planner.plan(in, rng).steer, -0.3);
}

// a steering model that predicts smooth ground and no collision whatever the actions
std::unique_ptr<StandIn> calm_steering() {
  return std::make_unique<StandIn>(kTerrainCollision, 8, [](const torch::Tensor& a) {
    learn::Prediction p;
    p.events.push_back(logits(torch::full_like(lateral(a), -10)));
    p.events.push_back(logits(torch::full_like(lateral(a), -10)));
    return p;
  });
}

TEST(Planner, TwoStageLocksOnlyWhereSlipIsPredicted) {
  const std::vector<learn::EventInfo> lock_events{{"slip", true, 2, 1}};
  auto steering = [] { return calm_steering(); };
  // slip at step t unless locked there, on ice only (first step) or everywhere
  auto lock_model = [&](bool ice_everywhere) {
    return std::make_unique<StandIn>(lock_events, 2, [ice_everywhere](const torch::Tensor& a) {
      learn::Prediction p;
      torch::Tensor lock = a.select(-1, 2);
      torch::Tensor ice = ice_everywhere ? torch::ones_like(lock) : (torch::arange(lock.size(1)) == 0).to(torch::kFloat32).expand_as(lock);
      p.events.push_back(logits((ice * (1 - lock)) * 20 - 10));
      return p;
    });
  };
  PlanConfig c = offroad_config();
  c.lock = PlanLock::two_stage;
  EXPECT_THROW(Planner(c, steering()), tcva::Error);  // two_stage needs the lock model
  Planner on_ice(c, steering(), lock_model(true));
  Rng rng(4);
  PlanOutput out = on_ice.plan(input(), rng);
  EXPECT_TRUE(out.lock);
  EXPECT_EQ(out.plan[2], 1.f);
  EXPECT_EQ(out.plan[5], 1.f);
  // ice only under the first step: lock now, not at the next (the usage term)
  Planner mixed(c, steering(), lock_model(false));
  out = mixed.plan(input(), rng);
  EXPECT_TRUE(out.lock);
  EXPECT_EQ(out.plan[5], 0.f);
  // no ice: the lock-usage term keeps it off
  auto dry = std::make_unique<StandIn>(lock_events, 2, [](const torch::Tensor& a) {
    learn::Prediction p;
    p.events.push_back(logits(torch::full_like(a.select(-1, 2), -10)));
    return p;
  });
  Planner on_dirt(c, steering(), std::move(dry));
  EXPECT_FALSE(on_dirt.plan(input(), rng).lock);
}

// the lock stage plans on the steering the first stage chose: a lock model
// that predicts slip only when turning left (the ice lies to the left) locks
// when the steering plan goes left and not when it goes right
TEST(Planner, TwoStageLockPlanDependsOnThePlannedSteering) {
  const std::vector<learn::EventInfo> lock_events{{"slip", true, 2, 1}};
  // rough (class 1) on one side: the steering plan goes to the other
  auto steering = [&](double smooth_side) {
    return std::make_unique<StandIn>(kTerrainCollision, 8, [smooth_side](const torch::Tensor& a) {
      learn::Prediction p;
      p.events.push_back(logits(-20 * smooth_side * lateral(a)));
      p.events.push_back(logits(torch::full_like(lateral(a), -10)));
      return p;
    });
  };
  auto ice_on_the_left = [&]() {
    return std::make_unique<StandIn>(lock_events, 2, [](const torch::Tensor& a) {
      learn::Prediction p;
      torch::Tensor left = (a.select(-1, 0) > 0.2).to(torch::kFloat32), lock = a.select(-1, 2);
      p.events.push_back(logits(left * (1 - lock) * 20 - 10));
      return p;
    });
  };
  PlanConfig c = offroad_config();
  c.lock = PlanLock::two_stage;
  Rng rng(5);
  Planner left(c, steering(+1), ice_on_the_left());
  PlanOutput go_left = left.plan(input(), rng);
  ASSERT_GT(go_left.steer, 0.2) << "the stand-in steering model should send the plan left";
  EXPECT_TRUE(go_left.lock);
  Planner right(c, steering(-1), ice_on_the_left());
  PlanOutput go_right = right.plan(input(), rng);
  ASSERT_LT(go_right.steer, 0.0) << "the stand-in steering model should send the plan right";
  EXPECT_FALSE(go_right.lock);
}

// on the traction deficit (a continuous event) the lock stage locks where
// locking lowers the predicted deficit by more than the lock's price (split
// friction), and not where the deficit is high either way (uniform ice)
TEST(Planner, TwoStageOnTheTractionDeficitLocksWhereLockingLowersIt) {
  const std::vector<learn::EventInfo> lock_events{{"traction_deficit", false, 0, 1}};
  auto steering = [] { return calm_steering(); };
  // deficit open and locked, the same at every step; [N, H, 1]
  auto deficit = [&](float open, float locked) {
    return std::make_unique<StandIn>(lock_events, 2, [open, locked](const torch::Tensor& a) {
      learn::Prediction p;
      torch::Tensor lock = a.select(-1, 2);
      p.events.push_back((open + (locked - open) * lock).unsqueeze(-1));
      return p;
    });
  };
  PlanConfig c = offroad_config();
  c.lock = PlanLock::two_stage;
  c.lock_stage.rewards = {{RewardTermKind::slip, 1.0, "traction_deficit", {}}, {RewardTermKind::lock_usage, 0.1, "", {}}};
  Rng rng(6);
  Planner split(c, steering(), deficit(0.6f, 0.2f));
  EXPECT_TRUE(split.plan(input(), rng).lock);
  Planner ice(c, steering(), deficit(0.8f, 0.8f));
  EXPECT_FALSE(ice.plan(input(), rng).lock);
  // a benefit below the lock's price: not worth it
  Planner small(c, steering(), deficit(0.5f, 0.45f));
  EXPECT_FALSE(small.plan(input(), rng).lock);
  // the slip term refuses a continuous event of two values
  c.lock_stage.rewards = {{RewardTermKind::slip, 1.0, "delta_position", {}}};
  const std::vector<learn::EventInfo> two{{"delta_position", false, 0, 2}};
  auto two_values = std::make_unique<StandIn>(two, 2, [](const torch::Tensor&) { return learn::Prediction{}; });
  try {
    Planner p(c, steering(), std::move(two_values));
    ADD_FAILURE() << "the slip term read a two-value event";
  } catch (const tcva::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'delta_position' has 2 values"), std::string::npos) << e.what();
  }
}

TEST(Planner, RefusesRewardsTheModelCannotScore) {
  PlanConfig c = offroad_config();
  c.rewards = {RewardTermConfig{RewardTermKind::offroad, 1.0, "turbulence_class", {"collision"}}};
  try {
    Planner p(c, std::make_unique<StandIn>(kTerrainCollision, 4, [](const torch::Tensor&) { return learn::Prediction{}; }));
    FAIL();
  } catch (const tcva::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("turbulence_class"), std::string::npos) << what;
    EXPECT_NE(what.find("terrain, collision"), std::string::npos) << what;
  }
}

TEST(Planner, RefusesAModelThatPredictsNaN) {
  auto model = std::make_unique<StandIn>(kTerrainCollision, 8, [](const torch::Tensor& a) {
    learn::Prediction p;
    p.events.push_back(logits(torch::full_like(lateral(a), std::nanf(""))));
    p.events.push_back(logits(torch::full_like(lateral(a), -10)));
    return p;
  });
  Planner planner(offroad_config(), std::move(model));
  Rng rng(1);
  try {
    planner.plan(input(), rng);
    FAIL() << "planned on NaN predictions";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos) << e.what();
  }
}

TEST(Rewards, OffroadMatchesEquationEleven) {
  // one rollout, one step: p(class 1 of 3) = 1, p(collision) = 0.25 -> -(0.75 * 1 + 0.25 * 3)
  learn::Prediction p;
  p.events.push_back(torch::tensor({-50.f, 50.f, -50.f}).view({1, 1, 3}));
  p.events.push_back(torch::tensor({0.f, std::log(1.f / 3.f)}).view({1, 1, 2}));
  Reward r({RewardTermConfig{}}, {{"turbulence_class", true, 3, 1}, {"collision", true, 2, 1}});
  RewardContext ctx;
  ctx.actions = torch::zeros({1, 1, 3});
  EXPECT_NEAR(r(p, ctx).item<double>(), -(0.75 * 1 + 0.25 * 3), 1e-5);
}


// bench plan's GFLOP/s: no-attention's pooled feature is folded into a bias
// once per plan, so its rollouts cost the same whatever the channel count;
// the attention models read the features every step
TEST(BenchPlan, NoAttentionRolloutsCountNoFeatureColumns) {
  const std::vector<learn::EventInfo> events{{"collision", true, 2, 1}};
  learn::ModelConfig m;
  m.type = "no_attention";
  EXPECT_EQ(rollout_flops(m, events, 48, 64), rollout_flops(m, events, 48, 1));
  for (const char* type : {"self_attention", "trajectory_attention"}) {
    m.type = type;
    EXPECT_GT(rollout_flops(m, events, 48, 64), rollout_flops(m, events, 48, 1)) << type;
  }
}

}  // namespace
}  // namespace tcva::plan
