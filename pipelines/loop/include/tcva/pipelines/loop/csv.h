#pragma once
// the CSV files users write and read: scripted actions in, trajectories out;
// and the tables the stages write (metrics.csv, episodes.csv, trace.csv) read back
#include <string>
#include <vector>

#include "tcva/physics/vehicle_sim.h"
#include "tcva/pipelines/loop/episode.h"
#include "tcva/worldgen/terrain_class.h"

namespace tcva::pipelines {

// columns t,steer,throttle,lock (any order, nothing else); one row per control
// step, t = step / control_rate; steer and throttle in [-1, 1], lock 0 or 1.
// Errors are schema::ConfigError naming the file, line and column.
std::vector<physics::Action> read_actions_csv(const std::string& path, double control_rate);

// one row per control step: the action and its time t, then the state at the
// end of the step and the events during it; numbers in shortest round-trip form
std::string trajectory_csv(const std::vector<StepRecord>& records, double control_rate,
                           const std::vector<worldgen::TerrainClass>& classes);

// a comma-separated table with a header line, cells trimmed
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // index of a named column, or -1
  int column(const std::string& name) const;
};
// reads a table a stage wrote; a missing file is an error naming it (files::read)
CsvTable read_csv_table(const std::string& path);

}  // namespace tcva::pipelines
