#include "tcva/pipelines/loop/drive.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "tcva/base/error.h"
#include "tcva/base/files.h"
#include "tcva/base/json_integer.h"
#include "tcva/base/statistics.h"
#include "tcva/pipelines/loop/csv.h"
#include "tcva/pipelines/loop/episode.h"
#include "tcva/pipelines/loop/exploration.h"
#include "tcva/pipelines/loop/images.h"
#include "tcva/pipelines/loop/progress.h"
#include "tcva/plan/planner.h"
#include "tcva/render/camera.h"
#include "tcva/render/renderer.h"
#include "tcva/worldgen/world_io.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {

namespace {

// axle_grounds beside the terrain classes: split, mixed, airborne
constexpr int kGroundsBesideClasses = 3;

// stream labels of an episode seed's random generators
constexpr std::uint64_t kStartStream = 0x57a27, kPlanStream = 0x91a2, kRandomStream = 0xe8b1;

double distance_to(const worldgen::Goal& g, double x, double y) { return std::hypot(g.x - x, g.y - y); }

// what the policy leaves for the pictures and steps.csv
struct StepInfo {
  double plan_ms = 0;
  float predicted = 0;
  int ground = 0;  // axle_ground at the end of the step
};

struct Frame {
  cv::Mat image;  // BGR, scaled
  int step = 0;
};

constexpr int kStripScale = 4;

// robot-frame points of a rollout: the model's attention points when it has
// them, else a kinematic bicycle at the current speed
std::vector<Eigen::Vector3d> rollout_points(const plan::Rollout& r, const TcvaConfig& c, double speed) {
  std::vector<Eigen::Vector3d> pts;
  const double z = c.model.ground_z;
  if (!r.path.empty()) {
    for (const auto& p : r.path) pts.emplace_back(p[0], p[1], z);
    return pts;
  }
  const double dt = 1.0 / c.sim.control_rate, v = std::max(1.0, speed);
  const double max_steer = c.vehicle.max_steer_deg * M_PI / 180.0;
  double x = 0, y = 0, yaw = 0;
  for (std::size_t t = 0; t < r.actions.size() / 3; ++t) {
    const double w = v * std::tan(r.actions[t * 3] * max_steer) / c.vehicle.wheelbase;
    for (int k = 0; k < 4; ++k) {
      x += v * std::cos(yaw) * dt / 4;
      y += v * std::sin(yaw) * dt / 4;
      yaw += w * dt / 4;
    }
    pts.emplace_back(x, y, z);
  }
  return pts;
}

// a first-person frame with the best rollouts projected into it (paper fig. 7)
cv::Mat strip_frame(const render::Image& img, const std::vector<plan::Rollout>& top, const render::Camera& cam, const TcvaConfig& c,
                    double speed, int step) {
  cv::Mat big;
  cv::resize(to_bgr(img), big, cv::Size(), kStripScale, kStripScale, cv::INTER_NEAREST);
  // the chosen rollout's attention, summed over the horizon, in red over its cells
  if (!top.empty() && !top[0].mask.empty()) {
    const auto& m = top[0].mask;
    const float peak = *std::max_element(m.begin(), m.end());
    // cell (r, q) is centred at pixel (origin + q cell, origin + r cell): its square, clipped to the frame
    const double cell_px = top[0].mask_cell_px * kStripScale, origin = top[0].mask_origin_px * kStripScale;
    const cv::Rect frame(0, 0, big.cols, big.rows);
    for (int r = 0; r < top[0].mask_rows && peak > 0; ++r)
      for (int q = 0; q < top[0].mask_cols; ++q) {
        const double a = 0.65 * m[static_cast<std::size_t>(r * top[0].mask_cols + q)] / peak;
        if (a < 0.02) continue;
        const cv::Rect square(static_cast<int>(std::lround(origin + (q - 0.5) * cell_px)),
                              static_cast<int>(std::lround(origin + (r - 0.5) * cell_px)), static_cast<int>(std::lround(cell_px)),
                              static_cast<int>(std::lround(cell_px)));
        const cv::Rect inside = square & frame;
        if (inside.empty()) continue;
        cv::Mat cell = big(inside);
        cv::addWeighted(cell, 1 - a, cv::Mat(cell.size(), cell.type(), cv::Scalar(40, 40, 255)), a, 0, cell);
      }
  }
  for (int k = static_cast<int>(top.size()) - 1; k >= 0; --k) {
    std::vector<cv::Point> line;
    for (const auto& p : rollout_points(top[k], c, speed))
      if (auto uv = cam.project(p)) line.emplace_back(static_cast<int>(std::lround((*uv)[0] * kStripScale)),
                                                      static_cast<int>(std::lround((*uv)[1] * kStripScale)));
    const cv::Scalar colour = k == 0 ? cv::Scalar(60, 230, 60) : cv::Scalar(40, 200, 230);
    if (line.size() > 1) cv::polylines(big, line, false, colour, k == 0 ? 2 : 1, cv::LINE_AA);
    for (const auto& q : line) cv::circle(big, q, k == 0 ? 3 : 2, colour, cv::FILLED, cv::LINE_AA);
  }
  std::string label = fmt::format("step {}", step);
  if (!top.empty()) label += fmt::format("  R {:.1f}", top[0].reward);
  cv::putText(big, label, cv::Point(6, 16), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  // a warning rather than rollouts that show nothing
  std::vector<float> rewards;
  for (const auto& r : top) rewards.push_back(r.reward);
  if (const std::string w = strip_warning(rewards); !w.empty())
    cv::putText(big, w, cv::Point(6, big.rows - 8), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(60, 60, 255), 1, cv::LINE_AA);
  return big;
}

// every episode's path over the world's preview: a colour per episode, or on a
// world with a goal (where the lock is the question) blue, and orange where locked
cv::Mat paths_picture(const worldgen::World& world, const std::vector<std::vector<physics::Pose>>& paths,
                      const std::vector<std::vector<bool>>& locks, const std::vector<EpisodeMetrics>& episodes) {
  cv::Mat img = worldgen::preview_image(world, 900);
  const worldgen::PreviewFrame f = worldgen::preview_frame(world, 900);
  auto px = [&](double x, double y) {
    auto p = f.pixel(x, y);
    return cv::Point(static_cast<int>(std::lround(p[0])), static_cast<int>(std::lround(p[1])));
  };
  static const cv::Scalar palette[] = {{255, 80, 80}, {80, 80, 255}, {255, 255, 80}, {255, 80, 255}, {80, 255, 255}, {255, 160, 40}};
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const bool by_lock = world.data().goal.has_value();
    const cv::Scalar col = by_lock ? cv::Scalar(220, 110, 30) : palette[k % 6], locked(0, 140, 255);
    std::vector<cv::Point> line{px(episodes[k].start.x, episodes[k].start.y)};
    for (const auto& p : paths[k]) line.push_back(px(p.x, p.y));
    cv::polylines(img, line, false, col, 2, cv::LINE_AA);
    if (by_lock)
      for (std::size_t i = 0; i + 1 < line.size(); ++i)
        if (locks[k][i]) cv::line(img, line[i], line[i + 1], locked, 3, cv::LINE_AA);
    cv::circle(img, line.front(), 4, col, cv::FILLED, cv::LINE_AA);
    if (episodes[k].end != dataset::kTimeLimit && episodes[k].end != dataset::kGoal) {
      cv::drawMarker(img, line.back(), cv::Scalar(0, 0, 255), cv::MARKER_TILTED_CROSS, 12, 2, cv::LINE_AA);
    }
  }
  return img;
}

nlohmann::json stats(const std::vector<double>& v) {
  nlohmann::json j;
  const MeanSd m = mean_sd(v);  // the report's one definition: sample σ, 0 for one value
  j["mean"] = m.mean;
  j["std"] = m.sd;
  j["min"] = v.empty() ? 0.0 : *std::min_element(v.begin(), v.end());
  j["max"] = v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
  j["n"] = v.size();
  return j;
}

nlohmann::json summarize(const std::vector<EpisodeMetrics>& eps, const std::string& policy,
                         const std::vector<worldgen::TerrainClass>& classes) {
  nlohmann::json j;
  j["policy"] = policy;
  j["episodes"] = eps.size();
  auto column = [&](auto get) {
    std::vector<double> v;
    for (const auto& e : eps) v.push_back(get(e));
    return stats(v);
  };
  j["offroad_return"] = column([](const EpisodeMetrics& e) { return e.offroad_return; });
  j["percent_completed"] = column([](const EpisodeMetrics& e) { return e.percent_completed; });
  j["distance_driven"] = column([](const EpisodeMetrics& e) { return e.distance_driven; });
  j["seconds"] = column([](const EpisodeMetrics& e) { return e.seconds; });
  if (!eps.empty() && eps.front().has_goal) {
    j["route_percent"] = column([](const EpisodeMetrics& e) { return e.route_percent; });
    j["rate_to_goal"] = column([](const EpisodeMetrics& e) { return e.rate_to_goal; });
  }
  j["lock_usage"] = column([](const EpisodeMetrics& e) { return e.lock_usage; });
  j["slips_per_100m"] = column([](const EpisodeMetrics& e) { return e.slips_per_100m; });
  // pooled over all episodes' steps: where the lock was used, where it slipped, and the traction deficit locked and open,
  // per terrain class under the chassis and per ground under the driven axles
  const auto pool = [&](GroundTally EpisodeMetrics::*tally, const std::vector<std::string>& names) {
    nlohmann::json out;
    for (std::size_t k = 0; k < names.size(); ++k) {
      long long steps = 0, locked = 0, slips = 0;
      double deficit_locked = 0, deficit_open = 0;
      for (const auto& e : eps) {
        const GroundTally& t = e.*tally;
        if (k >= t.kinds()) continue;  // an episode recorded before this kind of ground was
        steps += t.steps[k];
        locked += t.locked[k];
        slips += t.slips[k];
        deficit_locked += t.deficit_locked.empty() ? 0.0 : t.deficit_locked[k];
        deficit_open += t.deficit_open.empty() ? 0.0 : t.deficit_open[k];
      }
      nlohmann::json& kj = out[names[k]];
      kj["steps"] = steps;
      kj["lock_usage"] = steps > 0 ? static_cast<double>(locked) / steps : 0.0;
      kj["slip_rate"] = steps > 0 ? static_cast<double>(slips) / steps : 0.0;
      kj["deficit_locked"] = locked > 0 ? deficit_locked / locked : 0.0;
      kj["deficit_open"] = steps > locked ? deficit_open / (steps - locked) : 0.0;
    }
    return out;
  };
  std::vector<std::string> class_names;
  for (const auto& c : classes) class_names.push_back(c.name);
  j["by_terrain"] = pool(&EpisodeMetrics::by_terrain, class_names);
  j["by_axle_ground"] = pool(&EpisodeMetrics::by_ground, axle_grounds(classes));
  if (policy == "planner") j["plan_ms"] = column([](const EpisodeMetrics& e) { return e.mean_plan_ms; });
  std::map<std::string, int> ends;
  for (const auto& e : eps) ends[e.end] += 1;
  j["ends"] = ends;
  return j;
}

std::string episodes_csv(const std::vector<EpisodeMetrics>& eps) {
  std::string s =
      "episode,seed,start_x,start_y,start_yaw,steps,seconds,end,offroad_return,percent_completed,route_percent,rate_to_goal,"
      "final_distance,distance_driven,mean_plan_ms,lock_usage,slips_per_100m\n";
  for (std::size_t k = 0; k < eps.size(); ++k) {
    const auto& e = eps[k];
    s += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", k, e.seed, e.start.x, e.start.y, e.start.yaw, e.steps,
                     e.seconds, e.end, e.offroad_return, e.percent_completed, e.has_goal ? fmt::format("{}", e.route_percent) : "",
                     e.has_goal ? fmt::format("{}", e.rate_to_goal) : "", e.has_goal ? fmt::format("{}", e.final_distance) : "",
                     e.distance_driven, e.mean_plan_ms, e.lock_usage, e.slips_per_100m);
  }
  return s;
}

