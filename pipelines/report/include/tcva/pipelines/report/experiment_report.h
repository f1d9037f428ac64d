#pragma once
// a run's report: every table and figure the run folder's results support
#include "tcva/pipelines/config.h"
#include "tcva/pipelines/run_folder.h"

namespace tcva::pipelines {

// `tcva run`'s last stage: results.json, plots/, report.md and report.html
// from what the earlier stages left in the run folder
void write_experiment_report(const LoadedConfig& config, const RunFolder& run);

}  // namespace tcva::pipelines
