#include "tcva/plan/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <optional>
#include <thread>

#include "tcva/base/error.h"
#include "tcva/plan/event_model.h"
#include "tcva/plan/rewards.h"

namespace tcva::plan {

namespace {

// CEM ranks NaN last, so a model that predicts NaN everywhere would still
// "plan": the first sample, blindly. Refuse instead.
void require_finite(const CemResult& r, const char* stage) {
  if (!std::isfinite(r.best_reward))
    throw Error(std::string("the ") + stage + " planner found no sequence with a finite reward (best " +
                             std::to_string(r.best_reward) + "): the model's predictions are NaN or infinite");
}

ActionDim lock_dim(PlanLock mode, bool lock_now) {
  if (mode == PlanLock::joint) return ActionDim::bernoulli();
  if (mode == PlanLock::on) return ActionDim::fixed(1);
  if (mode == PlanLock::two_stage) return ActionDim::fixed(lock_now ? 1 : 0);
  return ActionDim::fixed(0);
}

// scores [n, H, 3] sequences with a model and a reward, without autograd
struct ModelObjective {
  EventModel& model;
  const Reward& reward;
  RewardContext ctx;
  int H;
  void operator()(const std::vector<float>& actions, int n, std::vector<float>& rewards) {
    c10::InferenceMode guard;
    torch::Tensor a = torch::from_blob(const_cast<float*>(actions.data()), {n, H, 3}, torch::kFloat32);
    RewardContext c = ctx;
    c.actions = a;
    torch::Tensor r = reward(model.rollout(a), c).contiguous();
    std::copy(r.data_ptr<float>(), r.data_ptr<float>() + n, rewards.begin());
  }
};

}  // namespace

struct Planner::Impl {
  PlanConfig config;
  std::unique_ptr<EventModel> model, lock_model;
  Reward reward;
  std::optional<Reward> lock_reward;
  Cem cem, lock_cem;

