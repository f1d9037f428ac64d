#include "tcva/pipelines/report/plot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tcva/base/error.h"
#include "tcva/base/interrupt.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {
namespace {

// a `gnuplot` first on PATH that runs `script` instead of the real one
class FakeGnuplot {
 public:
  explicit FakeGnuplot(const std::string& script) : dir_(fs::temp_directory_path() / ("tcva_fake_gnuplot_" + std::to_string(::getpid()))) {
    fs::create_directories(dir_);
    std::ofstream(dir_ / "gnuplot") << "#!/bin/sh\n" << script << "\n";
    fs::permissions(dir_ / "gnuplot", fs::perms::owner_all);
    old_path_ = std::getenv("PATH");
    ::setenv("PATH", (dir_.string() + ":" + old_path_).c_str(), 1);
  }
  ~FakeGnuplot() {
    ::setenv("PATH", old_path_.c_str(), 1);
    fs::remove_all(dir_);
  }
  fs::path dir() const { return dir_; }

 private:
  fs::path dir_;
  std::string old_path_;
};

std::vector<Panel> one_panel() {
  Panel p;
  p.title = "t";
  p.series.push_back({"a", {1, 2}, {0.5, 0.6}, {}, false});
  return {p};
}

// Ctrl-C goes to the whole foreground group, gnuplot included: the figure is
// then unfinished because the run was stopped, and the run says how to go on
// (Interrupted, exit 130), rather than blaming gnuplot (exit 2)
TEST(Plot, AGnuplotStoppedByTheSameCtrlCIsAnInterruptionNotAFailure) {
  interrupt::install_handlers();
  interrupt::clear();
  const std::string pid = std::to_string(::getpid());
  FakeGnuplot fake("kill -INT " + pid + "\nkill -INT $$\nsleep 5\n");
  try {
    plot(one_panel(), (fake.dir() / "figure").string());
    FAIL() << "plot did not throw";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.exit_code(), 130);
    EXPECT_NE(std::string(e.what()).find("plotting"), std::string::npos) << e.what();
  }
  interrupt::clear();
}

// without a stop request a failing gnuplot is an error naming its script
TEST(Plot, AFailingGnuplotIsAnErrorNamingItsScript) {
  interrupt::clear();
  FakeGnuplot fake("echo 'no such terminal' >&2\nexit 1\n");
  const std::string stem = (fake.dir() / "figure").string();
  try {
    plot(one_panel(), stem);
    FAIL() << "plot did not throw";
  } catch (const Interrupted& e) {
    FAIL() << "taken for an interruption: " << e.what();
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 2);
    EXPECT_NE(std::string(e.what()).find(stem + ".gp"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no such terminal"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tcva::pipelines
