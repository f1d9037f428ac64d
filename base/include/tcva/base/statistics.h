#pragma once
// the statistics every table uses: mean ± sample standard deviation, and the
// percentile bootstrap interval of paired differences (seeded, so replayable)
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace tcva {

// "m ± s" of values, the sample standard deviation (n - 1; 0 for one value), scaled
struct MeanSd {
  double mean = 0, sd = 0;
  std::size_t n = 0;
};
MeanSd mean_sd(const std::vector<double>& values);
// "m ± s" with `digits` decimals, "m" alone for a single value
std::string format_mean_sd(const MeanSd& m, int digits);

// the mean of paired differences with its percentile bootstrap interval: the
// pairs resampled with replacement `resamples` times from an Rng seeded with
// `seed` (the same differences give the same interval); n < 2 has none (NaN)
struct PairedInterval {
  double mean = 0, lo = 0, hi = 0;
  std::size_t n = 0;
  bool excludes_zero() const { return n >= 2 && (lo > 0 || hi < 0); }
};
// the central `level` interval of a sample by its order statistics: lo is the
// k-th smallest and hi the k-th largest, k = floor((1 - level) / 2 * n), so
// that as many values lie below lo as above hi (NaN for an empty sample)
std::pair<double, double> percentile_interval(std::vector<double> values, double level);
PairedInterval paired_bootstrap(const std::vector<double>& differences, std::uint64_t seed, double level = 0.95, int resamples = 10000);
// the same for differences of two levels: d[s][e], training seed s and episode
// start e, the starts shared by every seed. Each resample draws the seeds with
// replacement, then the starts with replacement (one draw of starts for all the
// seeds: a start that is hard is hard for every seed's model), so the interval
// holds both the seed-to-seed and the start-to-start variation; its mean is the
// mean over every (s, e). One seed is paired_bootstrap over the starts; no
// interval (NaN) with fewer than 2 starts
PairedInterval seed_start_bootstrap(const std::vector<std::vector<double>>& d, std::uint64_t seed, double level = 0.95,
                                    int resamples = 10000);
// a paired difference in a table: "+m [lo, hi]", marked within noise where
// the interval holds 0; "–" without an interval (fewer than two pairs)
std::string format_interval(const PairedInterval& p);
// a - b over the seeds both have, NaN (undefined) on either side left out: two
// runs' numbers by training seed, e.g. a matched ablation beside its base run
PairedInterval paired_by_seed(const std::map<std::uint64_t, double>& a, const std::map<std::uint64_t, double>& b,
                              std::uint64_t seed);

}  // namespace tcva
