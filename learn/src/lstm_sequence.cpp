#include "tcva/learn/lstm_sequence.h"

#include "tcva/base/error.h"
#include "tcva/learn/lstm_kernel.h"

namespace tcva::learn {

namespace {

using torch::autograd::AutogradContext;
using torch::autograd::variable_list;

kernel::LstmSequence sequence_of(const torch::Tensor& input_gates, const torch::Tensor& w_hh, const torch::Tensor& h0,
                                 const torch::Tensor& c0, torch::Tensor& h, torch::Tensor& c, torch::Tensor& gates) {
  kernel::LstmSequence s;
  s.batch = h.size(0);
  s.steps = h.size(1);
  s.hidden = h.size(2);
  s.input_gates = input_gates.defined() ? input_gates.data_ptr<float>() : nullptr;
  s.w_hh = w_hh.data_ptr<float>();
  s.h0 = h0.data_ptr<float>();
  s.c0 = c0.data_ptr<float>();
  s.h = h.data_ptr<float>();
  s.c = c.data_ptr<float>();
  s.gates = gates.data_ptr<float>();
  return s;
}

struct LstmSequenceFunction : torch::autograd::Function<LstmSequenceFunction> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& x, const torch::Tensor& h0, const torch::Tensor& c0,
                               const torch::Tensor& w_ih, const torch::Tensor& w_hh, const torch::Tensor& b_ih, const torch::Tensor& b_hh) {
    const std::int64_t N = x.size(0), T = x.size(1), hidden = w_hh.size(1);
    // the inputs' share of every step's gates in one product
    const torch::Tensor input_gates = torch::addmm(b_ih + b_hh, x.reshape({N * T, x.size(2)}), w_ih.t()).contiguous();
    torch::Tensor h = torch::empty({N, T, hidden}), c = torch::empty({N, T, hidden}), gates = torch::empty({N, T, 4 * hidden});
    const torch::Tensor w = w_hh.contiguous(), h_0 = h0.contiguous(), c_0 = c0.contiguous();
    kernel::lstm_sequence_forward(sequence_of(input_gates, w, h_0, c_0, h, c, gates));
    ctx->save_for_backward({x, h_0, c_0, w_ih, w, h, c, gates});
    return h;
  }

  static variable_list backward(AutogradContext* ctx, variable_list grad_out) {
    const variable_list saved = ctx->get_saved_variables();
    const torch::Tensor &x = saved[0], &h0 = saved[1], &c0 = saved[2], &w_ih = saved[3], &w_hh = saved[4];
    torch::Tensor h = saved[5], c = saved[6], gates = saved[7];
    const std::int64_t N = h.size(0), T = h.size(1), hidden = h.size(2);
    const torch::Tensor dh = grad_out[0].defined() ? grad_out[0].contiguous() : torch::zeros_like(h);
    torch::Tensor d_gates = torch::empty({N, T, 4 * hidden}), dh0 = torch::empty({N, hidden}), dc0 = torch::empty({N, hidden});
    kernel::lstm_sequence_backward(sequence_of(torch::Tensor(), w_hh, h0, c0, h, c, gates), dh.data_ptr<float>(),
                                   d_gates.data_ptr<float>(), dh0.data_ptr<float>(), dc0.data_ptr<float>());
    // the weights' and the inputs' gradients, each one product over every step
    const torch::Tensor dg = d_gates.view({N * T, 4 * hidden});
    const torch::Tensor h_prev = torch::cat({h0.unsqueeze(1), h.narrow(1, 0, T - 1)}, 1).view({N * T, hidden});
    const torch::Tensor d_bias = dg.sum(0);
    return {dg.mm(w_ih).view_as(x), dh0, dc0, dg.t().mm(x.reshape({N * T, x.size(2)})), dg.t().mm(h_prev), d_bias, d_bias};
  }
};

}  // namespace

torch::Tensor lstm_sequence(torch::nn::LSTM& lstm, const torch::Tensor& x, const torch::Tensor& h0, const torch::Tensor& c0) {
  const auto& o = lstm->options;
  if (o.num_layers() != 1 || !o.batch_first() || o.bidirectional() || !o.bias() || o.proj_size() != 0)
    throw Error("lstm_sequence runs one-layer, batch-first, unidirectional LSTMs with biases and no projection");
  if (x.dim() != 3 || x.scalar_type() != torch::kFloat32 || x.size(2) != o.input_size() || x.size(1) < 1)
    throw Error("lstm_sequence: x must be float32 [N, T >= 1, " + std::to_string(o.input_size()) + "], got " + std::string(x.toString()) +
                " " + c10::str(x.sizes()));
  const std::int64_t N = x.size(0), hidden = o.hidden_size();
  const torch::Tensor zeros = torch::zeros({N, hidden});
  auto p = lstm->named_parameters();
  return LstmSequenceFunction::apply(x, h0.defined() ? h0 : zeros, c0.defined() ? c0 : zeros, p["weight_ih_l0"], p["weight_hh_l0"],
                                     p["bias_ih_l0"], p["bias_hh_l0"]);
}

}  // namespace tcva::learn
