#pragma once
// the closed loop every stage drives: observe (render the camera), decide (a
// policy), act (one control step of physics). `tcva sim` runs it with a
// scripted policy; collection and planning run it with theirs, so the loops
// cannot drift apart.
#include <functional>
#include <optional>
#include <vector>

#include "tcva/dataset/episode_end.h"

#include "tcva/physics/vehicle_sim.h"
#include "tcva/render/renderer.h"

namespace tcva::pipelines {

struct StepRecord {
  physics::Action action;
  physics::StepResult result;
};

// what a policy sees before choosing the action of a control step
struct Observation {
  int step = 0;                       // control step index
  const render::Image* image = nullptr;  // camera frame now (null when not rendering)
  physics::Pose pose;                 // pose now
  double speed = 0;
  const physics::StepResult* last = nullptr;  // the previous step's result (null at the first)
};

using Policy = std::function<physics::Action(const Observation&)>;
// called after each step with the observation it acted on; return false to stop
using StepCallback = std::function<bool(const Observation&, const StepRecord&)>;

// runs up to max_steps control steps; renders only when a renderer is given
std::vector<StepRecord> run_episode(physics::VehicleSim& sim, render::Renderer* renderer, const Policy& policy,
                                    int max_steps, const StepCallback& on_step = {});

// a policy that replays a fixed action list
Policy scripted(const std::vector<physics::Action>& actions);

// the one rule for the event that ends an episode at this step, if any:
// collision, then out_of_bounds, then flipped, then stuck (dataset::EpisodeEnd's order)
std::optional<dataset::EpisodeEnd> episode_end(const physics::StepResult& r);

}  // namespace tcva::pipelines
