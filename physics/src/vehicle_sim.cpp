#include "tcva/physics/vehicle_sim.h"

#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <BulletDynamics/Vehicle/btRaycastVehicle.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tcva/base/error.h"
#include "tcva/physics/drivetrain.h"

namespace tcva::physics {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity = 9.81;

// user indices tag what a body is
enum BodyTag : int { kTerrain = 1, kObstacle = 2, kChassis = 3 };
// collision groups: wheel rays must not see the chassis
constexpr int kGroupChassis = 1 << 6;
constexpr int kGroupStatic = 1 << 0;

// Bullet's raycast vehicle has a fixed internal layout: x right, y forward,
// z up in the chassis body frame. The robot frame is x forward, y left, z up:
// a rotation of +90 degrees about z.
const Eigen::Matrix3d& body_from_robot() {
  static const Eigen::Matrix3d R = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return R;
}

Eigen::Isometry3d to_eigen(const btTransform& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const btMatrix3x3& b = t.getBasis();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = b[r][c];
  T.translation() = Eigen::Vector3d(t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z());
  return T;
}

// a ray caster that ignores the chassis (rays start inside it) and remembers
// what each ray hit: btRaycastVehicle reports every ground as its own fixed
// body, so this is the only place that knows terrain from obstacle
class WheelRaycaster : public btVehicleRaycaster {
 public:
  explicit WheelRaycaster(btDynamicsWorld* world) : world_(world) {}
  // user index of the body hit by the latest ray cast from `from`, 0 for none
  int hit_tag(const btVector3& from) const {
    for (const auto& h : hits_)
      if (h.first == from) return h.second;
    return 0;
  }
  void* castRay(const btVector3& from, const btVector3& to, btVehicleRaycasterResult& result) override {
    btCollisionWorld::ClosestRayResultCallback cb(from, to);
    cb.m_collisionFilterGroup = btBroadphaseProxy::DefaultFilter;
    cb.m_collisionFilterMask = kGroupStatic;
    world_->rayTest(from, to, cb);
    if (hits_.size() >= 8) hits_.erase(hits_.begin(), hits_.begin() + 4);
    hits_.emplace_back(from, cb.hasHit() ? cb.m_collisionObject->getUserIndex() : 0);
    if (!cb.hasHit()) return nullptr;
    const btRigidBody* body = btRigidBody::upcast(cb.m_collisionObject);
    if (!body || !body->hasContactResponse()) return nullptr;
    result.m_hitPointInWorld = cb.m_hitPointWorld;
    result.m_hitNormalInWorld = cb.m_hitNormalWorld;
    result.m_hitNormalInWorld.normalize();
    result.m_distFraction = cb.m_closestHitFraction;
    return const_cast<btRigidBody*>(body);
  }

 private:
  btDynamicsWorld* world_;
  std::vector<std::pair<btVector3, int>> hits_;
};

}  // namespace

Pose pose_from(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d& R = T.linear();
  Pose p;
  p.x = T.translation().x();
  p.y = T.translation().y();
  p.z = T.translation().z();
  p.yaw = std::atan2(R(1, 0), R(0, 0));
  p.pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  p.roll = std::atan2(R(2, 1), R(2, 2));
  return p;
}

namespace {

// what one control step's physics substeps add up for its labels
struct StepSensing {
  double acc_sq = 0, rate_sq = 0;  // squared vertical acceleration and roll/pitch rate, summed over substeps
  int slip_steps = 0;
  double deficit = 0, demand = 0;  // the driven axles' undelivered and demanded force, summed over substeps [N]
  bool collision = false;
};

// one substep of the drivetrain, as the labels read it
struct DriveResult {
  bool slip = false;
  double deficit = 0, demand = 0;  // summed over the driven axles [N]
};

}  // namespace

struct VehicleSim::Impl {
  // static shapes survive resets; everything dynamic is rebuilt
  std::unique_ptr<btHeightfieldTerrainShape> terrain_shape;
  std::vector<std::unique_ptr<btCollisionShape>> obstacle_shapes;  // one per obstacle
  std::unique_ptr<btBoxShape> chassis_box;
  std::unique_ptr<btCompoundShape> chassis_shape;
  btVector3 terrain_origin;

