#pragma once
// a batch-first, one-layer torch::nn::LSTM's outputs through the kernel's
// sequence passes (learn/lstm_kernel.h, LstmSequence), as one autograd node:
// training's LSTMs at a batch of 32 spent most of their time dispatching
// torch's dozen ops per step each way (docs/speed.md). The module keeps its
// parameters and their names; only the arithmetic moves.
#include <torch/torch.h>

namespace tcva::learn {

// h_t for every step, [N, T, hidden], of x [N, T, inputs] (float32) from
// (h0, c0), each [N, hidden] or undefined for zeros; differentiable in x, the
// initial state and the module's four parameters
torch::Tensor lstm_sequence(torch::nn::LSTM& lstm, const torch::Tensor& x, const torch::Tensor& h0, const torch::Tensor& c0);

}  // namespace tcva::learn
