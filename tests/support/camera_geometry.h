#pragma once
// the learned models' view of the default camera, for tests that build models without a dataset
#include <cmath>
#include <vector>

#include "tcva/learn/attention.h"

namespace tcva::testing {

inline learn::CameraGeometry default_geometry() {
  // the default 96x72 camera, hfov 90, pitched 10 degrees down, 0.2 m forward and 0.25 m up
  const double d = 3.14159265358979323846 / 180 * 10, c = std::cos(d), s = std::sin(d);
  std::vector<double> K{48, 0, 48, 0, 48, 36, 0, 0, 1};
  // columns: camera x (right) = -robot y; camera y (down); camera z (forward), pitched down
  std::vector<double> T{0, -s, c, 0.2, -1, 0, 0, 0, 0, -c, -s, 0.25, 0, 0, 0, 1};
  return learn::CameraGeometry::from(K, T, 72, 96, 8, -0.19);
}

}  // namespace tcva::testing
