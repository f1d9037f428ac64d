#include "tcva/base/error.h"
#include "tcva/learn/attention.h"
#include "tcva/learn/lstm_kernel.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace tcva::learn {

CameraGeometry CameraGeometry::from(const std::vector<double>& K, const std::vector<double>& T, int image_h, int image_w,
                                    const ModelConfig& m) {
  if (m.feature_stride != 4 && m.feature_stride != 8)
    throw Error("model.feature_stride is " + std::to_string(m.feature_stride) + "; the encoder has feature maps at 4 and 8");
  return from(K, T, image_h, image_w, m.feature_stride, m.ground_z, m.cells_at_receptive_fields);
}

CameraGeometry CameraGeometry::from(const std::vector<double>& K, const std::vector<double>& T, int image_h, int image_w,
                                    int stride, double ground_z, bool centred) {
  if (K.size() != 9 || T.size() != 16) throw Error("camera_K must have 9 values and camera_T_robot_camera 16");
  CameraGeometry g;
  g.centred = centred;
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
  // a pixel is above the horizon when its ray, turned into the robot frame, does not point down
  std::vector<double> above(static_cast<std::size_t>(image_h * image_w));
  const double fx = K[0], cx = K[2], fy = K[4], cy = K[5];
  for (int v = 0; v < image_h; ++v)
    for (int u = 0; u < image_w; ++u) {
      const double rx = (u + 0.5 - cx) / fx, ry = (v + 0.5 - cy) / fy;  // camera frame ray (x right, y down, z forward)
      const double z_robot = T[8] * rx + T[9] * ry + T[10];              // third row of R_robot_camera times the ray
      above[static_cast<std::size_t>(v * image_w + u)] = z_robot >= 0 ? 1.0 : 0.0;
    }
  std::vector<double> sky(static_cast<std::size_t>(g.grid_h * g.grid_w));
  for (int i = 0; i < g.grid_h; ++i)
    for (int j = 0; j < g.grid_w; ++j) {
      double n = 0, a = 0;
      for (int v = std::max(0, stride * i - stride); v <= std::min(image_h - 1, stride * i + stride); ++v)
        for (int u = std::max(0, stride * j - stride); u <= std::min(image_w - 1, stride * j + stride); ++u) {
          a += above[static_cast<std::size_t>(v * image_w + u)];
          n += 1;
        }
      sky[static_cast<std::size_t>(i * g.grid_w + j)] = a / n;
    }
  g.sky_fraction = torch::tensor(sky, opts);
  return g;
}

CameraGeometry CameraGeometry::to(torch::Dtype dtype) const {
  CameraGeometry g = *this;
  g.K = K.to(dtype);
  g.R_camera_robot = R_camera_robot.to(dtype);
  g.t_camera_robot = t_camera_robot.to(dtype);
  g.sky_fraction = sky_fraction.to(dtype);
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
  // cell i's receptive field is centred on pixel s i, whose centre is at s i + 1/2
  if (g.centred) return (uv - 0.5) / static_cast<double>(g.stride);
  return uv / static_cast<double>(g.stride) - 0.5;
}

torch::Tensor attendable_cells(const CameraGeometry& g, double max_sky_fraction) {
  if (max_sky_fraction >= 1) return torch::ones_like(g.sky_fraction);
  return (g.sky_fraction <= max_sky_fraction).to(g.sky_fraction.scalar_type());
}

torch::Tensor self_attention_masks(const torch::Tensor& logits, const ModelConfig& c, const CameraGeometry& g) {
  if (c.max_sky_fraction >= 1) return torch::softmax(logits, -1);
  const torch::Tensor blocked = attendable_cells(g, c.max_sky_fraction) <= 0;
  return torch::softmax(logits.masked_fill(blocked, -std::numeric_limits<float>::infinity()), -1);
}

torch::Tensor mean_pool_weights(const ModelConfig& c, const CameraGeometry& g) {
  const torch::Tensor w = attendable_cells(g, c.max_sky_fraction);
  return w / w.sum();
}

torch::Tensor mean_pool(const torch::Tensor& features, const ModelConfig& c, const CameraGeometry& g) {
  // every cell: the plain mean (the bytes of models trained before the ground-cell rule)
  if (c.max_sky_fraction >= 1) return features.mean(-2);
  return torch::matmul(mean_pool_weights(c, g).to(features.scalar_type()), features);
}

