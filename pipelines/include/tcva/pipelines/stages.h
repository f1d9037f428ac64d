#pragma once
// the stages behind the `tcva` command. Each takes a resolved config and
// writes files; none keeps global state.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tcva/pipelines/config.h"
#include "tcva/worldgen/world.h"

namespace tcva::pipelines {

// `tcva worldgen`: every world of the config (or only `only`) into out_dir/<world>/
void write_worlds(const TcvaConfig& config, const std::string& out_dir, const std::string& only = "");

// `tcva sim`: a scripted drive through a world folder
struct SimOptions {
  std::string world_dir, actions_csv, out_csv, frames_dir;
  std::optional<worldgen::Pose2> start;  // default: the spawn region's centre and heading
};
void simulate(const TcvaConfig& config, const SimOptions& options);

// `tcva bench collect`: samples/s of collection with one worker and with one
// per core, and a worker's peak memory for 1x and 4x the samples
nlohmann::json bench_collect(const TcvaConfig& config, int samples_per_worker);

// `tcva run`: every stage that exists, into runs_dir/<name>/; stages whose
// inputs did not change since the last run are skipped unless `force`
void run(const LoadedConfig& config, const std::string& runs_dir, bool force);

// `tcva report`: the report of what a run folder holds now (a run still going,
// or cut short: only seeds that every model finished are counted, and it says so)
void report(const LoadedConfig& config, const std::string& runs_dir);

// `tcva bench sim`: control steps (render + physics), frames and physics steps
// per second on one core, medians over blocks
nlohmann::json bench_sim(const TcvaConfig& config, const std::string& world, int blocks, int steps_per_block);

// the default start pose of a world: centre of its spawn region, its fixed heading
worldgen::Pose2 default_start(const worldgen::World& world);

}  // namespace tcva::pipelines
