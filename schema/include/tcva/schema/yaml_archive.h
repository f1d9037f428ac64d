#pragma once
// YAML <-> config structs through their visit() functions.
//
//   Config c = schema::load_file<Config>("configs/x.yaml", {"vehicle.mass=12"});
//   std::string text = schema::to_yaml_string(c);
//   for (auto& row : schema::explain(Config{})) ...
//
// Loading is strict: an unknown key (with the nearest valid one suggested), a
// wrong type, a value outside its Spec or a missing required key throws
// ConfigError naming the file, line, column and dotted key. Keys absent from
// the YAML keep the struct's defaults.
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tcva/schema/errors.h"
#include "tcva/schema/spec.h"

namespace tcva::schema {

// scalar conversions (defined in yaml_archive.cpp); throw ConfigError
void read_scalar(const YAML::Node& n, bool& v, const std::string& file, const std::string& key);
void read_scalar(const YAML::Node& n, int& v, const std::string& file, const std::string& key);
void read_scalar(const YAML::Node& n, std::int64_t& v, const std::string& file, const std::string& key);
void read_scalar(const YAML::Node& n, std::uint64_t& v, const std::string& file, const std::string& key);
void read_scalar(const YAML::Node& n, double& v, const std::string& file, const std::string& key);
void read_scalar(const YAML::Node& n, std::string& v, const std::string& file, const std::string& key);

[[noreturn]] void fail_at(const YAML::Node& n, const std::string& file, const std::string& key,
                          const std::string& what);
void check_spec(const YAML::Node& n, double v, const Spec& spec, const std::string& file,
                const std::string& key);
void check_spec(const YAML::Node& n, const std::string& v, const Spec& spec, const std::string& file,
                const std::string& key);

// parse a YAML file; a syntax error becomes a ConfigError with its line
YAML::Node parse_file(const std::string& path);
YAML::Node parse_string(const std::string& text, const std::string& source);

// applies "a.b.2.c=value" (value parsed as YAML) to a tree; sequences take numeric indices
void apply_override(YAML::Node& root, const std::string& assignment);

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  // reads a whole visitable struct from a mapping node
  template <class T>
  void read_struct(const YAML::Node& node, T& obj, const std::string& path) {
    if (!node.IsMap()) fail_at(node, file_, path.empty() ? "<root>" : path, "expected a mapping");
    // frames live on a stack: assigning a YAML::Node would overwrite the node it refers to
    stack_.push_back(Frame{node, path, {}});
    obj.visit(*this);
    // every key must have been visited
    const std::set<std::string> visited = std::move(stack_.back().visited);
    stack_.pop_back();
    std::vector<std::string> known(visited.begin(), visited.end());
    for (auto it = node.begin(); it != node.end(); ++it) {
      std::string k = it->first.as<std::string>();
      if (!visited.count(k)) {
        std::string hint = nearest(k, known);
        fail_at(it->first, file_, join(path, k),
                hint.empty() ? "unknown key" : "unknown key (did you mean '" + hint + "'?)");
      }
    }
  }

  template <class T>
  void operator()(const char* name, T& value, const char* /*doc*/, const Spec& spec = {}) {
    Frame& frame = stack_.back();
    frame.visited.insert(name);
    std::string key = join(frame.path, name);
    const YAML::Node& parent = frame.node;
    const YAML::Node child = parent[name];
    if (!child.IsDefined() || child.IsNull()) {
      if (spec.is_required) fail_at(parent, file_, key, "missing required key");
      return;
    }
    read_value(child, value, key, spec);
  }

  const std::string& file() const { return file_; }

 private:
  struct Frame {
    YAML::Node node;
    std::string path;
    std::set<std::string> visited;
  };

  static std::string join(const std::string& path, const std::string& name) {
    return path.empty() ? name : path + "." + name;
  }

  template <class T>
  void read_value(const YAML::Node& n, T& value, const std::string& key, const Spec& spec) {
    if constexpr (is_visitable<T>::value) {
      read_struct(n, value, key);
    } else if constexpr (is_optional<T>::value) {
      typename T::value_type inner{};
      if (value) inner = *value;
      read_value(n, inner, key, spec);
      value = std::move(inner);
    } else if constexpr (is_vector<T>::value) {
      if (!n.IsSequence()) fail_at(n, file_, key, "expected a list");
      T out;
      for (std::size_t i = 0; i < n.size(); ++i) {
        typename T::value_type item{};
        read_value(n[i], item, key + "[" + std::to_string(i) + "]", spec);
        out.push_back(std::move(item));
      }
      value = std::move(out);
    } else if constexpr (is_array<T>::value) {
      if (!n.IsSequence() || n.size() != value.size())
        fail_at(n, file_, key, "expected a list of " + std::to_string(value.size()) + " values");
      for (std::size_t i = 0; i < value.size(); ++i)
        read_value(n[i], value[i], key + "[" + std::to_string(i) + "]", spec);
    } else if constexpr (is_named_enum<T>::value) {
      std::string name;
      read_scalar(n, name, file_, key);
      Spec named = spec;
      named.choices = enum_choices<T>();
      check_spec(n, name, named, file_, key);
      enum_from_name(name, value);
    } else {
      read_scalar(n, value, file_, key);
      if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
        check_spec(n, static_cast<double>(value), spec, file_, key);
      } else if constexpr (std::is_same_v<T, std::string>) {
        check_spec(n, value, spec, file_, key);
      }
    }
  }

  std::string file_;
  std::vector<Frame> stack_;
};

