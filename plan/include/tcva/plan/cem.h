#pragma once
// the cross-entropy method (paper III-E) over a whole action sequence
// a_{t:t+H-1} of D dimensions. Each dimension is Gaussian (continuous, clipped
// to its bounds), Bernoulli (a binary action such as the differential lock)
// or fixed (e.g. the throttle of a steering-only planner). Torch-free: the
// objective scores a whole batch of sequences at once, which is how the
// learned model evaluates N rollouts with one encoding.
#include <functional>
#include <vector>

#include "tcva/plan/config.h"
#include "tcva/base/rng.h"

namespace tcva::plan {

struct ActionDim {
  enum class Kind { gaussian, bernoulli, fixed };
  Kind kind = Kind::gaussian;
  double lo = -1, hi = 1;  // gaussian: bounds
  double value = 0;        // fixed: the value
  static ActionDim gaussian(double lo, double hi) { return {Kind::gaussian, lo, hi, 0}; }
  static ActionDim bernoulli() { return {Kind::bernoulli, 0, 1, 0}; }
  static ActionDim fixed(double v) { return {Kind::fixed, v, v, v}; }
};

// scores n sequences laid out [n, H, D] row-major: rewards[k] for sequence k
using Objective = std::function<void(const std::vector<float>& actions, int n, std::vector<float>& rewards)>;

struct CemResult {
  std::vector<float> best;          // [H, D] the highest-scoring sequence sampled
  float best_reward = 0;
  std::vector<float> mean;          // [H, D] the final distribution's mean (lock: probability)
  std::vector<std::vector<float>> top;  // the best sequences of the last iteration, best first
  std::vector<float> top_rewards;
  int evaluations = 0;              // sequences scored
};

class Cem {
 public:
  Cem(const CemConfig& config, int horizon, std::vector<ActionDim> dims);

  // samples, scores and refits `iterations` times; with warm_start the next
  // call starts from this call's final mean shifted by one step
  CemResult optimize(const Objective& objective, Rng& rng, int keep_top = 0);
  // forget the warm start (a new episode)
  void reset();
  // change a fixed dimension's value (e.g. this plan's throttle)
  void set_fixed(int dim, double value);

  // the mean the next optimize() starts from, [H, D]
  std::vector<float> start_mean() const;
  int horizon() const { return H_; }
  int dims() const { return static_cast<int>(dims_.size()); }
  const CemConfig& config() const { return config_; }

 private:
  CemConfig config_;
  int H_;
  std::vector<ActionDim> dims_;
  std::vector<float> previous_;  // last final mean, empty when none
};

}  // namespace tcva::plan
