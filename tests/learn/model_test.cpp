#include "tcva/learn/model.h"

#include <gtest/gtest.h>

#include "support/camera_geometry.h"

#include "tcva/base/error.h"
#include "tcva/learn/attention.h"
#include "tcva/learn/loss.h"

namespace tcva::learn {
namespace {

using tcva::testing::default_geometry;
using tcva::testing::toy_geometry;

// a synthetic batch: terrain class = sign of the first steer; positions follow the actions
Batch synthetic(int n, int H, int seed) {
  torch::manual_seed(seed);
  Batch b;
  b.images = torch::randint(0, 255, {n, 72, 96, 3}).to(torch::kUInt8);
  b.actions = torch::rand({n, H, 3}) * 2 - 1;
  b.mask = torch::ones({n, H});
  b.crash_mask = b.mask;
  torch::Tensor steer = b.actions.select(-1, 0);
  b.positions = torch::stack({torch::arange(1, H + 1).to(torch::kFloat32).expand({n, H}) * 1.1, steer.cumsum(1) * 0.3}, -1);
  b.labels.push_back((steer > 0).to(torch::kInt64));
  return b;
}

std::vector<EventInfo> terrain_event() { return {EventInfo{"terrain", true, 2, 1}}; }

// trajectory attention's points ~2 m ahead, on the ground in view, as after training (an
// untrained head puts them under the camera, off the image, where they read no cell)
void aim_points_ahead(TcvaModel& model) {
  torch::NoGradGuard g;
  auto p = model->named_parameters();
  p["attention_head.weight"].mul_(0.3);
  p["attention_head.bias"].copy_(torch::tensor({2.0, 0.3, 0.0}));
}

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
    Loss l = compute_loss(model->forward(b.images, b.actions, b.history), b, c, model->events());
    opt.zero_grad();
    l.total.backward();
    opt.step();
    if (it == 0) first = l.total.item<double>();
    last = l.total.item<double>();
  }
  EXPECT_LT(last, first / 10) << c.type << ": loss " << first << " -> " << last;
}

// every registered type: a new entry of model_types() is tested here without a test of its own
INSTANTIATE_TEST_SUITE_P(Models, Overfit, ::testing::ValuesIn(model_type_names()), [](const auto& info) { return info.param; });

