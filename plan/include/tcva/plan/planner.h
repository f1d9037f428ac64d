#pragma once
// the model-predictive planner: per control step, encode the camera frame
// once, optimise the action sequence with CEM over the model's predicted
// rewards, execute the first action (paper III-A, eqs. 2-4). With
// plan.lock = two_stage the steering plan is followed by a short Bernoulli CEM
// over the differential lock on a second, lock-predicting model (paper IV-F).
// Torch-free header: the driving loop includes it without LibTorch.
#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tcva/learn/config.h"
#include "tcva/learn/samples.h"
#include "tcva/plan/cem.h"
#include "tcva/plan/config.h"
#include "tcva/base/rng.h"

namespace tcva::plan {

class EventModel;

struct PlanInput {
  const std::uint8_t* rgb = nullptr;  // camera frame [height, width, 3]
  int height = 0, width = 0;
  double throttle = 1;                // held over the horizon (not planned)
  bool lock_now = false;              // lock executed last step (two_stage: the steering model's lock input)
  std::optional<std::array<double, 2>> goal;  // goal position in the robot frame [m]
  bool want_paths = false;            // fill Rollout::path from the model's attention points
  // the history network's input (Planner::history() frames, oldest first, each [height, width, 3]):
  // the frames before this one and the vehicle's position now in the robot frame of each
  std::vector<const std::uint8_t*> history_rgb;
  std::vector<std::array<double, 2>> history_points;
};

struct Rollout {
  std::vector<float> actions;  // [H, 3]
  float reward = 0;
  std::vector<std::array<double, 2>> path;  // robot-frame points the model attends to (trajectory attention), else empty
  std::vector<float> mask;                   // attention summed over the horizon, [rows x columns] (attention models), else empty
  int mask_rows = 0, mask_cols = 0;
  double mask_cell_px = 8, mask_origin_px = 0.5;  // cell (r, q) is centred at pixel (origin + q cell, origin + r cell)
};

struct PlanOutput {
  double steer = 0, throttle = 0;
  bool lock = false;
  float reward = 0;          // predicted reward of the executed sequence
  std::vector<float> plan;   // [H, 3] the executed sequence
  std::vector<Rollout> top;  // the best rollouts of the last iteration, best first
  double ms = 0;             // wall time of this plan
};

class Planner {
 public:
  // lock_model only with plan.lock = two_stage
  Planner(const PlanConfig& config, std::unique_ptr<EventModel> model, std::unique_ptr<EventModel> lock_model = nullptr);
  ~Planner();
  Planner(Planner&&) noexcept;
  Planner& operator=(Planner&&) noexcept;

  PlanOutput plan(const PlanInput& input, Rng& rng);
  // a new episode: forget the warm start
  void reset();

  int horizon() const;
  bool needs_goal() const;
  // past frames the models need (model.history of either network)
  int history() const;
  const PlanConfig& config() const;
  // the steering CEM (parameters, start mean), for tests and tuning
  const Cem& cem() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// a planner over checkpoint folders (lock_checkpoint only for two_stage)
Planner load_planner(const PlanConfig& config, const std::string& checkpoint, const std::string& lock_checkpoint = "");

// LibTorch's intra-op threads (0: all cores)
void set_torch_threads(int threads);

// the floating-point operations of one rollout of a model over its horizon
// (what bench_plan's GFLOP/s counts): grid cells and feature channels per image
double rollout_flops(const learn::ModelConfig& model, const std::vector<learn::EventInfo>& events, int grid, int channels);

// `tcva bench plan`: ms per plan, plans per second and GFLOP/s of the
// rollouts, for a freshly initialised model of this config predicting
// turbulence_class and collision under the off-road reward (eq. 11); medians
// over `repeats` plans after a warm-up
struct BenchPlanOptions {
  int threads = 2;
  int repeats = 20;
  int image_height = 72, image_width = 96;
  std::vector<double> camera_K, camera_T_robot_camera;  // row-major 3x3, 4x4
};
nlohmann::json bench_plan(const learn::ModelConfig& model, const PlanConfig& plan, const BenchPlanOptions& options);

}  // namespace tcva::plan
