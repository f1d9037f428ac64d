#include "tcva/learn/lock_benefit.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace tcva::learn {
namespace {

// two groups of four steps, by hand: where the network predicts nothing the
// lock changed nothing; where it predicts 0.4 the lock lowered the deficit
// from 0.7 to 0.2 on average
std::vector<LockStep> hand_made() {
  return {{0.0, 0.5, false}, {0.0, 0.5, false}, {0.0, 0.5, true}, {0.0, 0.5, true},
          {0.4, 0.6, false}, {0.4, 0.8, false}, {0.4, 0.2, true}, {0.4, 0.2, true}};
}

TEST(LockBenefit, MeasuredBenefitPerBinOfPredictedBenefitByHand) {
  const LockBenefit b = lock_benefit(hand_made(), 2);
  ASSERT_EQ(b.bins.size(), 2u);
  EXPECT_EQ(b.bins[0].open, 2);
  EXPECT_EQ(b.bins[0].locked, 2);
  EXPECT_DOUBLE_EQ(b.bins[0].mean_predicted, 0.0);
  EXPECT_NEAR(*b.bins[0].measured, 0.0, 1e-12);
  EXPECT_NEAR(*b.bins[0].measured_se, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(b.bins[1].mean_predicted, 0.4);
  EXPECT_NEAR(*b.bins[1].measured, 0.5, 1e-12);
  // sqrt(var_open / 2 + var_locked / 2) with the sample variances 0.02 and 0
  EXPECT_NEAR(*b.bins[1].measured_se, 0.1, 1e-12);
  // all steps: open 0.6 on average, locked 0.35
  EXPECT_NEAR(*b.all.measured, 0.25, 1e-12);
  EXPECT_EQ(b.all.open + b.all.locked, 8);
  // the same steps in another order within each prediction give the same bins
  std::vector<LockStep> turned = hand_made();
  std::reverse(turned.begin(), turned.begin() + 4);
  std::reverse(turned.begin() + 4, turned.end());
  const LockBenefit t = lock_benefit(turned, 2);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(t.bins[k].open, b.bins[k].open);
    EXPECT_EQ(t.bins[k].locked, b.bins[k].locked);
    EXPECT_NEAR(*t.bins[k].measured, *b.bins[k].measured, 1e-12);
  }
}

// steps of one prediction straddling a bin edge are split by their order, not
// by the lock or the deficit: with the locked steps first, the first bin holds them
TEST(LockBenefit, TiesAreBinnedByTheirOrderNotByTheLockOrTheOutcome) {
  std::vector<LockStep> steps{{0.1, 0.2, true}, {0.1, 0.2, true}, {0.1, 0.9, false}, {0.1, 0.9, false}};
  const LockBenefit b = lock_benefit(steps, 2);
  ASSERT_EQ(b.bins.size(), 2u);
  EXPECT_EQ(b.bins[0].locked, 2);
  EXPECT_EQ(b.bins[0].open, 0);
  EXPECT_EQ(b.bins[1].open, 2);
}

TEST(LockBenefit, ABinWithoutLockedStepsHasNoMeasuredBenefit) {
  std::vector<LockStep> steps{{0.1, 0.3, false}, {0.2, 0.4, false}, {0.3, 0.5, false}, {0.4, 0.1, true}};
  const LockBenefit b = lock_benefit(steps, 2);
  ASSERT_EQ(b.bins.size(), 2u);
  EXPECT_FALSE(b.bins[0].measured.has_value());
  EXPECT_TRUE(to_json(b)["bins"][0]["measured"].is_null());
  EXPECT_TRUE(b.bins[1].measured.has_value());
  EXPECT_FALSE(b.bins[1].measured_se.has_value());  // one step of each
  // fewer steps than bins: the whole only
  EXPECT_TRUE(lock_benefit({{0.1, 0.3, false}}, 5).bins.empty());
}

}  // namespace
}  // namespace tcva::learn
