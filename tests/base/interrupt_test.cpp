#include "tcva/base/interrupt.h"

#include <gtest/gtest.h>

#include <csignal>

namespace tcva {
namespace {

// the first signal is a request that the next safe point turns into Interrupted
// (exit 128 + signal); nothing happens before a check
TEST(Interrupt, FirstSignalIsARequestThatTheNextCheckThrows) {
  interrupt::install_handlers();
  interrupt::clear();
  EXPECT_NO_THROW(interrupt::check("nothing"));
  std::raise(SIGTERM);
  EXPECT_EQ(interrupt::requested(), SIGTERM);
  try {
    interrupt::check("epoch 3");
    FAIL() << "check did not throw";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal(), SIGTERM);
    EXPECT_EQ(e.exit_code(), 143);
    EXPECT_STREQ(e.what(), "interrupted by SIGTERM during epoch 3");
  }
  interrupt::clear();
  EXPECT_NO_THROW(interrupt::check("nothing"));
}

// a second signal stops the process at once with 128 + signal
TEST(InterruptDeathTest, SecondSignalExitsAtOnce) {
  EXPECT_EXIT(
      {
        interrupt::install_handlers();
        interrupt::clear();
        std::raise(SIGINT);
        std::raise(SIGINT);
        std::_Exit(0);  // not reached
      },
      ::testing::ExitedWithCode(130), "second signal, stopping at once");
}

}  // namespace
}  // namespace tcva
