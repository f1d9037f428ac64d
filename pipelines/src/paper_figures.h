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

}  // namespace tcva::pipelines
