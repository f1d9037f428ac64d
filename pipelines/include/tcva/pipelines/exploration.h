#pragma once
// random off-policy exploration, as the paper collects its data: temporally
// correlated steering, constant throttle or a target speed, and the
// differential lock off, on, random or driven by an expert (lock while a driven
// wheel slips). Every choice comes from the Rng it is given.
#include <cstdint>
#include <string>

#include "tcva/pipelines/episode.h"
#include "tcva/schema/spec.h"
#include "tcva/base/rng.h"

namespace tcva::pipelines {

struct SteeringConfig {
  std::string mode = "hold";  // hold: a uniform value held for hold_steps; ou: Ornstein-Uhlenbeck
  int hold_steps = 3;
  double ou_theta = 1.5;      // mean reversion [1/s]
  double ou_sigma = 1.2;      // noise [1/sqrt(s)]
  template <class V>
  void visit(V& v) {
    v("mode", mode, "steering process", schema::Spec().one_of({"hold", "ou"}));
    v("hold_steps", hold_steps, "hold: control steps each random steer is held", schema::Spec().range(1, 1000));
    v("ou_theta", ou_theta, "ou: mean reversion rate [1/s]", schema::Spec().min(0).max(100));
    v("ou_sigma", ou_sigma, "ou: noise scale [1/sqrt(s)]", schema::Spec().min(0).max(100));
  }
};

struct ThrottleConfig {
  std::string mode = "constant";  // constant | target_speed
  double value = 1.0;
  double target_speed = 6.9;      // [m/s]
  double gain = 0.5;              // throttle per m/s of speed error
  template <class V>
  void visit(V& v) {
    v("mode", mode, "throttle rule", schema::Spec().one_of({"constant", "target_speed"}));
    v("value", value, "constant: the throttle", schema::Spec().range(-1, 1));
    v("target_speed", target_speed, "target_speed: speed to hold [m/s]", schema::Spec().range(0, 100));
    v("gain", gain, "target_speed: throttle per m/s of error", schema::Spec().range(0, 100));
  }
};

struct LockConfig {
  std::string mode = "off";    // off | on | random | expert
  double switch_prob = 0.1;    // random: chance per step to toggle
  int expert_hold_steps = 4;   // expert: keep locked this long after a slip
  double random_share = 0;     // expert: chance per step of a random lock held expert_hold_steps (decorrelates lock and slip)
  template <class V>
  void visit(V& v) {
    v("mode", mode, "differential lock rule", schema::Spec().one_of({"off", "on", "random", "expert"}));
    v("switch_prob", switch_prob, "random: probability per step of toggling the lock", schema::Spec().range(0, 1));
    v("expert_hold_steps", expert_hold_steps, "expert: steps the lock stays on after a slip", schema::Spec().range(1, 1000));
    v("random_share", random_share, "expert: probability per step of a random lock value held for expert_hold_steps, so "
      "that a lock network sees both values on every terrain, not the lock only after slips", schema::Spec().range(0, 1));
  }
};

struct ExplorationConfig {
  SteeringConfig steering;
  ThrottleConfig throttle;
  LockConfig lock;
  template <class V>
  void visit(V& v) {
    v("steering", steering, "random steering");
    v("throttle", throttle, "throttle");
    v("lock", lock, "differential lock");
  }
};

// the throttle rule at a forward speed (collection and driving share it, so a
// planner feeds its model the throttle the data was recorded with)
double throttle_command(const ThrottleConfig& config, double speed, double no_load_speed);

// the expert lock (collection's lock.mode expert, drive.lock expert): lock
// while a driven axle slips and for hold_steps steps after the last slip
class ExpertLock {
 public:
  explicit ExpertLock(int hold_steps) : hold_steps_(hold_steps) {}
  // the lock for this step, given the previous step's result (null at the first)
  bool operator()(const physics::StepResult* last);

 private:
  int hold_steps_, left_ = 0;
};

class Explorer {
 public:
  Explorer(const ExplorationConfig& config, double control_rate, double no_load_speed, std::uint64_t seed);
  physics::Action operator()(const Observation& obs);

 private:
  ExplorationConfig config_;
  double dt_, no_load_speed_;
  Rng rng_;
  double steer_ = 0;
  int held_ = 0;
  bool lock_ = false;
  ExpertLock expert_;
  int random_left_ = 0;  // expert with random_share: steps the random lock still holds
};

}  // namespace tcva::pipelines