// steering towards the goal, as a driver who sees the hill top would
double goal_steer(const physics::Pose& pose, const worldgen::Goal& g, double gain) {
  const double bearing = std::remainder(std::atan2(g.y - pose.y, g.x - pose.x) - pose.yaw, 2 * M_PI);
  return std::clamp(gain * bearing, -1.0, 1.0);
}

// the metrics of one finished episode (m carries its seed and start)
void score_episode(EpisodeMetrics& m, const std::vector<StepRecord>& records, const std::vector<StepInfo>& info,
                   const std::string& end, int max_steps, int K, int n_terrain, const std::optional<worldgen::Goal>& goal,
                   double control_rate) {
  // K turbulence classes: the offroad return counts +K for class 0 ... +1 for the roughest
  m.steps = static_cast<int>(records.size());
  m.seconds = m.steps / control_rate;
  m.end = end;
  m.by_terrain.reset(static_cast<std::size_t>(n_terrain));
  m.by_ground.reset(static_cast<std::size_t>(n_terrain + kGroundsBesideClasses));
  double px = m.start.x, py = m.start.y, ms = 0;
  int locked = 0, slips = 0;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const auto& r = records[i].result;
    if (!episode_end(r)) m.offroad_return += K - r.turbulence_class;
    m.distance_driven += std::hypot(r.pose.x - px, r.pose.y - py);
    px = r.pose.x;
    py = r.pose.y;
    ms += info[i].plan_ms;
    locked += records[i].action.lock;
    slips += r.slip;
    const bool lock = records[i].action.lock;
    if (r.terrain >= 0 && r.terrain < n_terrain) m.by_terrain.add(static_cast<std::size_t>(r.terrain), lock, r.slip, r.traction_deficit);
    m.by_ground.add(static_cast<std::size_t>(info[i].ground), lock, r.slip, r.traction_deficit);
  }
  m.mean_plan_ms = records.empty() ? 0 : ms / static_cast<double>(records.size());
  m.lock_usage = records.empty() ? 0 : static_cast<double>(locked) / static_cast<double>(records.size());
  m.slips_per_100m = m.distance_driven > 1 ? 100.0 * slips / m.distance_driven : 0.0;
  m.percent_completed = end == dataset::kTimeLimit || end == dataset::kGoal ? 100.0 : 100.0 * m.steps / max_steps;
  if (goal) {
    const double d0 = distance_to(*goal, m.start.x, m.start.y);
    m.final_distance = distance_to(*goal, px, py);
    const double route = std::max(1e-9, d0 - goal->radius);
    m.route_percent = end == dataset::kGoal ? 100.0 : 100.0 * std::clamp((d0 - m.final_distance) / route, 0.0, 1.0);
    m.rate_to_goal = m.seconds > 0 ? (d0 - m.final_distance) / m.seconds : 0.0;
  }
}

}  // namespace

