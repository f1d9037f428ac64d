#pragma once
// the training objective (eqs. 9, 10): cross-entropy for discrete events,
// squared error for continuous ones, summed over the horizon's real steps and
// averaged over the batch, plus the trajectory loss for trajectory attention
#include <torch/torch.h>

#include <vector>

#include "tcva/learn/model.h"

namespace tcva::learn {

struct Batch {
  torch::Tensor images;     // uint8 [B, H, W, 3]
  torch::Tensor actions;    // [B, T, 3]
  torch::Tensor mask;       // [B, T] 1 for real steps
  torch::Tensor crash_mask; // [B, T] also 1 for the padded steps after a crash (the collision loss's mask)
  torch::Tensor positions;  // [B, T, 2]
  std::vector<torch::Tensor> labels;  // per event: int64 [B, T] or float [B, T, dims]
  History history;                    // model.history > 0: the past frames and points
};

struct Loss {
  torch::Tensor total;
  std::vector<torch::Tensor> events;  // per event term
  torch::Tensor attention;            // trajectory term (zero for other models)
};

Loss compute_loss(const Prediction& p, const Batch& b, const ModelConfig& config, const std::vector<EventInfo>& events);

// a batch of the given samples (copies images into one uint8 tensor)
Batch make_batch(const SampleSet& s, const std::vector<std::int64_t>& indices);

}  // namespace tcva::learn
