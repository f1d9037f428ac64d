#include "tcva/learn/event_metrics.h"

#include <algorithm>
#include <numeric>

namespace tcva::learn {

BinaryMetrics binary_metrics(const BinaryScores& s, double threshold, int bins) {
  BinaryMetrics m;
  m.threshold = threshold;
  const std::size_t n = s.size();
  double squared = 0;
  m.calibration.resize(static_cast<std::size_t>(std::max(1, bins)));
  for (std::size_t b = 0; b < m.calibration.size(); ++b) {
    m.calibration[b].lo = static_cast<double>(b) / m.calibration.size();
    m.calibration[b].hi = static_cast<double>(b + 1) / m.calibration.size();
  }
  for (std::size_t k = 0; k < n; ++k) {
    const bool pos = s.label[k] != 0;
    const double p = s.probability[k];
    (pos ? m.positives : m.negatives) += 1;
    if (p >= threshold) (pos ? m.true_positives : m.false_positives) += 1;
    squared += (p - pos) * (p - pos);
    const auto b = std::min(m.calibration.size() - 1, static_cast<std::size_t>(std::max(0.0, p) * m.calibration.size()));
    CalibrationBin& cb = m.calibration[b];
    cb.steps += 1;
    cb.mean_predicted += p;
    cb.observed += pos;
  }
  for (auto& cb : m.calibration)
    if (cb.steps > 0) {
      cb.mean_predicted /= static_cast<double>(cb.steps);
      cb.observed /= static_cast<double>(cb.steps);
    }
  if (n > 0) m.brier = squared / static_cast<double>(n);
  const std::int64_t predicted = m.true_positives + m.false_positives;
  if (predicted > 0) m.precision = static_cast<double>(m.true_positives) / static_cast<double>(predicted);
  if (m.positives > 0) m.recall = static_cast<double>(m.true_positives) / static_cast<double>(m.positives);
  if (m.precision && m.recall && *m.precision + *m.recall > 0)
    m.f1 = 2 * *m.precision * *m.recall / (*m.precision + *m.recall);
  else if (m.precision && m.recall)
    m.f1 = 0.0;
  // AUROC by ranks (Mann-Whitney U): tied probabilities share their mean rank
  if (m.positives > 0 && m.negatives > 0) {
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.probability[a] < s.probability[b]; });
    double rank_sum = 0;
    for (std::size_t i = 0; i < n;) {
      std::size_t j = i;
      while (j < n && s.probability[order[j]] == s.probability[order[i]]) ++j;
      const double mean_rank = 0.5 * static_cast<double>(i + 1 + j);  // ranks i+1 .. j
      for (std::size_t k = i; k < j; ++k)
        if (s.label[order[k]]) rank_sum += mean_rank;
      i = j;
    }
    const double P = static_cast<double>(m.positives), N = static_cast<double>(m.negatives);
    m.auroc = (rank_sum - P * (P + 1) / 2) / (P * N);
  }
  return m;
}

nlohmann::json to_json(const BinaryMetrics& m) {
  auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  nlohmann::json j;
  j["positives"] = m.positives;
  j["negatives"] = m.negatives;
  j["threshold"] = m.threshold;
  j["true_positives"] = m.true_positives;
  j["false_positives"] = m.false_positives;
  j["precision"] = opt(m.precision);
  j["recall"] = opt(m.recall);
  j["f1"] = opt(m.f1);
  j["auroc"] = opt(m.auroc);
  j["brier"] = opt(m.brier);
  nlohmann::json cal = nlohmann::json::array();
  for (const auto& b : m.calibration)
    cal.push_back({{"lo", b.lo}, {"hi", b.hi}, {"steps", b.steps}, {"mean_predicted", b.mean_predicted}, {"observed", b.observed}});
  j["calibration"] = cal;
  return j;
}

}  // namespace tcva::learn