torch::Tensor ground_depth(const torch::Tensor& xy, const CameraGeometry& g) {
  // depth = third row of R_camera_robot . [x, y, ground_z] + t_z
  torch::Tensor r = g.R_camera_robot[2];
  return (xy.select(-1, 0) * r[0] + xy.select(-1, 1) * r[1] + (r[2] * g.ground_z + g.t_camera_robot[2])).clamp_min(0.05);
}

torch::Tensor gaussian_mask(const torch::Tensor& grid_xy, const torch::Tensor& log_sigma2, int grid_h, int grid_w,
                            double cutoff) {
  auto opts = grid_xy.options();
  // the mass in cell [j - 1/2, j + 1/2] x [i - 1/2, i + 1/2] = column factor x row factor,
  // each a difference of normal CDFs: (erf((j + 1/2 - u) / (sigma sqrt 2)) - erf((j - 1/2 - u) / (sigma sqrt 2))) / 2
  torch::Tensor inv = torch::exp(-0.5 * log_sigma2).unsqueeze(-1) * M_SQRT1_2;  // 1 / (sigma sqrt 2), [..., 1]
  auto factor = [&](const torch::Tensor& centre, int cells) {
    torch::Tensor d = torch::arange(cells, opts) - centre;  // [..., cells]
    return 0.5 * (torch::erf((d + 0.5) * inv) - torch::erf((d - 0.5) * inv));
  };
  torch::Tensor col = factor(grid_xy.narrow(-1, 0, 1), grid_w);
  torch::Tensor row = factor(grid_xy.narrow(-1, 1, 1), grid_h);
  torch::Tensor m = (row.unsqueeze(-1) * col.unsqueeze(-2)).flatten(-2);  // cells row-major
  if (cutoff > 0) m = m * (m >= cutoff).to(m.scalar_type());
  return m;
}

TrajectoryMasks trajectory_points(const torch::Tensor& head, const ModelConfig& c, const CameraGeometry& g) {
  TrajectoryMasks out;
  out.xy = head.narrow(-1, 0, 2);
  torch::Tensor predicted = head.select(-1, 2);
  const SigmaRule rule = c.trajectory.sigma;
  if (rule == SigmaRule::predicted) {
    // a free sigma, capped (a large one lets far steps see the scenery)
    out.log_sigma2 = predicted.clamp_max(2 * std::log(c.sigma_max));
  } else {
    // the footprint's size on the feature grid at the point's depth: footprint * fx / (depth * stride) cells
    const double fx = g.K[0][0].item<double>();
    torch::Tensor footprint = 2 * torch::log(c.trajectory.footprint * fx / (ground_depth(out.xy, g) * g.stride));
    out.log_sigma2 = rule == SigmaRule::footprint ? footprint : torch::minimum(predicted, footprint);
  }
  out.grid = pixels_to_grid(project_to_pixels(out.xy, g), g);
  // below 0.05 cells a mask is one cell already; the floor keeps 1 / sigma finite
  out.log_sigma2 = out.log_sigma2.clamp_min(2 * std::log(0.05));
  return out;
}

TrajectoryMasks trajectory_masks(const torch::Tensor& head, const ModelConfig& c, const CameraGeometry& g) {
  TrajectoryMasks out = trajectory_points(head, c, g);
  out.masks = gaussian_mask(out.grid, out.log_sigma2, g.grid_h, g.grid_w, c.trajectory.mask_cutoff);
  // cells that see too much above the horizon are never attended: their features would carry the scenery
  if (c.trajectory.max_sky_fraction < 1) out.masks = out.masks * attendable_cells(g, c.trajectory.max_sky_fraction).to(out.masks.scalar_type());
  return out;
}

torch::Tensor pool(const torch::Tensor& masks, const torch::Tensor& features) { return torch::matmul(masks, features); }