std::vector<std::uint64_t> episode_seeds(const DriveConfig& c) {
  if (!c.seeds.empty()) return c.seeds;
  std::vector<std::uint64_t> s;
  for (int k = 1; k <= c.episodes; ++k) s.push_back(static_cast<std::uint64_t>(k));
  return s;
}

std::vector<std::uint64_t> episode_seeds(const DriveConfig& c, int n) {
  std::vector<std::uint64_t> s = episode_seeds(c);
  if (n < static_cast<int>(s.size())) s.resize(static_cast<std::size_t>(std::max(0, n)));
  for (std::uint64_t k = 1; static_cast<int>(s.size()) < n; ++k)
    if (std::find(s.begin(), s.end(), k) == s.end()) s.push_back(k);
  return s;
}

worldgen::Pose2 episode_start(const worldgen::World& world, std::uint64_t seed) {
  Rng rng(derive_seed(seed, kStartStream));
  return world.sample_spawn(rng);
}

namespace {

// what drive.policy needs before the first episode: the scripted actions, or
// the planner and its model; a policy that needs a goal in a world without one is refused
void prepare_policy(const TcvaConfig& c, const worldgen::World& world, const DriveOptions& o, std::vector<physics::Action>& script,
                    std::optional<plan::Planner>& planner) {
  const DrivePolicy policy = c.drive.policy;
  if (policy == DrivePolicy::scripted) {
    if (o.actions_csv.empty()) throw Error("drive.policy scripted needs --actions CSV");
    script = read_actions_csv(o.actions_csv, c.sim.control_rate);
  } else if (policy == DrivePolicy::planner) {
    if (o.checkpoint.empty()) throw Error("drive.policy planner needs --checkpoint DIR");
    plan::set_torch_threads(o.threads);
    planner.emplace(plan::load_planner(c.plan, o.checkpoint, o.lock_checkpoint));
    if (planner->needs_goal() && !world.data().goal)
      throw Error("the reward needs a goal, and world '" + world.id() + "' has none");
  } else if (policy == DrivePolicy::goal && !world.data().goal) {
    throw Error("drive.policy goal steers to the world's goal, and world '" + world.id() + "' has none");
  }
}

// the frames and poses an episode has seen so far (a history network reads the last ones)
struct SeenSoFar {
  std::vector<std::vector<std::uint8_t>> frames;
  std::vector<physics::Pose> poses;
};

// what the planner plans from at a step: the image, the throttle rule's
// throttle, the lock now, the goal in the robot frame, and for a history
// network of `history` steps the frames of steps t-P .. t-1 (clamped at the start, as in training)
plan::PlanInput planner_input(const TcvaConfig& c, const Observation& obs, bool lock_now, const std::optional<worldgen::Goal>& goal,
                              int history, SeenSoFar& seen) {
  plan::PlanInput in;
  in.rgb = obs.image->rgb.data();
  in.height = obs.image->height;
  in.width = obs.image->width;
  in.throttle = throttle_command(c.collect.exploration.throttle, obs.speed, c.vehicle.no_load_speed);
  in.lock_now = lock_now;
  if (goal) in.goal = learn::in_robot_frame(obs.pose.x, obs.pose.y, obs.pose.yaw, goal->x, goal->y);
  if (history > 0) {
    seen.frames.push_back(obs.image->rgb);
    seen.poses.push_back(obs.pose);
    for (int j = 0; j < history; ++j) {
      const auto k = static_cast<std::size_t>(std::max(0, obs.step - history + j));
      in.history_rgb.push_back(seen.frames[k].data());
      in.history_points.push_back(learn::in_robot_frame(seen.poses[k].x, seen.poses[k].y, seen.poses[k].yaw, obs.pose.x, obs.pose.y));
    }
  }
  return in;
}

// the one place a drive.policy becomes the action at a step: the scripted
// actions, the collection's random exploration, straight ahead or towards the
// goal at the exploration's throttle, or the planner (`plan`, which holds the
// planner's episode state)
Policy policy_of(const TcvaConfig& c, const std::optional<worldgen::Goal>& goal, Policy replay, Explorer& explorer, Policy plan) {
  const auto throttle = [&c](const Observation& obs) {
    return throttle_command(c.collect.exploration.throttle, obs.speed, c.vehicle.no_load_speed);
  };
  switch (c.drive.policy) {
    case DrivePolicy::scripted: return replay;
    case DrivePolicy::random: return [&explorer](const Observation& obs) { return explorer(obs); };
    case DrivePolicy::straight: return [throttle](const Observation& obs) { return physics::Action{0.0, throttle(obs), false}; };
    case DrivePolicy::goal:
      return [throttle, g = *goal, gain = c.drive.goal_gain](const Observation& obs) {
        return physics::Action{goal_steer(obs.pose, g, gain), throttle(obs), false};
      };
    case DrivePolicy::planner: return plan;
  }
  throw std::logic_error("policy_of: an unnamed drive.policy");
}

// drive.lock's rule over a policy's lock: as it chose, never, always, or the expert rule
Policy with_lock_rule(DriveLock rule, Policy policy, ExpertLock& expert) {
  if (rule == DriveLock::policy) return policy;
  return [rule, policy = std::move(policy), &expert](const Observation& obs) {
    physics::Action a = policy(obs);
    a.lock = rule == DriveLock::on || (rule == DriveLock::expert && expert(obs.last));
    return a;
  };
}

// the episode's rows of steps.csv: one per step with the action, the outcome and the planner's time and reward
std::string steps_rows(std::size_t episode, std::uint64_t seed, const std::vector<StepRecord>& records, const std::vector<StepInfo>& info) {
  std::string rows;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const auto& a = records[i].action;
    const auto& r = records[i].result;
    rows += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", episode, seed, i, r.pose.x, r.pose.y, r.pose.yaw, r.speed,
                        a.steer, a.throttle, a.lock ? 1 : 0, r.terrain, r.turbulence_class, r.collision ? 1 : 0, r.slip ? 1 : 0,
                        info[i].plan_ms, info[i].predicted);
  }
  return rows;
}

}  // namespace

