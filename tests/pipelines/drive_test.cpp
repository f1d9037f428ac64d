#include "tcva/pipelines/loop/drive.h"

#include <gtest/gtest.h>

#include <sstream>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tcva/base/error.h"
#include "tcva/base/files.h"
#include "tcva/pipelines/loop/worlds.h"
#include "tcva/pipelines/run/commands.h"
#include "tcva/worldgen/world_io.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {
namespace {

std::string read(const fs::path& p) { return files::read(p.string()); }

struct DriveFixture : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / ("tcva_drive_test_" + std::to_string(::getpid()));
  TcvaConfig c;
  void SetUp() override {
    fs::remove_all(dir);
    c = load_config(std::string(TCVA_SOURCE_DIR) + "/tests/pipelines/data/tiny.yaml").config;
    write_worlds(c, (dir / "worlds").string(), "train");
  }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(DriveFixture, ScriptedDriveReproducesSimOnTheSameActions) {
  {
    std::ofstream f(dir / "actions.csv");
    f << "t,steer,throttle,lock\n";
    for (int k = 0; k < 18; ++k) f << k / 6.0 << "," << 0.3 * std::sin(k * 0.5) << ",0.5," << (k % 4 == 0) << "\n";
  }
  const worldgen::World world = worldgen::load_world((dir / "worlds" / "train").string());
  c.drive.policy = DrivePolicy::scripted;
  c.drive.seeds = {7};
  c.drive.seconds = 10;
  DriveOptions o;
  o.actions_csv = (dir / "actions.csv").string();
  o.out_dir = (dir / "drive").string();
  o.progress = false;
  DriveResult r = drive(c, world, o);
  ASSERT_EQ(r.episodes.size(), 1u);
  EXPECT_EQ(r.episodes[0].end, "time_limit");
  EXPECT_EQ(r.episodes[0].steps, 18);

  SimOptions s;
  s.world_dir = (dir / "worlds" / "train").string();
  s.actions_csv = o.actions_csv;
  s.out_csv = (dir / "sim.csv").string();
  s.start = episode_start(world, 7);
  simulate(c, s);
  const std::string driven = read(dir / "drive" / "episodes" / "000_seed7.csv");
  ASSERT_FALSE(driven.empty());
  EXPECT_EQ(driven, read(dir / "sim.csv"));
  for (const char* f : {"episodes.csv", "steps.csv", "summary.json", "paths.png"}) EXPECT_TRUE(fs::exists(dir / "drive" / f)) << f;
}

TEST_F(DriveFixture, StartsDependOnlyOnTheSeedAndRunsReplayExactly) {
  const worldgen::World world = worldgen::load_world((dir / "worlds" / "train").string());
  c.drive.policy = DrivePolicy::random;
  c.drive.seeds = {3, 11};
  c.drive.seconds = 2;
  c.drive.frame_strips = 1;
  DriveOptions o;
  o.progress = false;
  o.out_dir = (dir / "a").string();
  DriveResult a = drive(c, world, o);
  o.out_dir = (dir / "b").string();
  DriveResult b = drive(c, world, o);
  EXPECT_EQ(read(dir / "a" / "steps.csv"), read(dir / "b" / "steps.csv"));
  EXPECT_EQ(read(dir / "a" / "episodes.csv"), read(dir / "b" / "episodes.csv"));
  EXPECT_TRUE(fs::exists(dir / "a" / "frames_000.png"));
  EXPECT_FALSE(fs::exists(dir / "a" / "frames_001.png"));
  // the start of a seed is the same whatever drives, and differs between seeds
  EXPECT_EQ(a.episodes[0].start.x, episode_start(world, 3).x);
  EXPECT_EQ(a.episodes[1].start.yaw, episode_start(world, 11).yaw);
  EXPECT_NE(a.episodes[0].start.x, a.episodes[1].start.x);
  // metrics are consistent with their definitions
  for (const auto& e : a.episodes) {
    EXPECT_LE(e.percent_completed, 100.0);
    EXPECT_GE(e.offroad_return, 0.0);
    EXPECT_LE(e.offroad_return, 3.0 * e.steps);
  }
  EXPECT_EQ(a.summary["episodes"].get<int>(), 2);
  EXPECT_TRUE(a.summary["offroad_return"].contains("std"));
}

// the straight-ahead reference runs through the same loop: the same starts,
// the wheel held straight at the exploration's throttle
TEST_F(DriveFixture, TheStraightAheadReferenceHoldsTheWheelOnTheSharedStarts) {
  const worldgen::World world = worldgen::load_world((dir / "worlds" / "train").string());
  c.drive.policy = DrivePolicy::straight;
  c.drive.seeds = {3, 11};
  c.drive.seconds = 2;
  DriveOptions o;
  o.progress = false;
  o.out_dir = (dir / "straight").string();
  int episodes = 0;
  o.on_episode = [&](int done, int total) {
    EXPECT_EQ(done, ++episodes);
    EXPECT_EQ(total, 2);
  };
  DriveResult r = drive(c, world, o);
  EXPECT_EQ(episodes, 2);
  EXPECT_EQ(r.episodes[0].start.x, episode_start(world, 3).x);
  EXPECT_EQ(r.episodes[1].start.yaw, episode_start(world, 11).yaw);
  EXPECT_EQ(r.summary["policy"], "straight");
  // steps.csv: episode,seed,step,x,y,yaw,speed,steer,throttle,...
  std::istringstream in(read(dir / "straight" / "steps.csv"));
  std::string line;
  std::getline(in, line);
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) cells.push_back(cell);
    EXPECT_EQ(std::stod(cells[7]), 0.0) << line;
    EXPECT_GT(std::stod(cells[8]), 0.0) << line;
    ++rows;
  }
  EXPECT_GT(rows, 0);
}

