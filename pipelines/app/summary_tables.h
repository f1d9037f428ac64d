#pragma once
// what `tcva evaluate` and `tcva drive` print for a person (--json prints the
// JSON they also write): a few aligned lines on stdout
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace tcva::app {

// per event: accuracy beside its baselines (changed steps when scored), each
// discrete event's confusion matrix with its classes named (confusion_classes),
// continuous events' MSE
std::string evaluation_table(const nlohmann::json& evaluation);

// the drive's metrics as mean ± sd [min, max] over its episodes, and how they ended
std::string drive_table(const nlohmann::json& summary);

}  // namespace tcva::app
