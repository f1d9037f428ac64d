#include "tcva/learn/event_metrics.h"

#include <gtest/gtest.h>

namespace tcva::learn {
namespace {

BinaryScores scores(std::vector<float> p, std::vector<std::uint8_t> label) {
  BinaryScores s;
  for (std::size_t k = 0; k < p.size(); ++k) s.add(p[k], label[k] != 0);
  return s;
}

// a hand-made case: 2 positives, 4 negatives, every figure worked out by hand
TEST(EventMetrics, PrecisionRecallAurocAndCalibrationOfAHandMadeCase) {
  // at 0.5: positives 0.95 (hit) and 0.3 (missed); negatives 0.6 (false alarm), 0.2, 0.1, 0.05
  const BinaryMetrics m = binary_metrics(scores({0.95f, 0.3f, 0.6f, 0.2f, 0.1f, 0.05f}, {1, 1, 0, 0, 0, 0}));
  EXPECT_EQ(m.positives, 2);
  EXPECT_EQ(m.negatives, 4);
  EXPECT_EQ(m.true_positives, 1);
  EXPECT_EQ(m.false_positives, 1);
  EXPECT_DOUBLE_EQ(*m.precision, 0.5);
  EXPECT_DOUBLE_EQ(*m.recall, 0.5);
  EXPECT_DOUBLE_EQ(*m.f1, 0.5);
  // pairs a positive outranks: 0.95 all 4, 0.3 three of 4 -> 7 / 8
  EXPECT_DOUBLE_EQ(*m.auroc, 7.0 / 8);
  EXPECT_NEAR(*m.brier, (0.0025 + 0.49 + 0.36 + 0.04 + 0.01 + 0.0025) / 6, 1e-7);
  ASSERT_EQ(m.calibration.size(), 10u);
  // 0.05 lands in [0, 0.1), 0.1 in [0.1, 0.2), 0.95 in [0.9, 1]
  EXPECT_EQ(m.calibration[0].steps, 1);
  EXPECT_EQ(m.calibration[1].steps, 1);
  EXPECT_EQ(m.calibration[9].steps, 1);
  EXPECT_DOUBLE_EQ(m.calibration[9].observed, 1.0);
  EXPECT_DOUBLE_EQ(m.calibration[6].observed, 0.0);
  EXPECT_EQ(m.calibration[4].steps, 0);
}

TEST(EventMetrics, TiesRankHalfAndAPerfectOrderingIsOne) {
  EXPECT_DOUBLE_EQ(*binary_metrics(scores({0.4f, 0.4f}, {1, 0})).auroc, 0.5);
  EXPECT_DOUBLE_EQ(*binary_metrics(scores({0.8f, 0.7f, 0.2f}, {1, 1, 0})).auroc, 1.0);
  EXPECT_DOUBLE_EQ(*binary_metrics(scores({0.1f, 0.7f}, {1, 0})).auroc, 0.0);
  EXPECT_DOUBLE_EQ(*binary_metrics(scores({1.0f, 0.0f}, {1, 0})).brier, 0.0);
}

// the majority rule at a rare event: accurate, and undefined or zero where it matters
TEST(EventMetrics, WhatADenominatorDoesNotHaveIsUndefinedNotZero) {
  // never predicts a positive: precision undefined, recall 0
  const BinaryMetrics never = binary_metrics(scores({0.01f, 0.02f, 0.01f}, {1, 0, 0}));
  EXPECT_FALSE(never.precision.has_value());
  EXPECT_DOUBLE_EQ(*never.recall, 0.0);
  EXPECT_FALSE(never.f1.has_value());
  // no positives at all: recall and AUROC undefined, and null in the JSON
  const BinaryMetrics none = binary_metrics(scores({0.2f, 0.7f}, {0, 0}));
  EXPECT_FALSE(none.recall.has_value());
  EXPECT_FALSE(none.auroc.has_value());
  EXPECT_DOUBLE_EQ(*none.precision, 0.0);
  const nlohmann::json j = to_json(none);
  EXPECT_TRUE(j["recall"].is_null());
  EXPECT_TRUE(j["auroc"].is_null());
  EXPECT_EQ(j["calibration"].size(), 10u);
  // nothing scored
  const BinaryMetrics empty = binary_metrics(BinaryScores{});
  EXPECT_FALSE(empty.brier.has_value());
  EXPECT_EQ(empty.positives + empty.negatives, 0);
}

}  // namespace
}  // namespace tcva::learn