  // the Bullet world, rebuilt by reset()
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> dynamics;
  std::vector<std::unique_ptr<btDefaultMotionState>> motion_states;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  btRigidBody* chassis = nullptr;
  std::unique_ptr<WheelRaycaster> raycaster;
  std::unique_ptr<btRaycastVehicle> vehicle;

  // per-wheel state the drivetrain uses
  std::vector<int> wheel_terrain;
  std::vector<double> wheel_friction, wheel_drive;
  // sensor state across control steps
  int step_index = 0;
  double steer_angle = 0;   // current front wheel angle [rad]
  double slow_time = 0;     // time spent below stuck_speed while throttling [s]
  bool have_chassis = false;

  void steer(double target, double max_delta);
  void wheel_contacts(const worldgen::World& world, double obstacle_friction, double traction[4], double wheel_speed[4]);
  DriveResult drive(const VehicleConfig& v, const SensorConfig& sc, double throttle, bool locked, const double traction[4],
                    const double wheel_speed[4]);
  void sense(double dt, btVector3& prev_vel, StepSensing& acc);

  void destroy_world() {
    if (dynamics) {
      if (vehicle) dynamics->removeAction(vehicle.get());
      for (auto& b : bodies) dynamics->removeRigidBody(b.get());
    }
    vehicle.reset();
    raycaster.reset();
    bodies.clear();
    motion_states.clear();
    dynamics.reset();
    solver.reset();
    broadphase.reset();
    dispatcher.reset();
    collision_config.reset();
    chassis = nullptr;
  }

  ~Impl() { destroy_world(); }

  btRigidBody* add_static(btCollisionShape* shape, const btTransform& t, int tag, double friction) {
    motion_states.push_back(std::make_unique<btDefaultMotionState>(t));
    btRigidBody::btRigidBodyConstructionInfo info(0, motion_states.back().get(), shape);
    info.m_friction = static_cast<btScalar>(friction);
    bodies.push_back(std::make_unique<btRigidBody>(info));
    btRigidBody* b = bodies.back().get();
    b->setUserIndex(tag);
    dynamics->addRigidBody(b, kGroupStatic, btBroadphaseProxy::AllFilter);
    return b;
  }
};

VehicleSim::VehicleSim(const worldgen::World& world, const VehicleConfig& vehicle, const SimConfig& sim)
    : world_(world), vehicle_(vehicle), sim_(sim), impl_(std::make_unique<Impl>()) {
  if (sim_.physics_rate < 60) throw Error("sim.physics_rate must be at least 60 Hz");
  double ratio = sim_.physics_rate / sim_.control_rate;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1)
    throw Error("sim.physics_rate (" + std::to_string(sim_.physics_rate) +
                                ") must be a whole multiple of sim.control_rate (" + std::to_string(sim_.control_rate) + ")");
  const auto& g = world_.grid();
  const auto& h = world_.heights();
  Impl& m = *impl_;
  m.terrain_shape = std::make_unique<btHeightfieldTerrainShape>(g.nx, g.ny, h.data(), world_.height_min(),
                                                                world_.height_max(), 2, false);
  m.terrain_shape->setLocalScaling(btVector3(static_cast<btScalar>(g.cell), static_cast<btScalar>(g.cell), 1));
  // Bullet centres the heightfield on its AABB
  m.terrain_origin = btVector3(static_cast<btScalar>(g.x0 + g.width() / 2), static_cast<btScalar>(g.y0 + g.depth() / 2),
                               static_cast<btScalar>((world_.height_min() + world_.height_max()) / 2.0));
  for (const auto& o : world_.obstacles()) {
    if (o.kind == worldgen::ObstacleKind::tree)
      m.obstacle_shapes.push_back(std::make_unique<btCylinderShapeZ>(
          btVector3(static_cast<btScalar>(o.radius), static_cast<btScalar>(o.radius), static_cast<btScalar>(o.height / 2 + 0.25))));
    else
      m.obstacle_shapes.push_back(std::make_unique<btSphereShape>(static_cast<btScalar>(o.radius)));
  }
  const VehicleConfig& v = vehicle_;
  // Bullet body frame: x right, y forward, z up; the box centre sits com_drop above the CoM
  m.chassis_box = std::make_unique<btBoxShape>(btVector3(static_cast<btScalar>(v.width / 2), static_cast<btScalar>(v.length / 2),
                                                         static_cast<btScalar>(v.height / 2)));
  m.chassis_shape = std::make_unique<btCompoundShape>();
  btTransform local;
  local.setIdentity();
  local.setOrigin(btVector3(0, 0, static_cast<btScalar>(v.com_drop)));
  m.chassis_shape->addChildShape(local, m.chassis_box.get());
  worldgen::Pose2 start;
  start.x = world_.data().spawn.cx;
  start.y = world_.data().spawn.cy;
  start.yaw = world_.data().spawn.yaw_deg * kPi / 180;
  reset(start);
}

