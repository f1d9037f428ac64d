#pragma once
// the differential model, free of Bullet so it can be tested alone.
//
// One driven axle gets a demanded force D (positive forwards) from the motor
// and has a traction limit T = mu * N at each wheel.
//  - open: both wheels get the same force, which cannot exceed what the weaker
//    wheel transmits: f_l = f_r = clamp(D/2, +-min(T_l, T_r)); the axle slips
//    when |D|/2 exceeds min(T_l, T_r).
//  - locked: each wheel takes up to its own limit and the excess of the weaker
//    wheel passes to the other; the axle slips only when |D| exceeds T_l + T_r.
//    A locked axle also couples the wheels' speeds: a force lock_coupling * dv
//    pushes the faster wheel back and the slower forwards (again within each
//    wheel's limit), which is what makes a locked vehicle resist turning.
//  - the deficit is what the axle could not deliver of its demand,
//    max(0, |D| - |f_l + f_r|): on even grip the same open or locked, on split
//    grip the weaker wheel's cap times two for open and the sum of the caps for
//    locked. It is what locking changes, where the slip flag is set by either.
// docs/physics.md derives and discusses it.
namespace tcva::physics {

struct AxleInput {
  double demand = 0;           // total force asked of the axle [N]
  double traction_left = 0;    // mu * normal force [N]
  double traction_right = 0;
  bool locked = false;
  double speed_left = 0;       // longitudinal ground speed of each wheel [m/s]
  double speed_right = 0;
  double lock_coupling = 0;    // [N s/m]
  double slip_margin = 0.05;   // relative excess that counts as slipping
};

struct AxleOutput {
  double force_left = 0, force_right = 0;  // delivered, positive forwards [N]
  bool slip = false;                        // demand exceeded what the axle transmits
  double deficit = 0;                       // |demand| - |force_left + force_right|, at least 0 [N]
};

AxleOutput split_axle(const AxleInput& in);

// motor force at throttle u in [-1, 1] and forward speed v: F = F_max (u - v / v0),
// clamped to [-F_max, F_max] (a DC motor with back-EMF; it also brakes at u = 0)
double motor_force(double throttle, double speed, double max_force, double no_load_speed);

}  // namespace tcva::physics
