#include "tcva/learn/attention.h"

#include <gtest/gtest.h>

#include "tcva/render/camera.h"
#include "support/camera_geometry.h"
#include "support/tensor_gap.h"

namespace tcva::learn {
namespace {

CameraGeometry geometry_of(const render::Camera& cam, double ground_z) {
  return CameraGeometry::from(cam.K_row_major(), cam.T_robot_camera_row_major(), cam.height(), cam.width(), 8, ground_z);
}

render::CameraConfig tilted_camera() {
  render::CameraConfig c;
  c.mount.pitch_deg = 11;
  c.mount.yaw_deg = 3;
  c.mount.roll_deg = -2;
  c.mount.y = 0.02;
  return c;
}

TEST(Attention, LearnsProjectionLandsOnTheRenderCamerasPixel) {
  render::Camera cam(tilted_camera());
  const double ground_z = -0.19;
  CameraGeometry g = geometry_of(cam, ground_z).to(torch::kFloat64);
  for (double x : {1.5, 3.0, 6.0, 12.0})
    for (double y : {-2.0, 0.0, 1.0}) {
      auto want = cam.project(Eigen::Vector3d(x, y, ground_z));
      ASSERT_TRUE(want);
      torch::Tensor uv = project_to_pixels(torch::tensor({x, y}, torch::kFloat64), g);
      EXPECT_NEAR(uv[0].item<double>(), want->x(), 1e-9) << x << "," << y;
      EXPECT_NEAR(uv[1].item<double>(), want->y(), 1e-9) << x << "," << y;
    }
  // grid convention: feature cell (row i, column j) is centred on the centre of pixel (8j, 8i), the middle of
  // its receptive field (Model.EachFeatureCellIsCentredOnItsReceptiveField checks it on the encoder)
  torch::Tensor grid = pixels_to_grid(torch::tensor({8 * 5 + 0.5, 8 * 2 + 0.5}, torch::kFloat64), g);
  EXPECT_DOUBLE_EQ(grid[0].item<double>(), 5.0);
  EXPECT_DOUBLE_EQ(grid[1].item<double>(), 2.0);
  // checkpoints from before model.cells_at_receptive_fields: the grid half a cell off, centres at (8j + 4, 8i + 4)
  g.centred = false;
  grid = pixels_to_grid(torch::tensor({8 * 5 + 4.0, 8 * 2 + 4.0}, torch::kFloat64), g);
  EXPECT_DOUBLE_EQ(grid[0].item<double>(), 5.0);
  EXPECT_DOUBLE_EQ(grid[1].item<double>(), 2.0);
}

TEST(Attention, MaskPeaksAtTheProjectedCellAndIntegratesToOne) {
  torch::Tensor xy = torch::tensor({4.0, 7.0}, torch::kFloat64);  // column 4, row 7
  torch::Tensor m = gaussian_mask(xy, torch::zeros({}, torch::kFloat64), 9, 12);
  ASSERT_EQ(m.size(0), 108);
  EXPECT_EQ(m.argmax().item<std::int64_t>(), 7 * 12 + 4);
  torch::Tensor wide = gaussian_mask(torch::tensor({5.5, 4.0}, torch::kFloat64), torch::log(torch::tensor(2.0, torch::kFloat64)), 9, 12);
  EXPECT_NEAR(wide.sum().item<double>(), 1.0, 0.02);
}

// central differences against autograd, in double precision, through
// projection -> grid -> Gaussian mask -> pooling
TEST(Attention, GradientsOfProjectionMaskAndPoolingMatchFiniteDifferences) {
  torch::manual_seed(3);
  render::Camera cam(tilted_camera());
  CameraGeometry g = geometry_of(cam, -0.19).to(torch::kFloat64);
  auto opts = torch::TensorOptions().dtype(torch::kFloat64);
  torch::Tensor xy = torch::tensor({{{3.0, 0.4}, {5.0, -0.8}}}, opts).requires_grad_(true);  // [1, 2, 2]
  torch::Tensor ls = torch::tensor({{0.2, 0.9}}, opts).requires_grad_(true);                // [1, 2]
  torch::Tensor feats = torch::randn({1, 108, 5}, opts).requires_grad_(true);
  torch::Tensor w = torch::randn({1, 2, 5}, opts);
  auto f = [&](const torch::Tensor& a, const torch::Tensor& b, const torch::Tensor& c) {
    torch::Tensor grid = pixels_to_grid(project_to_pixels(a, g), g);
    return (pool(gaussian_mask(grid, b, g.grid_h, g.grid_w), c) * w).sum();
  };
  f(xy, ls, feats).backward();
  auto check = [&](torch::Tensor& param, const torch::Tensor& grad, const char* name) {
    torch::NoGradGuard no_grad;
    const double eps = 1e-6;
    torch::Tensor flat = param.view({-1});
    for (std::int64_t k = 0; k < std::min<std::int64_t>(flat.numel(), 12); ++k) {
      double old = flat[k].item<double>();
      flat[k] = old + eps;
      double up = f(xy, ls, feats).item<double>();
      flat[k] = old - eps;
      double down = f(xy, ls, feats).item<double>();
      flat[k] = old;
      double numeric = (up - down) / (2 * eps), analytic = grad.view({-1})[k].item<double>();
      EXPECT_NEAR(analytic, numeric, 1e-6 * std::max(1.0, std::abs(numeric))) << name << "[" << k << "]";
    }
  };
  check(xy, xy.grad(), "xy");
  check(ls, ls.grad(), "log_sigma2");
  check(feats, feats.grad(), "features");
  EXPECT_GT(xy.grad().abs().sum().item<double>(), 0.0);
}

// the kernel's pooling and its hand-written gradient against the composite of
// torch ops it replaces (gaussian_mask, the cutoff, the ground-cell rule and
// the product), in double: three images of two rollouts, masks of every width
TEST(Attention, PooledTrajectoryAndItsGradientsMatchTheMasksTimesTheFeatures) {
  torch::manual_seed(11);
  const CameraGeometry g = testing::default_geometry().to(torch::kFloat32);
  ModelConfig c;
  c.trajectory.max_sky_fraction = 0.2;  // some cells closed
  const std::int64_t B = 3, per = 2, N = B * per, H = 5, G = g.grid_h * g.grid_w, C = 16;
  TrajectoryMasks t;
  t.grid = torch::stack({torch::rand({N, H}) * (g.grid_w + 2) - 1, torch::rand({N, H}) * (g.grid_h + 2) - 1}, -1);
  t.log_sigma2 = torch::rand({N, H}) * 4 - 2;
  const torch::Tensor features = torch::randn({B, G, C}), probe = torch::randn({N, H, C});
  auto leaves = [&](torch::Dtype d) {
    return std::vector<torch::Tensor>{t.grid.to(d).requires_grad_(true), t.log_sigma2.to(d).requires_grad_(true),
                                      features.to(d).requires_grad_(true)};
  };
  // the composite, in double
  std::vector<torch::Tensor> want = leaves(torch::kFloat64);
  const torch::Tensor masks = gaussian_mask(want[0], want[1], g.grid_h, g.grid_w, c.trajectory.mask_cutoff) *
                              attendable_cells(g.to(torch::kFloat64), c.trajectory.max_sky_fraction);
  const torch::Tensor pooled = torch::bmm(masks.reshape({B, per * H, G}), want[2]).view({N, H, C});
  (pooled * probe.to(torch::kFloat64)).sum().backward();
  // the kernel, in float
  std::vector<torch::Tensor> got = leaves(torch::kFloat32);
  TrajectoryMasks points = t;
  points.grid = got[0];
  points.log_sigma2 = got[1];
  const PooledTrajectory fused = pool_trajectory(points, got[2], c, g);
  (fused.pooled * probe).sum().backward();
  using testing::relative_gap;
  EXPECT_GT(masks.gt(0).sum().item<int>(), N * H) << "the masks should cover more than one cell each";
  EXPECT_LT(relative_gap(fused.masks, masks.detach()), 1e-5);
  EXPECT_LT(relative_gap(fused.pooled, pooled.detach()), 1e-5);
  const char* names[] = {"grid", "log_sigma2", "features"};
  for (int k = 0; k < 3; ++k) EXPECT_LT(relative_gap(got[k].grad(), want[k].grad()), 1e-5) << names[k];
}

}  // namespace
}  // namespace tcva::learn
