#include "tcva/learn/adam_step.h"

#include <gtest/gtest.h>

namespace tcva::learn {
namespace {

// two twins from the same weights, one stepped by torch's Adam, one by adam_step, on the same gradients
TEST(AdamStep, FollowsTorchsAdamOnItsOwnStateStepForStep) {
  torch::manual_seed(5);
  torch::nn::Sequential a(torch::nn::Linear(6, 5), torch::nn::Linear(5, 3));
  auto b = std::dynamic_pointer_cast<torch::nn::SequentialImpl>(a->clone());
  const auto options = torch::optim::AdamOptions(1e-2).weight_decay(1e-4);
  torch::optim::Adam torch_adam(a->parameters(), options), ours(b->parameters(), options);
  const auto pa = a->parameters(), pb = b->parameters();
  for (int step = 1; step <= 20; ++step) {
    // gradients over six decades, some near zero, where eps decides the step
    for (std::size_t k = 0; k < pa.size(); ++k) {
      const torch::Tensor g = torch::randn_like(pa[k]) * std::pow(10.0, -(step % 6));
      pa[k].mutable_grad() = g.clone();
      pb[k].mutable_grad() = g.clone();
    }
    torch_adam.step();
    adam_step(ours);
    for (std::size_t k = 0; k < pa.size(); ++k)
      ASSERT_LT((pa[k] - pb[k]).abs().max().item<double>(), 1e-6) << "parameter " << k << " at step " << step;
  }
  // the state is torch's: the same step counts and moments, so a checkpoint of either resumes the other
  for (std::size_t k = 0; k < pa.size(); ++k) {
    auto& sa = static_cast<torch::optim::AdamParamState&>(*torch_adam.state().at(c10::guts::to_string(pa[k].unsafeGetTensorImpl())));
    auto& sb = static_cast<torch::optim::AdamParamState&>(*ours.state().at(c10::guts::to_string(pb[k].unsafeGetTensorImpl())));
    EXPECT_EQ(sa.step(), sb.step());
    // within float rounding of each moment's scale (the kernel fuses multiply-adds that torch rounds apart)
    for (const auto& [ma, mb] : {std::pair{sa.exp_avg(), sb.exp_avg()}, std::pair{sa.exp_avg_sq(), sb.exp_avg_sq()}})
      EXPECT_LT((ma - mb).abs().max().item<double>(), 1e-6 * ma.abs().max().item<double>());
  }
}

TEST(AdamStep, AmsgradIsRefused) {
  torch::nn::Linear l(2, 2);
  torch::optim::Adam opt(l->parameters(), torch::optim::AdamOptions(1e-3).amsgrad(true));
  for (auto& p : l->parameters()) p.mutable_grad() = torch::ones_like(p);
  EXPECT_THROW(adam_step(opt), std::exception);
}

}  // namespace
}  // namespace tcva::learn
