#pragma once
// what a lock network predicts locking is worth, against what locking was
// worth in the data (issue 27). On data where the lock is a fair coin
// whatever the state (lock_data), the mean traction deficit of the open steps
// minus that of the locked steps is the lock's effect, in any group of steps
// chosen by the state alone; the groups here are equal-count bins of the
// predicted benefit, so that a network that knows where the lock helps shows a
// measured benefit that grows with its prediction. On data where the lock
// follows the state (the expert rule) the "measured" column is confounded.
// Torch-free: evaluate() fills it from a model's counterfactual predictions,
// and tests fill it by hand.
#include <cstdint>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

namespace tcva::learn {

// one scored step: the predicted benefit (deficit open - deficit locked), its
// recorded deficit and whether it was driven locked
struct LockStep {
  double predicted = 0;
  double deficit = 0;
  bool locked = false;
};

struct LockBenefitBin {
  double predicted_lo = 0, predicted_hi = 0;  // the predicted benefits it holds
  std::int64_t open = 0, locked = 0;          // steps
  double mean_predicted = 0;
  std::optional<double> measured;             // mean deficit open - locked (empty without both)
  std::optional<double> measured_se;          // its standard error (empty below two steps of each)
};

struct LockBenefit {
  LockBenefitBin all;
  std::vector<LockBenefitBin> bins;  // by increasing predicted benefit, equal counts (the last takes the rest)
};

// `bins` equal-count bins of the steps sorted by predicted benefit (ties keep
// the input's order, so that neither the lock nor the outcome picks a bin)
LockBenefit lock_benefit(std::vector<LockStep> steps, int bins = 5);

nlohmann::json to_json(const LockBenefit& b);

}  // namespace tcva::learn
