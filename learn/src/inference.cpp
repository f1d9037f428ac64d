#include "tcva/learn/inference.h"

#include <cmath>

namespace tcva::learn {

namespace {

constexpr std::int64_t kChannels = 64;  // feature map channels (model.cpp)

// rows [2h, 3h) of a gate-stacked tensor doubled: sigmoid(2x) gives tanh x = 2 sigmoid(2x) - 1
torch::Tensor double_g_gate(const torch::Tensor& w, std::int64_t h) {
  torch::Tensor out = w.detach().clone();
  out.narrow(0, 2 * h, h).mul_(2);
  return out;
}

// one LSTM cell update from pre-activation gates [N, 4h] (g gate doubled);
// c is updated in place, the new h written into h_out. Measured per
// [2048, 64] step on 2 cores: any broadcast (a bias row added to the gates)
// ran unvectorised and cost 0.3 ms, so biases ride in the action product as
// a column of ones; tanh cost 4x more per element than sigmoid, hence
// tanh x = 2 sigmoid(2x) - 1.
void cell(torch::Tensor& gates, torch::Tensor& c, torch::Tensor& tmp, torch::Tensor& h_out, std::int64_t h) {
  gates.sigmoid_();
  const torch::Tensor i = gates.narrow(1, 0, h), f = gates.narrow(1, h, h), g = gates.narrow(1, 2 * h, h), o = gates.narrow(1, 3 * h, h);
  // c' = f c + i (2 s_g - 1)
  c.mul_(f).addcmul_(i, g, 2.0).sub_(i);
  at::tanh_out(tmp, c);
  at::mul_out(h_out, o, tmp);
}

}  // namespace

RolloutEngine::RolloutEngine(TcvaModel model) : model_(std::move(model)) {
  torch::NoGradGuard no_grad;
  TcvaModelImpl& m = *model_;
  const std::int64_t h = m.config_.hidden;
  // [W_ih^T; b_ih + b_hh]: the bias is the last input row, met by the actions' column of ones
  auto prepare = [&](torch::nn::LSTM& l) {
    auto p = l->named_parameters();
    Lstm o;
    const torch::Tensor bias = (p["bias_ih_l0"] + p["bias_hh_l0"]).unsqueeze(1);  // [4h, 1]
    o.w_ih_t = double_g_gate(torch::cat({p["weight_ih_l0"], bias}, 1), h).t().contiguous();
    o.w_hh_t = double_g_gate(p["weight_hh_l0"], h).t().contiguous();
    return o;
  };
  if (m.lower_) lower_ = prepare(m.lower_);
  upper_ = prepare(m.upper_);
  // upper input rows: attended features, then actions, then the bias
  upper_w_att_t_ = upper_.w_ih_t.narrow(0, 0, kChannels).contiguous();
  upper_w_act_t_ = upper_.w_ih_t.narrow(0, kChannels, m.config_.action_embedding + 1).contiguous();
}

void RolloutEngine::encode(const torch::Tensor& image) {
  torch::NoGradGuard no_grad;
  TcvaModelImpl& m = *model_;
  if (image.size(0) != 1) throw std::invalid_argument("RolloutEngine encodes one image at a time");
  const std::int64_t h = m.config_.hidden;
  encoding_ = m.encode(image);
  const torch::Tensor& e = encoding_.embedding;  // [1, E]
  if (m.lower_) {
    torch::Tensor init = m.lower_init_(e);
    lower_h0_ = init.narrow(1, 0, h);
    lower_c0_ = init.narrow(1, h, h);
  }
  if (m.upper_init_) {
    torch::Tensor init = m.upper_init_(e);
    upper_h0_ = init.narrow(1, 0, h);
    upper_c0_ = init.narrow(1, h, h);
  } else {
    upper_h0_ = torch::zeros({1, h});
    upper_c0_ = torch::zeros({1, h});
  }
  const torch::Tensor f = encoding_.features[0];  // [G, C]
  if (m.config_.type == "no_attention") {
    // the mean feature's gates are the same every step: fold them into the bias row
    no_attention_w_act_t_ = upper_w_act_t_.clone();
    no_attention_w_act_t_[-1] += torch::matmul(f.mean(0), upper_w_att_t_);
  } else {
    feature_gates_ = torch::matmul(f, upper_w_att_t_);  // [G, 4h]
  }
}

Prediction RolloutEngine::rollout(const torch::Tensor& actions) {
  torch::NoGradGuard no_grad;
  TcvaModelImpl& m = *model_;
  const ModelConfig& c = m.config_;
  if (!encoding_.features.defined()) throw std::invalid_argument("RolloutEngine::rollout before encode");
  const std::int64_t N = actions.size(0), H = actions.size(1), h = c.hidden;
  // time-major [H, N, ...] throughout: each step's slice is contiguous
  const torch::Tensor a_only = m.action2_(torch::relu(m.action1_(actions.transpose(0, 1).contiguous())));  // [H, N, Ea]
  // a column of ones carries the biases through the action products
  const torch::Tensor a = torch::cat({a_only, torch::ones({H, N, 1})}, -1);  // [H, N, Ea + 1]
  torch::Tensor gates = torch::empty({N, 4 * h}), tmp = torch::empty({N, h});
  Prediction out;

  // lower LSTM over the whole horizon, then every mask at once
  torch::Tensor masks;  // [H, N, G]
  if (c.type != "no_attention") {
    torch::Tensor hs = torch::empty({H, N, h});
    torch::Tensor cs = lower_c0_.expand({N, h}).contiguous();
    torch::Tensor prev = lower_h0_.expand({N, h}).contiguous();
    for (std::int64_t t = 0; t < H; ++t) {
      at::mm_out(gates, a[t], lower_.w_ih_t);
      gates.addmm_(prev, lower_.w_hh_t);
      torch::Tensor next = hs[t];
      cell(gates, cs, tmp, next, h);
      prev = next;
    }
    torch::Tensor o = m.attention_head_(hs);  // [H, N, 3 or G]
    if (c.type == "trajectory_attention") {
      const CameraGeometry& g = m.camera_;
      const torch::Tensor xy = o.narrow(-1, 0, 2);
      const torch::Tensor ls = o.select(-1, 2).clamp_max(2 * std::log(c.sigma_max));
      out.attention_xy = xy.transpose(0, 1);
      out.log_sigma2 = ls.transpose(0, 1);
      const torch::Tensor grid = pixels_to_grid(project_to_pixels(xy, g), g);  // [H, N, 2]
      const torch::Tensor inv_var = torch::exp(-ls).unsqueeze(-1);               // [H, N, 1]
      const torch::Tensor du = grid.narrow(-1, 0, 1) - torch::arange(g.grid_w, grid.options());
      const torch::Tensor dv = grid.narrow(-1, 1, 1) - torch::arange(g.grid_h, grid.options());
      // exp(-(du^2 + dv^2) / 2 sigma^2) / (2 pi sigma^2) = row factor x column factor
      const torch::Tensor col = torch::exp(du.square().mul_(inv_var).mul_(-0.5));
      const torch::Tensor row = torch::exp(dv.square().mul_(inv_var).mul_(-0.5)).mul_(inv_var).mul_(1.0 / (2 * M_PI));
      masks = (row.unsqueeze(-1) * col.unsqueeze(-2)).view({H, N, g.grid_h * g.grid_w});
    } else {
      masks = torch::softmax(o, -1);
    }
  }

  // upper LSTM: attended features enter through masks x (F W_att^T)
  torch::Tensor hs = torch::empty({H, N, h});
  torch::Tensor cs = upper_c0_.expand({N, h}).contiguous();
  torch::Tensor prev = upper_h0_.expand({N, h}).contiguous();
  for (std::int64_t t = 0; t < H; ++t) {
    if (masks.defined()) {
      at::mm_out(gates, masks[t], feature_gates_);
      gates.addmm_(a[t], upper_w_act_t_);
    } else {
      at::mm_out(gates, a[t], no_attention_w_act_t_);
    }
    gates.addmm_(prev, upper_.w_hh_t);
    torch::Tensor next = hs[t];
    cell(gates, cs, tmp, next, h);
    prev = next;
  }
  for (auto& head : m.heads_) out.events.push_back(head(hs).transpose(0, 1));
  return out;
}

}  // namespace tcva::learn