namespace {

using torch::autograd::AutogradContext;
using torch::autograd::variable_list;

kernel::TrajectoryPool pool_of(const torch::Tensor& grid, const torch::Tensor& log_sigma2, const torch::Tensor& features,
                               const torch::Tensor& attendable, double cutoff, std::int64_t grid_h, std::int64_t grid_w) {
  kernel::TrajectoryPool p;
  p.grid = grid.data_ptr<float>();
  p.log_sigma2 = log_sigma2.data_ptr<float>();
  p.attendable = attendable.data_ptr<float>();
  p.features = features.data_ptr<float>();
  p.rows = log_sigma2.numel();
  p.grid_h = grid_h;
  p.grid_w = grid_w;
  p.channels = features.size(2);
  p.rows_per_image = p.rows / features.size(0);
  p.cutoff = static_cast<float>(cutoff);
  p.ld_out = p.channels;
  return p;
}

struct PoolTrajectoryFunction : torch::autograd::Function<PoolTrajectoryFunction> {
  // grid [rows, 2], log_sigma2 [rows], features [B, G, C], attendable [G]; the pooled rows and their masks
  static variable_list forward(AutogradContext* ctx, const torch::Tensor& grid, const torch::Tensor& log_sigma2,
                               const torch::Tensor& features, const torch::Tensor& attendable, double cutoff, std::int64_t grid_h,
                               std::int64_t grid_w) {
    const torch::Tensor u = grid.contiguous(), l = log_sigma2.contiguous(), f = features.contiguous(), a = attendable.contiguous();
    kernel::TrajectoryPool p = pool_of(u, l, f, a, cutoff, grid_h, grid_w);
    torch::Tensor pooled = torch::empty({p.rows, p.channels}), masks = torch::empty({p.rows, grid_h * grid_w});
    p.out = pooled.data_ptr<float>();
    p.masks = masks.data_ptr<float>();
    kernel::trajectory_pool(p);
    ctx->save_for_backward({u, l, f, a});
    ctx->saved_data["cutoff"] = cutoff;
    ctx->saved_data["grid_h"] = grid_h;
    ctx->saved_data["grid_w"] = grid_w;
    ctx->mark_non_differentiable({masks});
    return {pooled, masks};
  }

  static variable_list backward(AutogradContext* ctx, variable_list grad_out) {
    const variable_list saved = ctx->get_saved_variables();
    const torch::Tensor &u = saved[0], &l = saved[1], &f = saved[2], &a = saved[3];
    const kernel::TrajectoryPool p = pool_of(u, l, f, a, ctx->saved_data["cutoff"].toDouble(), ctx->saved_data["grid_h"].toInt(),
                                             ctx->saved_data["grid_w"].toInt());
    const torch::Tensor d_out = grad_out[0].defined() ? grad_out[0].contiguous() : torch::zeros({p.rows, p.channels});
    torch::Tensor d_grid = torch::empty_like(u), d_l = torch::empty_like(l), d_f = torch::empty_like(f);
    kernel::trajectory_pool_backward(p, d_out.data_ptr<float>(), d_grid.data_ptr<float>(), d_l.data_ptr<float>(), d_f.data_ptr<float>());
    return {d_grid, d_l, d_f, torch::Tensor(), torch::Tensor(), torch::Tensor(), torch::Tensor()};
  }
};

}  // namespace

PooledTrajectory pool_trajectory(const TrajectoryMasks& points, const torch::Tensor& features, const ModelConfig& c,
                                 const CameraGeometry& g) {
  const std::int64_t N = points.log_sigma2.size(0), H = points.log_sigma2.size(1), B = features.size(0), G = g.grid_h * g.grid_w;
  if (points.grid.scalar_type() != torch::kFloat32 || features.scalar_type() != torch::kFloat32 || features.dim() != 3 ||
      features.size(1) != G || N % B != 0)
    throw Error("pool_trajectory: float32 points [N, H] and features [B, " + std::to_string(G) + ", C] with N a multiple of B, got " +
                c10::str(points.log_sigma2.sizes()) + " and " + c10::str(features.sizes()) + " " + std::string(features.toString()));
  const torch::Tensor attendable = attendable_cells(g, c.trajectory.max_sky_fraction).to(torch::kFloat32);
  const variable_list out = PoolTrajectoryFunction::apply(points.grid.reshape({N * H, 2}), points.log_sigma2.reshape({N * H}), features,
                                                          attendable, c.trajectory.mask_cutoff, g.grid_h, g.grid_w);
  return {out[0].view({N, H, -1}), out[1].view({N, H, G})};
}

}  // namespace tcva::learn
