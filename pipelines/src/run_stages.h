#pragma once
// `tcva run`'s bookkeeping (private to pipelines): stamped stages, and the
// drive and tune stages of table II (run_drive.cpp)
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "run_folder.h"
#include "tcva/base/files.h"
#include "tcva/base/interrupt.h"
#include "tcva/pipelines/config.h"
#include "tcva/pipelines/worlds.h"

namespace tcva::pipelines {

// a run folder's stages: stamps (stages/<stage>.done holds the digest of the
// stage's inputs) and wall times (timing.json: seconds of work per stage,
// summed over the runs that did it)
class Stages {
 public:
  Stages(std::filesystem::path dir, bool force) : dir_(std::move(dir)), force_(force) {
    const std::filesystem::path t = dir_ / "timing.json";
    if (!force && std::filesystem::exists(t)) timing_ = nlohmann::json::parse(files::read(t.string()));
  }
  // true when the stage's stamp holds `key` (and --force is off)
  bool done(const std::string& stage, const std::string& key) const {
    return !force_ && files::read_if_exists((dir_ / "stages" / (stage + ".done")).string()) == key + "\n";
  }
  // runs `work` unless the stage's stamp holds `key`; returns whether it ran
  template <class F>
  bool run(const std::string& stage, const std::string& key, F&& work) {
    history_ += stage + "=" + key + "\n";
    if (done(stage, key)) {
      spdlog::info("stage {}: up to date, skipped", stage);
      return false;
    }
    // a safe point between stages; inside one, its own (episodes, batches, shards)
    interrupt::check(("stage " + stage).c_str());
    const auto t0 = std::chrono::steady_clock::now();
    work();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    timing_[stage] = timing_.value(stage, 0.0) + s;
    files::write_atomic((dir_ / "timing.json").string(), timing_.dump(2) + "\n");
    files::write_atomic((dir_ / "stages" / (stage + ".done")).string(), key + "\n");
    spdlog::info("stage {}: done in {:.1f} s", stage, s);
    return true;
  }
  // the digest of every stage's inputs so far: a stage that depends on all of them (the report) keys on it
  std::string history() const { return files::digest(history_); }

 private:
  std::filesystem::path dir_;
  bool force_;
  nlohmann::json timing_ = nlohmann::json::object();
  std::string history_;
};

// table II's closed loop: every reference policy, and every model of
// experiment.drive_seeds, drives drive.episodes on each of
// experiment.drive_worlds from the shared starts; with experiment.tune, each
// model's CEM is tuned on tune.world and every model drives again, tuned.
// Writes drive/<world>/<who>[_tuned]/ and tune/<who>/ (RunFolder)
void run_drive_stages(const LoadedConfig& config, const RunFolder& run, const std::vector<NamedWorld>& worlds,
                      const std::string& world_key, Stages& stages);

}  // namespace tcva::pipelines
