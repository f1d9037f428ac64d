#include "tcva/render/camera.h"

#include <cmath>

namespace tcva::render {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180;
}

Camera::Camera(const CameraConfig& config) : config_(config) {
  double fx = config.width / 2.0 / std::tan(config.hfov_deg * kDeg / 2);
  K_ << fx, 0, config.width / 2.0, 0, fx, config.height / 2.0, 0, 0, 1;
  // camera axes in the robot frame, looking along robot x: right = -y, down = -z, forward = x
  Eigen::Matrix3d R0;
  R0.col(0) = -Eigen::Vector3d::UnitY();
  R0.col(1) = -Eigen::Vector3d::UnitZ();
  R0.col(2) = Eigen::Vector3d::UnitX();
  const MountConfig& m = config.mount;
  // pan left about robot z, tilt down about robot y (positive rotation takes x towards -z), roll about the optical axis
  Eigen::Matrix3d R = Eigen::AngleAxisd(m.yaw_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                      Eigen::AngleAxisd(m.pitch_deg * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix() * R0 *
                      Eigen::AngleAxisd(m.roll_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_robot_camera_ = Eigen::Isometry3d::Identity();
  T_robot_camera_.linear() = R;
  T_robot_camera_.translation() = Eigen::Vector3d(m.x, m.y, m.z);
}

std::optional<Eigen::Vector2d> Camera::project(const Eigen::Vector3d& p_robot) const {
  Eigen::Vector3d pc = T_robot_camera_.inverse() * p_robot;
  if (pc.z() <= 1e-9) return std::nullopt;
  Eigen::Vector3d uv = K_ * (pc / pc.z());
  return Eigen::Vector2d(uv.x(), uv.y());
}

std::optional<Eigen::Vector2d> Camera::project_world(const Eigen::Isometry3d& T_world_robot,
                                                     const Eigen::Vector3d& p_world) const {
  return project(T_world_robot.inverse() * p_world);
}

Eigen::Matrix4d Camera::gl_projection() const {
  // camera frame -> clip: u = fx x/z + cx maps to x_ndc = 2u/W - 1, v to y_ndc = 1 - 2v/H
  const double W = config_.width, H = config_.height, n = config_.near, f = config_.far;
  const double fx = K_(0, 0), fy = K_(1, 1), cx = K_(0, 2), cy = K_(1, 2);
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2 * fx / W;
  P(0, 2) = 2 * cx / W - 1;
  P(1, 1) = -2 * fy / H;
  P(1, 2) = 1 - 2 * cy / H;
  P(2, 2) = (f + n) / (f - n);
  P(2, 3) = -2 * f * n / (f - n);
  P(3, 2) = 1;
  return P;
}

std::vector<double> Camera::K_row_major() const {
  std::vector<double> v;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) v.push_back(K_(r, k));
  return v;
}

std::vector<double> Camera::T_robot_camera_row_major() const {
  std::vector<double> v;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) v.push_back(T_robot_camera_.matrix()(r, k));
  return v;
}

}  // namespace tcva::render
