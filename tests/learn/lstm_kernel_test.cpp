#include "tcva/learn/lstm_kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace tcva::learn::kernel {
namespace {

double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

// a pass over x [steps + 1, rows, inputs + h] with weights [inputs + h, 4h] and cell state c [rows, h]
LstmPass lstm_pass(const std::vector<float>& w, std::int64_t inputs, std::int64_t h, std::int64_t steps, std::int64_t rows,
                   std::vector<float>& x, std::vector<float>& c) {
  LstmPass p;
  p.weights = w.data();
  p.inputs = inputs;
  p.hidden = h;
  p.steps = steps;
  p.rows = rows;
  p.x = x.data();
  p.c = c.data();
  return p;
}

// a pass's inputs: weights of standard deviation `scale`, inputs, h_0 and c_0 of unit scale
struct PassData {
  std::int64_t rows, inputs, h, steps, k;
  std::vector<float> w, x, c;
  PassData(std::int64_t rows_, std::int64_t inputs_, std::int64_t h_, std::int64_t steps_, float scale, unsigned seed)
      : rows(rows_), inputs(inputs_), h(h_), steps(steps_), k(inputs_ + h_) {
    std::mt19937 gen(seed);
    std::normal_distribution<float> wide(0.0f, scale), unit(0.0f, 1.0f);
    w.resize(k * 4 * h);
    x.assign((steps + 1) * rows * k, 0.0f);
    c.resize(rows * h);
    for (auto& v : w) v = wide(gen);
    for (std::int64_t t = 0; t < steps; ++t)
      for (std::int64_t r = 0; r < rows; ++r)
        for (std::int64_t j = 0; j < inputs; ++j) x[(t * rows + r) * k + j] = unit(gen);
    for (std::int64_t r = 0; r < rows; ++r)
      for (std::int64_t j = 0; j < h; ++j) x[r * k + inputs + j] = 0.5f * unit(gen), c[r * h + j] = unit(gen);
  }
};

// the same pass in double: every step's h [steps][rows h], the last c, the largest |gate| of i and f
struct Reference {
  std::vector<std::vector<double>> h;
  std::vector<double> c;
  double max_gate = 0;
};

Reference reference_lstm(const PassData& d) {
  const std::int64_t rows = d.rows, inputs = d.inputs, h = d.h, k = d.k;
  Reference ref;
  std::vector<double> hd(rows * h);
  ref.c.assign(d.c.begin(), d.c.end());
  for (std::int64_t r = 0; r < rows; ++r)
    for (std::int64_t j = 0; j < h; ++j) hd[r * h + j] = d.x[r * k + inputs + j];
  ref.h.assign(d.steps, std::vector<double>(rows * h));
  for (std::int64_t t = 0; t < d.steps; ++t) {
    for (std::int64_t r = 0; r < rows; ++r) {
      std::vector<double> in(k), g(4 * h, 0.0);
      for (std::int64_t j = 0; j < inputs; ++j) in[j] = d.x[(t * rows + r) * k + j];
      for (std::int64_t j = 0; j < h; ++j) in[inputs + j] = hd[r * h + j];
      for (std::int64_t i = 0; i < k; ++i)
        for (std::int64_t j = 0; j < 4 * h; ++j) g[j] += in[i] * d.w[i * 4 * h + j];
      for (std::int64_t j = 0; j < h; ++j) {
        ref.max_gate = std::max({ref.max_gate, std::abs(g[j]), std::abs(g[h + j])});
        ref.c[r * h + j] = sigmoid(g[h + j]) * ref.c[r * h + j] + sigmoid(g[j]) * std::tanh(g[2 * h + j]);
        ref.h[t][r * h + j] = sigmoid(g[3 * h + j]) * std::tanh(ref.c[r * h + j]);
      }
    }
    for (std::int64_t r = 0; r < rows; ++r)
      for (std::int64_t j = 0; j < h; ++j) hd[r * h + j] = ref.h[t][r * h + j];
  }
  return ref;
}

// the largest difference between the pass's h of every step and the reference's
double worst_h(const PassData& d, const std::vector<float>& x, const Reference& ref) {
  double worst = 0;
  for (std::int64_t t = 0; t < d.steps; ++t)
    for (std::int64_t r = 0; r < d.rows; ++r)
      for (std::int64_t j = 0; j < d.h; ++j) {
        const float got = x[((t + 1) * d.rows + r) * d.k + d.inputs + j];
        if (!std::isfinite(got)) return INFINITY;
        worst = std::max(worst, std::abs(got - ref.h[t][r * d.h + j]));
      }
  return worst;
}

// the fast-math kernel against a plain double-precision LSTM, with weights
// large enough that gates reach +-hundreds (a saturated sigmoid once gave NaN)
TEST(LstmKernel, MatchesADoubleReferenceWhenGatesSaturate) {
  PassData d(300, 5, 20, 4, 40.0f, 5);  // 300 rows: blocks of 128, the last partial
  const Reference ref = reference_lstm(d);
  ASSERT_GT(ref.max_gate, 100.0) << "the weights should saturate the gates";
  std::vector<float> x = d.x, c = d.c;
  run_lstm(lstm_pass(d.w, d.inputs, d.h, d.steps, d.rows, x, c));
  // saturated gates make the recurrence sensitive to float rounding of the products
  EXPECT_LT(worst_h(d, x, ref), 1e-3);
  for (std::int64_t r = 0; r < d.rows; ++r)
    for (std::int64_t j = 0; j < d.h; ++j)
      EXPECT_NEAR(c[r * d.h + j], ref.c[r * d.h + j], 1e-2 * std::max(1.0, std::abs(ref.c[r * d.h + j])));
}

// at the gates a trained network has, the fast-math cell (its own exp) stays
// within float rounding of the exact LSTM, and the heads read every step's h:
// a narrow head (dot products) and a wide one (an sgemm)
TEST(LstmKernel, CellAndHeadsMatchADoubleReference) {
  PassData d(300, 5, 64, 12, 0.3f, 9);
  const Reference ref = reference_lstm(d);
  ASSERT_GT(ref.max_gate, 3.0) << "the gates should leave sigmoid's linear range";
  for (const std::int64_t outputs : {3, 40}) {
    std::mt19937 gen(11);
    std::normal_distribution<float> unit(0.0f, 1.0f);
    std::vector<float> heads(outputs * (d.h + 1)), out(d.steps * d.rows * outputs, NAN);
    for (auto& v : heads) v = unit(gen);
    std::vector<float> x = d.x, c = d.c;
    LstmPass p = lstm_pass(d.w, d.inputs, d.h, d.steps, d.rows, x, c);
    p.head_weights = heads.data();
    p.head_outputs = outputs;
    p.head_out = out.data();
    run_lstm(p);
    EXPECT_LT(worst_h(d, x, ref), 2e-6) << outputs << " outputs";
    double worst = 0;
    for (std::int64_t t = 0; t < d.steps; ++t)
      for (std::int64_t r = 0; r < d.rows; ++r)
        for (std::int64_t o = 0; o < outputs; ++o) {
          // head_weights: each output's weights, then its bias
          double want = heads[o * (d.h + 1) + d.h];
          for (std::int64_t j = 0; j < d.h; ++j) want += ref.h[t][r * d.h + j] * heads[o * (d.h + 1) + j];
          const float got = out[(t * d.rows + r) * outputs + o];
          worst = std::isfinite(got) ? std::max(worst, std::abs(got - want)) : INFINITY;
        }
    EXPECT_LT(worst, 2e-5) << outputs << " outputs";
  }
}

TEST(LstmKernel, GemmIsRowMajorWithLeadingDimensions) {
  // C[2, 3] into a wider buffer (ldc 5) = A[2, 2] (lda 4) B[2, 3] (ldb 3)
  const std::vector<float> a{1, 2, -9, -9, 3, 4, -9, -9}, b{1, 0, 2, 0, 1, 3};
  std::vector<float> out(10, 7.0f);
  gemm(2, 3, 2, a.data(), 4, b.data(), 3, out.data(), 5);
  EXPECT_EQ(out, (std::vector<float>{1, 2, 8, 7, 7, 3, 4, 18, 7, 7}));
}

// the fused pooling against the masks written out in double: the cell-integrated
// Gaussian, the cutoff, the closed cells, then the sum over the features; with a
// cutoff (compact support) and without one (every cell), sub-cell to wide sigmas
TEST(TrajectoryPool, MatchesTheMasksTimesTheFeaturesInDouble) {
  const std::int64_t gh = 9, gw = 12, C = 64, rows = 500, ld = C + 7;
  std::mt19937 gen(11);
  std::uniform_real_distribution<float> where(-2.0f, 14.0f), log_s2(-6.0f, 3.0f), unit(-1.0f, 1.0f);
  std::vector<float> grid(rows * 2), ls2(rows), features(gh * gw * C), attendable(gh * gw);
  for (auto& v : grid) v = where(gen);
  for (auto& v : ls2) v = log_s2(gen);
  for (auto& v : features) v = unit(gen);
  for (std::int64_t k = 0; k < gh * gw; ++k) attendable[k] = k / gw >= 3 ? 1.0f : 0.0f;  // the top three rows see sky
  for (float cutoff : {0.005f, 0.0f}) {
    std::vector<float> out(rows * ld, 7.0f);
    TrajectoryPool p;
    p.grid = grid.data();
    p.log_sigma2 = ls2.data();
    p.attendable = attendable.data();
    p.features = features.data();
    p.rows = rows;
    p.grid_h = gh;
    p.grid_w = gw;
    p.channels = C;
    p.cutoff = cutoff;
    p.out = out.data();
    p.ld_out = ld;
    trajectory_pool(p);
    double worst = 0;
    int near_cutoff = 0;
    for (std::int64_t r = 0; r < rows; ++r) {
      const double inv = std::exp(-0.5 * ls2[r]) / std::sqrt(2.0);
      auto factor = [&](double centre, std::int64_t k) { return 0.5 * (std::erf((k + 0.5 - centre) * inv) - std::erf((k - 0.5 - centre) * inv)); };
      std::vector<double> want(C, 0.0);
      bool ambiguous = false;
      for (std::int64_t i = 0; i < gh; ++i)
        for (std::int64_t j = 0; j < gw; ++j) {
          const double m = factor(grid[2 * r + 1], i) * factor(grid[2 * r], j);
          // a mass within float rounding of the cutoff may fall either side: skip that row
          if (cutoff > 0 && std::abs(m - cutoff) < 1e-6) ambiguous = true;
          if (m < cutoff || attendable[i * gw + j] == 0) continue;
          for (std::int64_t c = 0; c < C; ++c) want[c] += m * features[(i * gw + j) * C + c];
        }
      if (ambiguous) {
        ++near_cutoff;
        continue;
      }
      for (std::int64_t c = 0; c < C; ++c) worst = std::max(worst, std::abs(out[r * ld + c] - want[c]));
      for (std::int64_t c = C; c < ld; ++c) ASSERT_EQ(out[r * ld + c], 7.0f) << "wrote past the channels";
    }
    EXPECT_LT(worst, 2e-5) << "cutoff " << cutoff;
    EXPECT_LT(near_cutoff, 5);
  }
}

// the pooled gates against the pooled features in x's columns: pooling each
// cell's feature times the input weights into the gates is the same product,
// summed in another order (trajectory attention's upper LSTM in the planner)
TEST(LstmKernel, PooledGatesMatchThePooledFeaturesAsInputs) {
  const std::int64_t gh = 6, gw = 8, C = 16, Ea = 3, h = 12, steps = 3, rows = 200;  // 200 rows: a partial block
  const std::int64_t in_full = C + Ea, k_full = in_full + h, k_rest = Ea + h;
  std::mt19937 gen(3);
  std::uniform_real_distribution<float> where(-1.0f, 9.0f), log_s2(-3.0f, 1.0f), unit(-1.0f, 1.0f);
  std::vector<float> grid(steps * rows * 2), ls2(steps * rows), features(gh * gw * C), attendable(gh * gw, 1.0f);
  std::vector<float> w_full(k_full * 4 * h), x_rest_in(steps * rows * Ea), h0(rows * h), c0(rows * h);
  for (auto* v : {&grid, &features, &w_full, &x_rest_in, &h0, &c0})
    for (auto& e : *v) e = v == &grid ? where(gen) : unit(gen);
  for (auto& e : ls2) e = log_s2(gen);
  attendable[5] = 0.0f;
  TrajectoryPool pool;
  pool.grid = grid.data();
  pool.log_sigma2 = ls2.data();
  pool.attendable = attendable.data();
  pool.rows = steps * rows;
  pool.grid_h = gh;
  pool.grid_w = gw;
  pool.cutoff = 0.005f;

  // the reference: pooled features written into x's first C columns, the full weights
  std::vector<float> x_full((steps + 1) * rows * k_full, 0.0f), pooled(steps * rows * C);
  pool.features = features.data();
  pool.channels = C;
  pool.out = pooled.data();
  pool.ld_out = C;
  trajectory_pool(pool);
  // the same pass with the feature rows' products pooled into the gates
  std::vector<float> x_rest((steps + 1) * rows * k_rest, 0.0f), w_rest(w_full.begin() + C * 4 * h, w_full.end());
  std::vector<float> cell_gates(gh * gw * 4 * h, 0.0f);
  for (std::int64_t g = 0; g < gh * gw; ++g)
    for (std::int64_t c = 0; c < C; ++c)
      for (std::int64_t j = 0; j < 4 * h; ++j) cell_gates[g * 4 * h + j] += features[g * C + c] * w_full[c * 4 * h + j];
  for (std::int64_t t = 0; t < steps; ++t)
    for (std::int64_t r = 0; r < rows; ++r) {
      for (std::int64_t c = 0; c < C; ++c) x_full[(t * rows + r) * k_full + c] = pooled[(t * rows + r) * C + c];
      for (std::int64_t j = 0; j < Ea; ++j)
        x_full[(t * rows + r) * k_full + C + j] = x_rest[(t * rows + r) * k_rest + j] = x_rest_in[(t * rows + r) * Ea + j];
    }
  for (std::int64_t r = 0; r < rows; ++r)
    for (std::int64_t j = 0; j < h; ++j) x_full[r * k_full + in_full + j] = x_rest[r * k_rest + Ea + j] = h0[r * h + j];
  std::vector<float> c_full = c0, c_rest = c0;
  run_lstm(lstm_pass(w_full, in_full, h, steps, rows, x_full, c_full));
  pool.features = cell_gates.data();
  pool.channels = 4 * h;
  pool.out = nullptr;
  LstmPass rest = lstm_pass(w_rest, Ea, h, steps, rows, x_rest, c_rest);
  rest.pooled_gates = &pool;
  run_lstm(rest);

  double worst = 0, largest = 0;
  for (std::int64_t t = 1; t <= steps; ++t)
    for (std::int64_t r = 0; r < rows; ++r)
      for (std::int64_t j = 0; j < h; ++j) {
        const float a = x_full[(t * rows + r) * k_full + in_full + j], b = x_rest[(t * rows + r) * k_rest + Ea + j];
        worst = std::max(worst, static_cast<double>(std::abs(a - b)));
        largest = std::max(largest, static_cast<double>(std::abs(a)));
      }
  EXPECT_LT(worst, 1e-5);
  EXPECT_GT(largest, 0.1) << "the hidden states should not all be near 0";

  // the pass refuses pooled gates of the wrong width
  pool.channels = C;
  EXPECT_THROW(run_lstm(rest), std::logic_error);
}

// the encoder's input in either layout: every byte value, each channel where the layout puts it
TEST(PixelsToFloat, MapsEveryByteToItsFloatInBothLayouts) {
  const std::int64_t N = 2, H = 3, W = 43;  // 2 x 3 x 43 x 3 = 774 bytes: every value 0..255 at least once
  std::vector<std::uint8_t> in(static_cast<std::size_t>(N * H * W * 3));
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = static_cast<std::uint8_t>((i * 7) % 256);
  std::vector<float> nhwc(in.size()), nchw(in.size());
  pixels_to_float(in.data(), N, H, W, false, nhwc.data());
  pixels_to_float(in.data(), N, H, W, true, nchw.data());
  for (std::int64_t b = 0; b < N; ++b)
    for (std::int64_t y = 0; y < H; ++y)
      for (std::int64_t x = 0; x < W; ++x)
        for (std::int64_t c = 0; c < 3; ++c) {
          const std::size_t at = static_cast<std::size_t>(((b * H + y) * W + x) * 3 + c);
          const double want = in[at] / 255.0 - 0.5;
          ASSERT_NEAR(nhwc[at], want, 1e-7) << at;
          ASSERT_EQ(nchw[static_cast<std::size_t>(((b * 3 + c) * H + y) * W + x)], nhwc[at]) << b << " " << y << " " << x << " " << c;
        }
}

}  // namespace
}  // namespace tcva::learn::kernel
