#include "tcva/physics/drivetrain.h"

#include <algorithm>
#include <cmath>

namespace tcva::physics {

namespace {
double clamp_abs(double v, double limit) { return std::clamp(v, -limit, limit); }
}  // namespace

AxleOutput split_axle(const AxleInput& in) {
  AxleOutput out;
  const double tl = std::max(0.0, in.traction_left), tr = std::max(0.0, in.traction_right);
  const double half = in.demand / 2;
  if (!in.locked) {
    double cap = std::min(tl, tr);
    out.force_left = out.force_right = clamp_abs(half, cap);
    out.slip = std::abs(half) > cap * (1 + in.slip_margin) + 1e-9;
    out.deficit = std::max(0.0, std::abs(in.demand) - std::abs(out.force_left + out.force_right));
    return out;
  }
  // locked: the axle carries min(|D|, tl + tr); each wheel up to its own limit,
  // the weaker wheel's share passing to the other
  double total = clamp_abs(in.demand, tl + tr);
  double fl = clamp_abs(total / 2, tl);
  double fr = clamp_abs(total - fl, tr);
  fl = clamp_abs(total - fr, tl);
  // speed coupling of the locked axle
  double c = in.lock_coupling * (in.speed_left - in.speed_right) / 2;
  out.force_left = clamp_abs(fl - c, tl);
  out.force_right = clamp_abs(fr + c, tr);
  out.slip = std::abs(in.demand) > (tl + tr) * (1 + in.slip_margin) + 1e-9;
  out.deficit = std::max(0.0, std::abs(in.demand) - std::abs(out.force_left + out.force_right));
  return out;
}

double motor_force(double throttle, double speed, double max_force, double no_load_speed) {
  double u = std::clamp(throttle, -1.0, 1.0);
  return clamp_abs(max_force * (u - speed / no_load_speed), max_force);
}

}  // namespace tcva::physics
