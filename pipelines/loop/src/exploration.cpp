#include "tcva/pipelines/loop/exploration.h"

#include <algorithm>
#include <cmath>

namespace tcva::pipelines {

double throttle_command(const ThrottleConfig& t, double speed, double no_load_speed) {
  if (t.mode == ThrottleMode::constant) return t.value;
  return std::clamp(t.target_speed / no_load_speed + t.gain * (t.target_speed - speed), -1.0, 1.0);
}

bool ExpertLock::operator()(const physics::StepResult* last) {
  if (last && last->slip) left_ = hold_steps_;
  if (left_ == 0) return false;
  --left_;
  return true;
}

Explorer::Explorer(const ExplorationConfig& config, double control_rate, double no_load_speed, std::uint64_t seed)
    : config_(config), dt_(1.0 / control_rate), no_load_speed_(no_load_speed), rng_(seed), expert_(config.lock.expert_hold_steps) {
  steer_ = config_.steering.mode == SteeringMode::ou ? rng_.uniform(-0.5, 0.5) : 0.0;
  lock_ = config_.lock.mode == ExplorationLock::on || (config_.lock.mode == ExplorationLock::random && rng_.bernoulli(0.5));
}

physics::Action Explorer::operator()(const Observation& obs) {
  physics::Action a;
  // steering: temporally correlated noise
  const SteeringConfig& s = config_.steering;
  if (s.mode == SteeringMode::hold) {
    if (held_ == 0) steer_ = rng_.uniform(-1, 1);
    held_ = (held_ + 1) % s.hold_steps;
  } else {
    steer_ += -s.ou_theta * steer_ * dt_ + s.ou_sigma * std::sqrt(dt_) * rng_.normal();
    steer_ = std::clamp(steer_, -1.0, 1.0);
  }
  a.steer = steer_;
  // throttle
  a.throttle = throttle_command(config_.throttle, obs.speed, no_load_speed_);
  // differential lock
  const LockConfig& l = config_.lock;
  if (l.mode == ExplorationLock::random) {
    if (rng_.bernoulli(l.switch_prob)) lock_ = !lock_;
  } else if (l.mode == ExplorationLock::expert) {
    const bool expert = expert_(obs.last);  // the rule keeps counting while a random lock holds
    if (random_left_ > 0) {
      --random_left_;
    } else if (l.random_share > 0 && rng_.bernoulli(l.random_share)) {
      lock_ = rng_.bernoulli(0.5);
      random_left_ = l.expert_hold_steps - 1;
    } else {
      lock_ = expert;
    }
  }
  a.lock = lock_;
  return a;
}

}  // namespace tcva::pipelines
