#pragma once
// how the random exploration explores (collect.exploration, drive.policy random):
// plain config structs, apart from the Explorer that runs them (loop/exploration.h)
#include <string>

#include "tcva/schema/spec.h"

namespace tcva::pipelines {

// hold: a uniform value held for hold_steps; ou: Ornstein-Uhlenbeck
enum class SteeringMode { hold, ou };
inline constexpr schema::EnumName<SteeringMode> kSteeringModeNames[] = {{SteeringMode::hold, "hold"}, {SteeringMode::ou, "ou"}};
constexpr const auto& enum_names(SteeringMode) { return kSteeringModeNames; }

enum class ThrottleMode { constant, target_speed };
inline constexpr schema::EnumName<ThrottleMode> kThrottleModeNames[] = {
    {ThrottleMode::constant, "constant"}, {ThrottleMode::target_speed, "target_speed"}};
constexpr const auto& enum_names(ThrottleMode) { return kThrottleModeNames; }

// the exploration's lock: never, always, toggled at random, or the expert rule
enum class ExplorationLock { off, on, random, expert };
inline constexpr schema::EnumName<ExplorationLock> kExplorationLockNames[] = {
    {ExplorationLock::off, "off"}, {ExplorationLock::on, "on"}, {ExplorationLock::random, "random"}, {ExplorationLock::expert, "expert"}};
constexpr const auto& enum_names(ExplorationLock) { return kExplorationLockNames; }

struct SteeringConfig {
  SteeringMode mode = SteeringMode::hold;
  int hold_steps = 3;
  double ou_theta = 1.5;      // mean reversion [1/s]
  double ou_sigma = 1.2;      // noise [1/sqrt(s)]
  template <class V>
  void visit(V& v) {
    v("mode", mode, "steering process");
    v("hold_steps", hold_steps, "hold: control steps each random steer is held", schema::Spec().range(1, 1000));
    v("ou_theta", ou_theta, "ou: mean reversion rate [1/s]", schema::Spec().min(0).max(100));
    v("ou_sigma", ou_sigma, "ou: noise scale [1/sqrt(s)]", schema::Spec().min(0).max(100));
  }
};

struct ThrottleConfig {
  ThrottleMode mode = ThrottleMode::constant;
  double value = 1.0;
  double target_speed = 6.9;      // [m/s]
  double gain = 0.5;              // throttle per m/s of speed error
  template <class V>
  void visit(V& v) {
    v("mode", mode, "throttle rule");
    v("value", value, "constant: the throttle", schema::Spec().range(-1, 1));
    v("target_speed", target_speed, "target_speed: speed to hold [m/s]", schema::Spec().range(0, 100));
    v("gain", gain, "target_speed: throttle per m/s of error", schema::Spec().range(0, 100));
  }
};

struct LockConfig {
  ExplorationLock mode = ExplorationLock::off;
  double switch_prob = 0.1;    // random: chance per step to toggle
  int expert_hold_steps = 4;   // expert: keep locked this long after a slip
  double random_share = 0;     // expert: chance per step of a random lock held expert_hold_steps (decorrelates lock and slip)
  template <class V>
  void visit(V& v) {
    v("mode", mode, "differential lock rule");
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

}  // namespace tcva::pipelines