// the ground under the driven axles, the lens the lock is judged through:
// split only where an axle's two wheels stand on different friction
TEST(AxleGround, SplitOnlyWhereAnAxlesWheelsStandOnDifferentFriction) {
  std::vector<worldgen::TerrainClass> classes(3);
  classes[0].name = "dirt";
  classes[0].friction = 0.9;
  classes[1].name = "ice";
  classes[1].friction = 0.15;
  classes[2].name = "mud";
  classes[2].friction = 0.9;  // another class of dirt's friction
  EXPECT_EQ(axle_grounds(classes), (std::vector<std::string>{"dirt", "ice", "mud", "split", "mixed", "airborne"}));
  // four driven wheels: front left, front right, rear left, rear right
  auto wheels = [](int fl, int fr, int rl, int rr) {
    std::vector<physics::WheelState> w(4);
    const int on[4] = {fl, fr, rl, rr};
    for (int k = 0; k < 4; ++k) {
      w[k].front = k < 2;
      w[k].left = k % 2 == 0;
      w[k].driven = true;
      w[k].contact = on[k] >= 0;
      w[k].terrain = on[k];
    }
    return w;
  };
  EXPECT_EQ(axle_ground(wheels(0, 0, 0, 0), classes), 0);
  EXPECT_EQ(axle_ground(wheels(1, 1, 1, 1), classes), 1);
  EXPECT_EQ(axle_ground(wheels(0, 1, 0, 0), classes), 3);   // front axle split
  EXPECT_EQ(axle_ground(wheels(0, 0, 1, 0), classes), 3);   // rear axle split
  EXPECT_EQ(axle_ground(wheels(1, 1, 0, 0), classes), 4);   // ice in front, dirt behind: mixed, not split
  EXPECT_EQ(axle_ground(wheels(0, 2, 0, 2), classes), 4);   // two classes of one friction: not split
  EXPECT_EQ(axle_ground(wheels(0, 0, -1, 0), classes), 5);  // a wheel in the air
  // an undriven axle's ground does not count
  auto rear_drive = wheels(0, 1, 1, 1);
  rear_drive[0].driven = rear_drive[1].driven = false;
  EXPECT_EQ(axle_ground(rear_drive, classes), 1);
}

