#pragma once
// `tcva dataset inspect`: what a dataset holds, in numbers and pictures, so a
// person can see what a model will learn from
#include <nlohmann/json.hpp>
#include <string>

namespace tcva::pipelines {

struct InspectOptions {
  std::string out_dir;  // where inspect.json and contact_sheet.png go (default: the dataset folder)
  bool skip_bad = false;
  int frames = 24;      // frames on the contact sheet
};

// counts, class balance per event, event rates, action histograms; writes
// inspect.json and contact_sheet.png; returns the JSON
nlohmann::json inspect_dataset(const std::string& dir, const InspectOptions& options);

// the same as readable text
std::string inspect_summary(const nlohmann::json& report);

}  // namespace tcva::pipelines
