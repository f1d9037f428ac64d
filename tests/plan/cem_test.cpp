#include "tcva/plan/cem.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tcva/base/error.h"
#include "tcva/schema/parameters.h"

namespace tcva::plan {
namespace {

// reward = -sum (a - target)^2 over a steering-only sequence
Objective quadratic(const std::vector<float>& target, int D) {
  return [target, D](const std::vector<float>& a, int n, std::vector<float>& r) {
    const std::size_t HD = target.size() * D;
    for (int k = 0; k < n; ++k) {
      double s = 0;
      for (std::size_t t = 0; t < target.size(); ++t) {
        const double d = a[k * HD + t * D] - target[t];
        s += d * d;
      }
      r[k] = static_cast<float>(-s);
    }
  };
}

TEST(Cem, ConvergesToTheOptimumOfAQuadratic) {
  CemConfig c;
  c.samples = 512;
  c.iterations = 8;
  c.elite_fraction = 0.05;
  c.warm_start = false;
  const std::vector<float> target{0.5f, -0.3f, 0.8f, 0.0f, -0.9f, 0.2f};
  Cem cem(c, 6, {ActionDim::gaussian(-1, 1), ActionDim::fixed(0.7)});
  Rng rng(1);
  CemResult r = cem.optimize(quadratic(target, 2), rng);
  for (std::size_t t = 0; t < target.size(); ++t) {
    EXPECT_NEAR(r.mean[t * 2], target[t], 0.05) << "step " << t;
    EXPECT_FLOAT_EQ(r.best[t * 2 + 1], 0.7f);  // the fixed dimension is never sampled
  }
  EXPECT_GT(r.best_reward, -0.02);
  EXPECT_EQ(r.evaluations, 512 * 8);
  // one iteration from the same start is clearly worse: the iterations do the work
  c.iterations = 1;
  Cem once(c, 6, {ActionDim::gaussian(-1, 1), ActionDim::fixed(0.7)});
  Rng rng1(1);
  EXPECT_LT(once.optimize(quadratic(target, 2), rng1).best_reward, r.best_reward - 0.1);
}

TEST(Cem, FindsTheHigherOfTwoPeaks) {
  // a narrow tall peak at +0.6 and a broad lower one at -0.5, for a 1-step sequence
  Objective two_peaks = [](const std::vector<float>& a, int n, std::vector<float>& r) {
    for (int k = 0; k < n; ++k) {
      const double x = a[k];
      r[k] = static_cast<float>(2.0 * std::exp(-std::pow((x - 0.6) / 0.08, 2)) + 1.0 * std::exp(-std::pow((x + 0.5) / 0.4, 2)));
    }
  };
  CemConfig c;
  c.samples = 256;
  c.iterations = 5;
  c.init_std = 1.0;
  c.warm_start = false;
  Cem cem(c, 1, {ActionDim::gaussian(-1, 1)});
  Rng rng(3);
  CemResult r = cem.optimize(two_peaks, rng);
  EXPECT_NEAR(r.best[0], 0.6, 0.03);
  EXPECT_NEAR(r.mean[0], 0.6, 0.05);
}

TEST(Cem, RespectsBoundsAndIsDeterministic) {
  CemConfig c;
  c.samples = 200;
  c.iterations = 3;
  c.init_std = 2.0;
  // the optimum lies outside the bounds: the plan sits on the bound
  Cem a(c, 4, {ActionDim::gaussian(-0.5, 0.25)}), b(c, 4, {ActionDim::gaussian(-0.5, 0.25)});
  Rng ra(9), rb(9);
  CemResult x = a.optimize(quadratic({1, 1, 1, 1}, 1), ra), y = b.optimize(quadratic({1, 1, 1, 1}, 1), rb);
  for (float v : x.best) {
    EXPECT_LE(v, 0.25f);
    EXPECT_GE(v, -0.5f);
    EXPECT_NEAR(v, 0.25f, 0.02);
  }
  EXPECT_EQ(x.best, y.best);
  EXPECT_EQ(x.mean, y.mean);
}

TEST(Cem, WarmStartShiftsThePreviousMeanOneStep) {
  CemConfig c;
  c.samples = 300;
  c.iterations = 4;
  c.warm_start = true;
  Cem cem(c, 5, {ActionDim::gaussian(-1, 1), ActionDim::fixed(0.3), ActionDim::bernoulli()});
  // before any plan: centre of the bounds and the initial lock probability
  std::vector<float> s0 = cem.start_mean();
  for (int t = 0; t < 5; ++t) {
    EXPECT_FLOAT_EQ(s0[t * 3], 0.f);
    EXPECT_FLOAT_EQ(s0[t * 3 + 1], 0.3f);
    EXPECT_FLOAT_EQ(s0[t * 3 + 2], static_cast<float>(c.lock_init_prob));
  }
  Rng rng(5);
  CemResult r = cem.optimize(quadratic({0.9f, -0.6f, 0.3f, 0.7f, -0.2f}, 3), rng);
  cem.set_fixed(1, 0.8);
  std::vector<float> s = cem.start_mean();
  for (int t = 0; t < 4; ++t) {
    EXPECT_FLOAT_EQ(s[t * 3], r.mean[(t + 1) * 3]) << "step " << t;
    EXPECT_FLOAT_EQ(s[t * 3 + 2], r.mean[(t + 1) * 3 + 2]);
    EXPECT_FLOAT_EQ(s[t * 3 + 1], 0.8f);  // fixed dimensions take their current value
  }
  EXPECT_FLOAT_EQ(s[4 * 3], r.mean[4 * 3]);  // the last step is repeated
  cem.reset();
  EXPECT_FLOAT_EQ(cem.start_mean()[0], 0.f);
}

TEST(Cem, BernoulliFindsTheRightLockPattern) {
  // reward +1 per step where the lock matches the pattern
  const std::vector<int> pattern{1, 0, 0, 1, 1, 0, 1, 0};
  Objective match = [&](const std::vector<float>& a, int n, std::vector<float>& r) {
    for (int k = 0; k < n; ++k) {
      float s = 0;
      for (std::size_t t = 0; t < pattern.size(); ++t) s += (a[(k * pattern.size() + t) * 2 + 1] > 0.5f) == (pattern[t] == 1);
      r[k] = s;
    }
  };
  CemConfig c;
  c.samples = 128;
  c.iterations = 4;
  c.elite_fraction = 0.1;
  Cem cem(c, 8, {ActionDim::fixed(0), ActionDim::bernoulli()});
  Rng rng(2);
  CemResult r = cem.optimize(match, rng);
  for (std::size_t t = 0; t < pattern.size(); ++t) {
    EXPECT_EQ(r.best[t * 2 + 1] > 0.5f, pattern[t] == 1) << "step " << t;
    // the probabilities moved to the pattern but stay within [min, 1 - min]
    if (pattern[t]) EXPECT_GT(r.mean[t * 2 + 1], 0.9f);
    else EXPECT_LT(r.mean[t * 2 + 1], 0.1f);
    EXPECT_GE(r.mean[t * 2 + 1], c.lock_min_prob - 1e-6);
  }
}

TEST(Cem, KeepsTheTopRolloutsBestFirst) {
  CemConfig c;
  c.samples = 64;
  c.iterations = 2;
  Cem cem(c, 3, {ActionDim::gaussian(-1, 1)});
  Rng rng(4);
  CemResult r = cem.optimize(quadratic({0.2f, 0.2f, 0.2f}, 1), rng, 5);
  ASSERT_EQ(r.top.size(), 5u);
  for (std::size_t k = 1; k < r.top_rewards.size(); ++k) EXPECT_GE(r.top_rewards[k - 1], r.top_rewards[k]);
}

TEST(CemParameters, AreDeclaredByNameWithTheirRanges) {
  CemConfig c;
  auto ps = schema::numeric_parameters(c);
  auto find = [&](const std::string& n) {
    for (const auto& p : ps)
      if (p.name == n) return p;
    ADD_FAILURE() << n << " not declared";
    return schema::Parameter{};
  };
  EXPECT_TRUE(find("samples").integer);
  EXPECT_EQ(find("samples").value, 2048);
  EXPECT_EQ(find("iterations").lo, 1);
  EXPECT_FALSE(find("init_std").integer);
  schema::set_parameter(c, "samples", 511.6);
  EXPECT_EQ(c.samples, 512);
  schema::set_parameter(c, "smoothing", 0.25);
  EXPECT_DOUBLE_EQ(schema::get_parameter(c, "smoothing"), 0.25);
  EXPECT_THROW(schema::set_parameter(c, "elite_fraction", 0.0), tcva::Error);  // outside (0, 1]
  try {
    schema::set_parameter(c, "sample", 3);
    FAIL();
  } catch (const tcva::Error& e) {
    EXPECT_NE(std::string(e.what()).find("samples"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tcva::plan