// a drive block's episodes read back with their counts per terrain and per axle ground
TEST(GroundTally, ADrivenEpisodeReadsBackItsCountsAndOlderRecordsReadWithoutTheNewerOnes) {
  DrivenEpisode d;
  d.metrics.by_terrain.reset(2);
  d.metrics.by_ground.reset(5);
  d.metrics.by_terrain.add(1, true, true, 0.25);
  d.metrics.by_terrain.add(1, false, false, 0.5);
  d.metrics.by_ground.add(2, true, false, 0.125);
  const nlohmann::json j = to_json(d);
  const DrivenEpisode back = driven_episode_from_json(j);
  for (const auto* t : {&back.metrics.by_terrain, &back.metrics.by_ground}) {
    const GroundTally& want = t == &back.metrics.by_terrain ? d.metrics.by_terrain : d.metrics.by_ground;
    EXPECT_EQ(t->steps, want.steps);
    EXPECT_EQ(t->locked, want.locked);
    EXPECT_EQ(t->slips, want.slips);
    EXPECT_EQ(t->deficit_locked, want.deficit_locked);
    EXPECT_EQ(t->deficit_open, want.deficit_open);
  }
  EXPECT_EQ(back.metrics.by_terrain.deficit_open, (std::vector<double>{0.0, 0.5}));
  // an episode recorded before the axles' ground and the terrain's deficit were: those read empty
  nlohmann::json old = j;
  for (const char* key : {"steps_by_ground", "locked_by_ground", "slips_by_ground", "deficit_locked_by_ground",
                          "deficit_open_by_ground", "deficit_locked_by_terrain", "deficit_open_by_terrain"})
    old["metrics"].erase(key);
  const DrivenEpisode older = driven_episode_from_json(old);
  EXPECT_EQ(older.metrics.by_terrain.steps, d.metrics.by_terrain.steps);
  EXPECT_EQ(older.metrics.by_ground.kinds(), 0u);
  EXPECT_TRUE(older.metrics.by_terrain.deficit_locked.empty());
  // the terrain's counts are required; counts of different lengths, or a float for a count, are errors
  nlohmann::json bad = j;
  bad["metrics"].erase("steps_by_terrain");
  EXPECT_ANY_THROW(driven_episode_from_json(bad));
  bad = j;
  bad["metrics"]["slips_by_ground"] = {0, 0};
  EXPECT_THROW(driven_episode_from_json(bad), Error);
  bad = j;
  bad["metrics"]["steps_by_terrain"] = {0, 1e300};
  EXPECT_THROW(driven_episode_from_json(bad), nlohmann::json::type_error);
}

// a frame strip warns when the planner's best rollouts all score the same (a
// model that predicts nothing to choose by), and only then
TEST(FrameStrip, WarnsWhenEveryRolloutScoresTheSame) {
  EXPECT_NE(strip_warning({36.0f, 36.0f, 36.0f}).find("every rollout scores the same"), std::string::npos);
  EXPECT_EQ(strip_warning({36.0f, 36.0f, 35.5f}), "");
  EXPECT_EQ(strip_warning({36.0f}), "") << "one rollout is no tie";
  EXPECT_EQ(strip_warning({}), "") << "the references' strips have no rollouts";
}

TEST(EpisodeSeeds, MoreEpisodesThanSeedsAddUnusedSeedsAndNeverRepeatOne) {
  DriveConfig d;
  d.seeds = {3};
  EXPECT_EQ(episode_seeds(d, 3), (std::vector<std::uint64_t>{3, 1, 2}));
  d.seeds = {2, 5, 1};
  EXPECT_EQ(episode_seeds(d, 2), (std::vector<std::uint64_t>{2, 5}));
  EXPECT_EQ(episode_seeds(d, 5), (std::vector<std::uint64_t>{2, 5, 1, 3, 4}));
  d.seeds.clear();
  d.episodes = 4;
  EXPECT_EQ(episode_seeds(d, 2), (std::vector<std::uint64_t>{1, 2}));
}

TEST_F(DriveFixture, MissingInputsAreClearErrors) {
  const worldgen::World world = worldgen::load_world((dir / "worlds" / "train").string());
  DriveOptions o;
  o.progress = false;
  c.drive.policy = DrivePolicy::planner;
  EXPECT_THROW(drive(c, world, o), tcva::Error);  // no --checkpoint
  c.drive.policy = DrivePolicy::scripted;
  EXPECT_THROW(drive(c, world, o), tcva::Error);  // no --actions
  o.checkpoint = (dir / "nowhere").string();
  c.drive.policy = DrivePolicy::planner;
  EXPECT_ANY_THROW(drive(c, world, o));
}

