#include "tcva/base/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace tcva {
namespace {

// the paired bootstrap: the mean of the differences, an interval that holds it
// and narrows with more pairs, excludes 0 for a consistent gain and not for
// noise around 0, and is the same for the same seed
TEST(PairedBootstrap, IntervalsHoldTheMeanExcludeZeroOnlyForAConsistentDifferenceAndReplay) {
  const std::vector<double> gain{4.1, 5.3, 3.8, 6.0, 4.7, 5.5};
  const PairedInterval g = paired_bootstrap(gain, 7);
  EXPECT_NEAR(g.mean, 29.4 / 6, 1e-12);
  EXPECT_LT(g.lo, g.mean);
  EXPECT_GT(g.hi, g.mean);
  EXPECT_GE(g.lo, 3.8);  // a resampled mean never leaves the values' range
  EXPECT_LE(g.hi, 6.0);
  EXPECT_TRUE(g.excludes_zero());

  const std::vector<double> noise{2.0, -1.5, 0.5, -2.5, 1.0, 0.2};
  const PairedInterval n = paired_bootstrap(noise, 7);
  EXPECT_LT(n.lo, 0);
  EXPECT_GT(n.hi, 0);
  EXPECT_FALSE(n.excludes_zero());

  const PairedInterval again = paired_bootstrap(gain, 7);
  EXPECT_EQ(again.lo, g.lo);
  EXPECT_EQ(again.hi, g.hi);

  // a 90 % interval sits inside the 95 % one
  const PairedInterval narrow = paired_bootstrap(gain, 7, 0.90);
  EXPECT_GE(narrow.lo, g.lo);
  EXPECT_LE(narrow.hi, g.hi);

  // one pair has a mean and no interval
  const PairedInterval one = paired_bootstrap({3.0}, 7);
  EXPECT_EQ(one.n, 1u);
  EXPECT_EQ(one.mean, 3.0);
  EXPECT_TRUE(std::isnan(one.lo));
  EXPECT_FALSE(one.excludes_zero());
}

// two runs' numbers pair on the seeds both have; an undefined value (NaN) drops its seed
TEST(PairedBySeed, PairsTheSharedSeedsAndLeavesOutUndefinedOnes) {
  const std::map<std::uint64_t, double> a{{1, 90.0}, {2, 92.0}, {3, 91.0}, {5, 95.0}};
  const std::map<std::uint64_t, double> b{{2, 80.0}, {3, std::nan("")}, {4, 70.0}, {5, 85.0}, {1, 84.0}};
  const PairedInterval p = paired_by_seed(a, b, 3);
  EXPECT_EQ(p.n, 3u);  // seeds 1, 2 and 5; 3 is undefined in b, 4 is not in a
  EXPECT_NEAR(p.mean, (6.0 + 12.0 + 10.0) / 3, 1e-12);
  EXPECT_TRUE(p.excludes_zero());
  EXPECT_EQ(paired_by_seed(a, {{7, 1.0}}, 3).n, 0u);
}

// over seeds and starts: a gain every seed shows is measured; one seed's large
// gain that the others do not share widens the interval until it holds 0, which
// resampling the pooled episodes alone would not show
TEST(SeedStartBootstrap, TheIntervalHoldsTheSeedToSeedVariation) {
  const std::vector<std::vector<double>> consistent{{4, 6, 5, 3, 7, 5}, {5, 4, 6, 5, 4, 6}, {6, 5, 4, 6, 5, 4}};
  const PairedInterval c = seed_start_bootstrap(consistent, 3);
  EXPECT_EQ(c.n, 18u);
  EXPECT_NEAR(c.mean, 90.0 / 18, 1e-12);
  EXPECT_TRUE(c.excludes_zero());
  // one seed gains about 20 per start, two lose 2 to 4
  const std::vector<std::vector<double>> one_seed{{20, 22, 19, 21, 20, 18}, {-3, -2, -4, -3, -2, -4}, {-2, -4, -3, -3, -4, -2}};
  std::vector<double> pooled;
  for (const auto& row : one_seed) pooled.insert(pooled.end(), row.begin(), row.end());
  const PairedInterval p = paired_bootstrap(pooled, 3), o = seed_start_bootstrap(one_seed, 3);
  EXPECT_NEAR(o.mean, p.mean, 1e-12);
  EXPECT_FALSE(o.excludes_zero()) << "[" << o.lo << ", " << o.hi << "]";
  EXPECT_GT(o.hi - o.lo, 1.5 * (p.hi - p.lo)) << "the seeds' spread must widen the interval";
  EXPECT_LT(o.hi - o.lo, 30.0);
  // replayable, and one seed is the starts' bootstrap
  EXPECT_EQ(seed_start_bootstrap(one_seed, 3).lo, o.lo);
  EXPECT_EQ(seed_start_bootstrap({consistent[0]}, 3).lo, paired_bootstrap(consistent[0], 3).lo);
  EXPECT_THROW(seed_start_bootstrap({{1, 2}, {1}}, 3), std::logic_error);
  EXPECT_TRUE(std::isnan(seed_start_bootstrap({{1}, {2}}, 3).lo));
}

// order statistics by hand: as many values below lo as above hi (the old
// index, ceil at the top, put hi one value higher: 9 and 39 here)
TEST(PercentileInterval, LeavesAsManyValuesAboveHiAsBelowLo) {
  std::vector<double> ten, forty;
  for (int k = 9; k >= 0; --k) ten.push_back(k);  // unsorted on purpose
  for (int k = 0; k < 40; ++k) forty.push_back(k);
  EXPECT_EQ(percentile_interval(ten, 0.8), std::make_pair(1.0, 8.0));
  EXPECT_EQ(percentile_interval(forty, 0.95), std::make_pair(1.0, 38.0));
  EXPECT_EQ(percentile_interval({5.0}, 0.95), std::make_pair(5.0, 5.0));
  EXPECT_TRUE(std::isnan(percentile_interval({}, 0.95).first));
}

// two hand-made tables whose bootstrap distributions are known exactly: with
// no start-to-start variation only the seeds' draw matters (means 0, 2, 4 with
// chances 1/4, 1/2, 1/4), with identical seeds only the starts' (1, 2, 3 alike),
// so the 95 % interval is the extremes and the mean the middle
TEST(SeedStartBootstrap, HandMadeTablesGiveTheIntervalWorkedOutByHand) {
  const PairedInterval seeds_only = seed_start_bootstrap({{0, 0}, {4, 4}}, 5);
  EXPECT_DOUBLE_EQ(seeds_only.mean, 2.0);
  EXPECT_DOUBLE_EQ(seeds_only.lo, 0.0);
  EXPECT_DOUBLE_EQ(seeds_only.hi, 4.0);
  const PairedInterval starts_only = seed_start_bootstrap({{1, 3}, {1, 3}}, 5);
  EXPECT_DOUBLE_EQ(starts_only.mean, 2.0);
  EXPECT_DOUBLE_EQ(starts_only.lo, 1.0);
  EXPECT_DOUBLE_EQ(starts_only.hi, 3.0);
  // a 40 % interval of the first: the chance mass of 2 covers it
  const PairedInterval narrow = seed_start_bootstrap({{0, 0}, {4, 4}}, 5, 0.40);
  EXPECT_DOUBLE_EQ(narrow.lo, 2.0);
  EXPECT_DOUBLE_EQ(narrow.hi, 2.0);
}

}  // namespace
}  // namespace tcva
