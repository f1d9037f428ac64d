#include "tcva/pipelines/loop/episode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "tcva/pipelines/config.h"
#include "tcva/pipelines/loop/csv.h"
#include "tcva/pipelines/loop/worlds.h"
#include "tcva/pipelines/run/commands.h"
#include "tcva/worldgen/world_io.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {
namespace {

std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// the one rule for how an episode ended: collection, drive and sim all ask episode_end()
TEST(Episode, OneRuleNamesTheEventThatEndedAnEpisode) {
  physics::StepResult r;
  EXPECT_FALSE(episode_end(r));
  r.slip = true;  // not an ending event
  EXPECT_FALSE(episode_end(r));
  r.stuck = true;
  EXPECT_STREQ(dataset::end_name(*episode_end(r)), "stuck");
  r.flipped = true;
  EXPECT_STREQ(dataset::end_name(*episode_end(r)), "flipped");
  r.out_of_bounds = true;
  EXPECT_STREQ(dataset::end_name(*episode_end(r)), "out_of_bounds");
  r.collision = true;
  EXPECT_STREQ(dataset::end_name(*episode_end(r)), "collision");
  // the crashes: the learner keeps their collision label on after the end
  EXPECT_TRUE(dataset::is_crash("collision"));
  EXPECT_TRUE(dataset::is_crash("out_of_bounds"));
  for (const char* other : {"flipped", "stuck", dataset::kTimeLimit, dataset::kBudget, dataset::kGoal})
    EXPECT_FALSE(dataset::is_crash(other)) << other;
}

TEST(Episode, TheLoopWithAScriptedPolicyReproducesDirectStepping) {
  TcvaConfig c = load_config(std::string(TCVA_SOURCE_DIR) + "/tests/pipelines/data/tiny.yaml").config;
  auto worlds = build_worlds(c);
  std::vector<physics::Action> actions;
  for (int k = 0; k < 30; ++k) actions.push_back({std::sin(k * 0.4), 0.8, k % 5 == 0});
  physics::VehicleSim a(worlds[0].world, c.vehicle, c.sim), b(worlds[0].world, c.vehicle, c.sim);
  a.reset({20, 0, 0});
  b.reset({20, 0, 0});
  render::Renderer renderer(worlds[0].world, c.camera, c.render);
  auto looped = run_episode(a, &renderer, scripted(actions), static_cast<int>(actions.size()));
  ASSERT_EQ(looped.size(), actions.size());
  for (std::size_t k = 0; k < actions.size(); ++k) {
    physics::StepResult direct = b.step(actions[k]);
    EXPECT_EQ(0, std::memcmp(&direct.pose, &looped[k].result.pose, sizeof(physics::Pose))) << "step " << k;
    EXPECT_EQ(looped[k].action.steer, actions[k].steer);
  }
}

TEST(Episode, SimWritesTheSameBytesEveryTime) {
  TcvaConfig c = load_config(std::string(TCVA_SOURCE_DIR) + "/tests/pipelines/data/tiny.yaml").config;
  fs::path dir = fs::temp_directory_path() / "tcva_sim_test";
  fs::remove_all(dir);
  write_worlds(c, (dir / "worlds").string());
  {
    std::ofstream f(dir / "actions.csv");
    f << "t,steer,throttle,lock\n";
    for (int k = 0; k < 24; ++k) f << k / 6.0 << "," << 0.6 * std::sin(k * 0.5) << ",1," << (k > 12) << "\n";
  }
  for (const char* run : {"a", "b"}) {
    SimOptions o;
    o.world_dir = (dir / "worlds" / "train").string();
    o.actions_csv = (dir / "actions.csv").string();
    o.out_csv = (dir / run / "traj.csv").string();
    o.frames_dir = (dir / run / "frames").string();
    simulate(c, o);
  }
  std::string a = read(dir / "a" / "traj.csv");
  EXPECT_EQ(a, read(dir / "b" / "traj.csv"));
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 25);
  int frames = 0;
  for (auto& e : fs::directory_iterator(dir / "a" / "frames")) {
    EXPECT_EQ(read(e.path()), read(dir / "b" / "frames" / e.path().filename())) << e.path();
    ++frames;
  }
  EXPECT_EQ(frames, 24);
  fs::remove_all(dir);
}


// bench sim's episodes are collection's: collect.episode_seconds long, not a fixed 30 s
TEST(BenchSim, EpisodesLastCollectEpisodeSeconds) {
  TcvaConfig c = load_config(std::string(TCVA_SOURCE_DIR) + "/tests/pipelines/data/tiny.yaml",
                             {"collect.episode_seconds=1", "sim.control_rate=6"}).config;
  const nlohmann::json j = bench_sim(c, "", 1, 60);
  EXPECT_EQ(j["episode_steps"].get<int>(), 6);
  // two drives of 60 steps in the timed block, each at least ten 6-step episodes
  EXPECT_GE(j["episodes"].get<long>(), 20) << j.dump();
}

}  // namespace
}  // namespace tcva::pipelines
