#include "tcva/pipelines/loop/episode.h"

#include <memory>

#include "tcva/base/interrupt.h"

namespace tcva::pipelines {

std::vector<StepRecord> run_episode(physics::VehicleSim& sim, render::Renderer* renderer, const Policy& policy,
                                    int max_steps, const StepCallback& on_step) {
  std::vector<StepRecord> out;
  out.reserve(static_cast<std::size_t>(max_steps));
  render::Image image;
  for (int k = 0; k < max_steps; ++k) {
    // a safe point: the episode is dropped (collect, drive and tune redo it on resume)
    interrupt::check("an episode");
    Observation obs;
    obs.step = k;
    obs.pose = sim.pose();
    obs.speed = sim.speed();
    obs.last = out.empty() ? nullptr : &out.back().result;
    if (renderer) {
      image = renderer->render(sim.chassis_pose());
      obs.image = &image;
    }
    StepRecord rec;
    rec.action = policy(obs);
    rec.result = sim.step(rec.action);
    out.push_back(rec);
    if (on_step && !on_step(obs, rec)) break;
  }
  return out;
}

Policy scripted(const std::vector<physics::Action>& actions) {
  auto list = std::make_shared<std::vector<physics::Action>>(actions);
  return [list](const Observation& obs) {
    return obs.step < static_cast<int>(list->size()) ? (*list)[obs.step] : physics::Action{};
  };
}

std::optional<dataset::EpisodeEnd> episode_end(const physics::StepResult& r) {
  using dataset::EpisodeEnd;
  if (r.collision) return EpisodeEnd::collision;
  if (r.out_of_bounds) return EpisodeEnd::out_of_bounds;
  if (r.flipped) return EpisodeEnd::flipped;
  if (r.stuck) return EpisodeEnd::stuck;
  return std::nullopt;
}

}  // namespace tcva::pipelines
