// json_integer: integers from JSON files are checked, never cast
#include "tcva/base/json_integer.h"

#include <gtest/gtest.h>

namespace tcva {
namespace {

using nlohmann::json;

TEST(JsonInteger, ReadsIntegersThatFit) {
  EXPECT_EQ(json_integer<int>(json(7)), 7);
  EXPECT_EQ(json_integer<int>(json(-3)), -3);
  EXPECT_EQ(json_integer<std::uint64_t>(json(18446744073709551615ull)), 18446744073709551615ull);
  EXPECT_EQ(json_integer<std::int64_t>(json(-9223372036854775807ll - 1)), -9223372036854775807ll - 1);
  EXPECT_EQ(json_integers<int>(json::parse("[1, 2, 3]")), (std::vector<int>{1, 2, 3}));
}

TEST(JsonInteger, AFloatOrAValueOutOfRangeIsATypeErrorNamingIt) {
  // the shard fuzzer's input: a float too large for any integer (a cast would be undefined behaviour)
  for (const char* text : {"1e300", "2.5", "-1e300", "\"7\"", "true", "null"}) {
    try {
      json_integer<std::int64_t>(json::parse(text));
      ADD_FAILURE() << text << " was read as an integer";
    } catch (const json::type_error& e) {
      EXPECT_NE(std::string(e.what()).find(json::parse(text).dump()), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(json_integer<int>(json(std::int64_t{1} << 40)), json::type_error);
  EXPECT_THROW(json_integer<int>(json(std::uint64_t{1} << 63)), json::type_error);
  EXPECT_THROW(json_integer<std::uint64_t>(json(-1)), json::type_error);
  EXPECT_THROW(json_integer<unsigned>(json(std::int64_t{1} << 33)), json::type_error);
  EXPECT_THROW(json_integers<int>(json::parse("[1, 2.5]")), json::type_error);
  EXPECT_THROW(json_integers<int>(json::parse("{\"a\": 1}")), json::type_error);
}

}  // namespace
}  // namespace tcva
