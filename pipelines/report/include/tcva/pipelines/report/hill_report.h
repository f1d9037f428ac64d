#pragma once
// the report's closed-loop section on worlds with a goal (private to
// pipelines): table III (route and rate to goal per row of worlds and share of
// the training data, over the training seeds of experiment.drive_seeds) and its
// paired differences by start, the lock-matters check of the reference drivers, lock use
// and slip per terrain class, the friction ablation, maps
#include <nlohmann/json.hpp>

#include "tcva/pipelines/report/document.h"
#include "tcva/pipelines/experiment_plan.h"
#include "tcva/pipelines/run_folder.h"

namespace tcva::pipelines {

// the whole section; returns what it showed, for results.json (null: nothing driven yet)
nlohmann::json hill_section(ReportDocument& doc, const TcvaConfig& config, const ExperimentPlan& run_plan, const RunFolder& run);

// what the run's headline.md shows: table III and its paired differences (the
// models against each other, and each planner against the other lock rules and
// the reference drivers); an ablation with a friction sweep, the sweep
void hill_tables(ReportDocument& doc, const TcvaConfig& config, const ExperimentPlan& run_plan, const RunFolder& run);

}  // namespace tcva::pipelines
