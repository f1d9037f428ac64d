#pragma once
// where everything lives in a run folder runs/<name>/ (private to pipelines):
// the one place that spells the layout the README documents
#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "tcva/pipelines/config.h"

namespace tcva::pipelines {

struct RunFolder {
  std::filesystem::path dir;
  explicit RunFolder(std::filesystem::path d) : dir(std::move(d)) {}
  std::filesystem::path worlds() const { return dir / "worlds"; }
  std::filesystem::path data() const { return dir / "data"; }
  std::filesystem::path data(const std::string& world) const { return dir / "data" / world; }
  // models/<type>_seed<s>/: checkpoints/, best/, metrics.csv, {train,validation,test}/evaluation.json
  std::filesystem::path model(const std::string& type, std::uint64_t seed) const {
    return dir / "models" / fmt::format("{}_seed{}", type, seed);
  }
  std::filesystem::path overlays() const { return dir / "overlays"; }
  std::filesystem::path plots() const { return dir / "plots"; }
};

// a model type as the paper's tables name it
inline std::string model_label(const std::string& type) {
  if (type == "no_attention") return "no-attention";
  if (type == "self_attention") return "self-attention";
  if (type == "trajectory_attention") return "trajectory attention";
  return type;
}

// `tcva run`'s last stage: results.json, plots/, report.md and report.html
// from what the earlier stages left in the run folder
void write_experiment_report(const LoadedConfig& config, const RunFolder& run);

}  // namespace tcva::pipelines
