#pragma once
// json_integer: an integer read from a JSON file tcva did not write itself in
// this process (a manifest, a checkpoint's state, a drive's episodes). A JSON
// float or an integer outside T's range is a json type_error naming the value;
// nlohmann's own get<int>() casts a float with static_cast, which is undefined
// behaviour when it does not fit (the shard fuzzer found 1e300 in a manifest).
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

namespace tcva {

template <class T>
T json_integer(const nlohmann::json& v) {
  static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>, "json_integer reads integers");
  constexpr auto lo = std::numeric_limits<T>::min();
  constexpr auto hi = std::numeric_limits<T>::max();
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u <= static_cast<std::uint64_t>(hi)) return static_cast<T>(u);
  } else if (v.is_number_integer()) {
    const auto i = v.get<std::int64_t>();
    const bool fits = std::is_signed_v<T> ? (i >= static_cast<std::int64_t>(lo) && i <= static_cast<std::int64_t>(hi))
                                          : (i >= 0 && static_cast<std::uint64_t>(i) <= static_cast<std::uint64_t>(hi));
    if (fits) return static_cast<T>(i);
  }
  throw nlohmann::json::type_error::create(
      302, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + v.dump(), &v);
}

// a JSON array of such integers
template <class T>
std::vector<T> json_integers(const nlohmann::json& v) {
  if (!v.is_array()) throw nlohmann::json::type_error::create(302, "expected an array of integers, got " + v.dump(), &v);
  std::vector<T> out;
  out.reserve(v.size());
  for (const auto& x : v) out.push_back(json_integer<T>(x));
  return out;
}

}  // namespace tcva
