#pragma once
// the learned models' view of the default camera, for tests that build models without a dataset
#include <cmath>
#include <vector>

#include "tcva/learn/attention.h"

namespace tcva::testing {

// a width x height camera of `hfov_deg`, `mount_z` above the robot origin and pitched `pitch_deg` down, for a
// feature map of `stride`
inline learn::CameraGeometry camera_geometry(double mount_z, double pitch_deg, double hfov_deg, int stride, int width = 96,
                                             int height = 72) {
  const double pi = 3.14159265358979323846, d = pi / 180 * pitch_deg, c = std::cos(d), s = std::sin(d);
  const double f = width / 2.0 / std::tan(pi / 180 * hfov_deg / 2);
  std::vector<double> K{f, 0, width / 2.0, 0, f, height / 2.0, 0, 0, 1};
  std::vector<double> T{0, -s, c, 0.2, -1, 0, 0, 0, 0, -c, -s, mount_z, 0, 0, 0, 1};
  return learn::CameraGeometry::from(K, T, height, width, stride, -0.19);
}

// the toy experiments' camera (configs/toy_swap.yaml, toy_short.yaml): 96x72 on a mast 0.8 m above the robot
// origin (0.99 m above the ground), pitched 14 degrees down, attended at the stride-8 feature map
inline learn::CameraGeometry toy_geometry() { return camera_geometry(0.8, 14, 90, 8); }

inline learn::CameraGeometry default_geometry() {
  // the default 96x72 camera, hfov 90, pitched 10 degrees down, 0.2 m forward and 0.25 m up
  const double d = 3.14159265358979323846 / 180 * 10, c = std::cos(d), s = std::sin(d);
  std::vector<double> K{48, 0, 48, 0, 48, 36, 0, 0, 1};
  // columns: camera x (right) = -robot y; camera y (down); camera z (forward), pitched down
  std::vector<double> T{0, -s, c, 0.2, -1, 0, 0, 0, 0, -c, -s, 0.25, 0, 0, 0, 1};
  return learn::CameraGeometry::from(K, T, 72, 96, 8, -0.19);
}

}  // namespace tcva::testing
