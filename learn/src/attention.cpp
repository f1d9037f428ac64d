#include "tcva/learn/attention.h"

#include <cmath>
#include <stdexcept>

namespace tcva::learn {

CameraGeometry CameraGeometry::from(const std::vector<double>& K, const std::vector<double>& T, int image_h, int image_w,
                                    int stride, double ground_z) {
  if (K.size() != 9 || T.size() != 16) throw std::invalid_argument("camera_K must have 9 values and camera_T_robot_camera 16");
  CameraGeometry g;
  auto opts = torch::TensorOptions().dtype(torch::kFloat64);
  g.K = torch::tensor(K, opts).reshape({3, 3});
  torch::Tensor T_rc = torch::tensor(T, opts).reshape({4, 4});
  // invert the rigid transform: camera <- robot
  torch::Tensor R = T_rc.index({torch::indexing::Slice(0, 3), torch::indexing::Slice(0, 3)});
  torch::Tensor t = T_rc.index({torch::indexing::Slice(0, 3), 3});
  g.R_camera_robot = R.transpose(0, 1).contiguous();
  g.t_camera_robot = -torch::matmul(g.R_camera_robot, t);
  g.stride = stride;
  g.grid_h = (image_h + stride - 1) / stride;
  g.grid_w = (image_w + stride - 1) / stride;
  g.ground_z = ground_z;
  return g;
}

CameraGeometry CameraGeometry::to(torch::Dtype dtype) const {
  CameraGeometry g = *this;
  g.K = K.to(dtype);
  g.R_camera_robot = R_camera_robot.to(dtype);
  g.t_camera_robot = t_camera_robot.to(dtype);
  return g;
}

torch::Tensor project_to_pixels(const torch::Tensor& xy, const CameraGeometry& g) {
  auto z = torch::full_like(xy.narrow(-1, 0, 1), g.ground_z);
  torch::Tensor p = torch::cat({xy, z}, -1);                                      // [..., 3] robot frame
  torch::Tensor pc = torch::matmul(p, g.R_camera_robot.transpose(0, 1)) + g.t_camera_robot;  // camera frame
  torch::Tensor depth = pc.narrow(-1, 2, 1).clamp_min(0.05);
  torch::Tensor n = pc.narrow(-1, 0, 2) / depth;                                  // normalised coordinates
  torch::Tensor f = torch::stack({g.K[0][0], g.K[1][1]});
  torch::Tensor c = torch::stack({g.K[0][2], g.K[1][2]});
  return n * f + c;
}

torch::Tensor pixels_to_grid(const torch::Tensor& uv, const CameraGeometry& g) {
  return uv / static_cast<double>(g.stride) - 0.5;
}

torch::Tensor gaussian_mask(const torch::Tensor& grid_xy, const torch::Tensor& log_sigma2, int grid_h, int grid_w) {
  auto opts = grid_xy.options();
  // exp(-(du^2 + dv^2) / 2 sigma^2) / (2 pi sigma^2) = row factor x column factor
  torch::Tensor inv_var = torch::exp(-log_sigma2).unsqueeze(-1);              // [..., 1]
  torch::Tensor du = grid_xy.narrow(-1, 0, 1) - torch::arange(grid_w, opts);  // [..., grid_w]
  torch::Tensor dv = grid_xy.narrow(-1, 1, 1) - torch::arange(grid_h, opts);  // [..., grid_h]
  torch::Tensor col = torch::exp(-0.5 * du.square() * inv_var);
  torch::Tensor row = torch::exp(-0.5 * dv.square() * inv_var) * inv_var / (2 * M_PI);
  return (row.unsqueeze(-1) * col.unsqueeze(-2)).flatten(-2);  // cells row-major
}

torch::Tensor pool(const torch::Tensor& masks, const torch::Tensor& features) { return torch::matmul(masks, features); }

}  // namespace tcva::learn
