#include "tcva/base/error.h"
#include "tcva/learn/model.h"

#include "tcva/learn/lstm_kernel.h"
#include "tcva/learn/lstm_sequence.h"

#include <ATen/autocast_mode.h>

#include <cmath>
#include <stdexcept>

namespace tcva::learn {

namespace {

// (h_0, c_0), [N, hidden] each, of a one-layer LSTM from a precomputed [N, 2 hidden] (h_0 | c_0) row per rollout
std::pair<torch::Tensor, torch::Tensor> split_state(const torch::Tensor& hc_rows) {
  const std::int64_t hidden = hc_rows.size(1) / 2;
  return {hc_rows.narrow(1, 0, hidden), hc_rows.narrow(1, hidden, hidden)};
}

// uint8 NHWC -> float NCHW in [-0.5, 0.5]. fp32 wants it contiguous: the
// permuted view kept channels-last strides into the convolutions, whose steps
// then ran 8-12 % slower (tcva bench train, paired runs). bf16 wants channels
// last, which NHWC already is: the permuted view, with no transposing copy
torch::Tensor to_pixels(const torch::Tensor& images_nhwc, bool channels_last) {
  const torch::Tensor in = images_nhwc.contiguous();
  if (in.scalar_type() != torch::kUInt8 || in.dim() != 4 || in.size(3) != 3)
    throw Error("images must be uint8 [N, H, W, 3], got " + std::string(in.toString()) + " " + c10::str(in.sizes()));
  const std::int64_t N = in.size(0), H = in.size(1), W = in.size(2);
  // one pass (the kernel), where three torch ops were most of a millisecond per training step
  torch::Tensor out = channels_last ? torch::empty({N, H, W, 3}) : torch::empty({N, 3, H, W});
  kernel::pixels_to_float(in.data_ptr<std::uint8_t>(), N, H, W, !channels_last, out.data_ptr<float>());
  return channels_last ? out.permute({0, 3, 1, 2}) : out;
}

// CPU autocast to bfloat16 for one scope, restoring what was set before; the
// weight casts it caches are dropped at the end, so the next step casts the updated weights
class Bf16Autocast {
 public:
  explicit Bf16Autocast(bool on) : on_(on) {
    if (!on_) return;
    was_enabled_ = at::autocast::is_cpu_enabled();
    was_dtype_ = at::autocast::get_autocast_cpu_dtype();
    at::autocast::set_cpu_enabled(true);
    at::autocast::set_autocast_cpu_dtype(at::kBFloat16);
    at::autocast::increment_nesting();
  }
  ~Bf16Autocast() {
    if (!on_) return;
    if (at::autocast::decrement_nesting() == 0) at::autocast::clear_cache();
    at::autocast::set_cpu_enabled(was_enabled_);
    at::autocast::set_autocast_cpu_dtype(was_dtype_);
  }
  Bf16Autocast(const Bf16Autocast&) = delete;
  Bf16Autocast& operator=(const Bf16Autocast&) = delete;

