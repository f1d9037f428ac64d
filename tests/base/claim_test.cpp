#include "tcva/base/claim.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "tcva/base/files.h"
#include "tcva/base/interrupt.h"

namespace fs = std::filesystem;

namespace tcva {
namespace {

using namespace std::chrono_literals;

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("tcva_claim_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::size_t files_in(const fs::path& d) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++n;
  return n;
}

// one holder at a time; the file names who holds it; released on destruction
TEST(Claim, OneHolderAtATimeAndTheFileNamesIt) {
  const fs::path d = fresh_dir("one");
  const std::string path = (d / "job.claim").string();
  auto a = Claim::try_take(path, 60s);
  ASSERT_TRUE(a);
  std::optional<ClaimInfo> holder;
  EXPECT_FALSE(Claim::try_take(path, 60s, &holder));
  ASSERT_TRUE(holder);
  EXPECT_EQ(holder->host, host_name());
  EXPECT_EQ(holder->pid, ::getpid());
  EXPECT_EQ(holder->token, a->info().token);
  a.reset();
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(files_in(d), 0u) << "no temporaries are left";
  EXPECT_TRUE(Claim::try_take(path, 60s));
}

// a claim whose holder stopped beating is taken over, once, and said so
TEST(Claim, AStaleClaimIsTakenOver) {
  const fs::path d = fresh_dir("stale");
  const std::string path = (d / "job.claim").string();
  ClaimInfo dead{"elsewhere", 12345, "dead-token", 1000.0};  // a heartbeat in 1970
  files::write_atomic(path, dead.text());
  bool took_over = false;
  auto c = Claim::try_take(path, 60s, nullptr, &took_over);
  ASSERT_TRUE(c);
  EXPECT_TRUE(took_over);
  EXPECT_EQ(Claim::read(path)->token, c->info().token);
  c.reset();
  EXPECT_EQ(files_in(d), 0u);
}

// the holder's heartbeat keeps its claim fresh past the stale time
TEST(Claim, TheHeartbeatKeepsAClaimFresh) {
  const fs::path d = fresh_dir("beat");
  const std::string path = (d / "job.claim").string();
  auto c = Claim::try_take(path, 0.4s);
  ASSERT_TRUE(c);
  const double first = Claim::read(path)->heartbeat;
  std::this_thread::sleep_for(1.2s);
  const auto now = Claim::read(path);
  ASSERT_TRUE(now);
  EXPECT_GT(now->heartbeat, first);
  EXPECT_FALSE(Claim::stale(*now, 0.4s));
  EXPECT_FALSE(Claim::try_take(path, 0.4s)) << "a live claim is not taken over";
  EXPECT_TRUE(c->held());
}

// a holder whose claim was taken over while it stalled learns it at its next
// heartbeat, and asks its work to stop
TEST(Claim, AHolderThatLostItsClaimStopsItsWork) {
  const fs::path d = fresh_dir("lost");
  const std::string path = (d / "job.claim").string();
  interrupt::clear();
  auto c = Claim::try_take(path, 0.4s);
  ASSERT_TRUE(c);
  files::write_atomic(path, ClaimInfo{"other", 1, "other-token", 2e9}.text());
  for (int k = 0; k < 40 && c->held(); ++k) std::this_thread::sleep_for(50ms);
  EXPECT_FALSE(c->held());
  EXPECT_EQ(interrupt::requested(), SIGTERM);
  interrupt::clear();
  c.reset();
  EXPECT_EQ(Claim::read(path)->token, "other-token") << "the new holder's claim stays";
}

// processes racing for one claim: exactly one wins each round
TEST(Claim, RacingProcessesOneWins) {
  const fs::path d = fresh_dir("race");
  for (int round = 0; round < 5; ++round) {
    const std::string path = (d / ("job" + std::to_string(round) + ".claim")).string();
    std::vector<pid_t> kids;
    for (int k = 0; k < 4; ++k) {
      pid_t pid = fork();
      ASSERT_GE(pid, 0);
      if (pid == 0) {
        auto c = Claim::try_take(path, 60s);
        if (c) std::ofstream((d / ("won" + std::to_string(round) + "_" + std::to_string(k))).string()) << "1";
        std::ofstream((d / ("tried" + std::to_string(round) + "_" + std::to_string(k))).string()) << "1";
        // the winner holds (and lives, so that nobody takes it for dead) until every process has tried
        auto tried = [&] {
          int n = 0;
          for (const auto& e : fs::directory_iterator(d)) n += e.path().filename().string().rfind("tried" + std::to_string(round) + "_", 0) == 0;
          return n;
        };
        for (int w = 0; c && w < 1000 && tried() < 4; ++w) std::this_thread::sleep_for(10ms);
        c.release();  // keep the claim file for the count below
        std::_Exit(0);
      }
      kids.push_back(pid);
    }
    for (pid_t p : kids) waitpid(p, nullptr, 0);
    int won = 0;
    for (const auto& e : fs::directory_iterator(d)) won += e.path().filename().string().rfind("won" + std::to_string(round) + "_", 0) == 0;
    EXPECT_EQ(won, 1) << "round " << round;
  }
}

TEST(Claim, ClaimFilesParseBackAndRejectJunk) {
  ClaimInfo c{"h", 7, "t", 123.5};
  auto back = ClaimInfo::parse(c.text());
  ASSERT_TRUE(back);
  EXPECT_EQ(back->host, "h");
  EXPECT_EQ(back->pid, 7);
  EXPECT_EQ(back->token, "t");
  EXPECT_DOUBLE_EQ(back->heartbeat, 123.5);
  EXPECT_FALSE(ClaimInfo::parse("host: h\npid: x\n"));
  EXPECT_FALSE(ClaimInfo::parse(""));
}

}  // namespace
}  // namespace tcva
