#include "tcva/learn/model.h"

#include <gtest/gtest.h>

#include "support/camera_geometry.h"

#include "tcva/learn/loss.h"

namespace tcva::learn {
namespace {

using tcva::testing::default_geometry;

// a synthetic batch: terrain class = sign of the first steer; positions follow the actions
Batch synthetic(int n, int H, int seed) {
  torch::manual_seed(seed);
  Batch b;
  b.images = torch::randint(0, 255, {n, 72, 96, 3}).to(torch::kUInt8);
  b.actions = torch::rand({n, H, 3}) * 2 - 1;
  b.mask = torch::ones({n, H});
  torch::Tensor steer = b.actions.select(-1, 0);
  b.positions = torch::stack({torch::arange(1, H + 1).to(torch::kFloat32).expand({n, H}) * 1.1, steer.cumsum(1) * 0.3}, -1);
  b.labels.push_back((steer > 0).to(torch::kInt64));
  return b;
}

std::vector<EventInfo> terrain_event() { return {EventInfo{"terrain", true, 2, 1}}; }

class Overfit : public ::testing::TestWithParam<std::string> {};

TEST_P(Overfit, EachModelOverfitsOneFixedBatch) {
  torch::manual_seed(1);
  torch::set_num_threads(2);
  ModelConfig c;
  c.type = GetParam();
  c.horizon = 6;
  TcvaModel model(c, terrain_event(), default_geometry());
  Batch b = synthetic(16, c.horizon, 2);
  torch::optim::Adam opt(model->parameters(), torch::optim::AdamOptions(3e-3));
  double first = 0, last = 0;
  // train until the loss is down 10x (or give up after 300 steps)
  for (int it = 0; it < 300 && (it == 0 || last >= first / 10); ++it) {
    Loss l = compute_loss(model->forward(b.images, b.actions), b, c, model->events());
    opt.zero_grad();
    l.total.backward();
    opt.step();
    if (it == 0) first = l.total.item<double>();
    last = l.total.item<double>();
  }
  EXPECT_LT(last, first / 10) << c.type << ": loss " << first << " -> " << last;
}

INSTANTIATE_TEST_SUITE_P(Models, Overfit, ::testing::Values("no_attention", "self_attention", "trajectory_attention"));

TEST(Model, TheAttentionLossAloneMovesPredictedPositionsOntoTheTrajectory) {
  torch::manual_seed(4);
  torch::set_num_threads(2);
  ModelConfig c;
  c.horizon = 6;
  c.events[0].weight = 0;  // only the trajectory term
  TcvaModel model(c, terrain_event(), default_geometry());
  Batch b = synthetic(24, c.horizon, 5);
  torch::optim::Adam opt(model->parameters(), torch::optim::AdamOptions(3e-3));
  auto error = [&] {
    torch::NoGradGuard g;
    return (model->forward(b.images, b.actions).attention_xy - b.positions).norm(2, -1).mean().item<double>();
  };
  const double before = error();
  double after = before;
  for (int it = 0; it < 500 && !(after < 0.25 && after < before / 10); ++it) {
    Loss l = compute_loss(model->forward(b.images, b.actions), b, c, model->events());
    opt.zero_grad();
    l.total.backward();
    opt.step();
    if (it % 20 == 19) after = error();
  }
  EXPECT_LT(after, 0.25) << "mean distance to the true future positions [m], was " << before;
  EXPECT_LT(after, before / 10);
}

TEST(Model, OneEncodingServesManyRollouts) {
  torch::manual_seed(6);
  ModelConfig c;
  c.horizon = 5;
  TcvaModel model(c, terrain_event(), default_geometry());
  torch::NoGradGuard g;
  torch::Tensor image = torch::randint(0, 255, {1, 72, 96, 3}).to(torch::kUInt8);
  torch::Tensor actions = torch::rand({7, 5, 3});
  Prediction many = model->rollout(model->encode(image), actions);
  Prediction one = model->forward(image.expand({7, 72, 96, 3}).contiguous(), actions);
  EXPECT_EQ(many.events[0].sizes(), (std::vector<std::int64_t>{7, 5, 2}));
  EXPECT_TRUE(torch::allclose(many.events[0], one.events[0], 1e-5, 1e-5));
  EXPECT_TRUE(torch::allclose(many.masks, one.masks, 1e-6, 1e-6));
}

}  // namespace
}  // namespace tcva::learn
