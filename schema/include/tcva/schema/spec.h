#pragma once
// what a config field accepts beyond its C++ type: a numeric range, a list of
// string choices, or being required (a closed set of choices is better an
// enum: tcva/schema/enums.h). Every field of every config struct is
// declared once, with its Spec, in the struct's visit() function:
//
//   template <class V> void visit(V& v) {
//     v("mass", mass, "chassis mass [kg]", Spec().min(0.1));
//   }
//
// The same visit() drives YAML loading (YamlReader), dumping (to_yaml) and the
// documentation printed by `tcva config --explain` (explain).
#include <array>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "tcva/schema/enums.h"

namespace tcva::schema {

struct Spec {
  std::optional<double> lo, hi;
  bool lo_open = false, hi_open = false;
  std::vector<std::string> choices;
  bool is_required = false;

  Spec& min(double v) { lo = v; lo_open = false; return *this; }
  Spec& max(double v) { hi = v; hi_open = false; return *this; }
  Spec& above(double v) { lo = v; lo_open = true; return *this; }
  Spec& below(double v) { hi = v; hi_open = true; return *this; }
  Spec& range(double a, double b) { return min(a).max(b); }
  Spec& one_of(std::vector<std::string> c) { choices = std::move(c); return *this; }
  Spec& required() { is_required = true; return *this; }

  // "[0, 1]", "(0, inf)", "one of a|b" or "" when unconstrained
  std::string describe() const;
  // true when v lies inside the range (choices are checked separately)
  bool admits(double v) const;
};

// a visitor that accepts every field; used only to detect visit() members
struct AnyVisitor {
  template <class T>
  void operator()(const char*, T&, const char*, const Spec& = {}) {}
};

template <class T, class = void>
struct is_visitable : std::false_type {};
template <class T>
struct is_visitable<T, std::void_t<decltype(std::declval<T&>().visit(std::declval<AnyVisitor&>()))>>
    : std::true_type {};

template <class T> struct is_vector : std::false_type {};
template <class T, class A> struct is_vector<std::vector<T, A>> : std::true_type {};
// a list of visitable structs
template <class T> struct is_struct_list : std::false_type {};
template <class T, class A> struct is_struct_list<std::vector<T, A>> : is_visitable<T> {};
template <class T> struct is_optional : std::false_type {};
template <class T> struct is_optional<std::optional<T>> : std::true_type {};
template <class T> struct is_array : std::false_type {};
template <class T, std::size_t N> struct is_array<std::array<T, N>> : std::true_type {};

}  // namespace tcva::schema
