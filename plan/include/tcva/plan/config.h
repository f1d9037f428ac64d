#pragma once
// what the planner does (YAML section `plan`): CEM's hyperparameters, the
// reward terms and how the differential lock is chosen. Torch-free. Every
// numeric CEM field is a named, bounded parameter through its visit()
// (schema/parameters.h), which is what `tcva tune` and sweeps act on.
#include <string>
#include <vector>

#include "tcva/schema/spec.h"

namespace tcva::plan {

// the cross-entropy method over a whole action sequence a_{t:t+H-1}
struct CemConfig {
  int samples = 2048;           // N rollouts per iteration
  int iterations = 2;
  double elite_fraction = 0.05; // N_top = max(1, round(elite_fraction * N))
  double init_std = 0.5;        // steering sigma of the first iteration (and after each warm start)
  double min_std = 0.02;        // floor of the steering sigma
  double smoothing = 0.0;       // new = smoothing * old + (1 - smoothing) * elite statistic
  double lock_init_prob = 0.5;  // Bernoulli CEM: first probability of locking
  double lock_min_prob = 0.02;  // ... kept inside [min, 1 - min] so that both values stay sampled
  bool warm_start = true;       // start from the previous plan shifted one step
  template <class V>
  void visit(V& v) {
    v("samples", samples, "rollouts per iteration N", schema::Spec().range(1, 65536));
    v("iterations", iterations, "CEM iterations", schema::Spec().range(1, 50));
    v("elite_fraction", elite_fraction, "share of the rollouts that form the elite set", schema::Spec().above(0).max(1));
    v("init_std", init_std, "initial steering standard deviation", schema::Spec().above(0).max(4));
    v("min_std", min_std, "floor of the steering standard deviation", schema::Spec().range(0, 4));
    v("smoothing", smoothing, "weight of the previous distribution in each update", schema::Spec().min(0).below(1));
    v("lock_init_prob", lock_init_prob, "Bernoulli CEM: initial lock probability", schema::Spec().range(0, 1));
    v("lock_min_prob", lock_min_prob, "Bernoulli CEM: lock probability kept within [min, 1-min]", schema::Spec().range(0, 0.5));
    v("warm_start", warm_start, "start from the previous plan shifted by one step");
  }
};

// one named reward term; the planner's reward is the weighted sum of its terms
//   offroad    eq. 11: -sum_i (1 - c_i) E[class_i] + c_i K   (event: a class event, 0 = smoothest)
//   hill       eq. 12:  sum_i (1 - c_i) (dp_i . g) - c_i      (event: delta_position; g: unit goal vector)
//   slip       -sum_i p(slip_i), or -sum_i d_i for a continuous event (event: traction_deficit)
//   lock_usage -sum_i lock_i                                  (penalises the action itself)
// c_i is the probability that any of `hazards` happens at step i.
enum class RewardTermKind { offroad, hill, slip, lock_usage };
inline constexpr schema::EnumName<RewardTermKind> kRewardTermKindNames[] = {
    {RewardTermKind::offroad, "offroad"}, {RewardTermKind::hill, "hill"}, {RewardTermKind::slip, "slip"}, {RewardTermKind::lock_usage, "lock_usage"}};
constexpr const auto& enum_names(RewardTermKind) { return kRewardTermKindNames; }

struct RewardTermConfig {
  RewardTermKind term = RewardTermKind::offroad;
  double weight = 1.0;
  std::string event;                               // empty: the term's default
  std::vector<std::string> hazards{"collision"};   // offroad, hill
  template <class V>
  void visit(V& v) {
    v("term", term, "reward term");
    v("weight", weight, "weight of the term", schema::Spec().range(-1e6, 1e6));
    v("event", event, "event the term reads (default: turbulence_class for offroad, delta_position for hill, slip for slip; "
                      "slip also reads traction_deficit)");
    v("hazards", hazards, "events counted as collisions (offroad, hill)",
      schema::Spec().one_of({"collision", "stuck", "slip"}));
  }
};

// the differential-lock planner of the hill experiment's second stage
struct LockStageConfig {
  CemConfig cem{64, 2, 0.1, 0.5, 0.02, 0.0, 0.5, 0.02, false};
  std::vector<RewardTermConfig> rewards{{RewardTermKind::slip, 1.0, "", {}}, {RewardTermKind::lock_usage, 0.1, "", {}}};
  template <class V>
  void visit(V& v) {
    v("cem", cem, "CEM of the lock stage (Bernoulli over the lock only)");
    v("rewards", rewards, "reward terms of the lock stage");
  }
};

// the differential lock: off / on, a fixed lock; joint, a Bernoulli CEM together
// with steering; two_stage, steering first, then the lock network (paper IV-F)
enum class PlanLock { off, on, joint, two_stage };
inline constexpr schema::EnumName<PlanLock> kPlanLockNames[] = {
    {PlanLock::off, "off"}, {PlanLock::on, "on"}, {PlanLock::joint, "joint"}, {PlanLock::two_stage, "two_stage"}};
constexpr const auto& enum_names(PlanLock) { return kPlanLockNames; }

struct PlanConfig {
  CemConfig cem;
  std::vector<RewardTermConfig> rewards{RewardTermConfig{}};
  double steer_min = -1, steer_max = 1;
  PlanLock lock = PlanLock::off;
  LockStageConfig lock_stage;
  int top_rollouts = 5;  // best rollouts kept per plan for pictures
  template <class V>
  void visit(V& v) {
    v("cem", cem, "CEM hyperparameters of the steering plan");
    v("rewards", rewards, "reward terms, summed with their weights");
    v("steer_min", steer_min, "lowest planned steering", schema::Spec().range(-1, 1));
    v("steer_max", steer_max, "highest planned steering", schema::Spec().range(-1, 1));
    v("lock", lock, "differential lock");
    v("lock_stage", lock_stage, "two_stage: the lock planner");
    v("top_rollouts", top_rollouts, "best rollouts kept per plan (pictures)", schema::Spec().range(0, 1000));
  }
};

}  // namespace tcva::plan