VehicleSim::~VehicleSim() = default;

int VehicleSim::substeps_per_step() const {
  return static_cast<int>(std::lround(sim_.physics_rate / sim_.control_rate));
}

void VehicleSim::reset(const worldgen::Pose2& start) {
  Impl& m = *impl_;
  const VehicleConfig& v = vehicle_;
  m.destroy_world();
  m.collision_config = std::make_unique<btDefaultCollisionConfiguration>();
  m.dispatcher = std::make_unique<btCollisionDispatcher>(m.collision_config.get());
  m.broadphase = std::make_unique<btDbvtBroadphase>();
  m.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  m.dynamics = std::make_unique<btDiscreteDynamicsWorld>(m.dispatcher.get(), m.broadphase.get(), m.solver.get(),
                                                         m.collision_config.get());
  m.dynamics->setGravity(btVector3(0, 0, static_cast<btScalar>(-kGravity)));
  // static obstacles never move: update only the active bodies' bounding boxes
  m.dynamics->setForceUpdateAllAabbs(false);

  btTransform t;
  t.setIdentity();
  t.setOrigin(m.terrain_origin);
  m.add_static(m.terrain_shape.get(), t, kTerrain, 0.9);
  const auto& obstacles = world_.obstacles();
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const auto& o = obstacles[k];
    double ground = world_.height_at(o.x, o.y);
    double z = o.kind == worldgen::ObstacleKind::tree ? ground + o.height / 2 - 0.25 : ground + o.height - o.radius;
    t.setIdentity();
    t.setOrigin(btVector3(static_cast<btScalar>(o.x), static_cast<btScalar>(o.y), static_cast<btScalar>(z)));
    m.add_static(m.obstacle_shapes[k].get(), t, kObstacle, 0.8);
  }

  // chassis: dropped level at the start pose, wheels just touching the ground
  double ride = v.wheel_radius + v.suspension.rest_length - v.connection_height;
  double ground = world_.height_at(start.x, start.y);
  for (double dx : {-v.length / 2, v.length / 2})
    for (double dy : {-v.width / 2, v.width / 2}) {
      double c = std::cos(start.yaw), s = std::sin(start.yaw);
      ground = std::max(ground, world_.height_at(start.x + c * dx - s * dy, start.y + s * dx + c * dy));
    }
  Eigen::Matrix3d R_world_robot = Eigen::AngleAxisd(start.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Quaterniond q(R_world_robot * body_from_robot().transpose());
  btTransform ct;
  ct.setIdentity();
  ct.setRotation(btQuaternion(static_cast<btScalar>(q.x()), static_cast<btScalar>(q.y()), static_cast<btScalar>(q.z()),
                              static_cast<btScalar>(q.w())));
  ct.setOrigin(btVector3(static_cast<btScalar>(start.x), static_cast<btScalar>(start.y), static_cast<btScalar>(ground + ride)));
  btVector3 inertia(0, 0, 0);
  m.chassis_shape->calculateLocalInertia(static_cast<btScalar>(v.mass), inertia);
  m.motion_states.push_back(std::make_unique<btDefaultMotionState>(ct));
  btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(v.mass), m.motion_states.back().get(),
                                                m.chassis_shape.get(), inertia);
  info.m_friction = 0.5;
  m.bodies.push_back(std::make_unique<btRigidBody>(info));
  m.chassis = m.bodies.back().get();
  m.chassis->setUserIndex(kChassis);
  m.chassis->setActivationState(DISABLE_DEACTIVATION);
  m.dynamics->addRigidBody(m.chassis, kGroupChassis, btBroadphaseProxy::AllFilter);

  m.raycaster = std::make_unique<WheelRaycaster>(m.dynamics.get());
  btRaycastVehicle::btVehicleTuning tuning;
  tuning.m_suspensionStiffness = static_cast<btScalar>(v.suspension.stiffness);
  tuning.m_suspensionCompression = static_cast<btScalar>(v.suspension.damping_compression);
  tuning.m_suspensionDamping = static_cast<btScalar>(v.suspension.damping_relaxation);
  tuning.m_maxSuspensionTravelCm = static_cast<btScalar>(v.suspension.max_travel * 100);
  tuning.m_maxSuspensionForce = static_cast<btScalar>(v.suspension.max_force);
  tuning.m_frictionSlip = 1.0;
  m.vehicle = std::make_unique<btRaycastVehicle>(tuning, m.chassis, m.raycaster.get());
  m.vehicle->setCoordinateSystem(0, 2, 1);
  m.dynamics->addAction(m.vehicle.get());
  // axle +x: with this, positive engine force pushes along +y (forward)
  const btVector3 down(0, 0, -1), axle(1, 0, 0);
  // wheel order: front-left, front-right, rear-left, rear-right
  for (int w = 0; w < 4; ++w) {
    bool front = w < 2, left = (w % 2) == 0;
    btVector3 p(static_cast<btScalar>(left ? -v.track / 2 : v.track / 2),
                static_cast<btScalar>(front ? v.wheelbase / 2 : -v.wheelbase / 2), static_cast<btScalar>(v.connection_height));
    btWheelInfo& wi = m.vehicle->addWheel(p, down, axle, static_cast<btScalar>(v.suspension.rest_length),
                                          static_cast<btScalar>(v.wheel_radius), tuning, front);
    wi.m_rollInfluence = static_cast<btScalar>(v.suspension.roll_influence);
  }
  m.wheel_terrain.assign(4, -1);
  m.wheel_friction.assign(4, 1.0);
  m.wheel_drive.assign(4, 0.0);
  m.step_index = 0;
  m.steer_angle = 0;
  m.slow_time = 0;

  // settle on the suspension, braked
  const double dt = 1.0 / sim_.physics_rate;
  int settle = static_cast<int>(std::lround(sim_.settle_time * sim_.physics_rate));
  for (int w = 0; w < 4; ++w) m.vehicle->setBrake(static_cast<btScalar>(v.mass), w);
  for (int k = 0; k < settle; ++k) m.dynamics->stepSimulation(static_cast<btScalar>(dt), 0, static_cast<btScalar>(dt));
  for (int w = 0; w < 4; ++w) m.vehicle->setBrake(0, w);
}

