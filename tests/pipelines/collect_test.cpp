#include "tcva/pipelines/loop/collect.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "tcva/base/error.h"
#include "tcva/dataset/dataset.h"
#include "tcva/pipelines/config.h"
#include "tcva/pipelines/loop/worlds.h"
#include "tcva/schema/errors.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {
namespace {

const std::string kTiny = std::string(TCVA_SOURCE_DIR) + "/tests/pipelines/data/tiny.yaml";

std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// every file of a dataset folder tree but the progress-free ones, by name
std::map<std::string, std::string> files(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) out[fs::relative(e.path(), root).string()] = read(e.path());
  return out;
}

class Collect : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tcva_collect_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    config_ = load_config(kTiny).config;
    worlds_ = build_worlds(config_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  CollectResult run(const fs::path& out, int workers = 1, int i = 0, int n = 1) {
    CollectOptions o;
    o.out_dir = out.string();
    o.workers = workers;
    o.shard_index = i;
    o.shard_count = n;
    o.progress = false;
    return collect(config_, worlds_, o);
  }
  fs::path dir_;
  TcvaConfig config_;
  std::vector<NamedWorld> worlds_;
};

TEST_F(Collect, LabelsAgreeWithTheWorld) {
  run(dir_);
  for (const auto& w : worlds_) {
    dataset::Dataset d = dataset::Dataset::open((dir_ / w.name).string());
    EXPECT_EQ(d.samples(), config_.collect.samples);
    const double dt = 1.0 / config_.sim.control_rate;
    int checked = 0, moved = 0;
    for (std::size_t s = 0; s < d.shards().size(); ++s)
      for (std::size_t e = 0; e < d.shards()[s].episode_names.size(); ++e) {
        dataset::Episode ep = d.read_episode(s, e);
        const std::size_t frame = static_cast<std::size_t>(ep.height) * ep.width * 3;
        for (int t = 0; t < ep.steps(); ++t) {
          const float* p = &ep.pose[t * 6];
          const float* q = &ep.pose_after[t * 6];
          EXPECT_EQ(ep.terrain_now[t], w.world.class_at(p[0], p[1]));
          EXPECT_EQ(ep.terrain[t], w.world.class_at(q[0], q[1]));
          if (t > 0) {
            // the pose at a step's start is the previous step's end
            EXPECT_FLOAT_EQ(p[0], ep.pose_after[(t - 1) * 6]);
            // distance covered agrees with speed x dt (speed at the two ends of the step)
            double dist = std::hypot(q[0] - p[0], q[1] - p[1]);
            double v = 0.5 * (std::abs(ep.speed[t - 1]) + std::abs(ep.speed[t]));
            EXPECT_NEAR(dist, v * dt, 0.1 + 0.15 * v * dt) << "episode " << e << " step " << t;
            // the image changes when the pose does
            if (std::hypot(p[0] - ep.pose[(t - 1) * 6], p[1] - ep.pose[(t - 1) * 6 + 1]) > 0.3) {
              EXPECT_NE(0, std::memcmp(&ep.image[t * frame], &ep.image[(t - 1) * frame], frame));
              ++moved;
            }
          }
          ++checked;
        }
        // the lock label of every step, a share of the driven axles' demand
        ASSERT_EQ(ep.traction_deficit.size(), static_cast<std::size_t>(ep.steps()));
        for (float d : ep.traction_deficit) EXPECT_TRUE(d >= 0 && d <= 1) << d;
        // only the last step of an episode may be marked done
        for (int t = 0; t + 1 < ep.steps(); ++t) EXPECT_EQ(ep.done[t], 0);
      }
    EXPECT_EQ(checked, config_.collect.samples);
    EXPECT_GT(moved, checked / 2);
  }
  // the scenery announces the terrain in the training world and contradicts it in its swapped twin
  auto agreement = [&](const std::string& world) {
    dataset::Dataset d = dataset::Dataset::open((dir_ / world).string());
    double same = 0, n = 0;
    for (std::size_t s = 0; s < d.shards().size(); ++s)
      for (std::size_t e = 0; e < d.shards()[s].episode_names.size(); ++e) {
        dataset::Episode ep = d.read_episode(s, e, false);
        for (int t = 0; t < ep.steps(); ++t)
          if (ep.scenery_class[t] >= 0) {
            same += ep.scenery_class[t] == ep.terrain_now[t];
            n += 1;
          }
      }
    EXPECT_GT(n, 30) << world;
    return same / std::max(1.0, n);
  };
  // (the tiny world's 20 m sections put the other section's scenery within reach near the border)
  const double train = agreement("train"), test = agreement("test");
  EXPECT_GT(train, 0.9);
  EXPECT_LT(test, 0.3);
}