// loads a struct from a YAML tree (after overrides have been applied)
template <class T>
T load_node(const YAML::Node& root, const std::string& file) {
  T obj{};
  YamlReader r(file);
  r.read_struct(root, obj, "");
  return obj;
}

// loads a struct from a YAML file with "key=value" overrides applied first
template <class T>
T load_file(const std::string& path, const std::vector<std::string>& overrides = {}) {
  YAML::Node root = parse_file(path);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  for (const auto& o : overrides) apply_override(root, o);
  return load_node<T>(root, path);
}

// ---- dumping ----
class YamlWriter {
 public:
  template <class T>
  void operator()(const char* name, const T& value, const char*, const Spec& = {}) {
    node_[name] = encode(value);
  }
  template <class T>
  static YAML::Node encode(const T& value) {
    if constexpr (is_visitable<T>::value) {
      YamlWriter w;
      const_cast<T&>(value).visit(w);
      return w.node_;
    } else if constexpr (is_optional<T>::value) {
      return value ? encode(*value) : YAML::Node(YAML::NodeType::Null);
    } else if constexpr (is_vector<T>::value || is_array<T>::value) {
      YAML::Node seq(YAML::NodeType::Sequence);
      for (const auto& item : value) seq.push_back(encode(item));
      // lists of numbers and strings on one line
      if constexpr (!is_visitable<typename T::value_type>::value) seq.SetStyle(YAML::EmitterStyle::Flow);
      return seq;
    } else if constexpr (is_named_enum<T>::value) {
      return YAML::Node(name_of(value));
    } else if constexpr (std::is_floating_point_v<T>) {
      return YAML::Node(shortest(static_cast<double>(value)));
    } else {
      return YAML::Node(value);
    }
  }
  // shortest text that reads back as the same double
  static std::string shortest(double v);
  YAML::Node node_{YAML::NodeType::Map};
};

template <class T>
YAML::Node to_yaml(const T& obj) {
  return YamlWriter::encode(obj);
}
// block-style YAML text, deterministic (keys in declaration order, fixed float format)
std::string emit(const YAML::Node& node);
template <class T>
std::string to_yaml_string(const T& obj) {
  return emit(to_yaml(obj));
}

// ---- documentation ----
struct FieldDoc {
  std::string key;       // dotted path; list items as key[]
  std::string type;      // bool, int, number, string, list of ..., ...
  std::string value;     // default (or current) value as YAML flow text
  std::string accepts;   // Spec::describe()
  std::string doc;
};

// std::optional of a section (worlds[].generate)
template <class T> struct is_optional_section : std::false_type {};
template <class T> struct is_optional_section<std::optional<T>> : is_visitable<T> {};

class Explainer {
 public:
  template <class T>
  void operator()(const char* name, T& value, const char* doc, const Spec& spec = {}) {
    std::string key = prefix_.empty() ? name : prefix_ + "." + name;
    if constexpr (is_visitable<T>::value) {
      rows.push_back({key, "section", "", "", doc});
      Explainer sub;
      sub.prefix_ = key;
      value.visit(sub);
      rows.insert(rows.end(), sub.rows.begin(), sub.rows.end());
    } else if constexpr (is_struct_list<T>::value) {
      rows.push_back({key, "list", "", "", doc});
      Explainer sub;
      sub.prefix_ = key + "[]";
      typename T::value_type item{};
      item.visit(sub);
      rows.insert(rows.end(), sub.rows.begin(), sub.rows.end());
    } else if constexpr (is_optional_section<T>::value) {
      // an optional section (worlds[].generate): absent by default, its keys with their defaults when given
      rows.push_back({key, "optional section", "~", "", doc});
      Explainer sub;
      sub.prefix_ = key;
      typename T::value_type item{};
      item.visit(sub);
      rows.insert(rows.end(), sub.rows.begin(), sub.rows.end());
    } else {
      rows.push_back({key, type_name<T>(), flow(YamlWriter::encode(value)), accepts<T>(spec), doc});
    }
  }
  std::vector<FieldDoc> rows;

 private:
  // an enum's (or a list of enums') names, else the Spec's range or choices
  template <class T>
  static std::string accepts(const Spec& spec) {
    if constexpr (is_vector<T>::value) {
      return accepts<typename T::value_type>(spec);
    } else if constexpr (is_named_enum<T>::value) {
      Spec named = spec;
      named.choices = enum_choices<T>();
      return named.describe();
    } else {
      return spec.describe();
    }
  }
  template <class T>
  static std::string type_name() {
    if constexpr (std::is_same_v<T, bool>) return "bool";
    else if constexpr (is_named_enum<T>::value) return "string";
    else if constexpr (std::is_integral_v<T>) return "int";
    else if constexpr (std::is_floating_point_v<T>) return "number";
    else if constexpr (std::is_same_v<T, std::string>) return "string";
    else if constexpr (is_optional<T>::value) return "optional " + type_name<typename T::value_type>();
    else if constexpr (is_vector<T>::value || is_array<T>::value) return "list of " + type_name<typename T::value_type>();
    else return "value";
  }
  static std::string flow(const YAML::Node& n);
  std::string prefix_;
};

template <class T>
std::vector<FieldDoc> explain(const T& obj) {
  Explainer e;
  const_cast<T&>(obj).visit(e);
  return e.rows;
}

}  // namespace tcva::schema
