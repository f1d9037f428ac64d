#pragma once
// the buggy and the simulation loop, as plain config structs (YAML sections
// `vehicle` and `sim`). Defaults are a ~1:5-scale off-road buggy that cruises
// at about 6.9 m/s on firm flat ground at full throttle.
#include <string>
#include <vector>

#include "tcva/schema/spec.h"

namespace tcva::physics {

// which axles the motor drives
enum class DrivenAxles { rwd, fwd, awd };
inline constexpr schema::EnumName<DrivenAxles> kDrivenAxlesNames[] = {
    {DrivenAxles::rwd, "rwd"}, {DrivenAxles::fwd, "fwd"}, {DrivenAxles::awd, "awd"}};
constexpr const auto& enum_names(DrivenAxles) { return kDrivenAxlesNames; }

// the differentials when the action does not lock them
enum class Differential { open, locked };
inline constexpr schema::EnumName<Differential> kDifferentialNames[] = {{Differential::open, "open"}, {Differential::locked, "locked"}};
constexpr const auto& enum_names(Differential) { return kDifferentialNames; }

struct SuspensionConfig {
  double rest_length = 0.10;        // [m]
  double stiffness = 45.0;          // Bullet units: force per metre per kg of chassis [1/s^2]
  double damping_compression = 2.4; // per kg of chassis [1/s]
  double damping_relaxation = 3.4;
  double max_travel = 0.08;         // [m]
  double max_force = 800.0;         // per wheel [N]
  double roll_influence = 0.25;     // Bullet's roll stabilisation (1 = none)
  template <class V>
  void visit(V& v) {
    v("rest_length", rest_length, "suspension rest length [m]", schema::Spec().above(0).max(2));
    v("stiffness", stiffness, "spring rate per kg of chassis [1/s^2]", schema::Spec().above(0).max(1000));
    v("damping_compression", damping_compression, "damper rate in compression per kg [1/s]", schema::Spec().min(0).max(100));
    v("damping_relaxation", damping_relaxation, "damper rate in rebound per kg [1/s]", schema::Spec().min(0).max(100));
    v("max_travel", max_travel, "suspension travel [m]", schema::Spec().above(0).max(2));
    v("max_force", max_force, "maximum suspension force per wheel [N]", schema::Spec().above(0));
    v("roll_influence", roll_influence, "how much side forces roll the chassis (1 = physical)", schema::Spec().range(0, 1));
  }
};

struct VehicleConfig {
  double mass = 10.0;             // [kg]
  double length = 0.80, width = 0.45, height = 0.18;  // chassis box [m]
  double com_drop = 0.04;         // centre of mass below the box centre [m]
  double wheelbase = 0.56, track = 0.44;              // [m]
  double wheel_radius = 0.10;     // [m]
  double connection_height = -0.04;  // suspension top below the centre of mass [m]
  SuspensionConfig suspension;
  double max_steer_deg = 28;      // steering angle at steer = 1
  double steer_rate_deg = 360;    // steering slew rate [deg/s] (0: instant)
  DrivenAxles drive = DrivenAxles::awd;
  Differential differential = Differential::open;  // when the action does not lock
  double max_drive_force = 60;    // total tractive force at stall and full throttle [N]
  double no_load_speed = 7.5;     // speed at which the motor's force falls to zero [m/s]
  double rolling_resistance = 0.05;   // coefficient (force / weight)
  double drag = 0.05;             // aerodynamic drag [N s^2 / m^2]
  double lock_coupling = 150;     // locked axle: force per m/s of left-right wheel speed difference [N s/m]
  double obstacle_friction = 0.8; // friction of a wheel resting on a rock or trunk
  template <class V>
  void visit(V& v) {
    v("mass", mass, "total mass [kg]", schema::Spec().above(0).max(10000));
    v("length", length, "chassis box length [m]", schema::Spec().above(0).max(20));
    v("width", width, "chassis box width [m]", schema::Spec().above(0).max(10));
    v("height", height, "chassis box height [m]", schema::Spec().above(0).max(10));
    v("com_drop", com_drop, "centre of mass below the box centre [m]", schema::Spec().range(0, 5));
    v("wheelbase", wheelbase, "front-rear axle distance [m]", schema::Spec().above(0).max(20));
    v("track", track, "left-right wheel distance [m]", schema::Spec().above(0).max(10));
    v("wheel_radius", wheel_radius, "[m]", schema::Spec().above(0).max(3));
    v("connection_height", connection_height, "suspension top relative to the centre of mass [m]",
      schema::Spec().range(-5, 5));
    v("suspension", suspension, "suspension, as Bullet's btRaycastVehicle models it");
    v("max_steer_deg", max_steer_deg, "front wheel angle at steer = 1 [deg]", schema::Spec().range(0, 60));
    v("steer_rate_deg", steer_rate_deg, "steering slew rate [deg/s], 0 = instant", schema::Spec().range(0, 10000));
    v("drive", drive, "driven axles");
    v("differential", differential, "differential when the action does not ask for the lock");
    v("max_drive_force", max_drive_force, "total tractive force at stall and full throttle [N]", schema::Spec().above(0));
    v("no_load_speed", no_load_speed, "speed at which the motor force reaches zero at full throttle [m/s]",
      schema::Spec().above(0).max(100));
    v("rolling_resistance", rolling_resistance, "rolling resistance coefficient", schema::Spec().range(0, 1));
    v("drag", drag, "aerodynamic drag coefficient [N s^2/m^2]", schema::Spec().range(0, 100));
    v("lock_coupling", lock_coupling, "locked axle coupling per m/s of wheel speed difference [N s/m]",
      schema::Spec().range(0, 1e5));
    v("obstacle_friction", obstacle_friction, "friction of a wheel on a rock or trunk", schema::Spec().above(0).max(3));
  }
};

struct SensorConfig {
  double stuck_speed = 0.3;        // [m/s]
  double stuck_time = 1.5;         // [s]
  double stuck_throttle = 0.1;     // |throttle| that counts as trying to move
  double slip_margin = 0.05;       // demand must exceed traction by this fraction
  double slip_skid_threshold = 0.1;  // Bullet skid info below this is a sliding wheel
  double slip_min_fraction = 0.25; // share of physics steps that must slip for a slip event
  double turbulence_rate_weight = 1.0;  // [m/s^2 per rad/s]
  std::vector<double> turbulence_bins{1.5, 4.0};  // class edges of the turbulence value
  double flip_angle_deg = 70;      // roll or pitch beyond this flags `flipped`
  template <class V>
  void visit(V& v) {
    v("stuck_speed", stuck_speed, "below this speed the vehicle may be stuck [m/s]", schema::Spec().min(0));
    v("stuck_time", stuck_time, "slow for this long while throttling is stuck [s]", schema::Spec().above(0));
    v("stuck_throttle", stuck_throttle, "throttle that counts as trying to move", schema::Spec().range(0, 1));
    v("slip_margin", slip_margin, "demanded force must exceed traction by this fraction", schema::Spec().range(0, 10));
    v("slip_skid_threshold", slip_skid_threshold, "Bullet skid info below this counts as slipping", schema::Spec().range(0, 1));
    v("slip_min_fraction", slip_min_fraction, "share of physics steps that must slip for a slip event",
      schema::Spec().range(0, 1));
    v("turbulence_rate_weight", turbulence_rate_weight, "weight of roll/pitch rate RMS [m/s^2 per rad/s]",
      schema::Spec().min(0));
    v("turbulence_bins", turbulence_bins, "increasing class edges of turbulence", schema::Spec().min(0));
    v("flip_angle_deg", flip_angle_deg, "roll or pitch beyond this flags 'flipped' [deg]", schema::Spec().range(1, 180));
  }
};

struct SimConfig {
  double physics_rate = 120;  // [Hz]
  double control_rate = 6;    // [Hz]
  double settle_time = 0.5;   // physics time after reset before the first control step [s]
  SensorConfig sensors;
  template <class V>
  void visit(V& v) {
    v("physics_rate", physics_rate, "physics steps per second (>= 60)", schema::Spec().range(60, 2000));
    v("control_rate", control_rate, "control steps per second", schema::Spec().above(0).max(100));
    v("settle_time", settle_time, "physics time after a reset before control starts [s]", schema::Spec().range(0, 10));
    v("sensors", sensors, "event labelling");
  }
};

}  // namespace tcva::physics
