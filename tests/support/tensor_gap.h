#pragma once
// how far a kernel's tensor is from torch's, for the tests that hold one to the other
#include <torch/torch.h>

namespace tcva::testing {

// the largest |a - b| over the largest |b|, in double: one scale for outputs and gradients alike
inline double relative_gap(const torch::Tensor& a, const torch::Tensor& b) {
  return (a.to(torch::kFloat64) - b.to(torch::kFloat64)).abs().max().item<double>() / b.abs().max().item<double>();
}

}  // namespace tcva::testing