std::vector<DrivenEpisode> drive_episodes(const TcvaConfig& c, const worldgen::World& world, const DriveOptions& o, int first,
                                          int count) {
  const DriveConfig& dc = c.drive;
  std::vector<physics::Action> script;
  std::optional<plan::Planner> planner;
  prepare_policy(c, world, o, script, planner);
  const bool write = !o.out_dir.empty();
  const fs::path out(o.out_dir);
  if (write) fs::create_directories(out / "episodes");

  physics::VehicleSim sim(world, c.vehicle, c.sim);
  std::unique_ptr<render::Renderer> renderer;
  const render::Camera camera(c.camera);
  const int K = static_cast<int>(c.sim.sensors.turbulence_bins.size()) + 1;
  const int max_steps = std::max(1, static_cast<int>(std::lround(dc.seconds * c.sim.control_rate)));
  const std::optional<worldgen::Goal> goal = world.data().goal;
  const std::vector<std::uint64_t> seeds = episode_seeds(dc);
  const std::size_t begin = static_cast<std::size_t>(std::clamp(first, 0, static_cast<int>(seeds.size())));
  const std::size_t stop = count < 0 ? seeds.size() : std::min(seeds.size(), begin + static_cast<std::size_t>(count));

  std::vector<DrivenEpisode> driven;
  const long long todo = static_cast<long long>(stop - begin) * max_steps;
  Progress bar(todo, o.progress, "drive " + schema::name_of(dc.policy), "steps");
  long long done_steps = 0;
  for (std::size_t k = begin; k < stop; ++k) {
    const std::uint64_t seed = seeds[k];
    EpisodeMetrics m;
    m.seed = seed;
    m.start = episode_start(world, seed);
    m.has_goal = goal.has_value();
    sim.reset(m.start);
    if (planner) planner->reset();
    Rng plan_rng(derive_seed(seed, kPlanStream));
    Explorer explorer(c.collect.exploration, c.sim.control_rate, c.vehicle.no_load_speed, derive_seed(seed, kRandomStream));
    const Policy replay = scripted(script);
    const bool strip = write && o.pictures && static_cast<int>(k) < dc.frame_strips;
    if ((planner || strip) && !renderer) renderer = std::make_unique<render::Renderer>(world, c.camera, c.render);

    bool lock_now = false;
    plan::PlanOutput last;
    SeenSoFar seen;  // this episode's frames and poses so far (models with a history network)
    std::vector<StepInfo> info;
    std::vector<cv::Mat> frames;
    ExpertLock expert(c.collect.exploration.lock.expert_hold_steps);
    // the policy's action, then drive.lock's rule over its lock
    const Policy plan = [&](const Observation& obs) {
      plan::PlanInput in = planner_input(c, obs, lock_now, goal, planner->history(), seen);
      in.want_paths = strip && obs.step % dc.strip_every == 0;
      last = planner->plan(in, plan_rng);
      return physics::Action{last.steer, last.throttle, last.lock};
    };
    const Policy policy = with_lock_rule(dc.lock, policy_of(c, goal, replay, explorer, plan), expert);
    std::string end = dataset::kTimeLimit;
    const int steps_allowed = dc.policy == DrivePolicy::scripted ? std::min<int>(max_steps, static_cast<int>(script.size())) : max_steps;
    auto records = run_episode(sim, planner || strip ? renderer.get() : nullptr, policy, steps_allowed,
                               [&](const Observation& obs, const StepRecord& rec) {
                                 lock_now = rec.action.lock;
                                 info.push_back({planner ? last.ms : 0.0, planner ? last.reward : 0.f, axle_ground(sim.wheels(), world.classes())});
                                 if (strip && obs.image && obs.step % dc.strip_every == 0 && static_cast<int>(frames.size()) < dc.strip_frames)
                                   frames.push_back(strip_frame(*obs.image, planner ? last.top : std::vector<plan::Rollout>{}, camera, c,
                                                                obs.speed, obs.step));
                                 bar.update(++done_steps, todo);
                                 if (auto why = episode_end(rec.result)) {
                                   end = dataset::end_name(*why);
                                   return false;
                                 }
                                 if (goal && distance_to(*goal, rec.result.pose.x, rec.result.pose.y) <= goal->radius) {
                                   end = dataset::kGoal;
                                   return false;
                                 }
                                 return true;
                               });
    done_steps = static_cast<long long>(k + 1 - begin) * max_steps;

    score_episode(m, records, info, end, max_steps, K, static_cast<int>(world.classes().size()), goal, c.sim.control_rate);
    DrivenEpisode d;
    d.index = static_cast<int>(k);
    d.metrics = m;
    for (const auto& rec : records) {
      d.path.push_back(rec.result.pose);
      d.locks.push_back(rec.action.lock);
    }

    if (write) {
      files::write_atomic((out / "episodes" / episode_file(d.index, seed)).string(),
                          trajectory_csv(records, c.sim.control_rate, world.classes()));
      d.steps_rows = steps_rows(k, seed, records, info);
      if (!frames.empty()) write_png((out / fmt::format("frames_{:03d}.png", k)).string(), tile_sheet(frames, 4));
    }
    driven.push_back(std::move(d));
    if (o.on_episode) o.on_episode(static_cast<int>(k + 1 - begin), static_cast<int>(stop - begin));
  }
  bar.finish();
  return driven;
}

