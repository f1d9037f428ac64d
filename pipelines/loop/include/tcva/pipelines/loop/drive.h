#pragma once
// `tcva drive`: closed-loop episodes in the simulator at the control rate,
// render -> plan -> act -> physics, with the vehicle and camera of collection,
// and the metrics of the paper's tables II and III. `tcva tune` scores CEM
// hyperparameters with the same episodes; `tcva bench plan` times the planner.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tcva/physics/vehicle_sim.h"
#include "tcva/pipelines/config.h"
#include "tcva/worldgen/world.h"

namespace tcva::pipelines {

// an episode's steps counted per kind of ground (a terrain class, or the
// ground under the driven axles): how many, of them locked, of them slipping,
// and the traction deficit summed over the locked and over the open ones
struct GroundTally {
  std::vector<int> steps, locked, slips;
  std::vector<double> deficit_locked, deficit_open;
  void reset(std::size_t kinds);  // kinds of ground, every count 0
  void add(std::size_t kind, bool lock, bool slip, double deficit);
  std::size_t kinds() const { return steps.size(); }
};

struct EpisodeMetrics {
  std::uint64_t seed = 0;
  worldgen::Pose2 start;
  int steps = 0;
  double seconds = 0;
  std::string end;                 // time_limit | goal | collision | out_of_bounds | flipped | stuck (tcva/dataset/episode_end.h)
  double offroad_return = 0;       // sum over traversed steps of K - turbulence class (+3 smooth ... +1 roughest)
  double percent_completed = 0;    // share of the episode's time driven before an ending event [%]
  bool has_goal = false;
  double route_percent = 0;        // share of the start-to-goal distance covered [%]
  double rate_to_goal = 0;         // distance to the goal gained per second [m/s]
  double final_distance = 0;       // to the goal at the end [m]
  double distance_driven = 0;      // path length [m]
  double mean_plan_ms = 0;         // planner only
  double lock_usage = 0;           // share of steps driven with the differential locked
  double slips_per_100m = 0;       // slip steps per 100 m driven
  GroundTally by_terrain;  // per terrain class under the chassis
  GroundTally by_ground;   // per ground under the driven axles (axle_grounds)
};

// the kinds of ground under the driven axles a drive reports lock use on:
// each terrain class (every driven wheel on it), then "split" (an axle's two
// wheels on classes of different friction: where a lock helps), "mixed" (no
// axle split, but the driven wheels on more than one class: the axles on
// different ground) and "airborne" (a driven wheel off the ground, or on an obstacle)
std::vector<std::string> axle_grounds(const std::vector<worldgen::TerrainClass>& classes);
// the index into axle_grounds of the ground under the driven wheels
int axle_ground(const std::vector<physics::WheelState>& wheels, const std::vector<worldgen::TerrainClass>& classes);

struct DriveOptions {
  std::string checkpoint, lock_checkpoint;  // policy planner (lock: plan.lock two_stage)
  std::string actions_csv;                  // policy scripted
  std::string out_dir;                      // empty: nothing written
  bool pictures = true;                     // paths.png and frame strips (with out_dir)
  bool progress = true;
  int threads = 0;                          // the planner's threads, 0 = all cores (config.threads: how fast, not what is driven)
  std::function<void(int done, int total)> on_episode;  // after each episode (tune: of every evaluation)
};

struct DriveResult {
  std::vector<EpisodeMetrics> episodes;
  nlohmann::json summary;  // per metric: mean, std (sample), min, max
};

// the episode seeds a config drives: drive.seeds, else 1..drive.episodes
std::vector<std::uint64_t> episode_seeds(const DriveConfig& config);
// the first n of them (`tcva drive --episodes n`); past the end, the smallest seeds not yet used, so no episode repeats
std::vector<std::uint64_t> episode_seeds(const DriveConfig& config, int n);
// the start pose of an episode seed: the same for every policy and model
worldgen::Pose2 episode_start(const worldgen::World& world, std::uint64_t seed);

// runs config.drive's episodes with config.drive.policy; with out_dir writes
// episodes.csv, summary.json, steps.csv, episodes/<k>_seed<s>.csv (the same
// trajectory CSV as `tcva sim`), paths.png and frames_<k>.png
DriveResult drive(const TcvaConfig& config, const worldgen::World& world, const DriveOptions& options);

// drive() in parts, for a drive cut into jobs: each episode depends only on
// its seed, so episodes [first, first + count) driven anywhere and then put
// together in order give drive()'s files byte for byte
struct DrivenEpisode {
  int index = 0;  // among the drive's episodes
  EpisodeMetrics metrics;
  std::vector<physics::Pose> path;  // after each step
  std::vector<bool> locks;          // per step: driven locked
  std::string steps_rows;           // its rows of steps.csv
};
// episodes [first, first + count) (count < 0: to the end); with out_dir writes
// their episodes/<k>_seed<s>.csv and frames_<k>.png
std::vector<DrivenEpisode> drive_episodes(const TcvaConfig& config, const worldgen::World& world, const DriveOptions& options,
                                          int first = 0, int count = -1);
// episodes.csv, steps.csv, summary.json and paths.png of all of a drive's episodes, in order
DriveResult write_drive(const TcvaConfig& config, const worldgen::World& world, const DriveOptions& options,
                        const std::vector<DrivenEpisode>& episodes);
// exact round trip (doubles as JSON keep every bit)
nlohmann::json to_json(const DrivenEpisode& episode);
DrivenEpisode driven_episode_from_json(const nlohmann::json& j);
// episodes/<file> of an episode
std::string episode_file(int index, std::uint64_t seed);

// what a frame strip says when the planner's best rollouts (their predicted
// rewards) all score the same, a model that predicts nothing to choose by; "" otherwise
std::string strip_warning(const std::vector<float>& rewards);

// `tcva tune`: NLopt over config.tune.parameters of plan.cem, scoring each
// candidate by the mean offroad return (or route percent on a world with a
// goal) of config.tune's episodes; writes trace.csv, best.yaml, tune.json
nlohmann::json tune(const TcvaConfig& config, const worldgen::World& world, const DriveOptions& options);

// `tcva bench plan`: the planner at the config's CEM settings for each hidden size
nlohmann::json bench_plan(const TcvaConfig& config, const std::vector<int>& hidden, int threads, int repeats);

}  // namespace tcva::pipelines
