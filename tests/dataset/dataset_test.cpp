#include "tcva/dataset/dataset.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace tcva::dataset {
namespace {

Episode make_episode(int T, int seed, bool deficit = true) {
  Episode e;
  e.height = 6;
  e.width = 8;
  for (int t = 0; t < T; ++t) {
    for (int k = 0; k < e.height * e.width * 3; ++k) e.image.push_back(static_cast<std::uint8_t>((k * 7 + t * 13 + seed) % 251));
    e.action.insert(e.action.end(), {0.1f * t, 1.f, static_cast<float>(t % 2)});
    for (int k = 0; k < 6; ++k) {
      e.pose.push_back(static_cast<float>(t + k));
      e.pose_after.push_back(static_cast<float>(t + k + 1));
    }
    e.speed.push_back(2.f);
    e.terrain.push_back(t % 2);
    e.terrain_now.push_back((t + 1) % 2);
    e.scenery_class.push_back(t % 3 - 1);
    e.turbulence.push_back(0.5f * t);
    e.turbulence_class.push_back(t % 3);
    e.collision.push_back(t == T - 1);
    e.stuck.push_back(0);
    e.slip.push_back(t % 4 == 0);
    e.slip_fraction.push_back(0.25f);
    if (deficit) e.traction_deficit.push_back(0.1f * static_cast<float>(t % 3));
    e.out_of_bounds.push_back(0);
    e.flipped.push_back(0);
    e.done.push_back(t == T - 1);
  }
  e.index = seed;
  e.start_x = 1.5;
  e.start_yaw = -0.5;
  e.end_reason = "collision";
  return e;
}

ShardAttributes attrs() {
  ShardAttributes a;
  a.world_id = "test/world";
  a.world_seed = 7;
  a.control_rate = 6;
  a.physics_rate = 120;
  a.camera_K = {4, 0, 4, 0, 4, 3, 0, 0, 1};
  a.camera_T_robot_camera.assign(16, 0.0);
  for (int k = 0; k < 4; ++k) a.camera_T_robot_camera[k * 5] = 1;
  a.image_height = 6;
  a.image_width = 8;
  a.class_names = {"smooth", "rough"};
  a.turbulence_bins = {1.0, 2.0};
  a.config_hash = "abc";
  a.tcva_version = "test";
  a.git_commit = "none";
  return a;
}

class DatasetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tcva_dataset_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // two shards of two episodes each, sidecars and manifest as collect writes them
  void write_dataset(const fs::path& dir, bool nan = false, bool deficit = true) {
    for (int s = 0; s < 2; ++s) {
      ShardAttributes a = attrs();
      a.shard_index = s;
      a.shard_count = 2;
      ShardWriter w((dir / ("shard_0000" + std::to_string(s) + ".h5")).string(), a, 1);
      w.add(make_episode(5, s * 10, deficit));
      Episode e = make_episode(3, s * 10 + 1, deficit);
      if (nan && s == 1) e.turbulence[1] = std::nanf("");
      w.add(e);
      write_sidecar(dir.string(), w.finish(), "abc");
    }
    Manifest m = scan_manifest(dir.string());
    m.expected_shards = 2;
    write_manifest(dir.string(), m);
  }
  std::string open_error(const fs::path& dir, ReadOptions o = {}) {
    try {
      Dataset::open(dir.string(), o);
    } catch (const DatasetError& e) {
      EXPECT_EQ(e.exit_code(), kExitBadInput);
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

TEST_F(DatasetTest, RoundTripsEveryArrayAndAttribute) {
  write_dataset(dir_);
  Dataset d = Dataset::open(dir_.string());
  ASSERT_EQ(d.shards().size(), 2u);
  EXPECT_EQ(d.samples(), 16);
  EXPECT_EQ(d.episodes(), 4);
  const ShardAttributes& a = d.shards()[1].attributes;
  EXPECT_EQ(a.world_id, "test/world");
  EXPECT_EQ(a.shard_index, 1);
  EXPECT_EQ(a.class_names, (std::vector<std::string>{"smooth", "rough"}));
  EXPECT_EQ(a.camera_K, attrs().camera_K);
  EXPECT_EQ(a.turbulence_bins, attrs().turbulence_bins);
  Episode want = make_episode(3, 11), got = d.read_episode(1, 1);
  EXPECT_EQ(got.image, want.image);
  EXPECT_EQ(got.action, want.action);
  EXPECT_EQ(got.pose_after, want.pose_after);
  EXPECT_EQ(got.terrain_now, want.terrain_now);
  EXPECT_EQ(got.collision, want.collision);
  EXPECT_EQ(got.done, want.done);
  EXPECT_EQ(got.traction_deficit, want.traction_deficit);
  EXPECT_EQ(got.end_reason, "collision");
  EXPECT_DOUBLE_EQ(got.start_yaw, -0.5);
  EXPECT_TRUE(d.read_episode(0, 0, false).image.empty());
}

// shards written before the traction deficit was recorded still read, with the
// array empty; one of the wrong length is refused before anything is written
TEST_F(DatasetTest, TheTractionDeficitIsOptionalOnReadingAndCheckedOnWriting) {
  write_dataset(dir_, false, false);
  Dataset d = Dataset::open(dir_.string());
  const Episode e = d.read_episode(1, 1);
  EXPECT_EQ(e.steps(), 3);
  EXPECT_TRUE(e.traction_deficit.empty());
  EXPECT_EQ(e.slip_fraction.size(), 3u);
  Episode bad = make_episode(3, 0);
  bad.traction_deficit.pop_back();
  ShardWriter w((dir_ / "other.h5").string(), attrs(), 1);
  try {
    w.add(bad);
    ADD_FAILURE() << "a 2-value deficit for 3 steps was written";
  } catch (const std::exception& x) {
    EXPECT_NE(std::string(x.what()).find("episode array 'traction_deficit' has 2 values for 3 steps"), std::string::npos) << x.what();
  }
}

TEST_F(DatasetTest, SameEpisodesGiveTheSameBytes) {
  write_dataset(dir_ / "a");
  write_dataset(dir_ / "b");
  for (const char* f : {"shard_00000.h5", "shard_00001.h5", "manifest.json"}) {
    std::ifstream a(dir_ / "a" / f, std::ios::binary), b(dir_ / "b" / f, std::ios::binary);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), std::string(std::istreambuf_iterator<char>(b), {})) << f;
  }
}

TEST_F(DatasetTest, AnUnfinishedWriterLeavesNoFile) {
  {
    ShardWriter w((dir_ / "shard_00000.h5").string(), attrs(), 1);
    w.add(make_episode(2, 0));
    EXPECT_TRUE(fs::exists(w.temp_path()));
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

// collect's output folder (one dataset per world) given for one dataset: the
// error names the world datasets inside instead of asking for a collect
TEST_F(DatasetTest, AFolderOfWorldDatasetsNamesTheWorldsInside) {
  fs::create_directories(dir_ / "train");
  write_dataset(dir_ / "train");
  fs::create_directories(dir_ / "test");
  fs::copy_file(dir_ / "train" / "manifest.json", dir_ / "test" / "manifest.json");
  const std::string e = open_error(dir_);
  EXPECT_NE(e.find("a folder of world datasets (test, train), not one dataset: give one of them, e.g. " + (dir_ / "test").string()),
            std::string::npos)
      << e;
  EXPECT_EQ(e.find("tcva collect"), std::string::npos) << e;
}

TEST_F(DatasetTest, EachMalformedInputIsRejectedNamingTheShard) {
  write_dataset(dir_);
  const std::string s1 = (dir_ / "shard_00001.h5").string();
  // truncated
  fs::copy_file(s1, dir_ / "keep.h5");
  fs::resize_file(s1, fs::file_size(s1) - 100);
  std::string e = open_error(dir_);
  EXPECT_NE(e.find("shard_00001.h5: is "), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
  // same size, one byte changed
  fs::copy_file(dir_ / "keep.h5", s1, fs::copy_options::overwrite_existing);
  {
    std::fstream f(s1, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(s1) / 2));
    char c = 0;
    f.read(&c, 1);
    f.seekp(-1, std::ios::cur);
    c = static_cast<char>(c ^ 0x5a);
    f.write(&c, 1);
  }
  e = open_error(dir_);
  EXPECT_NE(e.find("shard_00001.h5: SHA-256 does not match manifest.json"), std::string::npos) << e;
  // with --skip-bad the shard is left out, loudly
  ReadOptions skip;
  skip.skip_bad = true;
  Dataset d = Dataset::open(dir_.string(), skip);
  EXPECT_EQ(d.shards().size(), 1u);
  ASSERT_EQ(d.warnings().size(), 1u);
  EXPECT_NE(d.warnings()[0].find("left out"), std::string::npos);
  // a missing attribute (the checksum is refreshed so that only the attribute is wrong)
  fs::copy_file(dir_ / "keep.h5", s1, fs::copy_options::overwrite_existing);
  {
    hid_t f = H5Fopen(s1.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    H5Adelete(f, "camera_K");
    H5Fclose(f);
  }
  write_sidecar(dir_.string(), ShardRecord{"shard_00001.h5", 2, 8, static_cast<std::int64_t>(fs::file_size(s1)), sha256_file(s1)}, "abc");
  Manifest m = scan_manifest(dir_.string());
  m.expected_shards = 2;
  write_manifest(dir_.string(), m);
  e = open_error(dir_);
  EXPECT_NE(e.find("shard_00001.h5: missing attribute 'camera_K'"), std::string::npos) << e;
  // a NaN in a label
  fs::remove_all(dir_ / "nan");
  fs::create_directories(dir_ / "nan");
  write_dataset(dir_ / "nan", true);
  e = open_error(dir_ / "nan");
  EXPECT_NE(e.find("shard_00001.h5:episode_00001: non-finite value in 'turbulence' at index 1"), std::string::npos) << e;
  // no manifest; and a manifest expecting more shards than there are
  fs::remove(dir_ / "nan" / "manifest.json");
  EXPECT_NE(open_error(dir_ / "nan").find("manifest.json: missing: not a complete dataset"), std::string::npos);
  fs::create_directories(dir_ / "part");
  write_dataset(dir_ / "part");
  m = read_manifest((dir_ / "part").string());
  m.expected_shards = 3;
  write_manifest((dir_ / "part").string(), m);
  EXPECT_NE(open_error(dir_ / "part").find("incomplete: 2 of 3 shards"), std::string::npos);
}

}  // namespace
}  // namespace tcva::dataset
