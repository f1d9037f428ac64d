#include "tcva/schema/yaml_archive.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace tcva::schema {

namespace {
int line_of(const YAML::Node& n) { return n.Mark().is_null() ? 0 : n.Mark().line + 1; }
int column_of(const YAML::Node& n) { return n.Mark().is_null() ? 0 : n.Mark().column + 1; }

std::string text_of(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

void require_scalar(const YAML::Node& n, const std::string& file, const std::string& key,
                    const char* expected) {
  if (!n.IsScalar()) fail_at(n, file, key, std::string("expected ") + expected + ", got " + text_of(n));
}

template <class Int>
void read_integer(const YAML::Node& n, Int& v, const std::string& file, const std::string& key) {
  require_scalar(n, file, key, "an integer");
  const std::string& s = n.Scalar();
  Int out{};
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  if (ec == std::errc::result_out_of_range)
    fail_at(n, file, key, "integer " + s + " is out of range");
  if (ec != std::errc() || ptr != s.data() + s.size())
    fail_at(n, file, key, "expected an integer, got " + text_of(n));
  v = out;
}
}  // namespace

void fail_at(const YAML::Node& n, const std::string& file, const std::string& key, const std::string& what) {
  throw ConfigError(file, line_of(n), column_of(n), key, what);
}

void read_scalar(const YAML::Node& n, bool& v, const std::string& file, const std::string& key) {
  require_scalar(n, file, key, "true or false");
  const std::string& s = n.Scalar();
  if (s == "true" || s == "True" || s == "yes" || s == "on") v = true;
  else if (s == "false" || s == "False" || s == "no" || s == "off") v = false;
  else fail_at(n, file, key, "expected true or false, got " + text_of(n));
}
void read_scalar(const YAML::Node& n, int& v, const std::string& file, const std::string& key) {
  read_integer(n, v, file, key);
}
void read_scalar(const YAML::Node& n, std::int64_t& v, const std::string& file, const std::string& key) {
  read_integer(n, v, file, key);
}
void read_scalar(const YAML::Node& n, std::uint64_t& v, const std::string& file, const std::string& key) {
  if (n.IsScalar() && !n.Scalar().empty() && n.Scalar()[0] == '-')
    fail_at(n, file, key, "expected a non-negative integer, got " + text_of(n));
  read_integer(n, v, file, key);
}
void read_scalar(const YAML::Node& n, double& v, const std::string& file, const std::string& key) {
  require_scalar(n, file, key, "a number");
  const std::string& s = n.Scalar();
  double out = 0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(out))
    fail_at(n, file, key, "expected a finite number, got " + text_of(n));
  v = out;
}
void read_scalar(const YAML::Node& n, std::string& v, const std::string& file, const std::string& key) {
  require_scalar(n, file, key, "a string");
  v = n.Scalar();
}

void check_spec(const YAML::Node& n, double v, const Spec& spec, const std::string& file,
                const std::string& key) {
  if (!spec.admits(v)) {
    std::ostringstream s;
    s << "value " << n.Scalar() << " is outside " << spec.describe();
    fail_at(n, file, key, s.str());
  }
}

