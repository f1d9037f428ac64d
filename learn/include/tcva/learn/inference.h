#pragma once
// the model's rollout specialised for planning: one image, N action
// sequences, no gradients. It computes what TcvaModel::rollout computes (the
// tests hold them to float rounding), restructured for speed on a CPU:
//  - both LSTMs run step by step on cache-sized [N, 4h] gate buffers, with
//    the input, attention and hidden products accumulated into them (addmm)
//    instead of materialising [N*H, 4h] input projections;
//  - the upper LSTM's input weights are applied to the feature map once per
//    image (F W^T, [G, 4h]), so pooling and projecting become one product of
//    the masks with it;
//  - the Gaussian masks are built from separable row and column factors;
//  - the g gate's weights are doubled once, so that one sigmoid serves all
//    four gates (tanh x = 2 sigmoid(2x) - 1);
//  - biases ride in the action products as a column of ones (broadcast adds
//    ran unvectorised).
// Masks are not returned (Prediction::masks stays undefined).
#include <torch/torch.h>

#include "tcva/learn/model.h"

namespace tcva::learn {

class RolloutEngine {
 public:
  explicit RolloutEngine(TcvaModel model);
  // one image uint8 [1, H, W, 3]
  void encode(const torch::Tensor& image);
  // actions [N, H, 3] -> events (and attention points) of the encoded image
  Prediction rollout(const torch::Tensor& actions);
  const TcvaModel& model() const { return model_; }

 private:
  struct Lstm {
    // transposed, g gate doubled: [in + 1, 4h] with b_ih + b_hh as the last row, and [h, 4h]
    torch::Tensor w_ih_t, w_hh_t;
  };
  TcvaModel model_;
  Lstm lower_, upper_;
  // upper input weights split: attended features [C, 4h], actions with the bias row [Ea + 1, 4h]
  torch::Tensor upper_w_att_t_, upper_w_act_t_;
  // per image
  Encoding encoding_;
  torch::Tensor feature_gates_;          // [G, 4h] = F W_att^T (attention models)
  torch::Tensor no_attention_w_act_t_;   // upper_w_act_t_ with the mean feature's gates in its bias row
  torch::Tensor lower_h0_, lower_c0_, upper_h0_, upper_c0_;  // [1, h]
};

}  // namespace tcva::learn
