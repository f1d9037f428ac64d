#include "tcva/learn/lstm_sequence.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/tensor_gap.h"

namespace tcva::learn {
namespace {

using testing::relative_gap;

struct Gradients {
  torch::Tensor out;
  std::vector<torch::Tensor> grads;  // x, h0, c0, then the module's parameters in its order
};

// y = f(x, h0, c0), then the gradients of sum(y * probe)
template <class Run>
Gradients run(torch::nn::LSTM& lstm, const torch::Tensor& x, const torch::Tensor& h0, const torch::Tensor& c0, const torch::Tensor& probe,
              const Run& f) {
  std::vector<torch::Tensor> leaves{x.clone().requires_grad_(true), h0.clone().requires_grad_(true), c0.clone().requires_grad_(true)};
  lstm->zero_grad();
  Gradients g;
  g.out = f(leaves[0], leaves[1], leaves[2]);
  (g.out * probe).sum().backward();
  for (auto& l : leaves) g.grads.push_back(l.grad().clone());
  for (auto& p : lstm->parameters()) g.grads.push_back(p.grad().clone());
  return g;
}

// torch's own LSTM in double: the reference the kernel's float passes are held to
Gradients reference(const torch::nn::LSTM& lstm, const torch::Tensor& x, const torch::Tensor& h0, const torch::Tensor& c0,
                    const torch::Tensor& probe) {
  auto twin = std::dynamic_pointer_cast<torch::nn::LSTMImpl>(lstm->clone());
  torch::nn::LSTM d(twin);
  d->to(torch::kFloat64);
  return run(d, x.to(torch::kFloat64), h0.to(torch::kFloat64), c0.to(torch::kFloat64), probe.to(torch::kFloat64),
             [&](const torch::Tensor& xi, const torch::Tensor& hi, const torch::Tensor& ci) {
               return std::get<0>(d->forward(xi, std::make_tuple(hi.unsqueeze(0), ci.unsqueeze(0))));
             });
}

// rows that fill two blocks and part of a third, a training horizon, a planner-sized hidden state
TEST(LstmSequence, OutputsAndEveryGradientMatchTorchsLstmInDouble) {
  torch::manual_seed(3);
  const std::int64_t N = 37, T = 12, I = 20, h = 64;
  torch::nn::LSTM lstm(torch::nn::LSTMOptions(I, h).batch_first(true));
  const torch::Tensor x = torch::randn({N, T, I}), h0 = 0.5 * torch::randn({N, h}), c0 = torch::randn({N, h});
  const torch::Tensor probe = torch::randn({N, T, h});
  const Gradients want = reference(lstm, x, h0, c0, probe);
  const Gradients got = run(lstm, x, h0, c0, probe, [&](const torch::Tensor& xi, const torch::Tensor& hi, const torch::Tensor& ci) {
    return lstm_sequence(lstm, xi, hi, ci);
  });
  EXPECT_LT(relative_gap(got.out, want.out), 1e-5);
  const std::vector<std::string> names{"x", "h0", "c0", "weight_ih", "weight_hh", "bias_ih", "bias_hh"};
  ASSERT_EQ(got.grads.size(), names.size());
  for (std::size_t k = 0; k < names.size(); ++k) EXPECT_LT(relative_gap(got.grads[k], want.grads[k]), 1e-5) << names[k];
  // the blocks never race: a second run gives the same bits
  const Gradients again = run(lstm, x, h0, c0, probe, [&](const torch::Tensor& xi, const torch::Tensor& hi, const torch::Tensor& ci) {
    return lstm_sequence(lstm, xi, hi, ci);
  });
  EXPECT_TRUE(torch::equal(again.out, got.out));
  for (std::size_t k = 0; k < names.size(); ++k) EXPECT_TRUE(torch::equal(again.grads[k], got.grads[k])) << names[k];
}

TEST(LstmSequence, OneStepFromZerosMatchesToo) {
  torch::manual_seed(4);
  const std::int64_t N = 5, I = 3, h = 8;
  torch::nn::LSTM lstm(torch::nn::LSTMOptions(I, h).batch_first(true));
  const torch::Tensor x = torch::randn({N, 1, I}), probe = torch::randn({N, 1, h});
  const torch::Tensor want = std::get<0>(lstm->forward(x));
  const torch::Tensor got = lstm_sequence(lstm, x, {}, {});
  EXPECT_LT(relative_gap(got, want), 1e-5);
}

TEST(LstmSequence, AnLstmItCannotRunIsAnErrorNamingWhy) {
  torch::nn::LSTM two_layers(torch::nn::LSTMOptions(3, 8).num_layers(2).batch_first(true));
  try {
    lstm_sequence(two_layers, torch::randn({2, 4, 3}), {}, {});
    FAIL() << "a two-layer LSTM ran";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("one-layer"), std::string::npos) << e.what();
  }
  torch::nn::LSTM lstm(torch::nn::LSTMOptions(3, 8).batch_first(true));
  try {
    lstm_sequence(lstm, torch::randn({2, 4, 5}), {}, {});
    FAIL() << "5 inputs ran through an LSTM of 3";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("[N, T >= 1, 3]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tcva::learn
