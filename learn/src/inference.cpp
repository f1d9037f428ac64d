#include "tcva/learn/inference.h"

#include <cmath>

#include "tcva/base/error.h"
#include "tcva/learn/lstm_kernel.h"

namespace tcva::learn {

namespace {

// [W_ih^T; b_ih + b_hh; W_hh^T] of a one-layer LSTM, [in + 1 + h, 4h] contiguous
torch::Tensor stacked_weights(torch::nn::LSTM& lstm) {
  auto p = lstm->named_parameters();
  const torch::Tensor bias = (p["bias_ih_l0"] + p["bias_hh_l0"]).unsqueeze(0);
  return torch::cat({p["weight_ih_l0"].t(), bias, p["weight_hh_l0"].t()}, 0).contiguous();
}

// x [H + 1, N, in + h] of one LSTM pass: the inputs of every step ([features |] actions | 1) and h_0
torch::Tensor pass_input(const torch::Tensor& a, std::int64_t features, const torch::Tensor& h0, std::int64_t hidden) {
  const std::int64_t H = a.size(0), N = a.size(1), Ea = a.size(2), in = features + Ea + 1;
  torch::Tensor x = torch::empty({H + 1, N, in + hidden});
  torch::Tensor steps = x.narrow(0, 0, H);
  steps.narrow(-1, features, Ea).copy_(a);
  steps.narrow(-1, features + Ea, 1).fill_(1.0f);
  x[0].narrow(-1, in, hidden).copy_(h0.expand({N, hidden}));
  return x;
}

// [W | b] of linear heads one above the other, [sum of outputs, in + 1] contiguous (kernel::LstmPass::head_weights)
torch::Tensor stacked_heads(const std::vector<torch::nn::Linear>& heads) {
  std::vector<torch::Tensor> rows;
  for (const auto& head : heads) rows.push_back(torch::cat({head->weight, head->bias.unsqueeze(1)}, 1));
  return torch::cat(rows, 0).contiguous();
}

// runs one LSTM over x and the stacked heads on every step's h (stacked_heads),
// returns the heads' outputs [H, N, outputs]
torch::Tensor run_pass(torch::Tensor& x, const torch::Tensor& weights, const torch::Tensor& c0, std::int64_t hidden,
                       const torch::Tensor& heads, const kernel::TrajectoryPool* pooled_gates = nullptr) {
  const std::int64_t H = x.size(0) - 1, N = x.size(1), in = x.size(2) - hidden;
  torch::Tensor c = c0.expand({N, hidden}).contiguous();
  torch::Tensor out = torch::empty({H, N, heads.size(0)});
  kernel::LstmPass p;
  p.weights = weights.data_ptr<float>();
  p.inputs = in;
  p.hidden = hidden;
  p.steps = H;
  p.rows = N;
  p.x = x.data_ptr<float>();
  p.c = c.data_ptr<float>();
  p.pooled_gates = pooled_gates;
  p.head_weights = heads.data_ptr<float>();
  p.head_outputs = heads.size(0);
  p.head_out = out.data_ptr<float>();
  kernel::run_lstm(p);
  return out;
}

}  // namespace

RolloutEngine::RolloutEngine(TcvaModel model) : model_(std::move(model)) {
  torch::NoGradGuard no_grad;
  TcvaModelImpl& m = *model_;
  if (m.lower_) {
    lower_w_ = stacked_weights(m.lower_);
    attention_head_w_ = stacked_heads({m.attention_head_});
  }
  event_heads_w_ = stacked_heads(m.heads_);
  upper_w_ = stacked_weights(m.upper_);  // rows: attended features, actions, bias, hidden
  // the rows after the features: trajectory attention pools the features' gates
  // into the pass instead, and no-attention folds its mean feature's into the bias row
  const std::int64_t C = upper_w_.size(0) - m.config_.action_embedding - 1 - m.config_.hidden;
  upper_action_w_ = upper_w_.narrow(0, C, upper_w_.size(0) - C).contiguous();
  // trajectory attention's weight per cell: 1, or 0 where model.trajectory.max_sky_fraction closes it
  attendable_ = attendable_cells(m.camera_, m.config_.trajectory.max_sky_fraction).to(torch::kFloat32).contiguous();
}

void RolloutEngine::encode(const torch::Tensor& image, const History& history) {
  torch::NoGradGuard no_grad;
  TcvaModelImpl& m = *model_;
  if (image.size(0) != 1) throw Error("RolloutEngine encodes one image at a time");
  const std::int64_t h = m.config_.hidden;
  const Encoding enc = m.encode(image, history);
  const torch::Tensor& e = enc.embedding;  // [1, E]
  // (h_0, c_0) from the image embedding and the history state, or zero as in torch's LSTM without an initial state
  auto initial = [&](torch::nn::Linear& init, torch::nn::Linear& from_history, torch::Tensor& h0, torch::Tensor& c0) {
    torch::Tensor hc = init ? init(e) : torch::zeros({1, 2 * h});
    if (from_history) hc = hc + from_history(enc.history);
    h0 = hc.narrow(1, 0, h);
    c0 = hc.narrow(1, h, h);
  };
  if (m.lower_) initial(m.lower_init_, m.history_lower_, lower_h0_, lower_c0_);
  initial(m.upper_init_, m.history_upper_, upper_h0_, upper_c0_);
  features_ = enc.features[0].contiguous();  // [G, C]
  const std::int64_t C = features_.size(1);
  const AttentionKind kind = model_type(m.config_.type).attention;
  if (kind == AttentionKind::points) {
    // the pooled feature's gates are the pool of each cell's gates: the pass adds them, x has no feature columns
    feature_gates_ = torch::matmul(features_, upper_w_.narrow(0, 0, C)).contiguous();
  }
  if (kind == AttentionKind::mean) {
    // the mean feature's gates are the same every step: fold them into the bias row
    no_attention_upper_w_ = upper_action_w_.clone();
    no_attention_upper_w_[m.config_.action_embedding] += torch::matmul(mean_pool(features_, m.config_, m.camera_), upper_w_.narrow(0, 0, C));
  }
}

Prediction RolloutEngine::rollout(const torch::Tensor& actions) {
  torch::NoGradGuard no_grad;
  TcvaModelImpl& m = *model_;
  const ModelConfig& c = m.config_;
  if (!features_.defined()) throw Error("RolloutEngine::rollout before encode");
  const std::int64_t N = actions.size(0), H = actions.size(1), h = c.hidden, G = features_.size(0), C = features_.size(1);
  // time-major [H, N, ...] throughout: each step's rows are contiguous
  const torch::Tensor a = m.action2_(torch::relu(m.action1_(actions.transpose(0, 1).contiguous())));  // [H, N, Ea]
  const AttentionKind kind = model_type(c.type).attention;
  const bool trajectory = kind == AttentionKind::points, self = kind == AttentionKind::cells;
  // self-attention writes its pooled features into x's first C columns; trajectory attention pools into the gates
  torch::Tensor upper_x = pass_input(a, self ? C : 0, upper_h0_, h);
  const torch::Tensor* upper_w = self ? &upper_w_ : trajectory ? &upper_action_w_ : &no_attention_upper_w_;
  kernel::TrajectoryPool pool;
  torch::Tensor pool_grid, pool_log_sigma2;  // the pool's points, alive until the upper pass has read them
  Prediction out;

  if (trajectory || self) {
    // lower LSTM over the whole horizon, then every step's attention at once
    torch::Tensor lower_x = pass_input(a, 0, lower_h0_, h);
    const torch::Tensor o = run_pass(lower_x, lower_w_, lower_c0_, h, attention_head_w_);  // [H, N, 3 or G]
    if (trajectory) {
      // every step's pooled gates straight from the points, inside the upper pass: no [H N, G] masks
      TrajectoryMasks t = trajectory_points(o, c, m.camera_);
      out.attention_xy = t.xy.transpose(0, 1);
      out.log_sigma2 = t.log_sigma2.transpose(0, 1);
      pool_grid = t.grid.contiguous();
      pool_log_sigma2 = t.log_sigma2.contiguous();
      pool.grid = pool_grid.data_ptr<float>();
      pool.log_sigma2 = pool_log_sigma2.data_ptr<float>();
      pool.attendable = attendable_.data_ptr<float>();
      pool.features = feature_gates_.data_ptr<float>();
      pool.rows = H * N;
      pool.grid_h = m.camera_.grid_h;
      pool.grid_w = m.camera_.grid_w;
      pool.channels = 4 * h;
      pool.cutoff = static_cast<float>(c.trajectory.mask_cutoff);
    } else {
      // pooled features of every step, written into the upper LSTM's input columns
      const torch::Tensor masks = self_attention_masks(o, c, m.camera_).contiguous();  // [H, N, G]
      kernel::gemm(H * N, C, G, masks.data_ptr<float>(), G, features_.data_ptr<float>(), C, upper_x.data_ptr<float>(),
                   upper_x.size(2));
    }
  }

  const torch::Tensor events = run_pass(upper_x, *upper_w, upper_c0_, h, event_heads_w_, trajectory ? &pool : nullptr);
  std::int64_t column = 0;
  for (auto& head : m.heads_) {
    const std::int64_t n = head->weight.size(0);
    out.events.push_back(events.narrow(-1, column, n).transpose(0, 1));
    column += n;
  }
  return out;
}

}  // namespace tcva::learn
