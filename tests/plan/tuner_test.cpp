#include "tcva/plan/tuner.h"

#include <gtest/gtest.h>

#include <csignal>

#include "tcva/base/error.h"
#include "tcva/base/interrupt.h"

#include "tcva/plan/cem.h"

namespace tcva::plan {
namespace {

// a cheap synthetic objective: how close CEM with these settings gets to a
// known 10-step optimum, averaged over fixed seeds (common random numbers)
Measurement cem_quality(const CemConfig& c) {
  const std::vector<float> target{0.9f, -0.7f, 0.5f, 0.8f, -0.9f, 0.1f, 0.6f, -0.4f, 0.3f, -0.8f};
  Objective f = [&](const std::vector<float>& a, int n, std::vector<float>& r) {
    for (int k = 0; k < n; ++k) {
      double s = 0;
      for (std::size_t t = 0; t < target.size(); ++t) s += std::pow(a[k * target.size() + t] - target[t], 2);
      r[k] = static_cast<float>(-s);
    }
  };
  double sum = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    Cem cem(c, 10, {ActionDim::gaussian(-1, 1)});
    Rng rng(seed);
    sum += cem.optimize(f, rng).best_reward;
  }
  return {sum / 3, static_cast<double>(c.samples * c.iterations) * 1e-3};
}

class Tune : public ::testing::TestWithParam<TuneAlgorithm> {};

TEST_P(Tune, ImprovesOnPoorInitialParametersAndWritesATrace) {
  CemConfig initial;
  initial.samples = 16;
  initial.iterations = 1;
  initial.elite_fraction = 0.5;
  initial.init_std = 0.05;
  initial.warm_start = false;
  TuneConfig tc;
  tc.algorithm = GetParam();
  tc.parameters = {{"elite_fraction", 0.02, 0.5}, {"init_std", 0.05, 1.5}, {"iterations", 1, 4}};
  tc.evaluations = 25;
  TuneResult r = tune_cem(initial, tc, cem_quality);
  ASSERT_FALSE(r.trace.empty());
  EXPECT_LE(r.trace.size(), 25u);
  const double first = r.trace.front().objective, best = r.trace[r.best].objective;
  EXPECT_GT(best, first + 0.5) << "initial " << first << ", best " << best;
  // the best config is the one the trace says, and is within the bounds
  EXPECT_DOUBLE_EQ(cem_quality(r.best_cem).value, r.trace[r.best].measured.value);
  EXPECT_GE(r.best_cem.init_std, 0.05);
  EXPECT_LE(r.best_cem.iterations, 4);
  const std::string csv = trace_csv(r, tc);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "evaluation,elite_fraction,init_std,iterations,value,ms_per_plan,objective");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), r.trace.size() + 1);
  const std::string yaml = best_yaml(r, tc);
  EXPECT_NE(yaml.find("plan:\n  cem:\n    elite_fraction: "), std::string::npos) << yaml;
}

INSTANTIATE_TEST_SUITE_P(Algorithms, Tune, ::testing::Values(TuneAlgorithm::LN_BOBYQA, TuneAlgorithm::LN_SBPLX, TuneAlgorithm::GN_DIRECT_L),
                         [](const auto& info) { return schema::name_of(info.param); });

TEST(Tune, ThePenaltyTradesReturnForTime) {
  CemConfig initial;
  initial.warm_start = false;
  initial.samples = 64;
  TuneConfig tc;
  tc.parameters = {{"samples", 16, 2048}};
  tc.evaluations = 15;
  tc.budget_ms = 0.05;
  tc.penalty_per_ms = 100;  // ms_per_plan here is samples * iterations / 1000
  TuneResult r = tune_cem(initial, tc, cem_quality);
  EXPECT_LT(r.best_cem.samples, 200);
}

// the table's "default" row is the configured CEM: evaluation 0 measures it,
// even when it sits near a bound (BOBYQA would move such a start inward)
TEST_P(Tune, TheFirstEvaluationIsTheConfiguredCem) {
  CemConfig initial;
  initial.warm_start = false;
  initial.samples = 16;
  initial.iterations = 1;
  initial.elite_fraction = 0.05;
  initial.init_std = 0.5;
  TuneConfig tc;
  tc.algorithm = GetParam();
  tc.parameters = {{"init_std", 0.1, 1.2}, {"elite_fraction", 0.01, 0.2}};
  tc.evaluations = 3;
  TuneResult r = tune_cem(initial, tc, cem_quality);
  if (tc.algorithm == TuneAlgorithm::GN_DIRECT_L) GTEST_SKIP() << "DIRECT starts at the centre of the box by design";
  ASSERT_FALSE(r.trace.empty());
  EXPECT_DOUBLE_EQ(r.trace[0].parameters[0], 0.5);
  EXPECT_NEAR(r.trace[0].parameters[1], 0.05, 1e-12);
}

TEST(Tune, RejectsUnknownParametersAndBadBounds) {
  CemConfig cem;
  TuneConfig tc;
  tc.parameters = {{"sample", 1, 10}};
  EXPECT_THROW(check_tune_config(tc, cem), tcva::Error);
  tc.parameters = {{"samples", 10, 1}};
  EXPECT_THROW(check_tune_config(tc, cem), tcva::Error);
  tc.parameters = {{"elite_fraction", 0.1, 2.0}};  // beyond the declared (0, 1]
  EXPECT_THROW(check_tune_config(tc, cem), tcva::Error);
}

// a measurement that fails (an episode interrupted by Ctrl-C, a broken model)
// ends the tuning with its own error, not NLopt's "nlopt failure"
TEST_P(Tune, AFailedMeasurementEndsTheTuningWithItsOwnError) {
  TuneConfig tc;
  tc.algorithm = GetParam();
  tc.parameters = {{"init_std", 0.05, 1.5}};
  tc.evaluations = 10;
  int calls = 0;
  auto failing = [&](const CemConfig& c) {
    if (++calls == 3) throw Interrupted(SIGINT, "an episode");
    return cem_quality(c);
  };
  try {
    tune_cem(CemConfig{}, tc, failing);
    FAIL() << "tune_cem returned";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.exit_code(), 130);
    EXPECT_STREQ(e.what(), "interrupted by SIGINT during an episode");
  }
  EXPECT_EQ(calls, 3) << "NLopt went on measuring after the failure";
}

}  // namespace
}  // namespace tcva::plan