// Pearson's chi-square (1 degree of freedom) of a 2 x 2 table n[a][b]
double chi_square(const double n[2][2]) {
  const double total = n[0][0] + n[0][1] + n[1][0] + n[1][1];
  double x = 0;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const double expect = (n[a][0] + n[a][1]) * (n[0][b] + n[1][b]) / total;
      x += (n[a][b] - expect) * (n[a][b] - expect) / expect;
    }
  return x;
}

// the lock networks' own data (lock_data): the lock at a step is independent
// of whether the buggy slipped at the step before, where the steering data's
// expert lock follows the slip. On small dirt-and-ice patches, so that slips
// and grip both occur; 10.83 is chi-square's 0.1 % point
TEST(CollectLockData, TheLockIsIndependentOfThePreviousSlipUnlikeTheExperts) {
  const fs::path dir = fs::temp_directory_path() / "tcva_collect_lock_data";
  fs::remove_all(dir);
  const TcvaConfig c = load_config(std::string(TCVA_SOURCE_DIR) + "/tests/pipelines/data/tiny_ice.yaml").config;
  const std::vector<NamedWorld> worlds = build_worlds(c);
  // table[slip at t-1][lock at t] over every step after an episode's first
  auto table = [&](const TcvaConfig& config, const std::string& name, double n[2][2]) {
    CollectOptions o;
    o.out_dir = (dir / name).string();
    o.progress = false;
    collect(config, worlds, o);
    n[0][0] = n[0][1] = n[1][0] = n[1][1] = 0;
    dataset::Dataset d = dataset::Dataset::open((dir / name / "train").string());
    for (std::size_t s = 0; s < d.shards().size(); ++s)
      for (std::size_t e = 0; e < d.shards()[s].episode_names.size(); ++e) {
        const dataset::Episode ep = d.read_episode(s, e, false);
        for (int t = 1; t < ep.steps(); ++t) n[ep.slip[t - 1]][ep.action[t * 3 + 2] > 0.5f] += 1;
      }
  };
  double lock[2][2], expert[2][2];
  table(lock_data_collect(c), "lock", lock);
  table(c, "expert", expert);
  fs::remove_all(dir);
  // both kinds of step occur often enough for the test to see a dependence
  ASSERT_GE(lock[0][0] + lock[0][1], 50);
  ASSERT_GE(lock[1][0] + lock[1][1], 50);
  ASSERT_GE(expert[1][0] + expert[1][1], 50);
  EXPECT_LT(chi_square(lock), 10.83) << "P(lock | slip) " << lock[1][1] / (lock[1][0] + lock[1][1]) << ", P(lock | grip) "
                                     << lock[0][1] / (lock[0][0] + lock[0][1]);
  EXPECT_GT(chi_square(expert), 10.83);
  // a fair coin: about half the steps locked
  const double share = (lock[0][1] + lock[1][1]) / (lock[0][0] + lock[0][1] + lock[1][0] + lock[1][1]);
  EXPECT_NEAR(share, 0.5, 0.08);
}

TEST_F(Collect, RunsAreByteIdenticalAndShardJobsMergeIntoTheSameDataset) {
  run(dir_ / "one", 1);
  run(dir_ / "two", 2);
  auto one = files(dir_ / "one");
  EXPECT_EQ(one, files(dir_ / "two")) << "the number of workers must not change a byte";
  EXPECT_EQ(one.count("train/manifest.json"), 1u);
  EXPECT_EQ(one.count("test/shard_00002.h5"), 1u);
  // two cluster jobs writing into one folder
  CollectResult a = run(dir_ / "split", 1, 0, 2);
  CollectResult b = run(dir_ / "split", 1, 1, 2);
  EXPECT_GT(a.shards_written, 0);
  EXPECT_GT(b.shards_written, 0);
  EXPECT_EQ(files(dir_ / "split"), one);
  // a finished dataset is not redone
  CollectResult again = run(dir_ / "one", 2);
  EXPECT_EQ(again.shards_written, 0);
  EXPECT_EQ(again.shards_skipped, 6);
  EXPECT_EQ(files(dir_ / "one"), one);
}

// a matched ablation is another run of the same worlds: under another run name
// it draws the same samples (the world ids differ, the images and labels do not)
TEST_F(Collect, AnotherRunOfTheSameWorldsDrawsTheSameSamples) {
  run(dir_ / "base");
  TcvaConfig renamed = config_;
  renamed.name = config_.name + "_ablation";
  const std::vector<NamedWorld> worlds = build_worlds(renamed);
  ASSERT_NE(worlds.front().world.id(), worlds_.front().world.id());
  CollectOptions o;
  o.out_dir = (dir_ / "ablation").string();
  o.progress = false;
  collect(renamed, worlds, o);
  const dataset::Dataset a = dataset::Dataset::open((dir_ / "base" / "train").string());
  const dataset::Dataset b = dataset::Dataset::open((dir_ / "ablation" / "train").string());
  ASSERT_EQ(a.samples(), b.samples());
  const dataset::Episode ea = a.read_episode(0, 0), eb = b.read_episode(0, 0);
  EXPECT_EQ(ea.image, eb.image);
  EXPECT_EQ(ea.action, eb.action);
  EXPECT_EQ(ea.pose, eb.pose);
}

