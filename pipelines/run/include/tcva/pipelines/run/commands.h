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

// `tcva run`: every job of the run, in order, into runs_dir/<name>/; jobs whose
// inputs did not change since they were done are skipped unless `force`.
// Jobs another process has in hand (run_one_job) are waited for
void run(const LoadedConfig& config, const std::string& runs_dir, bool force);

// `tcva run --job ID`: one job, on any host that sees the run folder. It
// claims the job (a claim whose holder stopped beating is taken over), runs
// it and publishes its stamp; a job already done is skipped, one in hand
// elsewhere waited for. Its inputs must be done, or with `wait` it waits
// while some process has them in hand; else NotReady (exit 4) names them
void run_one_job(const LoadedConfig& config, const std::string& runs_dir, const std::string& id, bool wait);

// `tcva run --list-jobs`: every job, phase by phase (a dependency order), a line each: ID,
// phase, the IDs it needs (or -), its state (done, running, failed, todo) and
// `command --job ID`, tab-separated; with `json` {run: folder, name, partition, phases (in order), jobs:
// [{id, phase, deps, state, command, resources (config.cluster)}]}
std::string list_jobs(const LoadedConfig& config, const std::string& runs_dir, const std::string& command, bool json);

// `tcva report`: the report of what a run folder holds now (a run still going,
// or cut short: only seeds that every model finished are counted, and it says so)
void report(const LoadedConfig& config, const std::string& runs_dir);

// `tcva bench sim`: control steps (render + physics), frames and physics steps
// per second on one core, medians over blocks
nlohmann::json bench_sim(const TcvaConfig& config, const std::string& world, int blocks, int steps_per_block);

// the default start pose of a world: centre of its spawn region, its fixed heading
worldgen::Pose2 default_start(const worldgen::World& world);

}  // namespace tcva::pipelines