// steering with a slew-rate limit, toward target [rad]
void VehicleSim::Impl::steer(double target, double max_delta) {
  steer_angle += std::clamp(target - steer_angle, -max_delta, max_delta);
  vehicle->setSteeringValue(static_cast<btScalar>(steer_angle), 0);
  vehicle->setSteeringValue(static_cast<btScalar>(steer_angle), 1);
}

// per-wheel friction from the class under each contact point (Bullet ignores
// the ground body's friction for ray-cast wheels): each wheel's traction limit
// and its contact's forward speed
void VehicleSim::Impl::wheel_contacts(const worldgen::World& world, double obstacle_friction, double traction[4],
                                      double wheel_speed[4]) {
  const btVector3 fwd = chassis->getWorldTransform().getBasis().getColumn(1);
  const auto& classes = world.classes();
  for (int w = 0; w < 4; ++w) {
    btWheelInfo& wi = vehicle->getWheelInfo(w);
    double mu = obstacle_friction;
    wheel_terrain[w] = -1;
    if (wi.m_raycastInfo.m_isInContact && raycaster->hit_tag(wi.m_raycastInfo.m_hardPointWS) == kTerrain) {
      const btVector3& p = wi.m_raycastInfo.m_contactPointWS;
      int c = world.class_at(p.x(), p.y());
      wheel_terrain[w] = c;
      mu = classes[c].friction;
    }
    wi.m_frictionSlip = static_cast<btScalar>(mu);
    wheel_friction[w] = mu;
    traction[w] = wi.m_raycastInfo.m_isInContact ? mu * wi.m_wheelsSuspensionForce : 0.0;
    btVector3 rel = wi.m_raycastInfo.m_contactPointWS - chassis->getCenterOfMassPosition();
    wheel_speed[w] = chassis->getVelocityInLocalPoint(rel).dot(fwd);
  }
}

