#include "tcva/base/statistics.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "tcva/base/rng.h"

namespace tcva {

std::string format_mean_sd(const MeanSd& m, int digits) {
  return m.n > 1 ? fmt::format("{:.{}f} ± {:.{}f}", m.mean, digits, m.sd, digits) : fmt::format("{:.{}f}", m.mean, digits);
}

std::string format_interval(const PairedInterval& p) {
  if (p.n < 2 || std::isnan(p.lo)) return "–";
  return fmt::format("{:+.1f} [{:+.1f}, {:+.1f}]{}", p.mean, p.lo, p.hi, p.excludes_zero() ? "" : " (within noise)");
}

std::pair<double, double> percentile_interval(std::vector<double> values, double level) {
  if (values.empty()) return {std::nan(""), std::nan("")};
  std::sort(values.begin(), values.end());
  // (the tail's count rounded down; the 1e-9 keeps e.g. (1 - 0.8) / 2 * 10 from flooring to 0)
  const double tail = (1 - level) / 2 * static_cast<double>(values.size());
  const std::size_t k = std::min(values.size() / 2, static_cast<std::size_t>(tail + 1e-9));
  return {values[k], values[values.size() - 1 - k]};
}

PairedInterval paired_bootstrap(const std::vector<double>& d, std::uint64_t seed, double level, int resamples) {
  PairedInterval out;
  out.n = d.size();
  if (d.empty()) return out;
  for (double x : d) out.mean += x;
  out.mean /= static_cast<double>(d.size());
  if (d.size() < 2) {
    out.lo = out.hi = std::nan("");
    return out;
  }
  Rng rng(seed);
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (auto& m : means) {
    double sum = 0;
    for (std::size_t k = 0; k < d.size(); ++k) sum += d[rng.below(d.size())];
    m = sum / static_cast<double>(d.size());
  }
  std::tie(out.lo, out.hi) = percentile_interval(std::move(means), level);
  return out;
}

PairedInterval seed_start_bootstrap(const std::vector<std::vector<double>>& d, std::uint64_t seed, double level, int resamples) {
  PairedInterval out;
  const std::size_t S = d.size(), E = S ? d.front().size() : 0;
  for (const auto& row : d)
    if (row.size() != E) throw std::logic_error("seed_start_bootstrap: every seed needs the same starts");
  out.n = S * E;
  if (S == 0 || E == 0) return out;
  if (S == 1) return paired_bootstrap(d.front(), seed, level, resamples);
  for (const auto& row : d)
    for (double x : row) out.mean += x;
  out.mean /= static_cast<double>(S * E);
  if (E < 2) {
    out.lo = out.hi = std::nan("");
    return out;
  }
  Rng rng(seed);
  std::vector<double> means(static_cast<std::size_t>(resamples));
  std::vector<std::size_t> seeds(S), starts(E);
  for (auto& m : means) {
    for (auto& s : seeds) s = rng.below(S);
    for (auto& e : starts) e = rng.below(E);
    double sum = 0;
    for (std::size_t s : seeds)
      for (std::size_t e : starts) sum += d[s][e];
    m = sum / static_cast<double>(S * E);
  }
  std::tie(out.lo, out.hi) = percentile_interval(std::move(means), level);
  return out;
}

PairedInterval paired_by_seed(const std::map<std::uint64_t, double>& a, const std::map<std::uint64_t, double>& b,
                              std::uint64_t seed) {
  std::vector<double> d;
  for (const auto& [s, x] : a)
    if (const auto y = b.find(s); y != b.end() && !std::isnan(x) && !std::isnan(y->second)) d.push_back(x - y->second);
  return paired_bootstrap(d, seed);
}

MeanSd mean_sd(const std::vector<double>& v) {
  MeanSd r;
  r.n = v.size();
  if (v.empty()) return r;
  for (double x : v) r.mean += x;
  r.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double q = 0;
    for (double x : v) q += (x - r.mean) * (x - r.mean);
    r.sd = std::sqrt(q / static_cast<double>(v.size() - 1));
  }
  return r;
}

}  // namespace tcva
