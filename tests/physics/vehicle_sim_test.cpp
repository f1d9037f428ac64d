#include "tcva/physics/vehicle_sim.h"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <cstring>

#include "support/test_worlds.h"

namespace tcva::physics {
namespace {

using tcva::testing::make_class;
using tcva::testing::TestWorld;

constexpr double kPi = 3.14159265358979323846;

std::vector<StepResult> drive(VehicleSim& sim, const Action& a, int steps) {
  std::vector<StepResult> out;
  for (int k = 0; k < steps; ++k) out.push_back(sim.step(a));
  return out;
}

TEST(VehicleSim, ThrottleDrivesForwardAndSteerTurnsLeft) {
  worldgen::World world = TestWorld{}.build();
  VehicleSim sim(world, VehicleConfig{}, SimConfig{});
  sim.reset({0, 0, 0});
  auto r = drive(sim, {0, 1, false}, 12);
  EXPECT_GT(r.back().pose.x, 5.0);
  EXPECT_NEAR(r.back().pose.y, 0.0, 0.2);
  EXPECT_GT(r.back().speed, 3.0);
  drive(sim, {1, 0.5, false}, 6);
  EXPECT_GT(sim.pose().yaw, 0.3) << "positive steer must turn left (counter-clockwise)";
}

TEST(VehicleSim, CruisesNearSixPointNineMetresPerSecondOnFirmGround) {
  TestWorld tw;
  tw.width = 120;
  tw.x0 = -5;
  worldgen::World world = tw.build();
  VehicleSim sim(world, VehicleConfig{}, SimConfig{});
  sim.reset({0, 0, 0});
  auto r = drive(sim, {0, 1, false}, 60);  // 10 s
  EXPECT_NEAR(r.back().speed, 6.9, 0.35);
}

// left wheels on ice, right wheels on dirt, climbing along +x
TestWorld split_slope(double slope_deg) {
  TestWorld tw;
  tw.slope_deg = slope_deg;
  tw.classes = {make_class("ice", 0.1), make_class("dirt", 0.9)};
  tw.class_of = [](double, double y) { return y > 0 ? 0 : 1; };  // +y is the vehicle's left
  return tw;
}

// a driver holding the heading uphill (steer -4 x yaw, the same controller for both differentials:
// a locked axle on split friction yaws towards the slippery side) at a fixed throttle: how far the
// buggy gets, its heading, its slip steps, and the traction deficit averaged over the steps
struct Climb {
  double x = 0, yaw_deg = 0, deficit = 0;
  int slips = 0;
};
Climb heading_held_climb(const worldgen::World& world, const VehicleConfig& v, const SimConfig& s, bool lock, int steps,
                         double throttle = 1) {
  VehicleSim sim(world, v, s);
  sim.reset({0, 0, 0});
  Climb c;
  for (int k = 0; k < steps; ++k) {
    const StepResult r = sim.step({std::clamp(-4.0 * sim.pose().yaw, -1.0, 1.0), throttle, lock});
    c.slips += r.slip;
    c.deficit += r.traction_deficit / steps;
  }
  c.x = sim.pose().x;
  c.yaw_deg = sim.pose().yaw * 180 / kPi;
  return c;
}

// the icy hill's buggy (vehicle.no_load_speed 2.7, 4 Hz control) for 8 s (32 steps)
Climb hill_climb(const worldgen::World& world, bool lock, double throttle = 1) {
  VehicleConfig v;
  v.no_load_speed = 2.7;
  SimConfig s;
  s.control_rate = 4;
  return heading_held_climb(world, v, s, lock, 32, throttle);
}

TEST(VehicleSim, OpenDifferentialStallsOnSplitFrictionSlopeWhileLockedClimbs) {
  worldgen::World world = split_slope(10).build();
  // the default buggy for 6 s at full throttle, the heading held
  const Climb open = heading_held_climb(world, VehicleConfig{}, SimConfig{}, false, 36);
  const Climb locked = heading_held_climb(world, VehicleConfig{}, SimConfig{}, true, 36);
  EXPECT_LT(open.x, 2.0) << "open differential should stall (or slide back)";
  EXPECT_GT(open.slips, 20) << "open differential should spin the ice wheels";
  EXPECT_GT(locked.x, 10.0) << "locked differential should climb";
  EXPECT_LT(locked.slips, open.slips);
}

// the same slope with nobody steering (docs/physics.md, "Split friction"):
// full throttle asks for more than the four tyres carry, so the open buggy
// spins its ice wheels and slides back, and the locked one, pushed harder on
// its dirt side, yaws towards the ice; a locked axle at modest throttle holds
// without slipping (and turns a little towards the ice)
TEST(VehicleSim, SplitFrictionSlopeWithoutADriver) {
  worldgen::World world = split_slope(10).build();
  struct Outcome {
    double x, yaw;
    int slips;
  };
  auto run = [&](double throttle, bool lock) {
    VehicleSim sim(world, VehicleConfig{}, SimConfig{});
    sim.reset({0, 0, 0});
    int slips = 0;
    for (int k = 0; k < 48; ++k) slips += sim.step({0, throttle, lock}).slip;  // 8 s at 6 Hz
    return Outcome{sim.pose().x, sim.pose().yaw, slips};
  };
  const Outcome open = run(1, false), locked = run(1, true), gentle = run(0.3, true);
  std::printf("open x %.2f yaw %.1f slips %d | locked x %.2f yaw %.1f slips %d | locked 0.3 x %.2f yaw %.1f slips %d\n",
              open.x, open.yaw * 180 / kPi, open.slips, locked.x, locked.yaw * 180 / kPi, locked.slips, gentle.x,
              gentle.yaw * 180 / kPi, gentle.slips);
  EXPECT_LT(open.x, -3.0) << "the open buggy should slide back";
  EXPECT_GT(open.slips, 36);
  EXPECT_LT(std::abs(open.yaw), 20 * kPi / 180) << "an open axle pushes both sides alike: no yaw";
  EXPECT_GT(locked.yaw, 45 * kPi / 180) << "the locked buggy should yaw to its left, onto the ice";
  EXPECT_NEAR(gentle.x, 0.0, 1.0) << "locked at throttle 0.3 should hold its place";
  EXPECT_EQ(gentle.slips, 0);
  EXPECT_GT(gentle.yaw, 0.0) << "its dirt side still pushes harder";
  EXPECT_LT(gentle.yaw, locked.yaw / 2);
}

// docs/physics.md's split-friction table (the icy hill's ice 0.15 and dirt 0.9, left wheels on ice).
// A Coulomb budget says what the drivetrain can deliver: open, each axle twice its ice wheel's limit,
// 0.15 m g cos a in all, under the load m g (sin a + 0.05 rolling) from 6 deg up, so open crawls or
// slides back; locked, the sum of the wheels' limits, (0.15 + 0.9) / 2 m g cos a, above the load up
// to about 25 deg. Locked climbs and holds its heading at the 6, 10 and 14 deg; at 20 deg,
// where the budget still allows it, the driver can no longer hold the heading against the split
// grip's yaw moment (at full throttle, and at half: the tyres on dirt carry the axle's force and
// have little side grip left, the ones on ice little of either), and the buggy slews round and
// slides back; at 28 deg the budget itself is short. Locking cuts the deficit on every slope.
TEST(VehicleSim, SplitFrictionHeadingHeldClimbsLockedUpTo14DegreesAndNotBeyond) {
  for (double slope : {6.0, 10.0, 14.0, 20.0, 28.0}) {
    TestWorld tw = split_slope(slope);
    tw.classes = {make_class("ice", 0.15), make_class("dirt", 0.9)};
    const worldgen::World world = tw.build();
    const Climb open = hill_climb(world, false), locked = hill_climb(world, true);
    const Climb gentle = hill_climb(world, true, 0.5);
    std::printf("slope %4.0f | open x %6.2f yaw %6.1f slips %2d deficit %.2f | locked x %6.2f yaw %6.1f slips %2d deficit %.2f"
                " | locked at 0.5 x %6.2f yaw %6.1f slips %2d deficit %.2f\n",
                slope, open.x, open.yaw_deg, open.slips, open.deficit, locked.x, locked.yaw_deg, locked.slips, locked.deficit,
                gentle.x, gentle.yaw_deg, gentle.slips, gentle.deficit);
    const double a = slope * kPi / 180, load = std::sin(a) + 0.05;
    EXPECT_GT(load, 0.15 * std::cos(a)) << "the budget: open cannot climb at " << slope;
    EXPECT_LT(open.x, 3.0) << "open should crawl (under 0.4 m/s) or slide back at " << slope << " deg";
    EXPECT_GT(open.deficit, locked.deficit + 0.2) << "locking delivers more of the demand on split friction at " << slope;
    if (slope <= 14) {
      EXPECT_GT(locked.x, 5.0) << "locked should climb at " << slope << " deg";
      EXPECT_LT(std::abs(locked.yaw_deg), 20.0) << "the driver holds the heading at " << slope << " deg";
    } else {
      EXPECT_LT(locked.x, 0.0) << "locked should slide back at " << slope << " deg";
      EXPECT_GT(std::abs(locked.yaw_deg), 45.0) << "having lost the heading at " << slope << " deg";
      EXPECT_LT(gentle.x, 0.0) << "half throttle does not hold the heading at " << slope << " deg either";
    }
    if (slope == 20) EXPECT_GT(0.525 * std::cos(a), load + 0.05) << "at 20 deg the budget alone would let it climb";
    if (slope == 28) EXPECT_LT(0.525 * std::cos(a), load) << "at 28 deg the budget is short";
  }
}

// the lock label (issue 27): the traction deficit differs between locked and open where the two
// sides' grip differ, and not on uniform ice, where both deliver twice the same wheel's limit
// (the slip flag is set in both cases on uniform ice: it cannot say where locking helps)
TEST(VehicleSim, TheTractionDeficitTellsLockedFromOpenOnSplitFrictionAndNotOnUniformIce) {
  TestWorld split = split_slope(8);
  split.classes = {make_class("ice", 0.15), make_class("dirt", 0.9)};
  TestWorld ice = split;
  ice.class_of = [](double, double) { return 0; };
  const worldgen::World split_world = split.build(), ice_world = ice.build();
  const Climb split_open = hill_climb(split_world, false), split_locked = hill_climb(split_world, true);
  const Climb ice_open = hill_climb(ice_world, false), ice_locked = hill_climb(ice_world, true);
  EXPECT_GT(split_open.deficit - split_locked.deficit, 0.3) << split_open.deficit << " against " << split_locked.deficit;
  EXPECT_NEAR(ice_open.deficit, ice_locked.deficit, 0.05);
  EXPECT_GT(ice_open.deficit, 0.3) << "on uniform ice both fall short of the demand";
  EXPECT_GT(ice_open.slips, 0);
  EXPECT_GT(ice_locked.slips, 0) << "slip is set on uniform ice locked or not";
}

TEST(VehicleSim, SlipOnIceButNotOnDirtAtConstantThrottle) {
  TestWorld tw;
  tw.slope_deg = 8;
  tw.width = 50;
  tw.classes = {make_class("dirt", 0.9), make_class("ice", 0.1)};
  tw.class_of = [](double x, double) { return x < 12 ? 0 : 1; };
  worldgen::World world = tw.build();
  VehicleSim sim(world, VehicleConfig{}, SimConfig{});
  sim.reset({0, 0, 0});
  int slip_on_dirt = 0, slip_on_ice = 0, steps_on_dirt = 0, steps_on_ice = 0;
  for (int k = 0; k < 42; ++k) {
    StepResult r = sim.step({0, 1, false});
    if (k < 3) continue;  // the start, when the motor's full stall force meets an unloaded front axle
    if (r.terrain == 0) {
      ++steps_on_dirt;
      slip_on_dirt += r.slip;
    } else {
      ++steps_on_ice;
      slip_on_ice += r.slip;
    }
  }
  ASSERT_GT(steps_on_dirt, 5);
  ASSERT_GT(steps_on_ice, 3);
  EXPECT_EQ(slip_on_dirt, 0);
  EXPECT_GT(slip_on_ice, 0);
}

TEST(VehicleSim, RoughTerrainIsAtLeastTwiceAsTurbulentAsSmooth) {
  auto mean_turbulence = [](double roughness) {
    TestWorld tw;
    tw.width = 80;
    tw.classes = {make_class("ground", 0.9, roughness, 0.7)};
    worldgen::World world = tw.build();
    VehicleSim sim(world, VehicleConfig{}, SimConfig{});
    sim.reset({0, 0, 0});
    auto r = drive(sim, {0, 0.8, false}, 42);
    double sum = 0, speed = 0;
    for (int k = 12; k < 42; ++k) {
      sum += r[k].turbulence;
      speed += r[k].speed;
    }
    return std::make_pair(sum / 30, speed / 30);
  };
  auto [smooth, v_smooth] = mean_turbulence(0.0);
  auto [rough, v_rough] = mean_turbulence(0.04);
  EXPECT_GT(rough, 2 * smooth) << "smooth " << smooth << " rough " << rough;
  EXPECT_NEAR(v_smooth, v_rough, 0.25 * v_smooth) << "compare at about the same speed";
}

TEST(VehicleSim, CollisionWithTreeAtTheStepOfContactAndNoneWhenPassing) {
  auto run = [](double tree_y) {
    TestWorld tw;
    worldgen::Obstacle tree;
    tree.kind = worldgen::ObstacleKind::tree;
    tree.x = 12;
    tree.y = tree_y;
    tree.radius = 0.25;
    tree.height = 4;
    tw.obstacles = {tree};
    worldgen::World world = tw.build();
    VehicleSim sim(world, VehicleConfig{}, SimConfig{});
    sim.reset({0, 0, 0});
    return drive(sim, {0, 0.8, false}, 30);
  };
  const double front = VehicleConfig{}.length / 2, reach = 12 - 0.25 - front;
  auto hit = run(0.0);
  int first = -1;
  for (const auto& r : hit)
    if (r.collision) { first = r.step; break; }
  ASSERT_GE(first, 1) << "driving into the tree must collide";
  // contact happens during the step whose interval crosses the trunk surface
  EXPECT_LT(hit[first - 1].pose.x, reach + 0.02);
  EXPECT_GT(hit[first].pose.x + 0.1, reach - 0.3);
  for (int k = 0; k < first - 1; ++k) EXPECT_FALSE(hit[k].collision) << "step " << k;
  auto pass = run(3.0);
  for (const auto& r : pass) EXPECT_FALSE(r.collision) << "step " << r.step;
  EXPECT_GT(pass.back().pose.x, 14.0);
}

TEST(VehicleSim, SameWorldStartAndActionsGiveBitIdenticalTrajectories) {
  TestWorld tw;
  tw.classes = {make_class("dirt", 0.9, 0.03), make_class("ice", 0.1)};
  tw.class_of = [](double x, double y) { return std::fmod(std::abs(x + y), 6.0) < 3 ? 0 : 1; };
  worldgen::World world = tw.build();
  auto run = [&]() {
    VehicleSim sim(world, VehicleConfig{}, SimConfig{});
    std::vector<StepResult> out;
    for (int episode = 0; episode < 2; ++episode) {
      sim.reset({0, 0, 0.1});
      for (int k = 0; k < 40; ++k) out.push_back(sim.step({std::sin(k * 0.3), 0.9, (k / 7) % 2 == 1}));
    }
    return out;
  };
  auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(0, std::memcmp(&a[k].pose, &b[k].pose, sizeof(Pose))) << "step " << k;
    EXPECT_EQ(a[k].turbulence, b[k].turbulence);
    EXPECT_EQ(a[k].slip, b[k].slip);
  }
  // the second episode after a reset repeats the first exactly
  EXPECT_EQ(0, std::memcmp(&a[0].pose, &a[40].pose, sizeof(Pose)));
}

TEST(VehicleSim, LockedDifferentialResistsTurning) {
  worldgen::World world = TestWorld{}.build();
  auto yaw_after_turn = [&](bool lock) {
    VehicleSim sim(world, VehicleConfig{}, SimConfig{});
    sim.reset({0, 0, 0});
    drive(sim, {0.8, 0.5, lock}, 9);
    return sim.pose().yaw;
  };
  double open = yaw_after_turn(false), locked = yaw_after_turn(true);
  EXPECT_GT(open, 0.2);
  EXPECT_LT(locked, open * 0.9) << "open " << open << " locked " << locked;
}

}  // namespace
}  // namespace tcva::physics
