#include "tcva/worldgen/generate.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/trail_config.h"
#include "tcva/base/error.h"
#include "tcva/worldgen/transforms.h"

namespace tcva::worldgen {
namespace {

bool same_objects(const World& a, const World& b) {
  if (a.obstacles().size() != b.obstacles().size() || a.scenery().size() != b.scenery().size()) return false;
  for (std::size_t k = 0; k < a.obstacles().size(); ++k) {
    const auto &p = a.obstacles()[k], &q = b.obstacles()[k];
    if (p.kind != q.kind || p.x != q.x || p.y != q.y || p.radius != q.radius || p.height != q.height) return false;
  }
  for (std::size_t k = 0; k < a.scenery().size(); ++k) {
    const auto &p = a.scenery()[k], &q = b.scenery()[k];
    if (p.kind != q.kind || p.x != q.x || p.y != q.y || p.z != q.z || p.rx != q.rx) return false;
  }
  return true;
}

TEST(Generate, SameConfigAndSeedGiveTheSameWorld) {
  for (Generator gen : {Generator::trail, Generator::patches, Generator::hill}) {
    WorldGenConfig c = testing::small_trail();
    c.generator = gen;
    c.cell = 0.5;
    c.patches.size = c.hill.size = 80;
    c.hill.spawn_r_min = 30;
    c.hill.spawn_r_max = 35;
    World a = generate(c, "a"), b = generate(c, "b");
    EXPECT_EQ(a.heights(), b.heights()) << schema::name_of(gen);
    EXPECT_EQ(a.data().class_map, b.data().class_map) << schema::name_of(gen);
    EXPECT_TRUE(same_objects(a, b)) << schema::name_of(gen);
    c.seed += 1;
    World d = generate(c, "d");
    EXPECT_NE(a.heights(), d.heights()) << schema::name_of(gen) << ": another seed must give another world";
  }
}

TEST(Generate, TrailSectionsAreLongAndScenerySignalsTheirClass) {
  WorldGenConfig c = testing::small_trail();
  c.trail.length = 150;
  World w = generate(c, "trail");
  // three sections of 50 m: >= 3x the 14 m planning horizon
  EXPECT_EQ(w.class_at(10, 0), 0);
  EXPECT_EQ(w.class_at(75, 0), 1);
  EXPECT_EQ(w.class_at(140, 0), 0);
  EXPECT_EQ(w.class_at(75, 9), 1) << "a section's class spans the whole cross-section";
  int forest = 0, rocky = 0;
  for (const auto& s : w.scenery()) {
    int cls = w.class_at(s.x, 0);
    if (s.kind == SceneryKind::canopy || s.kind == SceneryKind::foliage) {
      EXPECT_EQ(cls, 0) << schema::name_of(s.kind) << " at x=" << s.x << " must stand by smooth ground";
      ++forest;
    } else {
      EXPECT_EQ(cls, 1) << "outcrop at x=" << s.x << " must stand by rough ground";
      ++rocky;
    }
  }
  for (const auto& o : w.obstacles())
    EXPECT_EQ(w.class_at(o.x, 0), o.kind == ObstacleKind::tree ? 0 : 1) << schema::name_of(o.kind) << " at x=" << o.x;
  EXPECT_GT(forest, 20);
  EXPECT_GT(rocky, 5);
  // canopies overhang the corridor edges
  int overhanging = 0;
  for (const auto& s : w.scenery())
    if (s.kind == SceneryKind::canopy && std::abs(s.y) - s.ry < c.trail.width / 2) ++overhanging;
  EXPECT_GT(overhanging, 10);
}

// trail.section_length: seeded lengths in [min, max], the classes cycling through
// trail.sections, scenery still announcing each section's class
TEST(Generate, ShortTrailSectionsHaveSeededLengthsInTheirRange) {
  WorldGenConfig c = testing::small_trail();
  c.trail.length = 150;
  c.trail.sections = {"smooth", "rough"};
  c.trail.section_length = {10, 15};
  World w = generate(c, "short");
  // walk the trail's centre line in 0.25 m steps: where the class changes, a section ends
  std::vector<double> starts{0};
  std::vector<int> classes{w.class_at(0.1, 0)};
  for (double x = 0.25; x < 150; x += 0.25)
    if (w.class_at(x, 0) != classes.back()) {
      starts.push_back(x);
      classes.push_back(w.class_at(x, 0));
    }
  ASSERT_GE(starts.size(), 10u) << "150 m of 10-15 m sections";
  for (std::size_t k = 1; k + 1 < starts.size(); ++k) {
    EXPECT_GE(starts[k + 1] - starts[k], 10 - 0.5) << "section " << k;
    EXPECT_LE(starts[k + 1] - starts[k], 15 + 0.5) << "section " << k;
  }
  for (std::size_t k = 0; k < classes.size(); ++k) EXPECT_EQ(classes[k], static_cast<int>(k % 2)) << "the cycle smooth, rough";
  for (const auto& o : w.obstacles())
    EXPECT_EQ(w.class_at(o.x, 0), o.kind == ObstacleKind::tree ? 0 : 1) << schema::name_of(o.kind) << " at x=" << o.x;
  // the same seed the same lengths, another seed others
  EXPECT_EQ(generate(c, "again").data().class_map, w.data().class_map);
  c.seed += 1;
  EXPECT_NE(generate(c, "other").data().class_map, w.data().class_map);
  // a range that is not one
  c.trail.section_length = {15, 10};
  try {
    generate(c, "bad");
    FAIL() << "section_length [15, 10] was accepted";
  } catch (const tcva::Error& e) {
    EXPECT_NE(std::string(e.what()).find("trail.section_length"), std::string::npos) << e.what();
  }
}

TEST(Generate, RoughClassesCarryMicroRoughness) {
  World w = generate(testing::small_trail(), "trail");
  // height variation along a line inside each section, after removing the smooth hills
  auto bumpiness = [&](double x0) {
    double s = 0;
    for (double x = x0; x < x0 + 10; x += 0.25) {
      double d = w.height_at(x + 0.25, 0) - 2 * w.height_at(x, 0) + w.height_at(x - 0.25, 0);
      s += d * d;
    }
    return s;
  };
  EXPECT_GT(bumpiness(40), 20 * bumpiness(5));
}

TEST(Generate, PatchesMatchTheirFractionsAndHillHasItsGoalOnTop) {
  WorldGenConfig c = testing::small_trail();
  c.generator = Generator::patches;
  c.cell = 0.5;
  c.patches.size = 100;
  c.patches.fractions = {0.7, 0.3};
  World p = generate(c, "patches");
  double ones = 0;
  for (auto k : p.data().class_map) ones += k;
  EXPECT_NEAR(ones / p.data().class_map.size(), 0.3, 0.02);
  EXPECT_FALSE(p.obstacles().empty());
  c.generator = Generator::hill;
  c.hill.size = 190;
  World h = generate(c, "hill");
  ASSERT_TRUE(h.data().goal.has_value());
  EXPECT_GT(h.height_at(0, 0), h.height_at(70, 0) + 8);
  Rng rng(5);
  for (int k = 0; k < 20; ++k) {
    Pose2 s = h.sample_spawn(rng);
    double r = std::hypot(s.x, s.y);
    EXPECT_GE(r, c.hill.spawn_r_min - 1e-9);
    EXPECT_LE(r, c.hill.spawn_r_max + 1e-9);
    EXPECT_GE(h.obstacle_clearance(s.x, s.y), h.data().spawn.clearance);
    // heading points up the hill, within the spread
    double to_top = std::atan2(-s.y, -s.x), d = std::remainder(s.yaw - to_top, 2 * 3.14159265358979323846);
    EXPECT_LE(std::abs(d), 30 * 3.14159265358979323846 / 180 + 1e-9);
  }
}

// the off-road world's visible end: a wall of trees and rocks just outside the
// drivable bounds, with no gap the buggy (1.2 m wide) could pass between two of its objects
TEST(Generate, APatchesBorderIsAWallJustOutsideTheBounds) {
  WorldGenConfig c = testing::small_trail();
  c.generator = Generator::patches;
  c.cell = 0.5;
  c.patches.size = 80;
  c.patches.border = 5;
  c.patches.tree_density = c.patches.rock_density = 0;
  World w = generate(c, "bordered");
  const Bounds& b = w.data().bounds;
  EXPECT_DOUBLE_EQ(b.x_max, 35);
  EXPECT_DOUBLE_EQ(b.y_min, -35);
  ASSERT_GT(w.obstacles().size(), 100u);
  for (const auto& o : w.obstacles()) EXPECT_FALSE(b.contains(o.x, o.y)) << o.x << ", " << o.y;
  // walking the bounds' edge, an obstacle surface is always near
  for (double a = -34; a <= 34; a += 0.5)
    for (auto [x, y] : {std::pair{a, 35.0}, std::pair{35.0, a}, std::pair{a, -35.0}, std::pair{-35.0, a}})
      EXPECT_LT(w.obstacle_clearance(x, y), 2.0) << x << ", " << y;
  // and the starts keep away from it
  Rng rng(3);
  for (int k = 0; k < 50; ++k) {
    Pose2 s = w.sample_spawn(rng);
    EXPECT_LE(std::max(std::abs(s.x), std::abs(s.y)), 35 - 12 + 1e-9);
  }
  c.patches.border = 30;  // leaves nothing inside
  EXPECT_THROW(generate(c, "x"), tcva::Error);
}

TEST(Generate, BadParametersAreRejectedWithTheirValues) {
  WorldGenConfig c = testing::small_trail();
  c.trail.sections = {"smooth", "mud"};
  try {
    generate(c, "x");
    FAIL();
  } catch (const tcva::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'mud'"), std::string::npos) << e.what();
  }
  c = testing::small_trail();
  c.generator = Generator::patches;
  c.patches.fractions = {1.0};
  EXPECT_THROW(generate(c, "x"), tcva::Error);
  c.classes.clear();
  EXPECT_THROW(generate(c, "x"), tcva::Error);
}

TEST(SwapClasses, KeepsEveryObjectAndGeometryAndPermutesTheClassMap) {
  World a = generate(testing::small_trail(), "train");
  World b = swap_classes(a, {1, 0}, "test");
  EXPECT_TRUE(same_objects(a, b));
  EXPECT_EQ(a.data().base_heights, b.data().base_heights);
  EXPECT_EQ(a.data().spawn.cx, b.data().spawn.cx);
  ASSERT_EQ(a.data().class_map.size(), b.data().class_map.size());
  for (std::size_t k = 0; k < a.data().class_map.size(); ++k) ASSERT_EQ(b.data().class_map[k], 1 - a.data().class_map[k]);
  EXPECT_EQ(b.classes()[0].name, "smooth") << "class definitions keep their ids";
  // micro-roughness moves with the classes: the old rough section is now smooth
  EXPECT_NE(a.heights(), b.heights());
  EXPECT_EQ(swap_classes(b, {1, 0}, "train").heights(), a.heights());
  EXPECT_THROW(swap_classes(a, {0, 0}, "bad"), tcva::Error);
  EXPECT_THROW(swap_classes(a, {1}, "bad"), tcva::Error);
}

}  // namespace
}  // namespace tcva::worldgen
