// `tcva bench plan`: the planner's cost per control step on a freshly
// initialised network (the weights do not change the arithmetic)
#include <algorithm>
#include <chrono>

#include "tcva/learn/model.h"
#include "tcva/plan/event_model.h"
#include "tcva/plan/planner.h"

namespace tcva::plan {

// multiply-adds x 2 of one rollout step (action embedding, lower LSTM,
// attention, pooling, upper LSTM, heads), plus the per-rollout initial states;
// no-attention's pooled feature is the same every step and the engine folds it
// into the upper LSTM's bias, so its feature columns cost nothing per step.
// Trajectory attention's are counted as the model computes them (C x 4h): the
// engine pools each cell's gates instead (a handful of cells of 4h each), so
// its GFLOP/s is an effective rate
double rollout_flops(const learn::ModelConfig& m, const std::vector<learn::EventInfo>& events, int grid, int channels) {
  const double h = m.hidden, ea = m.action_embedding, e = m.image_embedding, H = m.horizon, G = grid, C = channels;
  double step = 2 * (3 * ea + ea * ea);
  double per_rollout = 0;
  const learn::AttentionKind kind = learn::model_type(m.type).attention;
  if (kind != learn::AttentionKind::mean) {
    step += 2 * 4 * h * (ea + h);
    if (learn::lower_init_from_image(m)) per_rollout += 2 * e * 2 * h;
    step += kind == learn::AttentionKind::points ? 2 * h * 3 + 10 * G : 2 * h * G + 3 * G;
    step += 2 * G * C;
  }
  step += 2 * 4 * h * ((kind == learn::AttentionKind::mean ? 0 : C) + ea + h);
  if (learn::upper_init_from_image(m)) per_rollout += 2 * e * 2 * h;
  for (const auto& ev : events) step += 2 * h * (ev.discrete ? ev.classes : ev.dims);
  return step * H + per_rollout;
}

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

nlohmann::json bench_plan(const learn::ModelConfig& model_config, const PlanConfig& plan_config, const BenchPlanOptions& o) {
  set_torch_threads(o.threads);
  learn::ModelConfig mc = model_config;
  mc.events = {{"turbulence_class", 1.0}, {"collision", 1.0}};
  const std::vector<learn::EventInfo> events{{"turbulence_class", true, 3, 1}, {"collision", true, 2, 1}};
  const learn::CameraGeometry camera =
      learn::CameraGeometry::from(o.camera_K, o.camera_T_robot_camera, o.image_height, o.image_width, mc);
  torch::manual_seed(1);
  learn::TcvaModel net(mc, events, camera);
  PlanConfig pc = plan_config;
  pc.rewards = {RewardTermConfig{}};  // offroad, eq. 11
  pc.lock = PlanLock::off;
  pc.top_rollouts = 0;
  Planner planner(pc, wrap_model(net, o.image_height, o.image_width));

  // a fixed noise image: the cost does not depend on its content
  Rng rng(7);
  std::vector<std::uint8_t> image(static_cast<std::size_t>(o.image_height) * o.image_width * 3);
  for (auto& p : image) p = static_cast<std::uint8_t>(rng.below(256));
  PlanInput in;
  in.rgb = image.data();
  in.height = o.image_height;
  in.width = o.image_width;
  // a history network reads past frames: the same image, the vehicle a step ahead in each
  for (int k = 0; k < planner.history(); ++k) {
    in.history_rgb.push_back(image.data());
    in.history_points.push_back({0.5 * (planner.history() - k), 0.0});
  }
  for (int k = 0; k < 3; ++k) planner.plan(in, rng);  // warm-up: allocator, thread pool
  std::vector<double> ms;
  for (int k = 0; k < o.repeats; ++k) ms.push_back(planner.plan(in, rng).ms);

  const double flops = rollout_flops(mc, events, camera.grid_h * camera.grid_w, 64) * pc.cem.samples * pc.cem.iterations;
  const double med = median(ms);
  nlohmann::json j;
  j["model"] = mc.type;
  j["hidden"] = mc.hidden;
  j["horizon"] = mc.horizon;
  j["samples"] = pc.cem.samples;
  j["iterations"] = pc.cem.iterations;
  j["threads"] = o.threads;
  j["repeats"] = o.repeats;
  j["statistic"] = "median";
  j["ms_per_plan"] = med;
  j["ms_per_plan_min"] = *std::min_element(ms.begin(), ms.end());
  j["ms_per_plan_max"] = *std::max_element(ms.begin(), ms.end());
  j["plans_per_s"] = 1000.0 / med;
  j["rollout_gflop_per_plan"] = flops * 1e-9;
  j["gflops"] = flops * 1e-9 / (med * 1e-3);
  return j;
}

}  // namespace tcva::plan