// the hill experiment's premise (issue 12, docs/results/ablations): on the
// shipped train hill with ice of friction 0.15 a driver steering for the goal
// gets clearly further when it locks (always, or by the expert rule) than when
// it never does, and with the ice as grippy as dirt the lock is worth nothing
// (the shipped hill's ice is slicker, 0.05: issue 27 chose it for the learned
// planner, whose steering needs the lock only there)
TEST(IcyHill, TheLockMattersOnIceAndNotOnDirt) {
  TcvaConfig c = load_config(std::string(TCVA_SOURCE_DIR) + "/configs/icy_hill.yaml").config;
  c.worlds.resize(1);  // the train hill
  const worldgen::World hill = with_friction(build_worlds(c).front().world, "ice", 0.15, "icy_hill/train_ice0.15");
  c.drive.policy = DrivePolicy::goal;
  c.drive.episodes = 16;
  DriveOptions o;
  o.progress = false;
  auto route = [&](const worldgen::World& w, DriveLock lock) {
    c.drive.lock = lock;
    return drive(c, w, o).summary["route_percent"]["mean"].get<double>();
  };
  const double never = route(hill, DriveLock::off), always = route(hill, DriveLock::on), expert = route(hill, DriveLock::expert);
  EXPECT_GT(always, never + 8) << "never " << never << " always " << always;
  EXPECT_GT(expert, never + 8) << "never " << never << " expert " << expert;
  const worldgen::World dirt = with_friction(hill, "ice", 0.9, "icy_hill/train_ice0.9");
  const double dirt_never = route(dirt, DriveLock::off), dirt_always = route(dirt, DriveLock::on);
  EXPECT_NEAR(dirt_never, dirt_always, 6.0);
  EXPECT_GT(dirt_never, never + 8) << "ice should cost the never-locking driver";
}

// the friction sweep's world copies differ from the hill in the ice's friction alone (world files compared)
TEST(IcyHill, AFrictionCopyDiffersOnlyInThatClassesFriction) {
  const fs::path dir = fs::temp_directory_path() / ("tcva_friction_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  {
    std::ofstream(dir.string() + ".yaml") << "include: " << TCVA_SOURCE_DIR << "/configs/icy_hill.yaml\n"
                                          << "name: ice_ablation\nexperiment: {friction_sweep: {terrain: ice, values: [0.1]}}\n";
  }
  TcvaConfig c = load_config(dir.string() + ".yaml").config;
  ASSERT_EQ(c.worlds.front().generate->classes.at(1).friction, 0.05);  // from the included hill config
  c.worlds.resize(1);
  const worldgen::World hill = build_worlds(c).front().world;
  worldgen::save_world(hill, (dir / "train").string());
  worldgen::save_world(with_friction(hill, c.experiment.friction_sweep.terrain, c.experiment.friction_sweep.values.at(0), "x/train_ice0.1"),
                       (dir / "train_ice0.1").string());
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir / "train")) {
    const std::string name = e.path().filename().string();
    const std::string a = read(e.path()), b = read(dir / "train_ice0.1" / name);
    ++files;
    if (name != "world.yaml") {
      EXPECT_EQ(a, b) << name;
      continue;
    }
    // world.yaml: the id aside, one line differs, the ice's friction
    std::istringstream sa(a), sb(b);
    std::vector<std::pair<std::string, std::string>> diff;
    for (std::string la, lb; std::getline(sa, la) && std::getline(sb, lb);)
      if (la != lb && la.find("id:") == std::string::npos) diff.push_back({la, lb});
    ASSERT_EQ(diff.size(), 1u);
    EXPECT_NE(diff[0].first.find("friction: 0.05"), std::string::npos) << diff[0].first;
    EXPECT_NE(diff[0].second.find("friction: 0.1"), std::string::npos) << diff[0].second;
  }
  EXPECT_GE(files, 2);
  fs::remove_all(dir);
  fs::remove(dir.string() + ".yaml");
}

}  // namespace
}  // namespace tcva::pipelines