 private:
  bool on_, was_enabled_ = false;
  at::ScalarType was_dtype_ = at::kBFloat16;
};

}  // namespace

TcvaModelImpl::TcvaModelImpl(const ModelConfig& c, const std::vector<EventInfo>& events, const CameraGeometry& camera)
    : config_(c), events_(events), camera_(camera.to(torch::kFloat32)) {
  const ModelType& type = model_type(c.type);
  const int C = 64, G = camera.grid_h * camera.grid_w;
  if (camera.stride != c.feature_stride)
    throw Error("the camera geometry is for feature stride " + std::to_string(camera.stride) +
                                " but model.feature_stride is " + std::to_string(c.feature_stride));
  if (!type.trajectory_settings && attendable_cells(camera, c.max_sky_fraction).sum().item<double>() <= 0)
    throw Error("model.max_sky_fraction " + std::to_string(c.max_sky_fraction) +
                                " leaves no feature cell to attend: the horizon lies below every receptive field");
  // encoder: conv1, conv2 (stride 4), conv3 (stride 8); the feature map F_t is
  // conv2's or conv3's output (model.feature_stride); conv3 always feeds a fourth
  // conv and the dense embedding
  conv1_ = register_module("conv1", torch::nn::Conv2d(torch::nn::Conv2dOptions(3, 32, 5).stride(2).padding(2)));
  conv2_ = register_module("conv2", torch::nn::Conv2d(torch::nn::Conv2dOptions(32, 64, 3).stride(2).padding(1)));
  conv3_ = register_module("conv3", torch::nn::Conv2d(torch::nn::Conv2dOptions(64, C, 3).stride(2).padding(1)));
  conv4_ = register_module("conv4", torch::nn::Conv2d(torch::nn::Conv2dOptions(C, 128, 3).stride(2).padding(1)));
  embed_ = register_module("embed", torch::nn::Linear(128, c.image_embedding));
  action1_ = register_module("action1", torch::nn::Linear(3, c.action_embedding));
  action2_ = register_module("action2", torch::nn::Linear(c.action_embedding, c.action_embedding));
  if (type.attends()) {
    lower_ = register_module("lower", torch::nn::LSTM(torch::nn::LSTMOptions(c.action_embedding, c.hidden).batch_first(true)));
    if (lower_init_from_image(c)) lower_init_ = register_module("lower_init", torch::nn::Linear(c.image_embedding, 2 * c.hidden));
    // trajectory attention: x, y, log sigma^2; self attention: one logit per feature cell
    attention_head_ = register_module("attention_head", torch::nn::Linear(c.hidden, type.attention == AttentionKind::points ? 3 : G));
  }
  upper_ = register_module("upper", torch::nn::LSTM(torch::nn::LSTMOptions(C + c.action_embedding, c.hidden).batch_first(true)));
  if (upper_init_from_image(c)) upper_init_ = register_module("upper_init", torch::nn::Linear(c.image_embedding, 2 * c.hidden));
  if (c.history > 0) {
    if (type.attention == AttentionKind::cells) history_attention_ = register_module("history_attention", torch::nn::Linear(c.image_embedding, G));
    history_lstm_ = register_module("history_lstm", torch::nn::LSTM(torch::nn::LSTMOptions(C, c.history_hidden).batch_first(true)));
    if (type.attends()) history_lower_ = register_module("history_lower", torch::nn::Linear(c.history_hidden, 2 * c.hidden));
    history_upper_ = register_module("history_upper", torch::nn::Linear(c.history_hidden, 2 * c.hidden));
  }
  for (std::size_t k = 0; k < events.size(); ++k) {
    int out = events[k].discrete ? events[k].classes : events[k].dims;
    heads_.push_back(register_module("head_" + events[k].name, torch::nn::Linear(c.hidden, out)));
  }
}

Encoding TcvaModelImpl::encode(const torch::Tensor& images, const History& history) {
  // the embedding only starts LSTMs: trajectory attention without image routes never reads it
  Encoding enc = encode_pixels(to_pixels(images, bf16_encoder_), lower_init_ || upper_init_);
  if (config_.history > 0) {
    if (!history.defined()) throw Error("model.history is " + std::to_string(config_.history) + " but no history images were given");
    enc.history = encode_history(history);
  }
  return enc;
}

torch::Tensor TcvaModelImpl::history_masks(const torch::Tensor& embeddings, const torch::Tensor& points) {
  // one past image per point; only self-attention reads the embeddings (undefined for the others)
  const std::int64_t n = points.numel() / 2, G = camera_.grid_h * camera_.grid_w;
  switch (model_type(config_.type).attention) {
    case AttentionKind::cells: return self_attention_masks(history_attention_(embeddings), config_, camera_);
    case AttentionKind::points: {
      // the current location is known: a Gaussian of the ground footprint there, no prediction
      ModelConfig fixed = config_;
      fixed.trajectory.sigma = SigmaRule::footprint;
      return trajectory_masks(torch::cat({points.reshape({n, 2}), torch::zeros({n, 1}, points.options())}, -1), fixed, camera_).masks;
    }
    case AttentionKind::mean: break;
  }
  return mean_pool_weights(config_, camera_).to(points.scalar_type()).expand({n, G});
}

torch::Tensor TcvaModelImpl::encode_history(const History& h) {
  const std::int64_t B = h.images.size(0), P = h.images.size(1);
  if (P != config_.history) throw Error("history of " + std::to_string(P) + " images, model.history is " + std::to_string(config_.history));
  const torch::Tensor flat = h.images.reshape({B * P, h.images.size(2), h.images.size(3), 3});
  // only masks over cells (self-attention's) read the past images' embeddings
  const Encoding past = encode_pixels(to_pixels(flat, bf16_encoder_), model_type(config_.type).attention == AttentionKind::cells);
  // each past image pooled by its mask: [B*P, 1, G] x [B*P, G, C]
  const torch::Tensor masks = history_masks(past.embedding, h.points.to(torch::kFloat32));
  const torch::Tensor pooled = torch::bmm(masks.unsqueeze(1), past.features).view({B, P, -1});
  return lstm_sequence(history_lstm_, pooled, {}, {}).select(1, -1);  // h_n [B, history_hidden]
}

Encoding TcvaModelImpl::encode_pixels(const torch::Tensor& pixels, bool with_embedding) {
  // bf16: oneDNN's bfloat16 convolutions are fastest on channels-last input (tcva bench train:
  // docs/speed.md measures it on an AVX512_BF16 EPYC), which to_pixels gives them
  Bf16Autocast bf16(bf16_encoder_);
  // relu in place: a convolution's backward reads its input and weights, never its output
  torch::Tensor x = conv1_(pixels).relu_();
  x = conv2_(x).relu_();                 // stride 4
  const torch::Tensor x3 = conv3_(x).relu_();  // stride 8
  const torch::Tensor& f = config_.feature_stride == 4 ? x : x3;  // [B, C, gh, gw]
  if (f.size(2) != camera_.grid_h || f.size(3) != camera_.grid_w)
    throw Error("feature map is " + std::to_string(f.size(2)) + "x" + std::to_string(f.size(3)) +
                                " but the camera geometry expects " + std::to_string(camera_.grid_h) + "x" +
                                std::to_string(camera_.grid_w));
  Encoding enc;
  // [B, G, C]: a view of a channels-last map (bf16), one copy of an NCHW one
  enc.features = f.permute({0, 2, 3, 1}).reshape({f.size(0), -1, f.size(1)}).to(torch::kFloat32).contiguous();
  if (with_embedding) enc.embedding = torch::relu(embed_(torch::relu(conv4_(x3)).mean({2, 3}))).to(torch::kFloat32);
  return enc;
}

Prediction TcvaModelImpl::rollout(const Encoding& enc, const torch::Tensor& actions) {
  const std::int64_t N = actions.size(0), H = actions.size(1), B = enc.features.size(0);
  if (N % B != 0) throw Error("rollouts must be a multiple of the encoded images");
  const std::int64_t per = N / B;
  // repeat each image's encoding for its rollouts (views when per == 1 or B == 1)
  auto repeat = [&](const torch::Tensor& t) { return per == 1 ? t : t.repeat_interleave(per, 0); };
  const torch::Tensor embedding = enc.embedding.defined() ? repeat(enc.embedding) : torch::Tensor();
  torch::Tensor a = action2_(torch::relu(action1_(actions)));  // [N, H, Ea]
  if (config_.history > 0 && !enc.history.defined()) throw Error("model.history > 0 but the encoding has no history state");
  const torch::Tensor history = config_.history > 0 ? repeat(enc.history) : torch::Tensor();
  // an LSTM's (h_0, c_0): from the image embedding and/or the history state (zeros without either)
  auto start = [&](torch::nn::Linear& from_image, torch::nn::Linear& from_history) {
    torch::Tensor hc;
    if (from_image) hc = from_image(embedding);
    if (from_history) hc = hc.defined() ? hc + from_history(history) : from_history(history);
    return hc.defined() ? split_state(hc) : std::pair<torch::Tensor, torch::Tensor>{};
  };
  Prediction out;
  torch::Tensor attended;
  const AttentionKind kind = model_type(config_.type).attention;
  if (kind == AttentionKind::mean) {
    attended = repeat(mean_pool(enc.features, config_, camera_)).unsqueeze(1).expand({N, H, enc.features.size(2)});
  } else {
    const auto [h0, c0] = start(lower_init_, history_lower_);
    torch::Tensor o = attention_head_(lstm_sequence(lower_, a, h0, c0));  // [N, H, 3 or G]
    if (kind == AttentionKind::points) {
      const TrajectoryMasks t = trajectory_points(o, config_, camera_);
      PooledTrajectory pooled = pool_trajectory(t, enc.features, config_, camera_);
      out.attention_xy = t.xy;
      out.log_sigma2 = t.log_sigma2;
      out.masks = pooled.masks;
      attended = pooled.pooled;
    } else {
      out.masks = self_attention_masks(o, config_, camera_);
      // features of image b serve its rollouts: pool per image group
      attended = pool(out.masks.view({B, per * H, -1}), enc.features).view({N, H, -1});
    }
  }
  torch::Tensor upper_in = torch::cat({attended, a}, -1);
  const auto [h0, c0] = start(upper_init_, history_upper_);
  torch::Tensor hs = lstm_sequence(upper_, upper_in, h0, c0);
  for (auto& head : heads_) out.events.push_back(head(hs));
  return out;
}

std::string first_non_finite_gradient(torch::nn::Module& m) {
  // one reduction for all gradients on every step: their norms' sum is finite
  // when every element is (bar an overflow, which the exact check per
  // parameter then clears), and the check per parameter runs only then
  std::vector<torch::Tensor> grads;
  for (const auto& p : m.parameters())
    if (p.grad().defined()) grads.push_back(p.grad());
  if (grads.empty() || std::isfinite(torch::stack(at::_foreach_norm(grads, 2)).sum().item<double>())) return "";
  for (const auto& p : m.named_parameters())
    if (p.value().grad().defined() && !torch::isfinite(p.value().grad()).all().item<bool>()) return p.key();
  return "";
}

}  // namespace tcva::learn
