#pragma once
// Camera: a pinhole camera mounted on the chassis. Its intrinsics K and its
// mount are what the learned attention projects through, and the renderer
// builds its GL projection from exactly these numbers.
//
// Pixel convention: u to the right, v down; u = 0 is the left edge of the
// image, so pixel column i covers [i, i+1) and its centre is at u = i + 0.5.
// Camera frame (OpenCV): x right, y down, z along the optical axis.
// Robot frame: x forward, y left, z up (see physics::VehicleSim).
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "tcva/schema/spec.h"

namespace tcva::render {

struct MountConfig {
  double x = 0.20, y = 0.0, z = 0.25;  // camera centre in the robot frame [m]
  double pitch_deg = 10;               // optical axis below the robot's x axis
  double yaw_deg = 0;                  // to the left
  double roll_deg = 0;                 // about the optical axis
  template <class V>
  void visit(V& v) {
    v("x", x, "forward of the robot origin [m]", schema::Spec().range(-10, 10));
    v("y", y, "left of the robot origin [m]", schema::Spec().range(-10, 10));
    v("z", z, "above the robot origin [m]", schema::Spec().range(-10, 10));
    v("pitch_deg", pitch_deg, "downward tilt of the optical axis [deg]", schema::Spec().range(-90, 90));
    v("yaw_deg", yaw_deg, "leftward pan [deg]", schema::Spec().range(-180, 180));
    v("roll_deg", roll_deg, "roll about the optical axis [deg]", schema::Spec().range(-180, 180));
  }
};

struct CameraConfig {
  int width = 96, height = 72;  // [px]
  double hfov_deg = 90;         // horizontal field of view
  double near = 0.05, far = 120;  // clip distances [m]
  MountConfig mount;
  template <class V>
  void visit(V& v) {
    v("width", width, "image width [px]", schema::Spec().range(8, 4096));
    v("height", height, "image height [px]", schema::Spec().range(8, 4096));
    v("hfov_deg", hfov_deg, "horizontal field of view [deg]", schema::Spec().range(10, 170));
    v("near", near, "near clip distance [m]", schema::Spec().above(0).max(10));
    v("far", far, "far clip distance [m]", schema::Spec().range(1, 10000));
    v("mount", mount, "pose of the camera on the chassis");
  }
};

class Camera {
 public:
  explicit Camera(const CameraConfig& config);

  const CameraConfig& config() const { return config_; }
  int width() const { return config_.width; }
  int height() const { return config_.height; }
  // intrinsics: [fx 0 cx; 0 fy cy; 0 0 1], square pixels, principal point at the image centre
  const Eigen::Matrix3d& K() const { return K_; }
  // pose of the camera frame in the robot frame (extrinsics: its inverse)
  const Eigen::Isometry3d& T_robot_camera() const { return T_robot_camera_; }
  Eigen::Isometry3d T_camera_robot() const { return T_robot_camera_.inverse(); }
  // K (9 values) and T_robot_camera (16 values) row-major, the form datasets and checkpoints record
  std::vector<double> K_row_major() const;
  std::vector<double> T_robot_camera_row_major() const;

  // pixel of a point given in the robot frame; empty when behind the camera
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_robot) const;
  // pixel of a world point seen from a robot pose T_world_robot
  std::optional<Eigen::Vector2d> project_world(const Eigen::Isometry3d& T_world_robot, const Eigen::Vector3d& p_world) const;
  // 4x4 OpenGL projection (column-major use) equivalent to K with the given clip range
  Eigen::Matrix4d gl_projection() const;

 private:
  CameraConfig config_;
  Eigen::Matrix3d K_;
  Eigen::Isometry3d T_robot_camera_;
};

}  // namespace tcva::render
