#pragma once
// reward terms: small named classes, chosen and weighted in YAML (plan.rewards),
// each mapping the model's predicted events of N rollouts to a reward per step
// [N, H]; the trajectory reward (paper eq. 3) is their weighted sum over terms
// and steps. Events are used as expected values: class probabilities from the
// logits, the expected class index, regressed values as they are.
#include <torch/torch.h>

#include <memory>
#include <string>
#include <vector>

#include "tcva/learn/model.h"
#include "tcva/learn/samples.h"
#include "tcva/plan/config.h"

namespace tcva::plan {

// what a term may read besides the predictions
struct RewardContext {
  torch::Tensor actions;  // [N, H, 3] the rollouts scored
  torch::Tensor goal;     // [2] unit vector to the goal in the robot frame (undefined when there is none)
};

class RewardTerm {
 public:
  virtual ~RewardTerm() = default;
  // reward per rollout and step [N, H]
  virtual torch::Tensor per_step(const learn::Prediction& p, const RewardContext& c) const = 0;
  virtual std::string name() const = 0;
};

class Reward {
 public:
  // builds the terms; throws tcva::Error naming the term and the
  // event when the model does not predict what a term reads
  Reward(const std::vector<RewardTermConfig>& terms, const std::vector<learn::EventInfo>& events);
  // trajectory reward per rollout [N]
  torch::Tensor operator()(const learn::Prediction& p, const RewardContext& c) const;
  bool needs_goal() const { return needs_goal_; }

 private:
  std::vector<std::unique_ptr<RewardTerm>> terms_;
  std::vector<double> weights_;
  bool needs_goal_ = false;
};

// helpers shared by the terms (and tests): probability that class `cls` of a
// discrete event happens [N, H], and the expected class index [N, H]
torch::Tensor event_probability(const torch::Tensor& logits, int cls = 1);
torch::Tensor expected_class(const torch::Tensor& logits);

}  // namespace tcva::plan