DriveResult write_drive(const TcvaConfig& c, const worldgen::World& world, const DriveOptions& o,
                        const std::vector<DrivenEpisode>& driven) {
  const DriveConfig& dc = c.drive;
  DriveResult result;
  std::vector<std::vector<physics::Pose>> paths;
  std::vector<std::vector<bool>> locks;  // per episode and step: driven locked
  std::string steps_csv = "episode,seed,step,x,y,yaw,speed,steer,throttle,lock,terrain,turbulence_class,collision,slip,plan_ms,predicted_reward\n";
  for (const auto& d : driven) {
    result.episodes.push_back(d.metrics);
    paths.push_back(d.path);
    locks.push_back(d.locks);
    steps_csv += d.steps_rows;
  }
  const bool write = !o.out_dir.empty();
  const fs::path out(o.out_dir);
  result.summary = summarize(result.episodes, schema::name_of(dc.policy), world.classes());
  result.summary["lock"] = schema::name_of(dc.lock);
  result.summary["world"] = world.id();
  result.summary["checkpoint"] = o.checkpoint;
  if (!o.lock_checkpoint.empty()) result.summary["lock_checkpoint"] = o.lock_checkpoint;
  result.summary["seconds_per_episode"] = dc.seconds;
  if (write) {
    files::write_atomic((out / "episodes.csv").string(), episodes_csv(result.episodes));
    files::write_atomic((out / "steps.csv").string(), steps_csv);
    files::write_atomic((out / "summary.json").string(), result.summary.dump(2) + "\n");
    if (o.pictures) write_png((out / "paths.png").string(), paths_picture(world, paths, locks, result.episodes));
  }
  return result;
}

