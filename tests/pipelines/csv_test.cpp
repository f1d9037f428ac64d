#include "tcva/pipelines/loop/csv.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tcva/schema/errors.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {
namespace {

std::string error_of(const std::string& text) {
  fs::path p = fs::temp_directory_path() / "tcva_actions_test.csv";
  std::ofstream(p) << text;
  try {
    read_actions_csv(p.string(), 6);
  } catch (const schema::ConfigError& e) {
    std::string s = e.what();
    return s.substr(s.find(".csv") + 4);
  }
  return "no error";
}

TEST(ActionsCsv, ReadsColumnsInAnyOrder) {
  fs::path p = fs::temp_directory_path() / "tcva_actions_ok.csv";
  std::ofstream(p) << "lock,t,throttle,steer\n0,0,1,-0.5\n1,0.1666667,0.5,0.25\n\n";
  auto a = read_actions_csv(p.string(), 6);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_DOUBLE_EQ(a[0].steer, -0.5);
  EXPECT_DOUBLE_EQ(a[1].throttle, 0.5);
  EXPECT_TRUE(a[1].lock);
}

// binary data (a picture given by mistake) is named as such, with where it starts
TEST(ActionsCsv, ABinaryFileIsNamedAsNotText) {
  EXPECT_EQ(error_of(std::string("\x00\x01\xff\xfe\x89PNG\r\n", 10)),
            ":1:1: not a text file: byte 1 is 0x00 (expected a CSV with columns t,steer,throttle,lock)");
  EXPECT_EQ(error_of("t,steer,throttle,lock\n0,0,1,0\x01\n"),
            ":2:8: not a text file: byte 30 is 0x01 (expected a CSV with columns t,steer,throttle,lock)");
}

TEST(ActionsCsv, EachMalformedInputIsRejectedWithItsLine) {
  EXPECT_EQ(error_of("t,steer,throttle\n0,0,1\n"), ":1: lock: missing column (expected t,steer,throttle,lock)");
  EXPECT_EQ(error_of("t,steer,throttle,lock,brake\n"), ":1:5: brake: unknown column (expected t,steer,throttle,lock)");
  EXPECT_EQ(error_of("t,steer,throttle,lock\n0,0,1,0\n0.1666667,x,1,0\n"), ":3:2: steer: 'x' is not a number");
  EXPECT_EQ(error_of("t,steer,throttle,lock\n0,0,1.5,0\n"), ":2:3: throttle: 1.5 is outside [-1, 1]");
  EXPECT_EQ(error_of("t,steer,throttle,lock\n0,0,1,2\n"), ":2:4: lock: 2 is not 0 or 1");
  EXPECT_EQ(error_of("t,steer,throttle,lock\n0,0,1\n"), ":2: expected 4 values, found 3");
  EXPECT_EQ(error_of("t,steer,throttle,lock\n0,0,1,0\n0.5,0,1,0\n"),
            ":3:1: t: t = 0.5 but control step 1 starts at 0.166667 s (control_rate 6 Hz)");
  EXPECT_EQ(error_of("t,steer,throttle,lock\n"), ":1: no actions");
  EXPECT_EQ(error_of("t,steer,throttle,lock\n0,nan,1,0\n"), ":2:2: steer: 'nan' is not a number");
}

TEST(TrajectoryCsv, HasOneRowPerStepWithEveryEvent) {
  StepRecord r;
  r.action = {0.5, 1, true};
  r.result.step = 0;
  r.result.terrain = 1;
  r.result.collision = true;
  std::vector<worldgen::TerrainClass> classes(2);
  classes[1].name = "ice";
  std::string csv = trajectory_csv({r, r}, 4, classes);
  std::string header = csv.substr(0, csv.find('\n'));
  for (const char* col : {"step", "t", "x", "yaw", "speed", "terrain", "terrain_name", "turbulence", "turbulence_class",
                          "collision", "stuck", "slip", "out_of_bounds", "flipped", "lock"})
    EXPECT_NE(header.find(col), std::string::npos) << col;
  EXPECT_NE(csv.find(",1,ice,"), std::string::npos) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
}

}  // namespace
}  // namespace tcva::pipelines
