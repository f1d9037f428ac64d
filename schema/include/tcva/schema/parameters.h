#pragma once
// the numeric fields of a config struct as named, bounded parameters (OMPL's
// ParamSet idea without a second declaration): the struct's visit() already
// names every field and gives its range, so sweeps and tuners get and set
// fields by dotted name with no code of their own.
//
//   CemConfig cem;
//   auto params = schema::numeric_parameters(cem);   // "samples", "init_std", ...
//   schema::set_parameter(cem, "samples", 512);       // rounded, range-checked
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "tcva/base/error.h"
#include "tcva/schema/spec.h"

namespace tcva::schema {

struct Parameter {
  std::string name;  // dotted path inside the struct
  std::string doc;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool integer = false;
  double value = 0;
};

namespace detail {

template <class F>
struct NumericVisitor {
  F f;
  std::string prefix;
  template <class T>
  void operator()(const char* key, T& field, const char* doc, const Spec& spec = {}) {
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if constexpr (std::is_same_v<T, bool>) {
      // flags are not tunable numbers
    } else if constexpr (std::is_arithmetic_v<T>) {
      f(name, field, doc, spec);
    } else if constexpr (is_visitable<T>::value) {
      NumericVisitor<F&> inner{f, name};
      field.visit(inner);
    }
  }
};

template <class T, class F>
void for_each_numeric(T& obj, F&& f) {
  NumericVisitor<F&> v{f, ""};
  obj.visit(v);
}

}  // namespace detail

// every int and floating-point field of obj (nested structs included), with
// the bounds of its Spec and its current value
template <class T>
std::vector<Parameter> numeric_parameters(T& obj) {
  std::vector<Parameter> out;
  detail::for_each_numeric(obj, [&](const std::string& name, auto& field, const char* doc, const Spec& spec) {
    Parameter p;
    p.name = name;
    p.doc = doc;
    if (spec.lo) p.lo = *spec.lo;
    if (spec.hi) p.hi = *spec.hi;
    p.integer = std::is_integral_v<std::decay_t<decltype(field)>>;
    p.value = static_cast<double>(field);
    out.push_back(p);
  });
  return out;
}

inline std::string parameter_names(const std::vector<Parameter>& ps) {
  std::string s;
  for (const auto& p : ps) s += (s.empty() ? "" : ", ") + p.name;
  return s;
}

template <class T>
double get_parameter(T& obj, const std::string& name) {
  double out = 0;
  bool found = false;
  detail::for_each_numeric(obj, [&](const std::string& n, auto& field, const char*, const Spec&) {
    if (n == name) out = static_cast<double>(field), found = true;
  });
  if (!found) throw Error("no numeric parameter '" + name + "' (there are: " + parameter_names(numeric_parameters(obj)) + ")");
  return out;
}

// sets a field by name; integers are rounded to the nearest; a value outside
// the field's Spec throws naming the parameter, the value and the range
template <class T>
void set_parameter(T& obj, const std::string& name, double value) {
  bool found = false;
  detail::for_each_numeric(obj, [&](const std::string& n, auto& field, const char*, const Spec& spec) {
    if (n != name) return;
    found = true;
    using F = std::decay_t<decltype(field)>;
    const double v = std::is_integral_v<F> ? std::round(value) : value;
    if (!std::isfinite(v) || !spec.admits(v))
      throw Error("parameter '" + name + "' = " + std::to_string(value) + " is outside " + spec.describe());
    field = static_cast<F>(v);
  });
  if (!found) throw Error("no numeric parameter '" + name + "' (there are: " + parameter_names(numeric_parameters(obj)) + ")");
}

}  // namespace tcva::schema
