#include "tcva/learn/lock_benefit.h"

#include <algorithm>
#include <cmath>

namespace tcva::learn {

namespace {

// the steps of [first, last), sorted by the prediction
LockBenefitBin summarise(std::vector<LockStep>::const_iterator first, std::vector<LockStep>::const_iterator last) {
  LockBenefitBin b;
  if (first == last) return b;
  b.predicted_lo = first->predicted;
  b.predicted_hi = (last - 1)->predicted;
  double sum[2] = {0, 0}, sq[2] = {0, 0}, predicted = 0;
  std::int64_t n[2] = {0, 0};
  for (auto it = first; it != last; ++it) {
    const int k = it->locked ? 1 : 0;
    sum[k] += it->deficit;
    sq[k] += it->deficit * it->deficit;
    ++n[k];
    predicted += it->predicted;
  }
  b.open = n[0];
  b.locked = n[1];
  b.mean_predicted = predicted / static_cast<double>(n[0] + n[1]);
  if (n[0] > 0 && n[1] > 0) b.measured = sum[0] / n[0] - sum[1] / n[1];
  if (n[0] > 1 && n[1] > 1) {
    // the sample variances of the two means
    double var = 0;
    for (int k = 0; k < 2; ++k) var += (sq[k] - sum[k] * sum[k] / n[k]) / (n[k] - 1) / n[k];
    b.measured_se = std::sqrt(std::max(0.0, var));
  }
  return b;
}

nlohmann::json optional(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

nlohmann::json to_json(const LockBenefitBin& b) {
  return {{"predicted_lo", b.predicted_lo}, {"predicted_hi", b.predicted_hi}, {"open", b.open}, {"locked", b.locked},
          {"mean_predicted", b.mean_predicted}, {"measured", optional(b.measured)}, {"measured_se", optional(b.measured_se)}};
}

}  // namespace

LockBenefit lock_benefit(std::vector<LockStep> steps, int bins) {
  // by the prediction alone, ties in the input's order: a bin's steps are chosen
  // by what the network predicts, never by the lock or the outcome
  std::stable_sort(steps.begin(), steps.end(), [](const LockStep& a, const LockStep& b) { return a.predicted < b.predicted; });
  LockBenefit out;
  out.all = summarise(steps.begin(), steps.end());
  const std::size_t n = steps.size(), k = static_cast<std::size_t>(std::max(1, bins));
  if (n < k) return out;
  for (std::size_t b = 0; b < k; ++b) {
    const auto first = steps.begin() + static_cast<std::ptrdiff_t>(b * (n / k));
    const auto last = b + 1 == k ? steps.end() : steps.begin() + static_cast<std::ptrdiff_t>((b + 1) * (n / k));
    out.bins.push_back(summarise(first, last));
  }
  return out;
}

nlohmann::json to_json(const LockBenefit& b) {
  nlohmann::json j;
  j["all"] = to_json(b.all);
  j["bins"] = nlohmann::json::array();
  for (const auto& bin : b.bins) j["bins"].push_back(to_json(bin));
  return j;
}

}  // namespace tcva::learn