TEST_F(Collect, RefusesToMixShardsOfAnotherConfig) {
  run(dir_);
  config_.collect.exploration.throttle.value = 0.5;
  try {
    run(dir_);
    FAIL() << "expected an error";
  } catch (const tcva::Error& e) {
    EXPECT_NE(std::string(e.what()).find("belongs to another config"), std::string::npos) << e.what();
  }
}

// a complete shard damaged since it was made is made again by the same
// collect, byte for byte, and counted: truncated (its size is always checked),
// missing, or with a byte changed (its SHA-256, with verify)
TEST_F(Collect, ADamagedShardIsMadeAgainByRerunningCollect) {
  run(dir_ / "a");
  const auto made = files(dir_ / "a");
  const fs::path shard = dir_ / "a" / "train" / "shard_00000.h5";
  const std::string good = read(shard);
  std::ofstream(shard, std::ios::binary | std::ios::trunc) << good.substr(0, good.size() / 2);
  EXPECT_TRUE(damaged_shards((dir_ / "a" / "train").string(), 0, 0));
  CollectResult r = run(dir_ / "a");
  EXPECT_EQ(r.shards_repaired, 1);
  EXPECT_EQ(r.shards_written, 1);
  EXPECT_FALSE(damaged_shards((dir_ / "a" / "train").string(), 0, 0));
  EXPECT_EQ(files(dir_ / "a"), made);
  fs::remove(shard);
  EXPECT_EQ(run(dir_ / "a").shards_repaired, 1);
  EXPECT_EQ(files(dir_ / "a"), made);
  // the same size, one byte changed: found by --verify only
  std::string flipped = good;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x5a);
  std::ofstream(shard, std::ios::binary | std::ios::trunc) << flipped;
  EXPECT_EQ(run(dir_ / "a").shards_repaired, 0);
  CollectOptions o;
  o.out_dir = (dir_ / "a").string();
  o.workers = 1;
  o.progress = false;
  o.verify = true;
  EXPECT_EQ(collect(config_, worlds_, o).shards_repaired, 1);
  EXPECT_EQ(files(dir_ / "a"), made);
}

TEST(CollectCli, ShardSpecsAreChecked) {
  EXPECT_EQ(parse_shard_spec("1/4"), std::make_pair(1, 4));
  EXPECT_THROW(parse_shard_spec("4/4"), schema::ConfigError);
  EXPECT_THROW(parse_shard_spec("1-4"), schema::ConfigError);
  EXPECT_THROW(parse_shard_spec("a/b"), schema::ConfigError);
}

// SIGKILL mid-shard, then run again: the dataset equals an uninterrupted one
TEST_F(Collect, KillAndResumeEndsWithTheUninterruptedDataset) {
  const std::string big = "--set collect.samples=150 --set collect.shard_samples=30";
  auto start = [&](const fs::path& out) {
    pid_t pid = fork();
    if (pid == 0) {
      std::string cmd = std::string("exec ") + TCVA_BINARY + " collect " + kTiny + " --out " + out.string() + " --workers 1 " + big +
                        " > /dev/null 2>&1";
      execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    return pid;
  };
  auto wait_ok = [](pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
  };
  ASSERT_TRUE(wait_ok(start(dir_ / "clean")));
  const fs::path out = dir_ / "killed";
  pid_t pid = start(out);
  // wait until one shard is complete and the next one is half written
  bool mid_shard = false;
  for (int k = 0; k < 600 && !mid_shard; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!fs::exists(out / "train" / "shard_00000.json") || !fs::exists(out / "train")) continue;
    for (const auto& e : fs::directory_iterator(out / "train"))
      if (e.path().filename().string().find(".h5.tmp-") != std::string::npos) mid_shard = true;
  }
  ASSERT_TRUE(mid_shard) << "collect finished before it could be interrupted";
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the worker dies with its parent
  EXPECT_FALSE(fs::exists(out / "train" / "manifest.json")) << "no manifest before the dataset is complete";
  ASSERT_TRUE(wait_ok(start(out)));
  EXPECT_EQ(files(out), files(dir_ / "clean"));
  dataset::Dataset d = dataset::Dataset::open((out / "train").string());
  EXPECT_EQ(d.samples(), 150);
}

}  // namespace
}  // namespace tcva::pipelines
