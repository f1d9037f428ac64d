#include "tcva/base/error.h"

#include <gtest/gtest.h>

namespace tcva {
namespace {

// an Error carries its exit code; bad input is the default
TEST(Error, CarriesItsExitCodeWithBadInputByDefault) {
  const Error bad("configs/x.yaml:3:1: vehicle.mas: unknown key");
  EXPECT_EQ(bad.exit_code(), kExitBadInput);
  EXPECT_STREQ(bad.what(), "configs/x.yaml:3:1: vehicle.mas: unknown key");
  const Error diverged("the loss is nan", kExitDiverged);
  EXPECT_EQ(diverged.exit_code(), kExitDiverged);
  try {
    throw diverged;
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "the loss is nan");
  }
}

}  // namespace
}  // namespace tcva
