#pragma once
// VehicleSim: the running simulation of one buggy in one World. The World is
// immutable and must outlive the sim; everything that changes (Bullet bodies,
// the vehicle, sensor accumulators) lives here. Bullet stays behind a pImpl so
// that code including this header needs no Bullet headers.
//
// Frames. World: Z-up. Robot frame: origin at the chassis centre of mass,
// x forward, y left, z up. chassis_pose() is T_world_robot.
//
// Time. step() runs one control step: 1/control_rate seconds of physics at
// physics_rate. The StepResult describes that interval: events accumulated
// over it and the pose at its end. A camera frame rendered *before* step() is
// the observation the action was chosen from.
//
// Determinism: reset() rebuilds the Bullet world, so the same World, start
// pose and action sequence give bit-identical results.
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "tcva/physics/vehicle_config.h"
#include "tcva/worldgen/world.h"

namespace tcva::physics {

struct Action {
  double steer = 0;     // [-1, 1], positive turns left
  double throttle = 0;  // [-1, 1]
  bool lock = false;    // lock the differentials for this step
};

struct Pose {
  double x = 0, y = 0, z = 0;          // [m]
  double roll = 0, pitch = 0, yaw = 0; // [rad], ZYX Euler of the robot frame
};

struct StepResult {
  int step = 0;             // index of the control step (0 for the first)
  double time = 0;          // control time at the end of the step [s]
  Pose pose;                // at the end of the step
  double speed = 0;         // forward speed at the end [m/s]
  double yaw_rate = 0;      // [rad/s]
  int terrain = 0;          // class under the chassis centre at the end
  double turbulence = 0;    // vertical_accel_rms + w * angular_rate_rms
  double vertical_accel_rms = 0;  // [m/s^2]
  double angular_rate_rms = 0;    // roll/pitch rate [rad/s]
  int turbulence_class = 0; // turbulence binned by sensors.turbulence_bins
  bool collision = false;   // chassis touched an obstacle during the step
  bool stuck = false;       // slow for stuck_time while throttling
  bool slip = false;        // a driven axle slipped for >= slip_min_fraction of the step
  double slip_fraction = 0; // share of physics steps with a slipping driven axle
  double traction_deficit = 0;  // the driven axles' undelivered demand over their demand, summed over the step (0-1; 0 without demand)
  bool out_of_bounds = false;  // left the world's drivable bounds
  bool flipped = false;     // roll or pitch beyond flip_angle_deg
};

struct WheelState {
  bool front = false, left = false, driven = false;
  bool contact = false;
  Eigen::Vector3d contact_point = Eigen::Vector3d::Zero();
  int terrain = -1;          // -1 when not on the ground (or on an obstacle)
  double friction = 0;       // mu in use
  double normal_force = 0;   // [N]
  double drive_force = 0;    // delivered [N]
  double skid = 1;           // Bullet's skid info (1 = gripping)
};

class VehicleSim {
 public:
  VehicleSim(const worldgen::World& world, const VehicleConfig& vehicle, const SimConfig& sim);
  ~VehicleSim();
  VehicleSim(const VehicleSim&) = delete;
  VehicleSim& operator=(const VehicleSim&) = delete;

  // places the buggy at the start pose (on the ground, level with yaw) and lets it settle
  void reset(const worldgen::Pose2& start);
  // one control step; actions outside [-1, 1] are clamped
  StepResult step(const Action& action);

  Eigen::Isometry3d chassis_pose() const;  // T_world_robot
  Pose pose() const;
  double speed() const;                    // forward [m/s]
  std::vector<WheelState> wheels() const;
  int steps() const;                       // control steps since reset
  int substeps_per_step() const;

  const worldgen::World& world() const { return world_; }
  const VehicleConfig& vehicle_config() const { return vehicle_; }
  const SimConfig& sim_config() const { return sim_; }

 private:
  struct Impl;
  const worldgen::World& world_;
  VehicleConfig vehicle_;
  SimConfig sim_;
  std::unique_ptr<Impl> impl_;
};

// ZYX Euler angles of a rotation
Pose pose_from(const Eigen::Isometry3d& T);

}  // namespace tcva::physics
