#include "tcva/base/files.h"

#include "tcva/base/error.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

namespace fs = std::filesystem;

namespace tcva::files {
namespace {

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("tcva_files_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

TEST(Files, ReadGivesBackWhatWasWritten) {
  const fs::path p = scratch("a/b.txt");
  write_atomic(p.string(), std::string("one\0two", 7));
  EXPECT_EQ(read(p.string()), std::string("one\0two", 7));
  EXPECT_EQ(read_if_exists(p.string()), std::string("one\0two", 7));
}

TEST(Files, AMissingFileIsAnErrorNamingItsPath) {
  const fs::path p = scratch("missing.txt");
  try {
    read(p.string());
    FAIL() << "read of a missing file returned";
  } catch (const Error& e) {
    // a missing input is bad input (exit 2), not a bug (exit 1)
    EXPECT_EQ(e.exit_code(), kExitBadInput);
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_if_exists(p.string()), "");
  // a folder is not a file either
  EXPECT_THROW(read(p.parent_path().string()), Error);
}

TEST(Files, AnUnreadableFileIsAnError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads every file";
  const fs::path p = scratch("locked.txt");
  write_atomic(p.string(), "x");
  fs::permissions(p, fs::perms::none);
  EXPECT_THROW(read(p.string()), Error);
  EXPECT_THROW(read_if_exists(p.string()), Error);
}

// a full disk (/dev/full's folder stands in: nothing can be created there, and
// writes to /dev/full fail with ENOSPC) is an error naming the path and why,
// and an old file under the final name stays whole
TEST(Files, AFailedWriteNamesThePathAndKeepsTheOldFile) {
  const fs::path p = scratch("kept.txt");
  write_atomic(p.string(), "old");
  fs::permissions(p.parent_path(), fs::perms::owner_read | fs::perms::owner_exec);
  bool threw = false;
  try {
    write_atomic(p.string(), "new");
  } catch (const Error& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("cannot write " + p.string()), std::string::npos) << e.what();
    EXPECT_EQ(e.exit_code(), kExitBadInput);
  }
  fs::permissions(p.parent_path(), fs::perms::owner_all);
  if (::geteuid() != 0) EXPECT_TRUE(threw);
  if (threw) EXPECT_EQ(read(p.string()), "old");
  // a folder that cannot be made
  EXPECT_THROW(write_atomic("/dev/full/x/y.txt", "z"), Error);
}

}  // namespace
}  // namespace tcva::files
