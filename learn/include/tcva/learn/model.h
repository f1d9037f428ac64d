#pragma once
// the event-predictive network of the paper (fig. 2) and its two baselines,
// chosen by ModelConfig::type:
//   trajectory_attention: the lower LSTM predicts a ground point x_r and
//     log sigma^2 per step; Coord-to-Mask turns them into a Gaussian mask on the
//     feature map (attention.h); trained with the trajectory loss (eq. 10).
//     By default (model.trajectory) the image reaches its predictions only
//     through those masks: no LSTM starts from the image embedding.
//   self_attention: the lower LSTM predicts mask logits, softmax over space.
//   no_attention: the pooled feature map goes straight to the upper LSTM.
// The encoder runs once per image; rollout() takes one encoding and many
// action sequences (the planner's use). Since the lower LSTM does not depend
// on the upper one, it runs over the whole horizon first, then all masks are
// made and pooled at once, then the upper LSTM runs.
// With model.history = P (the hill, paper IV-F) a history network reads the P
// images before o_t: each through the same encoder, pooled by the variant's
// attention (self-attention: a mask learned from the image's embedding;
// trajectory attention: a Gaussian at the vehicle's current location projected
// into that image; no-attention: the mean), an LSTM over the P pooled vectors;
// its final state enters both LSTMs' initial states through a linear map (the
// paper concatenates it to their initial hidden state: a linear map of the
// concatenation [image embedding; history] is this sum).
#include <torch/torch.h>

#include <vector>

#include "tcva/learn/attention.h"
#include "tcva/learn/config.h"
#include "tcva/learn/samples.h"

namespace tcva::learn {

struct Encoding {
  torch::Tensor features;   // [B, G, C] feature map, cells row-major
  torch::Tensor embedding;  // [B, E]; undefined when nothing reads it (trajectory attention without image routes)
  torch::Tensor history;    // [B, history_hidden] the history network's final state (model.history > 0)
};

// the images before o_t for the history network, oldest first (model.history = P)
struct History {
  torch::Tensor images;  // uint8 [B, P, H, W, 3]
  torch::Tensor points;  // [B, P, 2] the vehicle's position at t in the robot frame of each past image
  bool defined() const { return images.defined(); }
};

struct Prediction {
  std::vector<torch::Tensor> events;  // per event: logits [N, H, K] or values [N, H, dims]
  torch::Tensor attention_xy;         // [N, H, 2] robot-frame points (trajectory attention)
  torch::Tensor log_sigma2;           // [N, H]
  torch::Tensor masks;                // [N, H, G] (attention models)
};

class TcvaModelImpl : public torch::nn::Module {
 public:
  TcvaModelImpl(const ModelConfig& config, const std::vector<EventInfo>& events, const CameraGeometry& camera);

  // images uint8 [B, H, W, 3] (with model.history > 0 also their history)
  Encoding encode(const torch::Tensor& images, const History& history = {});
  // the history network alone: [B, history_hidden]
  torch::Tensor encode_history(const History& history);
  // its masks over each past image's feature cells [B, P, G] (no-attention: uniform)
  torch::Tensor history_masks(const torch::Tensor& embeddings, const torch::Tensor& points);
  // float pixels NCHW in [-0.5, 0.5] (what encode feeds the encoder; gradient tests take derivatives here)
  // with_embedding false skips conv4 and the dense embedding (12 % of the encoder's multiply-adds)
  Encoding encode_pixels(const torch::Tensor& pixels, bool with_embedding = true);
  // the encoder's convolutions in bfloat16 (train.precision bf16): channels-last pixels, fp32 master
  // weights cast per step, features and embedding returned as float; off (fp32) unless training sets it
  void set_bf16_encoder(bool on) { bf16_encoder_ = on; }
  bool bf16_encoder() const { return bf16_encoder_; }
  // actions [N, H, 3]; N a multiple of the encoding's batch (N rollouts per image when it is 1)
  Prediction rollout(const Encoding& encoding, const torch::Tensor& actions);
  Prediction forward(const torch::Tensor& images, const torch::Tensor& actions, const History& history = {}) {
    return rollout(encode(images, history), actions);
  }
  // (h_0, c_0) contributions of the history state to the lower and upper LSTMs, [N, 2 hidden] each (undefined without history)
  torch::Tensor history_to_lower(const torch::Tensor& h) { return history_lower_ ? history_lower_(h) : torch::Tensor(); }
  torch::Tensor history_to_upper(const torch::Tensor& h) { return history_upper_ ? history_upper_(h) : torch::Tensor(); }

  const ModelConfig& config() const { return config_; }
  const std::vector<EventInfo>& events() const { return events_; }
  const CameraGeometry& camera() const { return camera_; }

 private:
  friend class RolloutEngine;  // inference.h reads the weights
  ModelConfig config_;
  std::vector<EventInfo> events_;
  CameraGeometry camera_;
  torch::nn::Conv2d conv1_{nullptr}, conv2_{nullptr}, conv3_{nullptr}, conv4_{nullptr};
  torch::nn::Linear embed_{nullptr}, action1_{nullptr}, action2_{nullptr};
  torch::nn::Linear lower_init_{nullptr}, upper_init_{nullptr}, attention_head_{nullptr};
  torch::nn::LSTM lower_{nullptr}, upper_{nullptr};
  // the history network: self-attention's mask head, its LSTM, and its final state into both LSTMs' initial states
  torch::nn::Linear history_attention_{nullptr}, history_lower_{nullptr}, history_upper_{nullptr};
  torch::nn::LSTM history_lstm_{nullptr};
  std::vector<torch::nn::Linear> heads_;
  bool bf16_encoder_ = false;
};
TORCH_MODULE(TcvaModel);

// the name of the first parameter whose gradient holds a NaN or an infinity,
// or "" when every gradient is finite: training stops before a step that would
// write them into the weights
std::string first_non_finite_gradient(torch::nn::Module& m);

}  // namespace tcva::learn
