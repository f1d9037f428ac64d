#include "tcva/pipelines/loop/csv.h"

#include <fmt/format.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>

#include "tcva/base/files.h"
#include "tcva/schema/errors.h"

namespace tcva::pipelines {

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) {
    auto a = cell.find_first_not_of(" \t\r"), b = cell.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}
}  // namespace

int CsvTable::column(const std::string& name) const {
  for (std::size_t k = 0; k < header.size(); ++k)
    if (header[k] == name) return static_cast<int>(k);
  return -1;
}

CsvTable read_csv_table(const std::string& path) {
  std::istringstream in(files::read(path));
  CsvTable t;
  std::string line;
  if (std::getline(in, line)) t.header = split(line);
  while (std::getline(in, line))
    if (!line.empty()) t.rows.push_back(split(line));
  return t;
}

std::vector<physics::Action> read_actions_csv(const std::string& path, double control_rate) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw schema::ConfigError(path, 0, 0, "", "cannot open file");
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  // a binary file (a picture, an HDF5 shard given by mistake) is named as such,
  // not read as a header of garbage
  int text_line = 1, text_column = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto b = static_cast<unsigned char>(text[i]);
    ++text_column;
    if (b == '\n') {
      ++text_line;
      text_column = 0;
    } else if (b == 0 || (b < 0x20 && b != '\t' && b != '\r') || b == 0x7f) {
      throw schema::ConfigError(path, text_line, text_column, "",
                                fmt::format("not a text file: byte {} is 0x{:02x} (expected a CSV with columns t,steer,throttle,lock)", i + 1, b));
    }
  }
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  // header
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") != std::string::npos) break;
  }
  const std::vector<std::string> required{"t", "steer", "throttle", "lock"};
  std::vector<std::string> header = split(line);
  std::map<std::string, std::size_t> col;
  for (std::size_t k = 0; k < header.size(); ++k) {
    bool known = false;
    for (const auto& r : required) known = known || header[k] == r;
    if (!known)
      throw schema::ConfigError(path, lineno, static_cast<int>(k + 1), header[k],
                                "unknown column (expected t,steer,throttle,lock)");
    if (col.count(header[k])) throw schema::ConfigError(path, lineno, static_cast<int>(k + 1), header[k], "column given twice");
    col[header[k]] = k;
  }
  for (const auto& r : required)
    if (!col.count(r)) throw schema::ConfigError(path, lineno, 0, r, "missing column (expected t,steer,throttle,lock)");

  std::vector<physics::Action> actions;
  const double dt = 1.0 / control_rate;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::vector<std::string> cells = split(line);
    if (cells.size() != header.size())
      throw schema::ConfigError(path, lineno, 0, "",
                                fmt::format("expected {} values, found {}", header.size(), cells.size()));
    auto number = [&](const std::string& name) {
      std::size_t k = col.at(name);
      const std::string& s = cells[k];
      double v = 0;
      auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
      if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v))
        throw schema::ConfigError(path, lineno, static_cast<int>(k + 1), name, "'" + s + "' is not a number");
      return v;
    };
    auto in_range = [&](const std::string& name, double v, double lo, double hi) {
      if (v < lo || v > hi)
        throw schema::ConfigError(path, lineno, static_cast<int>(col.at(name) + 1), name,
                                  fmt::format("{} is outside [{}, {}]", v, lo, hi));
    };
    double t = number("t"), steer = number("steer"), throttle = number("throttle"), lock = number("lock");
    double expected = actions.size() * dt;
    if (std::abs(t - expected) > 1e-3)
      throw schema::ConfigError(path, lineno, static_cast<int>(col.at("t") + 1), "t",
                                fmt::format("t = {} but control step {} starts at {:.6g} s (control_rate {} Hz)", t,
                                            actions.size(), expected, control_rate));
    in_range("steer", steer, -1, 1);
    in_range("throttle", throttle, -1, 1);
    if (lock != 0 && lock != 1)
      throw schema::ConfigError(path, lineno, static_cast<int>(col.at("lock") + 1), "lock", fmt::format("{} is not 0 or 1", lock));
    actions.push_back({steer, throttle, lock == 1});
  }
  if (actions.empty()) throw schema::ConfigError(path, lineno, 0, "", "no actions");
  return actions;
}

std::string trajectory_csv(const std::vector<StepRecord>& records, double control_rate,
                           const std::vector<worldgen::TerrainClass>& classes) {
  std::string out =
      "step,t,steer,throttle,lock,x,y,z,roll,pitch,yaw,speed,yaw_rate,terrain,terrain_name,turbulence,"
      "turbulence_class,vertical_accel_rms,angular_rate_rms,collision,stuck,slip,slip_fraction,out_of_bounds,flipped\n";
  for (const auto& rec : records) {
    const auto& a = rec.action;
    const auto& r = rec.result;
    const std::string& tname = r.terrain >= 0 && r.terrain < static_cast<int>(classes.size()) ? classes[r.terrain].name : "";
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.step,
                       r.step / control_rate, a.steer, a.throttle, int(a.lock), r.pose.x, r.pose.y, r.pose.z, r.pose.roll,
                       r.pose.pitch, r.pose.yaw, r.speed, r.yaw_rate, r.terrain, tname, r.turbulence, r.turbulence_class,
                       r.vertical_accel_rms, r.angular_rate_rms, int(r.collision), int(r.stuck), int(r.slip),
                       r.slip_fraction, int(r.out_of_bounds), int(r.flipped));
  }
  return out;
}

}  // namespace tcva::pipelines