void check_spec(const YAML::Node& n, const std::string& v, const Spec& spec, const std::string& file,
                const std::string& key) {
  if (spec.choices.empty()) return;
  for (const auto& c : spec.choices)
    if (c == v) return;
  std::string hint = nearest(v, spec.choices);
  fail_at(n, file, key,
          "'" + v + "' is not " + spec.describe() + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
}

// a key written twice in one mapping: yaml-cpp keeps both and a lookup finds
// the first, so the second would be ignored without a word
void refuse_duplicate_keys(const YAML::Node& n, const std::string& source, const std::string& where) {
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) refuse_duplicate_keys(n[i], source, where + "[" + std::to_string(i) + "]");
    return;
  }
  if (!n.IsMap()) return;
  std::map<std::string, YAML::Node> seen;
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) continue;
    const std::string key = kv.first.Scalar(), path = where.empty() ? key : where + "." + key;
    if (key == "<<") continue;  // YAML merge keys may repeat
    if (const auto it = seen.find(key); it != seen.end()) {
      const int a = line_of(it->second), b = line_of(kv.first);
      throw ConfigError(source, b, column_of(kv.first), path,
                        a != b ? "given twice, at line " + std::to_string(a) + " and line " + std::to_string(b)
                               : "given twice on line " + std::to_string(a) + ", at columns " + std::to_string(column_of(it->second)) +
                                     " and " + std::to_string(column_of(kv.first)));
    }
    seen.emplace(key, kv.first);
    refuse_duplicate_keys(kv.second, source, path);
  }
}

YAML::Node checked(YAML::Node root, const std::string& source) {
  refuse_duplicate_keys(root, source, "");
  return root;
}

YAML::Node parse_string(const std::string& text, const std::string& source) {
  try {
    return checked(YAML::Load(text), source);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source, e.mark.is_null() ? 0 : e.mark.line + 1,
                      e.mark.is_null() ? 0 : e.mark.column + 1, "", "YAML syntax error: " + e.msg);
  }
}

YAML::Node parse_file(const std::string& path) {
  try {
    return checked(YAML::LoadFile(path), path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path, 0, 0, "", "cannot open file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, e.mark.is_null() ? 0 : e.mark.line + 1,
                      e.mark.is_null() ? 0 : e.mark.column + 1, "", "YAML syntax error: " + e.msg);
  }
}

void apply_override(YAML::Node& root, const std::string& assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set", 0, 0, assignment, "expected KEY=VALUE");
  std::string path = assignment.substr(0, eq);
  YAML::Node value = parse_string(assignment.substr(eq + 1), "--set " + path);
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) {
    if (p.empty()) throw ConfigError("--set", 0, 0, path, "empty key component");
    parts.push_back(p);
  }
  // walk with fresh handles (yaml-cpp nodes are references into the tree)
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node cur = chain.back();
    const std::string& p = parts[i];
    if (cur.IsSequence()) {
      std::size_t idx = 0;
      auto [ptr, ec] = std::from_chars(p.data(), p.data() + p.size(), idx);
      if (ec != std::errc() || ptr != p.data() + p.size() || idx >= cur.size())
        throw ConfigError("--set", 0, 0, path, "'" + p + "' is not an index of a list of " +
                                                   std::to_string(cur.size()));
      chain.push_back(cur[idx]);
    } else {
      if (!cur[p].IsDefined() || cur[p].IsNull()) cur[p] = YAML::Node(YAML::NodeType::Map);
      chain.push_back(cur[p]);
    }
  }
  YAML::Node parent = chain.back();
  const std::string& last = parts.back();
  if (parent.IsSequence()) {
    std::size_t idx = 0;
    auto [ptr, ec] = std::from_chars(last.data(), last.data() + last.size(), idx);
    if (ec != std::errc() || ptr != last.data() + last.size() || idx >= parent.size())
      throw ConfigError("--set", 0, 0, path, "'" + last + "' is not an index of a list of " +
                                                 std::to_string(parent.size()));
    parent[idx] = value;
  } else {
    parent[last] = value;
  }
}

std::string emit(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetIndent(2);
  out << node;
  return std::string(out.c_str()) + "\n";
}

std::string YamlWriter::shortest(double v) {
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, ptr);
  // keep numbers recognisable as floating point in the YAML text
  if (s.find_first_of(".eE") == std::string::npos && s.find("inf") == std::string::npos &&
      s.find("nan") == std::string::npos)
    s += ".0";
  return s;
}

std::string Explainer::flow(const YAML::Node& n) {
  YAML::Emitter out;
  out << YAML::Flow << n;
  return out.c_str();
}

}  // namespace tcva::schema