  Impl(const PlanConfig& c, std::unique_ptr<EventModel> m, std::unique_ptr<EventModel> lm)
      : config(c),
        model(std::move(m)),
        lock_model(std::move(lm)),
        reward(c.rewards, model->events()),
        cem(c.cem, model->horizon(), {ActionDim::gaussian(c.steer_min, c.steer_max), ActionDim::fixed(1), lock_dim(c.lock, false)}),
        lock_cem(c.lock_stage.cem, lock_model ? lock_model->horizon() : 1,
                 {ActionDim::fixed(0), ActionDim::fixed(1), ActionDim::bernoulli()}) {
    if (lock_model) lock_reward.emplace(c.lock_stage.rewards, lock_model->events());
  }
};

Planner::Planner(const PlanConfig& c, std::unique_ptr<EventModel> model, std::unique_ptr<EventModel> lock_model) {
  if (!model) throw Error("the planner needs a model");
  if (c.steer_min > c.steer_max)
    throw Error("plan.steer_min " + std::to_string(c.steer_min) + " is above plan.steer_max " + std::to_string(c.steer_max));
  if (c.lock == PlanLock::two_stage && !lock_model) throw Error("plan.lock is two_stage but no lock model (checkpoint) was given");
  if (c.lock != PlanLock::two_stage && lock_model)
    throw Error("a lock model was given but plan.lock is '" + schema::name_of(c.lock) + "', not two_stage");
  impl_ = std::make_unique<Impl>(c, std::move(model), std::move(lock_model));
}
Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

int Planner::horizon() const { return impl_->model->horizon(); }
bool Planner::needs_goal() const { return impl_->reward.needs_goal() || (impl_->lock_reward && impl_->lock_reward->needs_goal()); }
int Planner::history() const {
  return std::max(impl_->model->history(), impl_->lock_model ? impl_->lock_model->history() : 0);
}
const PlanConfig& Planner::config() const { return impl_->config; }
const Cem& Planner::cem() const { return impl_->cem; }

void Planner::reset() {
  impl_->cem.reset();
  impl_->lock_cem.reset();
}

PlanOutput Planner::plan(const PlanInput& in, Rng& rng) {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& p = *impl_;
  if (!in.rgb || in.height <= 0 || in.width <= 0) throw Error("the planner needs a camera frame");
  c10::InferenceMode guard;
  torch::Tensor image = torch::from_blob(const_cast<std::uint8_t*>(in.rgb), {1, in.height, in.width, 3}, torch::kUInt8);
  RewardContext ctx;
  if (in.goal) {
    const double n = std::hypot((*in.goal)[0], (*in.goal)[1]);
    if (n > 1e-9) ctx.goal = torch::tensor({static_cast<float>((*in.goal)[0] / n), static_cast<float>((*in.goal)[1] / n)});
    else ctx.goal = torch::zeros({2});
  }
  if (needs_goal() && !ctx.goal.defined()) throw Error("the reward needs a goal, and none was given");

  // the past frames, for models with a history network
  auto history_of = [&](const EventModel& m) {
    learn::History h;
    const int P = m.history();
    if (P == 0) return h;
    if (static_cast<int>(in.history_rgb.size()) < P || in.history_points.size() != in.history_rgb.size())
      throw Error("the model reads " + std::to_string(P) + " past frames and their points, the planner was given " +
                                  std::to_string(in.history_rgb.size()));
    const std::size_t first = in.history_rgb.size() - static_cast<std::size_t>(P), frame = static_cast<std::size_t>(in.height) * in.width * 3;
    h.images = torch::empty({1, P, in.height, in.width, 3}, torch::kUInt8);
    h.points = torch::empty({1, P, 2});
    for (int k = 0; k < P; ++k) {
      std::memcpy(h.images[0][k].data_ptr<std::uint8_t>(), in.history_rgb[first + k], frame);
      h.points[0][k][0] = static_cast<float>(in.history_points[first + k][0]);
      h.points[0][k][1] = static_cast<float>(in.history_points[first + k][1]);
    }
    return h;
  };

  // stage 1: steering (and the lock when joint) over the full horizon
  p.model->observe(image, history_of(*p.model));
  const int H = p.model->horizon();
  p.cem.set_fixed(1, in.throttle);
  if (p.config.lock != PlanLock::joint) p.cem.set_fixed(2, lock_dim(p.config.lock, in.lock_now).value);
  ModelObjective objective{*p.model, p.reward, ctx, H};
  CemResult r = p.cem.optimize(std::ref(objective), rng, p.config.top_rollouts);
  require_finite(r, "steering");

  PlanOutput out;
  out.plan = r.best;
  out.reward = r.best_reward;
  out.steer = r.best[0];
  out.throttle = in.throttle;
  out.lock = r.best[2] > 0.5f;

  // stage 2: the lock over the lock model's short horizon, given the planned steering
  if (p.lock_model) {
    p.lock_model->observe(image, history_of(*p.lock_model));
    const int Hl = p.lock_model->horizon();
    p.lock_cem.set_fixed(1, in.throttle);
    ModelObjective lock_objective{*p.lock_model, *p.lock_reward, ctx, Hl};
    auto with_steering = [&](const std::vector<float>& actions, int n, std::vector<float>& rewards) {
      std::vector<float> a = actions;
      for (int k = 0; k < n; ++k)
        for (int t = 0; t < Hl; ++t) a[(static_cast<std::size_t>(k) * Hl + t) * 3] = r.best[std::min(t, H - 1) * 3];
      lock_objective(a, n, rewards);
    };
    CemResult lr = p.lock_cem.optimize(with_steering, rng);
    require_finite(lr, "lock");
    out.lock = lr.best[2] > 0.5f;
    for (int t = 0; t < std::min(H, Hl); ++t) out.plan[t * 3 + 2] = lr.best[t * 3 + 2];
  }

  // the plan's time: what follows is for pictures only
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  // the best rollouts, with the ground points the model attends to and its attention masks
  for (std::size_t k = 0; k < r.top.size(); ++k) out.top.push_back({r.top[k], r.top_rewards[k], {}, {}, 0, 0});
  if (in.want_paths && !out.top.empty()) {
    std::vector<float> flat;
    for (const auto& t : out.top) flat.insert(flat.end(), t.actions.begin(), t.actions.end());
    const auto n = static_cast<std::int64_t>(out.top.size());
    learn::Prediction pred = p.model->explain(torch::from_blob(flat.data(), {n, H, 3}, torch::kFloat32));
    if (pred.attention_xy.defined()) {
      torch::Tensor xy = pred.attention_xy.contiguous();
      const float* d = xy.data_ptr<float>();
      for (std::int64_t k = 0; k < n; ++k)
        for (int t = 0; t < H; ++t) out.top[k].path.push_back({d[(k * H + t) * 2], d[(k * H + t) * 2 + 1]});
    }
    const auto grid = p.model->attention_grid();
    const auto cells = p.model->attention_cells();
    if (pred.masks.defined() && grid[0] * grid[1] == pred.masks.size(-1)) {
      torch::Tensor m = pred.masks.sum(1).contiguous();  // [n, G]
      for (std::int64_t k = 0; k < n; ++k) {
        out.top[k].mask.assign(m[k].data_ptr<float>(), m[k].data_ptr<float>() + m.size(1));
        out.top[k].mask_rows = grid[0];
        out.top[k].mask_cols = grid[1];
        out.top[k].mask_cell_px = cells[0];
        out.top[k].mask_origin_px = cells[1];
      }
    }
  }
  return out;
}

Planner load_planner(const PlanConfig& config, const std::string& checkpoint, const std::string& lock_checkpoint) {
  return Planner(config, load_event_model(checkpoint), lock_checkpoint.empty() ? nullptr : load_event_model(lock_checkpoint));
}

void set_torch_threads(int threads) {
  torch::set_num_threads(threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
}

}  // namespace tcva::plan