// the motor's force split over the driven axles by their differentials (open
// or locked) and applied to the wheels; whether a driven wheel slips, and what the axles could not deliver
DriveResult VehicleSim::Impl::drive(const VehicleConfig& v, const SensorConfig& sc, double throttle, bool locked, const double traction[4],
                             const double wheel_speed[4]) {
  const bool front_driven = v.drive != DrivenAxles::rwd, rear_driven = v.drive != DrivenAxles::fwd;
  const int driven_axles = (front_driven ? 1 : 0) + (rear_driven ? 1 : 0);
  const btVector3 fwd = chassis->getWorldTransform().getBasis().getColumn(1);
  const double speed = chassis->getLinearVelocity().dot(fwd);
  const double total = motor_force(throttle, speed, v.max_drive_force, v.no_load_speed);
  DriveResult d;
  for (int axle = 0; axle < 2; ++axle) {
    bool driven = axle == 0 ? front_driven : rear_driven;
    int l = axle * 2, r = axle * 2 + 1;
    if (!driven) {
      wheel_drive[l] = wheel_drive[r] = 0;
      continue;
    }
    AxleInput in;
    in.demand = total / driven_axles;
    in.traction_left = traction[l];
    in.traction_right = traction[r];
    in.locked = locked;
    in.speed_left = wheel_speed[l];
    in.speed_right = wheel_speed[r];
    in.lock_coupling = v.lock_coupling;
    in.slip_margin = sc.slip_margin;
    AxleOutput out = split_axle(in);
    wheel_drive[l] = out.force_left;
    wheel_drive[r] = out.force_right;
    d.slip = d.slip || out.slip;
    d.deficit += out.deficit;
    d.demand += std::abs(in.demand);
    for (int w : {l, r})
      if (vehicle->getWheelInfo(w).m_raycastInfo.m_isInContact && vehicle->getWheelInfo(w).m_skidInfo < sc.slip_skid_threshold)
        d.slip = true;
  }
  for (int w = 0; w < 4; ++w) vehicle->applyEngineForce(static_cast<btScalar>(wheel_drive[w]), w);
  // rolling resistance and drag act on the chassis against its motion
  const double resist = v.rolling_resistance * v.mass * kGravity * std::tanh(speed / 0.2) + v.drag * speed * std::abs(speed);
  chassis->applyCentralForce(fwd * static_cast<btScalar>(-resist));
  return d;
}

// a substep's sensor readings: vertical acceleration (from the velocity before it),
// roll and pitch rates, and contact of the chassis with an obstacle
void VehicleSim::Impl::sense(double dt, btVector3& prev_vel, StepSensing& acc) {
  btVector3 vel = chassis->getLinearVelocity();
  double az = (vel.z() - prev_vel.z()) / dt;
  prev_vel = vel;
  acc.acc_sq += az * az;
  btVector3 w_world = chassis->getAngularVelocity();
  const btMatrix3x3& B = chassis->getWorldTransform().getBasis();
  // robot x = body y (forward), robot y = -body x (left)
  double roll_rate = w_world.dot(B.getColumn(1)), pitch_rate = -w_world.dot(B.getColumn(0));
  acc.rate_sq += roll_rate * roll_rate + pitch_rate * pitch_rate;
  int manifolds = dispatcher->getNumManifolds();
  for (int k = 0; k < manifolds && !acc.collision; ++k) {
    btPersistentManifold* pm = dispatcher->getManifoldByIndexInternal(k);
    int a = pm->getBody0()->getUserIndex(), b = pm->getBody1()->getUserIndex();
    if (!((a == kChassis && b == kObstacle) || (a == kObstacle && b == kChassis))) continue;
    for (int c = 0; c < pm->getNumContacts(); ++c)
      if (pm->getContactPoint(c).getDistance() < 0.01f) acc.collision = true;
  }
}

