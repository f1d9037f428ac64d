#pragma once
// the report's closed-loop and data-efficiency sections (private to pipelines):
// table II from drive/, the tuning from tune/, fig. 6 from the sweep's models
#include <nlohmann/json.hpp>

#include "tcva/pipelines/drivers.h"
#include "tcva/pipelines/experiment_plan.h"
#include "tcva/pipelines/report/document.h"
#include "tcva/pipelines/run_folder.h"

namespace tcva::pipelines {

// table II (default and tuned CEM, with the reference policies and the
// paper's figures), how episodes ended, the planner's ms per step, the maps
// and frame strips; returns what it showed, for results.json (null: nothing driven yet)
nlohmann::json drive_section(ReportDocument& doc, const TcvaConfig& config, const ExperimentPlan& run_plan, const RunFolder& run);

// table II alone: return and percent completed, per world, default and tuned, beside the paper's
void drive_tables(ReportDocument& doc, const TcvaConfig& config, const ExperimentPlan& run_plan, const RunFolder& run);

// what a table cell of a model says when only `driven` of its `configured`
// training seeds have driven: " (k of n seeds)", with "; ± over its episodes"
// for one seed ("" when every seed has)
std::string seeds_driven_note(std::size_t driven, std::size_t configured);

// the maps of every drive (paths.png) and the models' first-person frame strips (fig. 7), per drive world
// (frame strips are drawn for models only)
void drive_pictures(ReportDocument& doc, const TcvaConfig& config, const RunFolder& run, const std::vector<Driver>& who,
                    const std::string& maps_text);

// each tuned model's NLopt trace and the parameters it chose
nlohmann::json tune_section(ReportDocument& doc, const TcvaConfig& config, const ExperimentPlan& run_plan, const RunFolder& run);

// fig. 6: accuracy averaged over the horizon versus training-set share, per set and event
nlohmann::json sweep_section(ReportDocument& doc, const TcvaConfig& config, const RunFolder& run);

}  // namespace tcva::pipelines
