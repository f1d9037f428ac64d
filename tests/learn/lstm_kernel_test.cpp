#include "tcva/learn/lstm_kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace tcva::learn::kernel {
namespace {

double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

// the fast-math kernel against a plain double-precision LSTM, with weights
// large enough that gates reach +-hundreds (a saturated sigmoid once gave NaN)
TEST(LstmKernel, MatchesADoubleReferenceWhenGatesSaturate) {
  const std::int64_t rows = 300, inputs = 5, h = 20, steps = 4, k = inputs + h;  // 300 rows: blocks of 128, the last partial
  std::mt19937 gen(5);
  std::normal_distribution<float> wide(0.0f, 40.0f), unit(0.0f, 1.0f);
  std::vector<float> w(k * 4 * h), x((steps + 1) * rows * k, 0.0f), c(rows * h);
  for (auto& v : w) v = wide(gen);
  for (std::int64_t t = 0; t < steps; ++t)
    for (std::int64_t r = 0; r < rows; ++r)
      for (std::int64_t j = 0; j < inputs; ++j) x[(t * rows + r) * k + j] = unit(gen);
  for (std::int64_t r = 0; r < rows; ++r)
    for (std::int64_t j = 0; j < h; ++j) x[r * k + inputs + j] = 0.5f * unit(gen), c[r * h + j] = unit(gen);

  // reference, in double
  std::vector<double> hd(rows * h), cd(c.begin(), c.end());
  double max_gate = 0;
  for (std::int64_t r = 0; r < rows; ++r)
    for (std::int64_t j = 0; j < h; ++j) hd[r * h + j] = x[r * k + inputs + j];
  std::vector<std::vector<double>> ref(steps, std::vector<double>(rows * h));
  for (std::int64_t t = 0; t < steps; ++t) {
    for (std::int64_t r = 0; r < rows; ++r) {
      std::vector<double> in(k), g(4 * h, 0.0);
      for (std::int64_t j = 0; j < inputs; ++j) in[j] = x[(t * rows + r) * k + j];
      for (std::int64_t j = 0; j < h; ++j) in[inputs + j] = hd[r * h + j];
      for (std::int64_t i = 0; i < k; ++i)
        for (std::int64_t j = 0; j < 4 * h; ++j) g[j] += in[i] * w[i * 4 * h + j];
      for (std::int64_t j = 0; j < h; ++j) {
        max_gate = std::max({max_gate, std::abs(g[j]), std::abs(g[h + j])});
        cd[r * h + j] = sigmoid(g[h + j]) * cd[r * h + j] + sigmoid(g[j]) * std::tanh(g[2 * h + j]);
        hd[r * h + j] = ref[t][r * h + j] = sigmoid(g[3 * h + j]) * std::tanh(cd[r * h + j]);
      }
    }
  }
  ASSERT_GT(max_gate, 100.0) << "the weights should saturate the gates";

  LstmPass p;
  p.weights = w.data();
  p.inputs = inputs;
  p.hidden = h;
  p.steps = steps;
  p.rows = rows;
  p.x = x.data();
  p.c = c.data();
  run_lstm(p);
  double worst = 0;
  for (std::int64_t t = 0; t < steps; ++t)
    for (std::int64_t r = 0; r < rows; ++r)
      for (std::int64_t j = 0; j < h; ++j) {
        const float got = x[((t + 1) * rows + r) * k + inputs + j];
        ASSERT_TRUE(std::isfinite(got)) << "step " << t << " row " << r;
        worst = std::max(worst, std::abs(got - ref[t][r * h + j]));
      }
  // saturated gates make the recurrence sensitive to float rounding of the products
  EXPECT_LT(worst, 1e-3);
  for (std::int64_t r = 0; r < rows; ++r)
    for (std::int64_t j = 0; j < h; ++j) EXPECT_NEAR(c[r * h + j], cd[r * h + j], 1e-2 * std::max(1.0, std::abs(cd[r * h + j])));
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

}  // namespace
}  // namespace tcva::learn::kernel
