#pragma once
// the model's rollout specialised for planning: one image, N action
// sequences, no gradients. It computes what TcvaModel::rollout computes (the
// tests hold them to float rounding), restructured for speed on a CPU:
//  - both LSTMs run on raw buffers (learn/lstm_kernel.h): oneDNN's sgemm
//    on one [input_t | h_{t-1}] product per step, a fused vectorised cell,
//    and rows in independent blocks, one thread each, through every step;
//  - the lower LSTM runs over the whole horizon first, then every step's
//    mask is made and pooled in one product written straight into the upper
//    LSTM's input rows;
//  - biases ride in the products as a column of ones; for the no-attention
//    model the mean feature's gates are folded into that bias row per image.
// Masks are not returned (Prediction::masks stays undefined).
#include <torch/torch.h>

#include "tcva/learn/model.h"

namespace tcva::learn {

class RolloutEngine {
 public:
  explicit RolloutEngine(TcvaModel model);
  // one image uint8 [1, H, W, 3], with its history when the model has a history network
  void encode(const torch::Tensor& image, const History& history = {});
  // actions [N, H, 3] -> events (and attention points) of the encoded image
  Prediction rollout(const torch::Tensor& actions);
  const TcvaModel& model() const { return model_; }

 private:
  TcvaModel model_;
  // [W_ih^T; b_ih + b_hh; W_hh^T] ([in + 1 + h, 4h]); the upper input is [attended features | actions]
  torch::Tensor lower_w_, upper_w_;
  torch::Tensor upper_action_w_;           // upper_w_ without the feature rows (trajectory attention's upper pass)
  torch::Tensor attention_head_w_, event_heads_w_;  // [W | b] of the attention head, and of the event heads stacked
  torch::Tensor attendable_;               // [G] trajectory attention's weight per cell (0 where the sky closes it)
  // per image
  torch::Tensor features_;                 // [G, C] feature map, contiguous
  torch::Tensor no_attention_upper_w_;     // upper_action_w_ with the mean feature's gates in its bias row
  torch::Tensor feature_gates_;            // trajectory attention: [G, 4h] each cell's feature times the feature rows
  torch::Tensor lower_h0_, lower_c0_, upper_h0_, upper_c0_;  // [1, h]
};

}  // namespace tcva::learn