DriveResult drive(const TcvaConfig& c, const worldgen::World& world, const DriveOptions& o) {
  return write_drive(c, world, o, drive_episodes(c, world, o));
}

void GroundTally::reset(std::size_t kinds) {
  steps.assign(kinds, 0);
  locked = slips = steps;
  deficit_locked.assign(kinds, 0.0);
  deficit_open = deficit_locked;
}

void GroundTally::add(std::size_t kind, bool lock, bool slip, double deficit) {
  steps.at(kind) += 1;
  locked.at(kind) += lock;
  slips.at(kind) += slip;
  (lock ? deficit_locked : deficit_open).at(kind) += deficit;
}

std::vector<std::string> axle_grounds(const std::vector<worldgen::TerrainClass>& classes) {
  std::vector<std::string> out;
  for (const auto& c : classes) out.push_back(c.name);
  out.insert(out.end(), {"split", "mixed", "airborne"});
  static_assert(kGroundsBesideClasses == 3, "axle_grounds' names beside the classes");
  return out;
}

int axle_ground(const std::vector<physics::WheelState>& wheels, const std::vector<worldgen::TerrainClass>& classes) {
  const int n = static_cast<int>(classes.size());
  const int split = n, mixed = n + 1, airborne = n + 2;
  bool any = false;
  for (const auto& w : wheels)
    if (w.driven) {
      if (!w.contact || w.terrain < 0 || w.terrain >= n) return airborne;
      any = true;
    }
  if (!any) return airborne;
  // the friction under each driven axle's two wheels
  int first = -1;
  bool one_class = true;
  for (const bool front : {true, false}) {
    double mu = -1;
    for (const auto& w : wheels) {
      if (!w.driven || w.front != front) continue;
      const double m = classes[static_cast<std::size_t>(w.terrain)].friction;
      if (mu >= 0 && m != mu) return split;
      mu = m;
      if (first < 0) first = w.terrain;
      one_class = one_class && w.terrain == first;
    }
  }
  return one_class ? first : mixed;
}

