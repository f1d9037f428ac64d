#include "tcva/pipelines/drive.h"

#include <gtest/gtest.h>

#include <sstream>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tcva/files/files.h"
#include "tcva/pipelines/stages.h"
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
  c.drive.policy = "scripted";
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
  c.drive.policy = "random";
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
  c.drive.policy = "straight";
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
  c.drive.policy = "planner";
  EXPECT_THROW(drive(c, world, o), std::invalid_argument);  // no --checkpoint
  c.drive.policy = "scripted";
  EXPECT_THROW(drive(c, world, o), std::invalid_argument);  // no --actions
  o.checkpoint = (dir / "nowhere").string();
  c.drive.policy = "planner";
  EXPECT_ANY_THROW(drive(c, world, o));
}

}  // namespace
}  // namespace tcva::pipelines
