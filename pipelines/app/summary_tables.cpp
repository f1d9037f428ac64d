#include "summary_tables.h"

#include <fmt/format.h>

#include <algorithm>

namespace tcva::app {

namespace {

std::string percent(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? fmt::format("{:.1f} %", 100 * j[key].get<double>()) : "–";
}

// a row-major n x n confusion matrix (rows: the label, columns: the prediction)
std::string confusion(const std::vector<long long>& m, const std::vector<std::string>& names) {
  const std::size_t n = names.size();
  std::size_t w = 9;
  for (const auto& name : names) w = std::max(w, name.size() + 2);
  std::string out = fmt::format("    {:<{}}", "label \\ predicted", w + 8);
  for (const auto& name : names) out += fmt::format("{:>{}}", name, w);
  out += "\n";
  for (std::size_t r = 0; r < n; ++r) {
    out += fmt::format("    {:<{}}", names[r], w + 8);
    for (std::size_t c = 0; c < n; ++c) out += fmt::format("{:>{}}", m[r * n + c], w);
    out += "\n";
  }
  return out;
}

}  // namespace

std::string evaluation_table(const nlohmann::json& e) {
  std::string out = fmt::format("{} on {}\n", e.value("checkpoint", ""), e.value("data", ""));
  out += fmt::format("  {:<18}{:>10}{:>10}{:>16}{:>15}{:>16}\n", "event", "accuracy", "majority", "constant class", "scenery only",
                     "changed steps");
  for (const auto& [name, ev] : e.at("events").items()) {
    if (!ev.contains("accuracy")) continue;
    const std::string changed =
        ev.contains("terrain_change") && ev["terrain_change"].contains("model") ? percent(ev["terrain_change"]["model"], "changed_accuracy") : "–";
    out += fmt::format("  {:<18}{:>10}{:>10}{:>16}{:>15}{:>16}\n", name, percent(ev, "accuracy"), percent(ev, "baseline_majority"),
                       percent(ev, "baseline_constant_class"), percent(ev, "baseline_scenery_only"), changed);
  }
  for (const auto& [name, ev] : e.at("events").items()) {
    if (ev.contains("mse")) out += fmt::format("  {}: MSE {:.4g}\n", name, ev["mse"].get<double>());
    if (!ev.contains("confusion")) continue;
    const auto m = ev["confusion"].get<std::vector<long long>>();
    const auto names = ev.at("confusion_classes").get<std::vector<std::string>>();
    if (m.size() != names.size() * names.size()) continue;
    out += fmt::format("  {} confusion (samples x steps):\n", name) + confusion(m, names);
  }
  return out;
}

std::string drive_table(const nlohmann::json& s) {
  std::string out = fmt::format("{} episodes of {:g} s, policy {}, lock {}, world {}\n", s.value("episodes", 0),
                                s.value("seconds_per_episode", 0.0), s.value("policy", ""), s.value("lock", ""), s.value("world", ""));
  out += fmt::format("  {:<20}{:>12}{:>10}{:>22}\n", "metric", "mean", "sd", "[min, max]");
  for (const char* key : {"offroad_return", "percent_completed", "route_percent", "rate_to_goal", "distance_driven", "lock_usage",
                          "slips_per_100m", "plan_ms"}) {
    if (!s.contains(key) || !s[key].contains("mean")) continue;
    const auto& m = s[key];
    out += fmt::format("  {:<20}{:>12.2f}{:>10.2f}{:>22}\n", key, m["mean"].get<double>(), m.value("std", 0.0),
                       fmt::format("[{:.2f}, {:.2f}]", m.value("min", 0.0), m.value("max", 0.0)));
  }
  if (s.contains("ends")) {
    std::string ends;
    for (const auto& [name, n] : s["ends"].items()) ends += fmt::format("{}{} {}", ends.empty() ? "" : ", ", name, n.get<int>());
    out += "  ended by: " + ends + "\n";
  }
  return out;
}

}  // namespace tcva::app