std::string episode_file(int index, std::uint64_t seed) { return fmt::format("{:03d}_seed{}.csv", index, seed); }

std::string strip_warning(const std::vector<float>& rewards) {
  if (rewards.size() < 2) return "";
  const auto [lo, hi] = std::minmax_element(rewards.begin(), rewards.end());
  return *hi - *lo <= 1e-6f * std::max(1.f, std::abs(*hi)) ? "every rollout scores the same: the model predicts nothing to plan by" : "";
}

namespace {

// a tally's five counts as <count>_by_<kind> fields of an episode's metrics
void write_tally(nlohmann::json& m, const GroundTally& t, const std::string& kind) {
  m["steps_by_" + kind] = t.steps;
  m["locked_by_" + kind] = t.locked;
  m["slips_by_" + kind] = t.slips;
  m["deficit_locked_by_" + kind] = t.deficit_locked;
  m["deficit_open_by_" + kind] = t.deficit_open;
}

// ... read back; an episode recorded before a count was has it empty (a
// required tally must have its steps, locked and slips)
GroundTally read_tally(const nlohmann::json& m, const std::string& kind, bool required) {
  GroundTally t;
  const auto ints = [&](const std::string& name) {
    const std::string key = name + "_by_" + kind;
    return m.contains(key) || required ? json_integers<int>(m.at(key)) : std::vector<int>{};
  };
  const auto reals = [&](const std::string& name) { return m.value(name + "_by_" + kind, std::vector<double>{}); };
  t.steps = ints("steps");
  t.locked = ints("locked");
  t.slips = ints("slips");
  t.deficit_locked = reals("deficit_locked");
  t.deficit_open = reals("deficit_open");
  const std::size_t n = t.kinds();
  if (t.locked.size() != n || t.slips.size() != n || (t.deficit_locked.size() != n && !t.deficit_locked.empty()) ||
      t.deficit_open.size() != t.deficit_locked.size())
    throw Error(fmt::format("a recorded episode's counts by {} differ in length", kind));
  return t;
}

}  // namespace

nlohmann::json to_json(const DrivenEpisode& d) {
  const EpisodeMetrics& m = d.metrics;
  nlohmann::json j;
  j["index"] = d.index;
  j["metrics"] = {{"seed", m.seed}, {"start", {m.start.x, m.start.y, m.start.yaw}}, {"steps", m.steps}, {"seconds", m.seconds},
                  {"end", m.end}, {"offroad_return", m.offroad_return}, {"percent_completed", m.percent_completed},
                  {"has_goal", m.has_goal}, {"route_percent", m.route_percent}, {"rate_to_goal", m.rate_to_goal},
                  {"final_distance", m.final_distance}, {"distance_driven", m.distance_driven}, {"mean_plan_ms", m.mean_plan_ms},
                  {"lock_usage", m.lock_usage}, {"slips_per_100m", m.slips_per_100m}, };
  write_tally(j["metrics"], m.by_terrain, "terrain");
  write_tally(j["metrics"], m.by_ground, "ground");
  nlohmann::json path = nlohmann::json::array();
  for (const auto& p : d.path) path.push_back({p.x, p.y, p.z, p.roll, p.pitch, p.yaw});
  j["path"] = path;
  j["locks"] = d.locks;
  j["steps_rows"] = d.steps_rows;
  return j;
}