// the registry: each type's modules follow its entry, and a name without an entry is refused naming the types
TEST(ModelType, ModulesFollowTheEntryAndAnUnknownTypeIsRefused) {
  for (const ModelType& t : model_types()) {
    ModelConfig c;
    c.type = t.name;
    TcvaModel m(c, terrain_event(), default_geometry());
    bool lower = false;
    std::int64_t head = 0;
    for (const auto& p : m->named_parameters()) {
      lower = lower || p.key().rfind("lower.", 0) == 0;
      if (p.key() == "attention_head.weight") head = p.value().size(0);
    }
    EXPECT_EQ(lower, t.attends()) << t.name;
    EXPECT_EQ(head, t.attention == AttentionKind::points ? 3 : t.attends() ? default_geometry().grid_h * default_geometry().grid_w : 0)
        << t.name;
  }
  EXPECT_EQ(std::string(model_type("self_attention").label), "self-attention");
  EXPECT_EQ(method_type_name(), "trajectory_attention");
  ModelConfig c;
  c.type = "cross_attention";
  try {
    TcvaModel m(c, terrain_event(), default_geometry());
    ADD_FAILURE() << "an unknown type was built";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'cross_attention' is none of no_attention, self_attention, trajectory_attention"),
              std::string::npos) << e.what();
  }
}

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
    return (model->forward(b.images, b.actions, b.history).attention_xy - b.positions).norm(2, -1).mean().item<double>();
  };
  const double before = error();
  double after = before;
  for (int it = 0; it < 500 && !(after < 0.25 && after < before / 10); ++it) {
    Loss l = compute_loss(model->forward(b.images, b.actions, b.history), b, c, model->events());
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

// train.precision bf16: the encoder's convolutions in bfloat16 (8 bits of mantissa) predict what
// fp32 does on a fixed batch: event probabilities within 1e-3 of fp32's (seen: 2e-6 to 7e-6 on
// these freshly initialised networks), but not bit for bit, which would mean the bf16 path never ran
class Bf16Encoder : public ::testing::TestWithParam<std::string> {};

TEST_P(Bf16Encoder, PredictsWhatFp32PredictsWithinTolerance) {
  ModelConfig c;
  c.type = GetParam();
  c.horizon = 6;
  torch::manual_seed(3);
  TcvaModel model(c, terrain_event(), default_geometry());
  Batch b = synthetic(8, c.horizon, 4);
  torch::NoGradGuard g;
  if (c.type == "trajectory_attention") aim_points_ahead(model);
  const torch::Tensor fp32 = torch::softmax(model->forward(b.images, b.actions).events[0], -1);
  model->set_bf16_encoder(true);
  const Encoding enc = model->encode(b.images);
  EXPECT_EQ(enc.features.scalar_type(), torch::kFloat32);  // what leaves the encoder is float
  const torch::Tensor bf16 = torch::softmax(model->forward(b.images, b.actions).events[0], -1);
  model->set_bf16_encoder(false);
  const torch::Tensor again = torch::softmax(model->forward(b.images, b.actions).events[0], -1);
  const double diff = (bf16 - fp32).abs().max().item<double>();
  RecordProperty("max_probability_difference", std::to_string(diff));
  EXPECT_LT(diff, 1e-3) << c.type;
  EXPECT_GT(diff, 0.0) << c.type << ": bf16 predicted fp32's exact bits";
  EXPECT_TRUE(torch::equal(again, fp32)) << "switching back to fp32 left autocast or a cast weight behind";
}

INSTANTIATE_TEST_SUITE_P(Model, Bf16Encoder, ::testing::Values("no_attention", "self_attention", "trajectory_attention"));


// which pixels an image's event predictions depend on: d(sum of weighted
// predictions)/d(pixel), absolute and summed over the colour channels [72, 96],
// and the mask support of the rollout [H, G] (attention models)
struct PixelDependence {
  torch::Tensor gradient, masks;
};
PixelDependence pixel_dependence(const ModelConfig& c, std::uint64_t seed) {
  torch::manual_seed(seed);
  TcvaModel model(c, terrain_event(), default_geometry());
  if (c.type == "trajectory_attention") aim_points_ahead(model);
  torch::Tensor pixels = (torch::rand({1, 3, 72, 96}) - 0.5).requires_grad_(true);
  torch::Tensor actions = torch::rand({1, c.horizon, 3}) * 2 - 1;
  Prediction p = model->rollout(model->encode_pixels(pixels), actions);
  (p.events[0] * torch::randn_like(p.events[0])).sum().backward();
  return {pixels.grad().abs().sum(1)[0], p.masks.defined() ? p.masks[0].detach() : torch::Tensor()};
}

// pixels inside the receptive fields of the feature cells a trajectory mask
// weights (conv 5x5/2, 3x3/2, 3x3/2: at stride s cell (i, j) sees pixels
// s i - s .. s i + s, s j - s .. s j + s; s = 4 after the first two convolutions)
torch::Tensor receptive_support(const torch::Tensor& masks, int grid_h, int grid_w, int s = 8, int height = 72, int width = 96) {
  torch::Tensor used = (masks > 0).any(0).view({grid_h, grid_w});
  torch::Tensor inside = torch::zeros({height, width}, torch::kBool);
  for (int i = 0; i < grid_h; ++i)
    for (int j = 0; j < grid_w; ++j)
      if (used[i][j].item<bool>())
        inside.index_put_({torch::indexing::Slice(std::max(0, s * i - s), s * i + s + 1), torch::indexing::Slice(std::max(0, s * j - s), s * j + s + 1)},
                          true);
  return inside;
}

// the property that lets trajectory attention generalise: its predictions read
// the image only through the cells its masks weight, so scenery elsewhere in
// the frame cannot move them (the gradient there is exactly zero)
TEST(Model, TrajectoryAttentionReadsOnlyThePixelsUnderItsMasks) {
  ModelConfig c;
  c.horizon = 6;
  auto [gradient, masks] = pixel_dependence(c, 11);
  const auto g = default_geometry();
  torch::Tensor inside = receptive_support(masks, g.grid_h, g.grid_w);
  const auto cells = (masks > 0).any(0).sum().item<std::int64_t>();
  ASSERT_GT(cells, 0) << "the masks must land on the image for this test to mean anything";
  ASSERT_LT(inside.sum().item<std::int64_t>(), 72 * 96 / 2) << cells << " cells: the masks cover most of the image";
  EXPECT_EQ(gradient.masked_select(inside.logical_not()).abs().max().item<double>(), 0.0);
  EXPECT_GT(gradient.masked_select(inside).abs().max().item<double>(), 0.0);
}

// with the toy camera (on a mast, pitch 14 degrees), the far steps read
// ground too: a point 9.2 m ahead (step 8 at 6.9 m/s)
// gets a mask on cells that see only ground, the predictions of steps 8-12
// depend on the pixels under it, and still on no pixel outside the receptive
// fields of those cells (sky and scenery among them); with the landed camera
// the same point's mask is empty
TEST(Model, FarStepsReadOnlyTheGroundUnderTheirMasksWithTheToyCamera) {
  ModelConfig c;
  c.horizon = 12;
  const CameraGeometry g = toy_geometry();
  const int H = 72, W = 96;
  torch::manual_seed(12);
  TcvaModel model(c, terrain_event(), g);
  {
    // every step's ground point 9.2 m straight ahead
    torch::NoGradGuard no_grad;
    auto p = model->named_parameters();
    p["attention_head.weight"].zero_();
    p["attention_head.bias"].copy_(torch::tensor({9.2, 0.0, 0.0}));
  }
  torch::Tensor pixels = (torch::rand({1, 3, H, W}) - 0.5).requires_grad_(true);
  const torch::Tensor actions = torch::rand({1, c.horizon, 3}) * 2 - 1;
  Prediction p = model->rollout(model->encode_pixels(pixels), actions);
  // the far steps' predictions only (steps 8 to 12)
  (p.events[0].narrow(1, 7, 5) * torch::randn_like(p.events[0].narrow(1, 7, 5))).sum().backward();
  const torch::Tensor gradient = pixels.grad().abs().sum(1)[0], masks = p.masks[0].detach();
  EXPECT_GT(masks[11].sum().item<double>(), 0.5) << "the far mask must keep most of its mass on ground-only cells";
  const torch::Tensor used = (masks > 0).any(0);
  ASSERT_GT(used.sum().item<std::int64_t>(), 0);
  EXPECT_EQ(g.sky_fraction.masked_select(used).max().item<double>(), 0.0) << "a weighted cell sees above the horizon";
  const torch::Tensor inside = receptive_support(masks, g.grid_h, g.grid_w, 8, H, W);
  ASSERT_LT(inside.sum().item<std::int64_t>(), H * W / 10) << "the far mask should cover a few cells";
  EXPECT_EQ(gradient.masked_select(inside.logical_not()).abs().max().item<double>(), 0.0);
  EXPECT_GT(gradient.masked_select(inside).abs().max().item<double>(), 0.0);
  // every pixel with a nonzero gradient lies below the horizon: at or above it nothing moves the far steps
  const torch::Tensor rows = gradient.gt(0).any(1).nonzero();
  EXPECT_GT(rows.min().item<std::int64_t>() + 0.5, H / 2.0 - W / 2.0 * std::tan(14 * M_PI / 180)) << "pixel row centres";
  // the landed camera (0.44 m, pitch 10, stride 8) leaves the same point with no ground cell to read
  ModelConfig landed;
  const CameraGeometry d = default_geometry();
  const TrajectoryMasks far = trajectory_masks(torch::tensor({{9.2, 0.0, 0.0}}), landed, d.to(torch::kFloat32));
  EXPECT_EQ(far.masks.sum().item<double>(), 0.0);
}

// the matched ablations' help for the baselines (model.max_sky_fraction 0, no
// upper start from the image): no-attention's mean then reads only ground-only
// cells (zero gradient outside their receptive fields), self-attention's masks
// put no weight on any other cell
TEST(Model, TheBaselinesGroundCellRuleKeepsThemOnCellsThatSeeOnlyGround) {
  ModelConfig c;
  c.horizon = 6;
  c.max_sky_fraction = 0;
  c.upper_init_from_image = false;
  c.type = "no_attention";
  const auto g = default_geometry();
  const torch::Tensor ground = (g.sky_fraction == 0).to(torch::kFloat32).unsqueeze(0);
  const torch::Tensor inside = receptive_support(ground, g.grid_h, g.grid_w);
  ASSERT_LT(inside.sum().item<std::int64_t>(), 72 * 96) << "some pixels must lie outside the ground cells' receptive fields";
  const PixelDependence none = pixel_dependence(c, 13);
  EXPECT_EQ(none.gradient.masked_select(inside.logical_not()).abs().max().item<double>(), 0.0);
  EXPECT_GT(none.gradient.masked_select(inside).abs().max().item<double>(), 0.0);
  c.type = "self_attention";
  const PixelDependence self = pixel_dependence(c, 13);
  EXPECT_EQ(self.masks.masked_select((g.sky_fraction > 0).to(torch::kFloat32).unsqueeze(0).expand_as(self.masks) > 0).abs().max().item<double>(), 0.0);
  EXPECT_NEAR(self.masks.sum(-1).min().item<double>(), 1.0, 1e-5);
  // without the rule the same baseline reads pixels above the horizon
  c.type = "no_attention";
  c.max_sky_fraction = 1;
  EXPECT_GT(pixel_dependence(c, 13).gradient.masked_select(inside.logical_not()).abs().max().item<double>(), 0.0);
}

// the same pixels do move the baselines' predictions, and the trajectory model's
// when one of its LSTMs starts from the image embedding (the route the default closes)
class ImageRoute : public ::testing::TestWithParam<std::pair<std::string, std::string>> {};
TEST_P(ImageRoute, ReachesPixelsOutsideTheTrajectoryMasks) {
  ModelConfig traj;
  traj.horizon = 6;
  auto [unused, masks] = pixel_dependence(traj, 11);
  const auto g = default_geometry();
  torch::Tensor outside = receptive_support(masks, g.grid_h, g.grid_w).logical_not();
  ModelConfig c = traj;
  c.type = GetParam().first;
  c.trajectory.image_init = schema::enum_value<ImageInit>(GetParam().second);
  auto dep = pixel_dependence(c, 11);
  EXPECT_GT(dep.gradient.masked_select(outside).abs().max().item<double>(), 0.0) << c.type << " " << GetParam().second;
}
INSTANTIATE_TEST_SUITE_P(Models, ImageRoute,
                         ::testing::Values(std::make_pair("no_attention", "none"), std::make_pair("self_attention", "none"),
                                           std::make_pair("trajectory_attention", "upper"),
                                           std::make_pair("trajectory_attention", "lower")),
                         [](const auto& info) { return info.param.first + "_" + info.param.second; });

TEST(Model, FootprintSigmaShrinksWithDepthAndMasksStayNormalised) {
  ModelConfig c;
  c.trajectory.max_sky_fraction = 1;  // every cell may be attended (the horizon rule is tested below)
  const auto g = default_geometry().to(torch::kFloat32);
  // points 3 m and 12 m straight ahead
  torch::Tensor head = torch::tensor({{3.0, 0.0, 5.0}, {12.0, 0.0, 5.0}});
  TrajectoryMasks t = trajectory_masks(head, c, g);
  const double fx = 48, near_depth = ground_depth(head.narrow(-1, 0, 2), g)[0].item<double>();
  EXPECT_NEAR(std::exp(0.5 * t.log_sigma2[0].item<double>()), c.trajectory.footprint * fx / (near_depth * 8), 1e-5);
  EXPECT_GT(t.log_sigma2[0].item<double>(), t.log_sigma2[1].item<double>() + 2);  // sigma far << sigma near
  // inside the image a mask holds (nearly) all the mass, less what the cutoff drops; the far one sits on few cells
  EXPECT_NEAR(t.masks[0].sum().item<double>(), 1.0, 0.05);
  EXPECT_NEAR(t.masks[1].sum().item<double>(), 1.0, 0.05);
  c.trajectory.mask_cutoff = 0;
  EXPECT_NEAR(trajectory_masks(head, c, g).masks[0].sum().item<double>(), 1.0, 0.005);
  EXPECT_LE((t.masks[1] > 0).sum().item<std::int64_t>(), 6);
  // with the horizon rule, a mask keeps only cells whose receptive field lies wholly below the horizon:
  // the 12 m point sits just under the horizon, so its mask is empty and the upper LSTM reads nothing there
  c.trajectory.max_sky_fraction = 0;
  c.trajectory.mask_cutoff = ModelConfig().trajectory.mask_cutoff;
  TrajectoryMasks ground = trajectory_masks(head, c, g);
  EXPECT_EQ(ground.masks[1].sum().item<double>(), 0.0);
  EXPECT_TRUE(torch::equal(ground.masks[0] > 0, (t.masks[0] > 0) & (g.sky_fraction == 0)));
  EXPECT_GT(ground.masks[0].sum().item<double>(), 0.0);
  // the predicted rule takes the head's sigma, capped at sigma_max
  c.trajectory.sigma = SigmaRule::predicted;
  EXPECT_NEAR(trajectory_masks(head, c, g).log_sigma2[0].item<double>(), 2 * std::log(c.sigma_max), 1e-6);
}

// the attention grid's convention matches the encoder: the pixels that move
// feature cell (i, j) span s i - s .. s i + s (and columns alike), and
// pixels_to_grid maps the centre of that span to (j, i), at stride 8 and 4
TEST(Model, EachFeatureCellIsCentredOnItsReceptiveField) {
  for (const int stride : {8, 4}) {
    ModelConfig c;
    c.feature_stride = stride;
    const CameraGeometry g = stride == 4 ? tcva::testing::camera_geometry(0.25, 10, 90, 4) : default_geometry();
    torch::manual_seed(2);
    TcvaModel model(c, terrain_event(), g);
    for (const auto [i, j] : {std::pair{2, 3}, std::pair{5, 7}}) {
      torch::Tensor pixels = (torch::rand({1, 3, 72, 96}) - 0.5).requires_grad_(true);
      model->encode_pixels(pixels).features[0][i * g.grid_w + j].sum().backward();
      const torch::Tensor moved = pixels.grad().abs().sum(1)[0] > 0;
      const torch::Tensor rows = moved.any(1).nonzero(), cols = moved.any(0).nonzero();
      EXPECT_EQ(rows.min().item<std::int64_t>(), stride * i - stride) << "stride " << stride;
      EXPECT_EQ(rows.max().item<std::int64_t>(), stride * i + stride) << "stride " << stride;
      EXPECT_EQ(cols.min().item<std::int64_t>(), stride * j - stride) << "stride " << stride;
      const double u = 0.5 * (cols.min().item<double>() + cols.max().item<double>()) + 0.5;
      const double v = 0.5 * (rows.min().item<double>() + rows.max().item<double>()) + 0.5;
      const torch::Tensor grid = pixels_to_grid(torch::tensor({u, v}, torch::kFloat64), g.to(torch::kFloat64));
      EXPECT_DOUBLE_EQ(grid[0].item<double>(), j) << "stride " << stride;
      EXPECT_DOUBLE_EQ(grid[1].item<double>(), i) << "stride " << stride;
    }
  }
}

// the history network (model.history, paper IV-F)
History random_history(int n, int P, int seed) {
  torch::manual_seed(seed);
  History h;
  h.images = torch::randint(0, 255, {n, P, 72, 96, 3}).to(torch::kUInt8);
  // the vehicle now lies ahead of where it was: 0.7, 1.4, 2.1 m ahead of the oldest ... newest frame
  h.points = torch::stack({torch::arange(P, 0, -1).to(torch::kFloat32).expand({n, P}) * 0.7, torch::zeros({n, P})}, -1);
  return h;
}

class HistoryNetwork : public ::testing::TestWithParam<std::string> {};

// history is an addition: off, the model is today's (no new weights); on, with
// its weights into the LSTMs' initial states at zero, it predicts what the
// model without history predicts from the same other weights
TEST_P(HistoryNetwork, OffIsTodaysModelAndOnOnlyAddsToTheInitialStates) {
  ModelConfig c;
  c.type = GetParam();
  c.horizon = 5;
  torch::manual_seed(3);
  TcvaModel off(c, terrain_event(), default_geometry());
  for (const auto& p : off->named_parameters()) EXPECT_EQ(p.key().rfind("history", 0), std::string::npos) << p.key();
  c.history = 3;
  TcvaModel on(c, terrain_event(), default_geometry());
  torch::NoGradGuard no_grad;
  auto on_params = on->named_parameters();
  for (const auto& p : off->named_parameters()) {
    ASSERT_TRUE(on_params.contains(p.key())) << p.key();
    EXPECT_EQ(on_params[p.key()].sizes(), p.value().sizes()) << p.key();
    on_params[p.key()].copy_(p.value());
  }
  for (const auto& p : on_params)
    if (p.key().rfind("history_lower", 0) == 0 || p.key().rfind("history_upper", 0) == 0) p.value().zero_();
  Batch b = synthetic(4, c.horizon, 5);
  const History h = random_history(4, 3, 6);
  const Prediction a = off->forward(b.images, b.actions), z = on->forward(b.images, b.actions, h);
  EXPECT_TRUE(torch::allclose(a.events[0], z.events[0], 1e-5, 1e-6));
  EXPECT_THROW(on->forward(b.images, b.actions), tcva::Error);  // history on: the past frames are needed
  // with its weights in place the history changes the prediction
  torch::manual_seed(8);
  TcvaModel fresh(c, terrain_event(), default_geometry());
  const Prediction p1 = fresh->forward(b.images, b.actions, h), p2 = fresh->forward(b.images, b.actions, random_history(4, 3, 9));
  EXPECT_GT((p1.events[0] - p2.events[0]).abs().max().item<double>(), 1e-7);
}

// gradients of an event loss reach the history LSTM and, through the pooled
// features, the shared encoder's response to the past images
TEST_P(HistoryNetwork, GradientsReachTheHistoryEncoder) {
  ModelConfig c;
  c.type = GetParam();
  c.horizon = 5;
  c.history = 3;
  torch::manual_seed(4);
  TcvaModel model(c, terrain_event(), default_geometry());
  Batch b = synthetic(4, c.horizon, 7);
  b.history = random_history(4, 3, 8);
  Loss l = compute_loss(model->forward(b.images, b.actions, b.history), b, c, model->events());
  l.total.backward();
  auto params = model->named_parameters();
  for (const char* name : {"history_lstm.weight_ih_l0", "history_upper.weight"})
    EXPECT_GT(params[name].grad().abs().sum().item<double>(), 0.0) << name;
  if (c.type == "self_attention") EXPECT_GT(params["history_attention.weight"].grad().abs().sum().item<double>(), 0.0);
  // the encoder sees the past images: its gradient changes with them
  const torch::Tensor g1 = params["conv1.weight"].grad().clone();
  model->zero_grad();
  b.history = random_history(4, 3, 10);
  compute_loss(model->forward(b.images, b.actions, b.history), b, c, model->events()).total.backward();
  EXPECT_GT((params["conv1.weight"].grad() - g1).abs().max().item<double>(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Models, HistoryNetwork, ::testing::Values("no_attention", "self_attention", "trajectory_attention"));

// trajectory attention's history mask is the vehicle's current location,
// projected into each past image (no prediction); self-attention learns its own
TEST(HistoryNetwork, TrajectoryMaskSitsWhereTheVehicleIsNowInEachPastImage) {
  ModelConfig c;
  c.type = "trajectory_attention";
  c.history = 3;
  c.trajectory.max_sky_fraction = 1;  // every cell attendable, so that the mask shows the bare projection
  const CameraGeometry g = default_geometry();
  TcvaModel model(c, terrain_event(), g);
  torch::NoGradGuard no_grad;
  const torch::Tensor points = torch::tensor({{1.2f, 0.1f}, {2.5f, 0.8f}, {4.0f, -1.5f}});
  const torch::Tensor masks = model->history_masks(torch::zeros({3, c.image_embedding}), points);
  const torch::Tensor cells = pixels_to_grid(project_to_pixels(points.to(torch::kFloat64), g.to(torch::kFloat64)), g);
  for (int k = 0; k < 3; ++k) {
    const auto peak = masks[k].argmax().item<std::int64_t>();
    const auto row = static_cast<std::int64_t>(std::lround(cells[k][1].item<double>()));
    const auto col = static_cast<std::int64_t>(std::lround(cells[k][0].item<double>()));
    EXPECT_EQ(peak, row * g.grid_w + col) << "point " << k;
    EXPECT_GT(masks[k].sum().item<double>(), 0.3);  // a near point's footprint reaches past the image's bottom
  }
  // a point further to the left moves the mask to the left
  const torch::Tensor left = model->history_masks(torch::zeros({1, c.image_embedding}), torch::tensor({{2.5f, 1.6f}}));
  EXPECT_LT(left[0].argmax().item<std::int64_t>() % g.grid_w, masks[1].argmax().item<std::int64_t>() % g.grid_w);
  // self-attention's mask comes from the image, not from the points
  c.type = "self_attention";
  TcvaModel self(c, terrain_event(), g);
  const torch::Tensor e = torch::randn({3, c.image_embedding});
  EXPECT_TRUE(torch::equal(self->history_masks(e, points), self->history_masks(e, torch::zeros_like(points))));
}

}  // namespace
}  // namespace tcva::learn

namespace tcva::learn {
namespace {

// training stops before a step with a broken gradient, naming the parameter;
// finite gradients too large for their norms' sum to stay finite are not broken
TEST(Model, TheFirstNonFiniteGradientIsNamedAndHugeFiniteOnesAreNot) {
  torch::nn::Sequential net(torch::nn::Linear(3, 4), torch::nn::Linear(4, 2));
  for (auto& p : net->parameters()) p.mutable_grad() = torch::ones_like(p);
  EXPECT_EQ(first_non_finite_gradient(*net), "");
  for (auto& p : net->parameters()) p.mutable_grad() = torch::full_like(p, 3e38f);
  EXPECT_EQ(first_non_finite_gradient(*net), "");
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    for (auto& p : net->parameters()) p.mutable_grad() = torch::ones_like(p);
    net->named_parameters()["1.bias"].mutable_grad()[1] = bad;
    EXPECT_EQ(first_non_finite_gradient(*net), "1.bias") << bad;
  }
}

}  // namespace
}  // namespace tcva::learn
