#pragma once
// the paper's published figures that a report sets beside ours
// (Wapnick et al., IROS 2021), chosen by experiment.paper
#include <map>
#include <string>

namespace tcva::pipelines {

struct PaperTable {
  std::string name, caption, event;
  // set (row) -> model type -> "mean ± sigma" in percent, as printed
  std::map<std::string, std::map<std::string, std::string>> cells;
};

// an unknown name is impossible: experiment.paper is checked against this list when loaded
inline const PaperTable* paper_table(const std::string& name) {
  static const std::map<std::string, PaperTable> tables{
      {"table_I",
       {"table_I",
        "Table I (toy experiment, 6 seeds): terrain accuracy averaged over the horizon and dataset",
        "terrain",
        {{"validation", {{"no_attention", "93.40 ± 0.91"}, {"self_attention", "94.23 ± 1.00"}, {"trajectory_attention", "95.00 ± 0.46"}}},
         {"test", {{"no_attention", "46.16 ± 4.44"}, {"self_attention", "58.06 ± 7.13"}, {"trajectory_attention", "87.69 ± 1.55"}}}}}},
  };
  auto it = tables.find(name);
  return it == tables.end() ? nullptr : &it->second;
}

// the paper's closed-loop table: metric -> world (train, test) -> model type -> "mean ± sigma" as printed
struct PaperDriveTable {
  std::string name, caption;
  std::map<std::string, std::map<std::string, std::map<std::string, std::string>>> cells;
};

inline const PaperDriveTable* paper_drive_table(const std::string& name) {
  static const std::map<std::string, PaperDriveTable> tables{
      {"table_II",
       {"table_II",
        "Table II (off-road, 90 episodes of 30 s from random starts shared by all models, ± σ over episodes)",
        {{"offroad_return",
          {{"train", {{"no_attention", "482.1 ± 89.6"}, {"self_attention", "502.5 ± 61.2"}, {"trajectory_attention", "507.5 ± 72.5"}}},
           {"test", {{"no_attention", "380.9 ± 101.6"}, {"self_attention", "396.0 ± 120.6"}, {"trajectory_attention", "444.8 ± 113.1"}}}}},
         {"percent_completed",
          {{"train", {{"no_attention", "96.9 ± 12.4"}, {"self_attention", "99.5 ± 5.9"}, {"trajectory_attention", "98.4 ± 11.8"}}},
           {"test", {{"no_attention", "87.3 ± 21.0"}, {"self_attention", "87.9 ± 24.6"}, {"trajectory_attention", "90.8 ± 19.2"}}}}}}}},
      // rows: "<world group>, <percent of the training data>"
      {"table_III",
       {"table_III",
        "Table III (icy hill, 90 train and 270 test episodes from random starts along the hill base, ± σ over episodes)",
        {{"route_percent",
          {{"train, 100", {{"no_attention", "72.1 ± 35.4"}, {"self_attention", "74.9 ± 33.6"}, {"trajectory_attention", "80.1 ± 31.0"}}},
           {"test, 100", {{"no_attention", "34.6 ± 27.8"}, {"self_attention", "64.2 ± 34.1"}, {"trajectory_attention", "65.4 ± 34.5"}}},
           {"train, 50", {{"no_attention", "50.5 ± 33.0"}, {"self_attention", "62.9 ± 30.9"}, {"trajectory_attention", "70.3 ± 32.7"}}},
           {"test, 50", {{"no_attention", "28.3 ± 26.1"}, {"self_attention", "38.0 ± 29.7"}, {"trajectory_attention", "58.3 ± 33.8"}}}}},
         {"rate_to_goal",
          {{"train, 100", {{"no_attention", "1.80 ± 0.26"}, {"self_attention", "1.82 ± 0.21"}, {"trajectory_attention", "1.82 ± 0.20"}}},
           {"test, 100", {{"no_attention", "1.43 ± 0.32"}, {"self_attention", "1.63 ± 0.25"}, {"trajectory_attention", "1.64 ± 0.28"}}},
           {"train, 50", {{"no_attention", "1.64 ± 0.29"}, {"self_attention", "1.69 ± 0.18"}, {"trajectory_attention", "1.72 ± 0.23"}}},
           {"test, 50", {{"no_attention", "1.36 ± 0.32"}, {"self_attention", "1.39 ± 0.29"}, {"trajectory_attention", "1.52 ± 0.31"}}}}}}}},
  };
  auto it = tables.find(name);
  return it == tables.end() ? nullptr : &it->second;
}

}  // namespace tcva::pipelines