DrivenEpisode driven_episode_from_json(const nlohmann::json& j) {
  DrivenEpisode d;
  d.index = json_integer<int>(j.at("index"));
  const nlohmann::json& m = j.at("metrics");
  EpisodeMetrics& e = d.metrics;
  e.seed = json_integer<std::uint64_t>(m.at("seed"));
  e.start = {m.at("start").at(0).get<double>(), m.at("start").at(1).get<double>(), m.at("start").at(2).get<double>()};
  e.steps = json_integer<int>(m.at("steps"));
  e.seconds = m.at("seconds").get<double>();
  e.end = m.at("end").get<std::string>();
  e.offroad_return = m.at("offroad_return").get<double>();
  e.percent_completed = m.at("percent_completed").get<double>();
  e.has_goal = m.at("has_goal").get<bool>();
  e.route_percent = m.at("route_percent").get<double>();
  e.rate_to_goal = m.at("rate_to_goal").get<double>();
  e.final_distance = m.at("final_distance").get<double>();
  e.distance_driven = m.at("distance_driven").get<double>();
  e.mean_plan_ms = m.at("mean_plan_ms").get<double>();
  e.lock_usage = m.at("lock_usage").get<double>();
  e.slips_per_100m = m.at("slips_per_100m").get<double>();
  e.by_terrain = read_tally(m, "terrain", true);
  e.by_ground = read_tally(m, "ground", false);
  for (const auto& p : j.at("path")) {
    physics::Pose q;
    q.x = p.at(0).get<double>();
    q.y = p.at(1).get<double>();
    q.z = p.at(2).get<double>();
    q.roll = p.at(3).get<double>();
    q.pitch = p.at(4).get<double>();
    q.yaw = p.at(5).get<double>();
    d.path.push_back(q);
  }
  d.locks = j.at("locks").get<std::vector<bool>>();
  d.steps_rows = j.at("steps_rows").get<std::string>();
  return d;
}

nlohmann::json tune(const TcvaConfig& c, const worldgen::World& world, const DriveOptions& o) {
  const plan::TuneConfig& tc = c.tune;
  const bool hill = world.data().goal.has_value();
  const fs::path out(o.out_dir);
  if (!o.out_dir.empty()) fs::create_directories(out);
  int evaluation = 0;
  plan::TuneResult r = plan::tune_cem(c.plan.cem, tc, [&](const plan::CemConfig& cem) {
    TcvaConfig cc = c;
    cc.plan.cem = cem;
    cc.drive.policy = DrivePolicy::planner;
    cc.drive.seeds = tc.seeds;
    cc.drive.seconds = tc.seconds;
    DriveOptions d = o;
    d.out_dir.clear();
    d.progress = false;
    DriveResult dr = drive(cc, world, d);
    plan::Measurement m;
    m.value = dr.summary[hill ? "route_percent" : "offroad_return"]["mean"].get<double>();
    m.ms_per_plan = dr.summary["plan_ms"]["mean"].get<double>();
    spdlog::info("tune evaluation {}: samples {} iterations {} elite_fraction {:.3f} init_std {:.3f} -> {} {:.2f}, {:.1f} ms/plan",
                 evaluation++, cem.samples, cem.iterations, cem.elite_fraction, cem.init_std, hill ? "route %" : "return", m.value,
                 m.ms_per_plan);
    return m;
  });
  nlohmann::json j;
  j["algorithm"] = schema::name_of(tc.algorithm);
  j["evaluations"] = r.trace.size();
  j["stop_reason"] = r.stop_reason;
  j["objective"] = hill ? "mean route_percent" : "mean offroad_return";
  j["initial"] = {{"objective", r.trace.front().objective}, {"parameters", r.trace.front().parameters}};
  j["best"] = {{"objective", r.trace[r.best].objective}, {"parameters", r.trace[r.best].parameters}, {"evaluation", r.best}};
  if (!o.out_dir.empty()) {
    files::write_atomic((out / "trace.csv").string(), plan::trace_csv(r, tc));
    files::write_atomic((out / "best.yaml").string(), plan::best_yaml(r, tc));
    files::write_atomic((out / "tune.json").string(), j.dump(2) + "\n");
  }
  return j;
}

nlohmann::json bench_plan(const TcvaConfig& c, const std::vector<int>& hidden, int threads, int repeats) {
  const render::Camera cam(c.camera);
  plan::BenchPlanOptions o;
  o.threads = threads;
  o.repeats = repeats;
  o.image_height = c.camera.height;
  o.image_width = c.camera.width;
  o.camera_K = cam.K_row_major();
  o.camera_T_robot_camera = cam.T_robot_camera_row_major();
  nlohmann::json j = nlohmann::json::array();
  for (int h : hidden) {
    learn::ModelConfig m = c.model;
    m.hidden = h;
    j.push_back(plan::bench_plan(m, c.plan, o));
  }
  return j;
}

}  // namespace tcva::pipelines
