#pragma once
// the hot loops of planning and training on raw buffers (no torch). The planner's LSTM: oneDNN's
// sgemm for the gate products, one fused loop for the cell and the heads' product, with rows
// (rollouts) processed in independent blocks, one OpenMP thread per block,
// through every step. A block's gates stay in cache between the product and
// the cell, and no thread waits for another until the pass ends.
// Its source is compiled apart with -O3 -ffast-math -march=<TCVA_KERNEL_ARCH>
// (CMake), so that the cell's own exp (inlined) and the pool's erf (glibc's
// libmvec) vectorise; it holds nothing else, and -ffast-math never reaches the
// link (no FTZ/DAZ elsewhere).
#include <cstdint>

namespace tcva::learn::kernel {

struct TrajectoryPool;  // below

struct LstmPass {
  // [inputs + hidden, 4 hidden] row-major, gates i, f, g, o (PyTorch's order):
  // the input rows (a bias row among them meets a column of ones), then W_hh^T
  const float* weights = nullptr;
  std::int64_t inputs = 0;  // input columns of x, before the hidden state
  std::int64_t hidden = 0;
  std::int64_t steps = 0;
  std::int64_t rows = 0;
  // [steps + 1, rows, inputs + hidden]: step t's row is [input_t | h_{t-1}].
  // The caller fills every step's inputs and step 0's h; the pass writes h_t
  // into step t + 1's hidden columns.
  float* x = nullptr;
  // [rows, hidden]: the initial cell state, left holding the last one
  float* c = nullptr;
  // optional: an input pooled straight into the gates. Its rows are the
  // pass's steps x rows, time-major (step t's row r is t rows + r), its
  // features each cell's feature times the input weights ([cells, 4 hidden]),
  // so that the gates get the pooled feature's product without its columns in
  // x: a handful of cells of 4 hidden each, where the product read every
  // channel. Its out and ld_out are not used.
  const TrajectoryPool* pooled_gates = nullptr;
  // optional: linear heads read each step's h while it is in cache, instead of
  // a pass over all the hidden states afterwards. head_weights is
  // [head_outputs, hidden + 1] row-major, torch's Linear layout with the bias
  // as a last column (each output's weights, then its bias); head_out is
  // [steps, rows, head_outputs]
  const float* head_weights = nullptr;
  std::int64_t head_outputs = 0;
  float* head_out = nullptr;
};

void run_lstm(const LstmPass& pass);

// a one-layer LSTM over a whole sequence, for training: the forward pass
// keeps what the backward pass needs (every step's cell state and activated
// gates), and the backward pass runs back through the steps on the same
// buffers. torch's own LSTM is a dozen dispatched ops per step each way, for
// a product of [batch, hidden] x [hidden, 4 hidden] that takes microseconds:
// at training's batch of 32 the dispatching was most of its time
// (learn/src/lstm_sequence.cpp is the autograd function around these two).
// Rows are split into one block per OpenMP thread; each block's steps run on
// its thread alone, so the result does not depend on the scheduling.
struct LstmSequence {
  std::int64_t batch = 0, steps = 0, hidden = 0;
  // [batch, steps, 4 hidden]: x_t W_ih^T + b_ih + b_hh, computed by the caller in one product
  const float* input_gates = nullptr;
  const float* w_hh = nullptr;  // [4 hidden, hidden], torch's layout, gates i, f, g, o
  const float* h0 = nullptr;    // [batch, hidden]
  const float* c0 = nullptr;    // [batch, hidden]
  // written by the forward pass, read by the backward pass
  float* h = nullptr;      // [batch, steps, hidden]: h_t, the sequence's output
  float* c = nullptr;      // [batch, steps, hidden]: c_t
  float* gates = nullptr;  // [batch, steps, 4 hidden]: sigmoid(i), sigmoid(f), tanh(g), sigmoid(o)
};

void lstm_sequence_forward(const LstmSequence& s);

// from the gradient of the outputs h_t (dh, [batch, steps, hidden]), the
// gradient of every step's gate pre-activations (d_gates, [batch, steps,
// 4 hidden]; the caller turns them into the weights' and inputs' gradients in
// three products) and of the initial state (dh0, dc0, [batch, hidden])
void lstm_sequence_backward(const LstmSequence& s, const float* dh, float* d_gates, float* dh0, float* dc0);

// trajectory attention's pooled features without its masks (learn/attention.h,
// gaussian_mask and trajectory_masks): a row's mask on cell (i, j) is
// row_i col_j, each factor a difference of normal CDFs over the cell's edges,
// zero below the cutoff and on cells that are not attendable; the row's pooled
// feature is the mask's sum over the cells' features. Only the cells whose
// factors reach the cutoff are visited: at the footprint's sigma that is a
// handful of the grid's cells, where the dense product read all of them.
// The planner pools straight into the LSTM's gates (LstmPass::pooled_gates);
// trajectory_pool() is the same pooling alone, into `out`: what the tests hold
// to the masks.
struct TrajectoryPool {
  const float* grid = nullptr;        // [rows, 2]: the point's (column, row) on the feature grid
  const float* log_sigma2 = nullptr;  // [rows]: log sigma^2 of the mask [cells^2]
  const float* attendable = nullptr;  // [grid_h * grid_w]: a weight per cell (0 or 1), row-major
  // [images, grid_h * grid_w, channels]: row r pools image r / rows_per_image
  // (rows_per_image 0: every row pools the one image)
  const float* features = nullptr;
  std::int64_t rows = 0, grid_h = 0, grid_w = 0, channels = 0, rows_per_image = 0;
  float cutoff = 0;                   // cells with less mask mass than this are zero (0: none)
  float* out = nullptr;               // trajectory_pool: [rows, ld_out], the first `channels` columns are written
  std::int64_t ld_out = 0;
  float* masks = nullptr;             // trajectory_pool, optional: [rows, grid_h * grid_w], each row's mask
};

void trajectory_pool(const TrajectoryPool& pool);

// the gradient of trajectory_pool's output, d_out [rows, ld_out], back to the
// grid points (d_grid [rows, 2]), log sigma^2 (d_log_sigma2 [rows]) and the
// features (d_features, like features); a cell below the cutoff or not
// attendable passes nothing back, as its mask is a constant 0 there. Images
// are split between threads, so each image's feature gradient has one writer.
void trajectory_pool_backward(const TrajectoryPool& pool, const float* d_out, float* d_grid, float* d_log_sigma2, float* d_features);

// one parameter's Adam update (torch::optim::Adam without amsgrad;
// learn/adam_step.h keeps its state and scalars): with g = grad + decay w,
// m = beta1 m + (1 - beta1) g, v = beta2 v + (1 - beta2) g^2, and
// w += step_size m / (sqrt(v) / root_bias_correction2 + eps)
struct AdamUpdate {
  float beta1 = 0, beta2 = 0, one_minus_beta1 = 0, one_minus_beta2 = 0, weight_decay = 0, eps = 0, root_bias_correction2 = 0,
        step_size = 0;  // -lr / bias_correction1
};
void adam_update(const AdamUpdate& a, float* w, const float* grad, float* m, float* v, std::int64_t n);

// the encoder's input: images [images, height, width, 3] uint8 to x / 255 - 1/2,
// as NCHW ([images, 3, height, width]) or in the images' own NHWC order
void pixels_to_float(const std::uint8_t* nhwc, std::int64_t images, std::int64_t height, std::int64_t width, bool nchw, float* out);

// C[m, n] (ldc) = A[m, k] (lda) B[k, n] (ldb), row-major, on all OpenMP threads
void gemm(std::int64_t m, std::int64_t n, std::int64_t k, const float* a, std::int64_t lda, const float* b, std::int64_t ldb, float* c,
          std::int64_t ldc);

}  // namespace tcva::learn::kernel
