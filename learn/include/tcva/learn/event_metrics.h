#pragma once
// what accuracy cannot say about a rare binary event (collision, stuck, slip):
// at a 0.2 % positive rate the majority rule is 99.8 % accurate and predicts
// nothing. Torch-free: evaluate() fills it from a model's probabilities, and
// tests fill it by hand.
//
// Every figure is over the scored steps; where its denominator is empty
// (no positives, nothing predicted positive) it is undefined (empty), never 0.
#include <cstdint>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

namespace tcva::learn {

// one binary event's scored steps: the probability of a positive and the label (0 or 1)
struct BinaryScores {
  std::vector<float> probability;
  std::vector<std::uint8_t> label;
  void add(float p, bool positive) {
    probability.push_back(p);
    label.push_back(positive ? 1 : 0);
  }
  std::size_t size() const { return label.size(); }
};

struct CalibrationBin {
  double lo = 0, hi = 0;          // predicted probability in [lo, hi) ([lo, 1] for the last)
  std::int64_t steps = 0;
  double mean_predicted = 0;      // of its steps (0 when empty)
  double observed = 0;            // share of positives among them (0 when empty)
};

struct BinaryMetrics {
  std::int64_t positives = 0, negatives = 0;
  std::int64_t true_positives = 0, false_positives = 0;  // at the threshold
  double threshold = 0.5;
  std::optional<double> precision, recall, f1;
  std::optional<double> auroc;    // the chance that a positive outranks a negative (ties count half)
  std::optional<double> brier;    // mean squared error of the probability
  std::vector<CalibrationBin> calibration;  // equal-width bins of the predicted probability
};

// the metrics of scored steps; `bins` calibration bins
BinaryMetrics binary_metrics(const BinaryScores& s, double threshold = 0.5, int bins = 10);

// the same as JSON: null where undefined
nlohmann::json to_json(const BinaryMetrics& m);

}  // namespace tcva::learn
