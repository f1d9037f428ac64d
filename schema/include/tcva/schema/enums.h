#pragma once
// enum config fields: a closed set of choices is a C++ enum whose names are
// declared once, beside it, and found by argument-dependent lookup:
//
//   enum class Drive { rwd, fwd, awd };
//   inline constexpr schema::EnumName<Drive> kDriveNames[] = {{Drive::rwd, "rwd"}, {Drive::fwd, "fwd"}, {Drive::awd, "awd"}};
//   constexpr const auto& enum_names(Drive) { return kDriveNames; }
//
// A visit() then declares the field like any other, `v("drive", drive, "...")`:
// YAML reads and writes the names, an unknown name fails naming the file,
// line, key and every accepted name (with "did you mean"), and `tcva config
// --explain` lists them. Code compares enum values, so a misspelt choice is
// a compile error rather than a branch never taken.
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace tcva::schema {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

template <class E, class = void>
struct is_named_enum : std::false_type {};
template <class E>
struct is_named_enum<E, std::void_t<decltype(enum_names(std::declval<E>()))>> : std::is_enum<E> {};

// the name of an enum value (a value without a name is a bug)
template <class E>
std::string name_of(E e) {
  static_assert(is_named_enum<E>::value, "declare enum_names(E) beside the enum");
  for (const auto& n : enum_names(e))
    if (n.value == e) return n.name;
  throw std::logic_error("an enum value without a name: " + std::to_string(static_cast<long long>(e)));
}

// every name, in declaration order
template <class E>
std::vector<std::string> enum_choices() {
  static_assert(is_named_enum<E>::value, "declare enum_names(E) beside the enum");
  std::vector<std::string> out;
  for (const auto& n : enum_names(E{})) out.emplace_back(n.name);
  return out;
}

// the value of a name; false when no value has it
template <class E>
bool enum_from_name(std::string_view s, E& out) {
  static_assert(is_named_enum<E>::value, "declare enum_names(E) beside the enum");
  for (const auto& n : enum_names(E{}))
    if (s == n.name) {
      out = n.value;
      return true;
    }
  return false;
}

// the value of a name that must exist (a name from code or a test; user input goes through the YAML reader)
template <class E>
E enum_value(std::string_view s) {
  E out{};
  if (!enum_from_name(s, out)) throw std::logic_error("no enum value is named '" + std::string(s) + "'");
  return out;
}

}  // namespace tcva::schema
