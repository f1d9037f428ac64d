#include "tcva/learn/inference.h"

#include <gtest/gtest.h>

#include "support/camera_geometry.h"

namespace tcva::learn {
namespace {

using tcva::testing::default_geometry;

struct Variant {
  std::string type;
  std::string image_init;  // trajectory attention: model.trajectory.image_init; baselines: "upper" or "none"
  std::string sigma = "footprint";
  int hidden = 32;
  int history = 0;  // model.history: past frames of the history network
  int stride = 8;   // model.feature_stride (4: the toy camera's stride-4 map)
  double max_sky = 1;  // model.max_sky_fraction (the baselines' ground-cell rule)
};

class EngineMatchesModel : public ::testing::TestWithParam<Variant> {};

// the planner's fast rollout computes the same numbers as the training model
TEST_P(EngineMatchesModel, OnEveryOutput) {
  torch::manual_seed(3);
  torch::set_num_threads(2);
  ModelConfig c;
  c.type = GetParam().type;
  c.upper_init_from_image = GetParam().image_init == "upper";
  c.trajectory.image_init = schema::enum_value<ImageInit>(GetParam().image_init);
  c.trajectory.sigma = schema::enum_value<SigmaRule>(GetParam().sigma);
  c.hidden = GetParam().hidden;
  c.history = GetParam().history;
  c.horizon = 7;
  c.feature_stride = GetParam().stride;
  c.max_sky_fraction = GetParam().max_sky;
  const std::vector<EventInfo> events{{"turbulence_class", true, 3, 1}, {"collision", true, 2, 1}, {"delta_position", false, 0, 2}};
  TcvaModel model(c, events, c.feature_stride == 4 ? tcva::testing::camera_geometry(0.25, 10, 90, 4) : default_geometry());
  model->eval();
  // a trained model's weights are not small: scale them so that the gates saturate somewhere
  {
    torch::NoGradGuard g;
    for (auto& p : model->parameters()) p.mul_(3);
  }
  torch::Tensor image = torch::randint(0, 255, {1, 72, 96, 3}).to(torch::kUInt8);
  // 300 rollouts: the kernel's row blocks of 128, the last one partial
  torch::Tensor actions = torch::rand({300, c.horizon, 3}) * 2 - 1;
  History history;
  if (c.history > 0) {
    history.images = torch::randint(0, 255, {1, c.history, 72, 96, 3}).to(torch::kUInt8);
    history.points = torch::rand({1, c.history, 2}) * 3;
  }
  RolloutEngine engine(model);
  engine.encode(image, history);
  Prediction fast = engine.rollout(actions);
  torch::NoGradGuard g;
  Prediction ref = model->rollout(model->encode(image, history), actions);
  ASSERT_EQ(fast.events.size(), ref.events.size());
  for (std::size_t k = 0; k < ref.events.size(); ++k) {
    const double scale = ref.events[k].abs().max().item<double>();
    EXPECT_LT((fast.events[k] - ref.events[k]).abs().max().item<double>(), 1e-4 * std::max(1.0, scale)) << events[k].name;
  }
  if (c.type == "trajectory_attention") {
    EXPECT_LT((fast.attention_xy - ref.attention_xy).abs().max().item<double>(), 1e-4);
    EXPECT_LT((fast.log_sigma2 - ref.log_sigma2).abs().max().item<double>(), 1e-4);
  }
  // and a change of one late action changes only that rollout's later predictions
  torch::Tensor changed = actions.clone();
  changed[207][c.horizon - 1][0] = -changed[207][c.horizon - 1][0];
  Prediction moved = engine.rollout(changed);
  EXPECT_TRUE(torch::equal(moved.events[0][206], fast.events[0][206]));
  EXPECT_TRUE(torch::equal(moved.events[0][207].narrow(0, 0, c.horizon - 1), fast.events[0][207].narrow(0, 0, c.horizon - 1)));
  EXPECT_GT((moved.events[0][207][c.horizon - 1] - fast.events[0][207][c.horizon - 1]).abs().max().item<double>(), 1e-6);
  // and the same actions give the same bytes
  EXPECT_TRUE(torch::equal(engine.rollout(actions).events[0], fast.events[0]));
}

INSTANTIATE_TEST_SUITE_P(Models, EngineMatchesModel,
                         ::testing::Values(Variant{"trajectory_attention", "none"}, Variant{"trajectory_attention", "both"},
                                           Variant{"trajectory_attention", "lower", "predicted"},
                                           Variant{"trajectory_attention", "upper", "footprint_cap", 20},
                                           Variant{"self_attention", "upper"}, Variant{"self_attention", "none"},
                                           Variant{"no_attention", "upper"},
                                           Variant{"trajectory_attention", "none", "footprint_cap", 32, 3},
                                           Variant{"self_attention", "upper", "footprint", 32, 3}, Variant{"no_attention", "none", "footprint", 32, 3},
                                           Variant{"trajectory_attention", "none", "footprint_cap", 32, 0, 4},
                                           Variant{"self_attention", "none", "footprint", 32, 0, 4, 0.0},
                                           Variant{"no_attention", "none", "footprint", 32, 0, 4, 0.0}),
                         [](const auto& info) {
                           return info.param.type + "_init_" + info.param.image_init + "_" + info.param.sigma + "_hidden" +
                                  std::to_string(info.param.hidden) + "_history" + std::to_string(info.param.history) + "_stride" +
                                  std::to_string(info.param.stride) + (info.param.max_sky < 1 ? "_ground" : "");
                         });

}  // namespace
}  // namespace tcva::learn
