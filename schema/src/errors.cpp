#include "tcva/schema/errors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "tcva/schema/spec.h"

namespace tcva::schema {

namespace {
std::string format_location(const std::string& file, int line, int column, const std::string& key,
                            const std::string& what) {
  std::ostringstream s;
  s << (file.empty() ? "<config>" : file);
  if (line > 0) {
    s << ':' << line;
    if (column > 0) s << ':' << column;
  }
  s << ": ";
  if (!key.empty()) s << key << ": ";
  s << what;
  return s.str();
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string format_number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

ConfigError::ConfigError(std::string file, int line, int column, std::string key, std::string what)
    : Error(format_location(file, line, column, key, what)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      reason_(std::move(what)) {}

std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& c : candidates) {
    std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // a suggestion only when it is plausibly a typo
  std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  return best_d <= limit ? best : std::string();
}

std::string Spec::describe() const {
  if (!choices.empty()) {
    std::string s = "one of ";
    for (std::size_t i = 0; i < choices.size(); ++i) s += (i ? "|" : "") + choices[i];
    return s;
  }
  if (!lo && !hi) return "";
  std::string s = lo ? (lo_open ? "(" : "[") + format_number(*lo) : "(-inf";
  s += ", ";
  s += hi ? format_number(*hi) + (hi_open ? ")" : "]") : "inf)";
  return s;
}

bool Spec::admits(double v) const {
  if (std::isnan(v)) return false;
  if (lo && (lo_open ? !(v > *lo) : !(v >= *lo))) return false;
  if (hi && (hi_open ? !(v < *hi) : !(v <= *hi))) return false;
  return true;
}

}  // namespace tcva::schema
