#include "tcva/learn/adam_step.h"

#include "tcva/base/error.h"
#include "tcva/learn/lstm_kernel.h"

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
      kernel::AdamUpdate a;
      a.beta1 = static_cast<float>(beta1);
      a.beta2 = static_cast<float>(beta2);
      a.one_minus_beta1 = static_cast<float>(1 - beta1);
      a.one_minus_beta2 = static_cast<float>(1 - beta2);
      a.weight_decay = static_cast<float>(o.weight_decay());
      a.eps = static_cast<float>(o.eps());
      a.root_bias_correction2 = static_cast<float>(std::sqrt(bias_correction2));
      a.step_size = static_cast<float>(-o.lr() / bias_correction1);
      kernel::adam_update(a, p.data_ptr<float>(), p.grad().data_ptr<float>(), s.exp_avg().data_ptr<float>(), s.exp_avg_sq().data_ptr<float>(),
                          p.numel());
    }
  }
}

}  // namespace tcva::learn
