#pragma once
// random off-policy exploration, as the paper collects its data: temporally
// correlated steering, constant throttle or a target speed, and the
// differential lock off, on, random or driven by an expert (lock while a driven
// wheel slips). Every choice comes from the Rng it is given.
#include <cstdint>
#include <string>

#include "tcva/base/rng.h"
#include "tcva/pipelines/exploration_config.h"
#include "tcva/pipelines/loop/episode.h"

namespace tcva::pipelines {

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
