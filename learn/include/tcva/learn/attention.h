#pragma once
// Coord-to-Mask (paper eqs. 7, 8, 6), differentiable end to end:
// robot-frame ground point -> camera frame -> K -> divide by depth -> divide
// by the encoder's output stride -> isotropic Gaussian on the feature grid ->
// pooled features. Works in the dtype of its inputs (double for gradient checks).
#include <torch/torch.h>

#include <vector>

namespace tcva::learn {

struct CameraGeometry {
  torch::Tensor K;             // [3, 3]
  torch::Tensor R_camera_robot;  // [3, 3]
  torch::Tensor t_camera_robot;  // [3]
  int stride = 8;              // encoder output stride
  int grid_h = 9, grid_w = 12; // feature map size
  double ground_z = -0.19;     // attention points lie on this plane of the robot frame

  // from a dataset's camera_K (3x3) and camera_T_robot_camera (4x4), row-major; float64
  static CameraGeometry from(const std::vector<double>& K, const std::vector<double>& T_robot_camera, int image_h,
                             int image_w, int stride, double ground_z);
  CameraGeometry to(torch::Dtype dtype) const;
};

// robot-frame ground points [..., 2] (x forward, y left) -> image pixels [..., 2]
// (u, v; pixel column i covers u in [i, i+1)); depth is clamped at 5 cm
torch::Tensor project_to_pixels(const torch::Tensor& xy, const CameraGeometry& g);

// pixels -> continuous feature-grid coordinates: cell (row i, column j) is centred at (j, i)
torch::Tensor pixels_to_grid(const torch::Tensor& uv, const CameraGeometry& g);

// eq. (6) with Sigma = sigma^2 I, divided by 2 pi so that it integrates to one:
// grid coordinates [..., 2] and log sigma^2 [...] -> masks [..., grid_h * grid_w]
torch::Tensor gaussian_mask(const torch::Tensor& grid_xy, const torch::Tensor& log_sigma2, int grid_h, int grid_w);

// attended features: masks [N, H, G] times features [N or 1, G, C] -> [N, H, C]
// (one matrix product; broadcasting a mask over the channels was ~60x slower)
torch::Tensor pool(const torch::Tensor& masks, const torch::Tensor& features);

}  // namespace tcva::learn
