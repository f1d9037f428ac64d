#include "tcva/learn/terrain_change.h"

#include <gtest/gtest.h>

#include "tcva/base/error.h"

namespace tcva::learn {
namespace {

// two samples of horizon 4 driving straight ahead 1 m per step; sample 0 leaves
// class 0 for class 1 at its third step, sample 1 stays on class 1 and has a
// padded last step
HorizonLabels two_samples() {
  HorizonLabels h;
  h.horizon = 4;
  h.now = {0, 1};
  h.label = {0, 0, 1, 1,  // changes at step 3 (2 changed steps)
             1, 1, 1, -1};
  for (int i = 0; i < 2; ++i)
    for (int k = 1; k <= 4; ++k) h.positions.insert(h.positions.end(), {static_cast<float>(k), 0.0f});
  return h;
}

TEST(TerrainChange, ChangedStepsAndBoundaryDistanceOnAHandMadeCase) {
  const HorizonLabels h = two_samples();
  EXPECT_DOUBLE_EQ(*boundary_distance(h, 0), 3.0);  // the first position on class 1 is 3 m along the path
  EXPECT_FALSE(boundary_distance(h, 1).has_value());
  // a rule that gets the first changed step right and the second wrong, and every unchanged step right but one
  const std::vector<std::int32_t> predicted{0, 1, 1, 0,  // step 2 wrong (unchanged), step 3 right, step 4 wrong
                                            1, 1, 1, 0};  // the padded step does not count
  const TerrainChangeScore s = score_terrain_change(h, predicted, 2.0, 6.0);
  EXPECT_EQ(s.changed.scored, 2);
  EXPECT_EQ(s.changed.correct, 1);
  EXPECT_DOUBLE_EQ(*s.changed.accuracy(), 0.5);
  // bins [0, 2), [2, 4), [4, 6), [6, inf), then no change: sample 0 in [2, 4) with 2 of 4 right, sample 1 in the
  // last, 3 of 3
  ASSERT_EQ(s.bins.size(), 5u);
  EXPECT_EQ(s.bins[3].lo, 6);
  EXPECT_EQ(s.bins[3].hi, -1);
  EXPECT_EQ(s.bins[3].score.scored, 0);
  EXPECT_EQ(s.bins[0].score.scored, 0);
  EXPECT_FALSE(s.bins[0].score.accuracy().has_value());
  EXPECT_EQ(s.bins[1].score.scored, 4);
  EXPECT_DOUBLE_EQ(*s.bins[1].score.accuracy(), 0.5);
  EXPECT_EQ(s.bins[4].lo, -1);
  EXPECT_EQ(s.bins[4].score.scored, 3);
  EXPECT_DOUBLE_EQ(*s.bins[4].score.accuracy(), 1.0);
  // a boundary at 3 m with bins only up to 2 m lands in the open-ended bin
  EXPECT_EQ(score_terrain_change(h, predicted, 2.0, 2.0).bins[1].score.scored, 4);
  // the constant-class rule scores 0 on changed steps by construction
  const std::vector<std::int32_t> constant{0, 0, 0, 0, 1, 1, 1, 1};
  EXPECT_DOUBLE_EQ(*score_terrain_change(h, constant).changed.accuracy(), 0.0);
}

TEST(TerrainChange, NoChangedStepIsUndefinedNotZeroOrOne) {
  HorizonLabels h = two_samples();
  h.label = {0, 0, 0, 0, 1, 1, 1, -1};
  const TerrainChangeScore s = score_terrain_change(h, std::vector<std::int32_t>(8, 0));
  EXPECT_EQ(s.changed.scored, 0);
  EXPECT_FALSE(s.changed.accuracy().has_value());
}

TEST(TerrainChange, ThePathLengthFollowsATurn) {
  HorizonLabels h;
  h.horizon = 2;
  h.now = {0};
  h.label = {0, 1};
  h.positions = {3, 4, 3, 5};  // 5 m to the first point, 1 m more to the second
  EXPECT_DOUBLE_EQ(*boundary_distance(h, 0), 6.0);
  EXPECT_THROW(score_terrain_change(h, {0}), tcva::Error);  // one prediction for two steps
}

}  // namespace
}  // namespace tcva::learn
