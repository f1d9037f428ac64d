#include "tcva/learn/adam_step.h"

#include "tcva/base/error.h"

#include <cmath>

namespace tcva::learn {

void adam_step(torch::optim::Adam& opt) {
  torch::NoGradGuard no_grad;
  for (auto& group : opt.param_groups()) {
    const auto& o = static_cast<const torch::optim::AdamOptions&>(group.options());
    if (o.amsgrad()) throw Error("adam_step runs Adam without amsgrad");
    const double beta1 = std::get<0>(o.betas()), beta2 = std::get<1>(o.betas());
    for (auto& p : group.params()) {
      if (!p.grad().defined()) continue;
      if (p.scalar_type() != torch::kFloat32 || !p.is_contiguous() || !p.grad().is_contiguous())
        throw Error("adam_step runs contiguous float32 parameters and gradients");
      // the state as torch's step keys and creates it
      const std::string key = c10::guts::to_string(p.unsafeGetTensorImpl());
      auto& states = opt.state();
      if (states.find(key) == states.end()) {
        auto fresh = std::make_unique<torch::optim::AdamParamState>();
        fresh->step(0);
        fresh->exp_avg(torch::zeros_like(p, torch::MemoryFormat::Preserve));
        fresh->exp_avg_sq(torch::zeros_like(p, torch::MemoryFormat::Preserve));
        states[key] = std::move(fresh);
      }
      auto& s = static_cast<torch::optim::AdamParamState&>(*states[key]);
      s.step(s.step() + 1);
      const double bias_correction1 = 1 - std::pow(beta1, s.step()), bias_correction2 = 1 - std::pow(beta2, s.step());
      // torch's scalars, as its ops take them into float
      const float b1 = static_cast<float>(beta1), b2 = static_cast<float>(beta2), a1 = static_cast<float>(1 - beta1),
                  a2 = static_cast<float>(1 - beta2), decay = static_cast<float>(o.weight_decay()), eps = static_cast<float>(o.eps()),
                  root2 = static_cast<float>(std::sqrt(bias_correction2)), step_size = static_cast<float>(-o.lr() / bias_correction1);
      float* __restrict w = p.data_ptr<float>();
      const float* __restrict g = p.grad().data_ptr<float>();
      float* __restrict m = s.exp_avg().data_ptr<float>();
      float* __restrict v = s.exp_avg_sq().data_ptr<float>();
      const std::int64_t n = p.numel();
      for (std::int64_t i = 0; i < n; ++i) {
        const float gi = decay != 0 ? g[i] + decay * w[i] : g[i];
        m[i] = m[i] * b1 + a1 * gi;
        v[i] = v[i] * b2 + a2 * gi * gi;
        w[i] += step_size * (m[i] / (std::sqrt(v[i]) / root2 + eps));
      }
    }
  }
}

}  // namespace tcva::learn
