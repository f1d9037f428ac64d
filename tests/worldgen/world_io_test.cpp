#include "tcva/worldgen/world_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "support/trail_config.h"
#include "tcva/schema/errors.h"

namespace fs = std::filesystem;

namespace tcva::worldgen {
namespace {

class WorldIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tcva_world_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string load_error(const std::string& dir) {
    try {
      load_world(dir);
    } catch (const schema::ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

TEST_F(WorldIo, SavedWorldLoadsBackBitIdentical) {
  WorldGenConfig wc = testing::small_trail();
  wc.palette.canopy_shape = 2.4;  // a conifer world
  wc.palette.sky_zenith = {0.4, 0.5, 0.6};
  World a = generate(wc, "quick/train");
  save_world(a, (dir_ / "train").string());
  for (const char* f : {"world.yaml", "heightmap.png", "classes.png", "preview.png"}) EXPECT_TRUE(fs::exists(dir_ / "train" / f)) << f;
  World b = load_world((dir_ / "train").string());
  EXPECT_EQ(a.id(), b.id());
  EXPECT_EQ(a.data().base_heights, b.data().base_heights);
  EXPECT_EQ(a.heights(), b.heights());
  EXPECT_EQ(a.data().class_map, b.data().class_map);
  ASSERT_EQ(a.obstacles().size(), b.obstacles().size());
  for (std::size_t k = 0; k < a.obstacles().size(); ++k) {
    EXPECT_EQ(a.obstacles()[k].x, b.obstacles()[k].x);
    EXPECT_EQ(a.obstacles()[k].canopy_radius, b.obstacles()[k].canopy_radius);
  }
  EXPECT_EQ(a.scenery().size(), b.scenery().size());
  EXPECT_EQ(b.data().palette.canopy_shape, 2.4);
  EXPECT_EQ(b.data().palette.sky_zenith, a.data().palette.sky_zenith);
  // and saving the loaded world writes the same bytes
  save_world(b, (dir_ / "again").string());
  auto read = [](const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  for (const char* f : {"world.yaml", "heightmap.png", "classes.png"})
    EXPECT_EQ(read(dir_ / "train" / f), read(dir_ / "again" / f)) << f;
}

TEST_F(WorldIo, ResavingReplacesTheFolderAtomically) {
  World a = generate(testing::small_trail(3), "w");
  World b = generate(testing::small_trail(4), "w");
  save_world(a, (dir_ / "w").string());
  save_world(b, (dir_ / "w").string());
  EXPECT_EQ(load_world((dir_ / "w").string()).heights(), b.heights());
  int entries = 0;
  for (auto& e : fs::directory_iterator(dir_)) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 1) << "no temporary folders left behind";
}

TEST_F(WorldIo, BadWorldFoldersAreRejectedWithTheFileAndTheProblem) {
  World a = generate(testing::small_trail(), "w");
  const std::string w = (dir_ / "w").string();
  EXPECT_NE(load_error((dir_ / "missing").string()).find("not a world folder"), std::string::npos);

  save_world(a, w);
  cv::Mat small(10, 10, CV_8UC1, cv::Scalar(0));
  cv::imwrite(w + "/classes.png", small);
  std::string e = load_error(w);
  EXPECT_NE(e.find("classes.png"), std::string::npos) << e;
  EXPECT_NE(e.find("image is 10x10"), std::string::npos) << e;

  save_world(a, w);
  cv::Mat cls = cv::imread(w + "/classes.png", cv::IMREAD_UNCHANGED);
  cls.at<std::uint8_t>(3, 4) = 7;
  cv::imwrite(w + "/classes.png", cls);
  e = load_error(w);
  EXPECT_NE(e.find("class id 7"), std::string::npos) << e;

  save_world(a, w);
  fs::remove(w + "/heightmap.png");
  EXPECT_NE(load_error(w).find("heightmap.png: missing"), std::string::npos);

  save_world(a, w);
  {
    std::ifstream in(w + "/world.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    text.replace(text.find("generator:"), 10, "generater:");
    std::ofstream out(w + "/world.yaml");
    out << text;
  }
  e = load_error(w);
  EXPECT_NE(e.find("world.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'generator'"), std::string::npos) << e;
}

}  // namespace
}  // namespace tcva::worldgen