StepResult VehicleSim::step(const Action& action) {
  Impl& m = *impl_;
  const VehicleConfig& v = vehicle_;
  const SensorConfig& sc = sim_.sensors;
  const int n = substeps_per_step();
  const double dt = 1.0 / sim_.physics_rate;
  const double steer_target = std::clamp(action.steer, -1.0, 1.0) * v.max_steer_deg * kPi / 180;
  const double throttle = std::clamp(action.throttle, -1.0, 1.0);
  const bool locked = action.lock || v.differential == Differential::locked;

  // the physics substeps: steer, wheel contacts, motor and drivetrain, step, sense
  StepSensing acc;
  btVector3 prev_vel = m.chassis->getLinearVelocity();
  for (int s = 0; s < n; ++s) {
    m.steer(steer_target, v.steer_rate_deg > 0 ? v.steer_rate_deg * kPi / 180 * dt : 1e9);
    double traction[4], wheel_speed[4];
    m.wheel_contacts(world_, v.obstacle_friction, traction, wheel_speed);
    const DriveResult d = m.drive(v, sc, throttle, locked, traction, wheel_speed);
    m.dynamics->stepSimulation(static_cast<btScalar>(dt), 0, static_cast<btScalar>(dt));
    m.sense(dt, prev_vel, acc);
    if (d.slip) ++acc.slip_steps;
    acc.deficit += d.deficit;
    acc.demand += d.demand;
  }
  // the control step's labels from what its substeps sensed
  StepResult r;
  r.step = m.step_index++;
  r.time = m.step_index / sim_.control_rate;
  r.pose = pose();
  r.speed = speed();
  r.yaw_rate = m.chassis->getAngularVelocity().z();
  r.terrain = world_.class_at(r.pose.x, r.pose.y);
  r.vertical_accel_rms = std::sqrt(acc.acc_sq / n);
  r.angular_rate_rms = std::sqrt(acc.rate_sq / n);
  r.turbulence = r.vertical_accel_rms + sc.turbulence_rate_weight * r.angular_rate_rms;
  r.turbulence_class = 0;
  for (double edge : sc.turbulence_bins)
    if (r.turbulence >= edge) ++r.turbulence_class;
  r.collision = acc.collision;
  r.slip_fraction = static_cast<double>(acc.slip_steps) / n;
  r.slip = r.slip_fraction >= sc.slip_min_fraction && acc.slip_steps > 0;
  r.traction_deficit = acc.demand > 0 ? acc.deficit / acc.demand : 0.0;
  bool trying = std::abs(throttle) >= sc.stuck_throttle;
  if (trying && std::abs(r.speed) < sc.stuck_speed) m.slow_time += 1.0 / sim_.control_rate;
  else m.slow_time = 0;
  r.stuck = m.slow_time >= sc.stuck_time - 1e-9;
  r.out_of_bounds = !world_.data().bounds.contains(r.pose.x, r.pose.y);
  double flip = sc.flip_angle_deg * kPi / 180;
  r.flipped = std::abs(r.pose.roll) > flip || std::abs(r.pose.pitch) > flip;
  return r;
}


Eigen::Isometry3d VehicleSim::chassis_pose() const {
  Eigen::Isometry3d T = to_eigen(impl_->chassis->getWorldTransform());
  T.linear() = T.linear() * body_from_robot();
  return T;
}

Pose VehicleSim::pose() const { return pose_from(chassis_pose()); }

double VehicleSim::speed() const {
  const btRigidBody* c = impl_->chassis;
  return c->getLinearVelocity().dot(c->getWorldTransform().getBasis().getColumn(1));
}

int VehicleSim::steps() const { return impl_->step_index; }

std::vector<WheelState> VehicleSim::wheels() const {
  const Impl& m = *impl_;
  const bool front_driven = vehicle_.drive != DrivenAxles::rwd, rear_driven = vehicle_.drive != DrivenAxles::fwd;
  std::vector<WheelState> out(4);
  for (int w = 0; w < 4; ++w) {
    const btWheelInfo& wi = m.vehicle->getWheelInfo(w);
    WheelState& s = out[w];
    s.front = w < 2;
    s.left = (w % 2) == 0;
    s.driven = s.front ? front_driven : rear_driven;
    s.contact = wi.m_raycastInfo.m_isInContact;
    const btVector3& p = wi.m_raycastInfo.m_contactPointWS;
    s.contact_point = Eigen::Vector3d(p.x(), p.y(), p.z());
    s.terrain = m.wheel_terrain[w];
    s.friction = m.wheel_friction[w];
    s.normal_force = wi.m_wheelsSuspensionForce;
    s.drive_force = m.wheel_drive[w];
    s.skid = wi.m_skidInfo;
  }
  return out;
}

}  // namespace tcva::physics
