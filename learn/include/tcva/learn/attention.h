#pragma once
// Coord-to-Mask (paper eqs. 7, 8, 6), differentiable end to end:
// robot-frame ground point -> camera frame -> K -> divide by depth -> divide
// by the encoder's output stride -> isotropic Gaussian on the feature grid ->
// pooled features. Works in the dtype of its inputs (double for gradient checks).
#include <torch/torch.h>

#include <vector>

#include "tcva/learn/config.h"

namespace tcva::learn {

struct CameraGeometry {
  torch::Tensor K;             // [3, 3]
  torch::Tensor R_camera_robot;  // [3, 3]
  torch::Tensor t_camera_robot;  // [3]
  int stride = 8;              // encoder output stride
  int grid_h = 9, grid_w = 12; // feature map size
  double ground_z = -0.19;     // attention points lie on this plane of the robot frame
  // cell (i, j) is centred on its receptive field, pixel (s j, s i) (true), or
  // half a cell further right and down (false: checkpoints from before the key)
  bool centred = true;
  // [G] share of each feature cell's receptive field (pixels s i - s .. s i + s,
  // s j - s .. s j + s for stride s = 8 after conv 5x5/2, 3x3/2, 3x3/2, and s = 4
  // after the first two) whose rays never meet the ground plane ahead: sky,
  // canopies, the horizon's scenery
  torch::Tensor sky_fraction;

  // from a dataset's camera_K (3x3) and camera_T_robot_camera (4x4), row-major; float64
  static CameraGeometry from(const std::vector<double>& K, const std::vector<double>& T_robot_camera, int image_h,
                             int image_w, int stride, double ground_z, bool centred = true);
  // the same for the feature map a model attends (model.feature_stride, ground_z, cells_at_receptive_fields)
  static CameraGeometry from(const std::vector<double>& K, const std::vector<double>& T_robot_camera, int image_h,
                             int image_w, const ModelConfig& model);
  CameraGeometry to(torch::Dtype dtype) const;
};

// robot-frame ground points [..., 2] (x forward, y left) -> image pixels [..., 2]
// (u, v; pixel column i covers u in [i, i+1)); depth is clamped at 5 cm
torch::Tensor project_to_pixels(const torch::Tensor& xy, const CameraGeometry& g);

// pixels -> continuous feature-grid coordinates: cell (row i, column j) is centred at (j, i),
// i.e. at the centre of pixel (s j, s i), the middle of its receptive field
torch::Tensor pixels_to_grid(const torch::Tensor& uv, const CameraGeometry& g);

// the pixel coordinate of feature cell 0's centre along either axis (cell k's is
// this plus k * stride): the centre of pixel 0, or half a cell in for legacy grids
inline double cell_origin_px(const CameraGeometry& g) { return g.centred ? 0.5 : g.stride / 2.0; }

// [G] 1 for the feature cells whose receptive field lies at most `max_sky_fraction`
// above the horizon, 0 for the rest (every cell when it is 1)
torch::Tensor attendable_cells(const CameraGeometry& g, double max_sky_fraction);

// camera-frame depth [m] of robot-frame ground points [..., 2] -> [...] (clamped at 5 cm like the projection)
torch::Tensor ground_depth(const torch::Tensor& xy, const CameraGeometry& g);

// eq. (6) with Sigma = sigma^2 I, integrated over each feature cell: grid
// coordinates [..., 2] and log sigma^2 [...] -> masks [..., grid_h * grid_w]
// holding the Gaussian's mass inside each cell. A mask sums to one while the
// Gaussian lies inside the grid and fades as it leaves it; it stays well scaled
// for any sigma (a sub-cell sigma selects the cell under the point). Cells
// with less mass than `cutoff` are exactly zero, so that a mask has compact
// support and nothing outside it reaches the prediction.
torch::Tensor gaussian_mask(const torch::Tensor& grid_xy, const torch::Tensor& log_sigma2, int grid_h, int grid_w,
                            double cutoff = 0);

// the trajectory-attention masks from the attention head's output [..., 3]
// (x, y on the ground in the robot frame, log sigma^2): the one place that
// applies model.trajectory's sigma rule and cutoff, for training and planning
struct TrajectoryMasks {
  torch::Tensor xy;          // [..., 2]
  torch::Tensor log_sigma2;  // [...] the sigma the mask used [feature cells^2]
  torch::Tensor grid;        // [..., 2] the point on the feature grid (column, row)
  torch::Tensor masks;       // [..., G]
};
TrajectoryMasks trajectory_masks(const torch::Tensor& head, const ModelConfig& config, const CameraGeometry& g);
// the same without the masks: what the planner's fused kernel
// (kernel::TrajectoryPool, inside the upper LSTM's pass) pools directly
TrajectoryMasks trajectory_points(const torch::Tensor& head, const ModelConfig& config, const CameraGeometry& g);

// self-attention's masks from its logits [..., G]: a softmax over the cells
// model.max_sky_fraction admits (all by default)
torch::Tensor self_attention_masks(const torch::Tensor& logits, const ModelConfig& config, const CameraGeometry& g);
// no-attention's pooling weights [G]: the mean over the cells model.max_sky_fraction admits
torch::Tensor mean_pool_weights(const ModelConfig& config, const CameraGeometry& g);
// no-attention's pooled feature: features [..., G, C] -> [..., C], the mean over the admitted cells
torch::Tensor mean_pool(const torch::Tensor& features, const ModelConfig& config, const CameraGeometry& g);

// trajectory attention's pooled features and masks in training and
// evaluation: the masks of trajectory_masks() times the features, through the
// kernel's pool and its hand-written gradient (kernel::trajectory_pool_backward)
// as one autograd node, where the composite was some forty ops each way.
// Differentiable in points.grid, points.log_sigma2 and the features
// [B, G, C]; the masks [N, H, G] are values only. The N rollouts are B images
// times N / B rollouts each, image-major.
struct PooledTrajectory {
  torch::Tensor pooled;  // [N, H, C]
  torch::Tensor masks;   // [N, H, G]
};
PooledTrajectory pool_trajectory(const TrajectoryMasks& points, const torch::Tensor& features, const ModelConfig& config,
                                 const CameraGeometry& g);

// attended features: masks [N, H, G] times features [N or 1, G, C] -> [N, H, C]
// (one matrix product; broadcasting a mask over the channels was ~60x slower)
torch::Tensor pool(const torch::Tensor& masks, const torch::Tensor& features);

}  // namespace tcva::learn
