#include "tcva/learn/loss.h"

#include <cstring>

namespace tcva::learn {

Loss compute_loss(const Prediction& p, const Batch& b, const ModelConfig& config, const std::vector<EventInfo>& events) {
  Loss out;
  const auto B = static_cast<double>(b.mask.size(0));
  out.total = torch::zeros({}, b.mask.options());
  for (std::size_t k = 0; k < events.size(); ++k) {
    torch::Tensor term;
    if (events[k].discrete) {
      auto options = torch::nn::functional::CrossEntropyFuncOptions().reduction(torch::kNone);
      // rebalanced binary events: a positive's term weighs positive_weight
      if (config.events[k].positive_weight != 1.0)
        options = options.weight(torch::tensor({1.0f, static_cast<float>(config.events[k].positive_weight)}));
      torch::Tensor ce = torch::nn::functional::cross_entropy(p.events[k].flatten(0, 1), b.labels[k].flatten(), options);
      // a crashed vehicle stays crashed: the collision term also counts the padded steps after a crash
      const torch::Tensor& mask = events[k].name == "collision" ? b.crash_mask : b.mask;
      term = (ce.view_as(mask) * mask).sum() / B;
    } else {
      term = ((p.events[k] - b.labels[k]).pow(2).sum(-1) * b.mask).sum() / B;
    }
    out.events.push_back(term);
    out.total = out.total + config.events[k].weight * term;
  }
  out.attention = torch::zeros({}, b.mask.options());
  if (model_type(config.type).position_loss()) {
    out.attention = ((p.attention_xy - b.positions).pow(2).sum(-1) * b.mask).sum() / B;
    out.total = out.total + config.attention_weight * out.attention;
  }
  return out;
}

Batch make_batch(const SampleSet& s, const std::vector<std::int64_t>& idx) {
  const auto n = static_cast<std::int64_t>(idx.size());
  const std::int64_t T = s.horizon;
  const std::size_t frame = static_cast<std::size_t>(s.height) * s.width * 3;
  Batch b;
  b.images = torch::empty({n, s.height, s.width, 3}, torch::kUInt8);
  b.actions = torch::empty({n, T, 3});
  b.mask = torch::empty({n, T});
  b.crash_mask = torch::empty({n, T});
  b.positions = torch::empty({n, T, 2});
  auto* img = b.images.data_ptr<std::uint8_t>();
  auto* act = b.actions.data_ptr<float>();
  auto* msk = b.mask.data_ptr<float>();
  auto* crash = b.crash_mask.data_ptr<float>();
  auto* pos = b.positions.data_ptr<float>();
  for (std::int64_t r = 0; r < n; ++r) {
    const std::int64_t i = idx[r];
    std::memcpy(img + r * frame, s.images.data() + s.frame[i] * frame, frame);
    std::memcpy(act + r * T * 3, s.actions.data() + i * T * 3, sizeof(float) * T * 3);
    std::memcpy(msk + r * T, s.mask.data() + i * T, sizeof(float) * T);
    std::memcpy(crash + r * T, s.crash_mask.data() + i * T, sizeof(float) * T);
    std::memcpy(pos + r * T * 2, s.positions.data() + i * T * 2, sizeof(float) * T * 2);
  }
  // the history network's past frames and points
  if (s.history > 0) {
    const std::int64_t P = s.history;
    b.history.images = torch::empty({n, P, s.height, s.width, 3}, torch::kUInt8);
    b.history.points = torch::empty({n, P, 2});
    auto* himg = b.history.images.data_ptr<std::uint8_t>();
    auto* hpt = b.history.points.data_ptr<float>();
    for (std::int64_t r = 0; r < n; ++r)
      for (std::int64_t j = 0; j < P; ++j) {
        std::memcpy(himg + (r * P + j) * frame, s.images.data() + s.history_frame[idx[r] * P + j] * frame, frame);
        std::memcpy(hpt + (r * P + j) * 2, s.history_points.data() + (idx[r] * P + j) * 2, sizeof(float) * 2);
      }
  }
  for (std::size_t k = 0; k < s.events.size(); ++k) {
    const int d = s.events[k].dims;
    torch::Tensor l = torch::empty({n, T, d});
    auto* lp = l.data_ptr<float>();
    for (std::int64_t r = 0; r < n; ++r) std::memcpy(lp + r * T * d, s.labels[k].data() + idx[r] * T * d, sizeof(float) * T * d);
    b.labels.push_back(s.events[k].discrete ? l.squeeze(-1).to(torch::kInt64) : l);
  }
  return b;
}

}  // namespace tcva::learn
