#include "tcva/learn/samples.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tcva/dataset/episode_end.h"

namespace tcva::learn {

namespace {

EventInfo describe(const std::string& name, const dataset::ShardAttributes& a) {
  if (name == "terrain") return {name, true, static_cast<int>(a.class_names.size()), 1};
  if (name == "turbulence_class") return {name, true, static_cast<int>(a.turbulence_bins.size()) + 1, 1};
  if (name == "collision" || name == "stuck" || name == "slip") return {name, true, 2, 1};
  if (name == "turbulence" || name == "traction_deficit") return {name, false, 0, 1};
  if (name == "delta_position") return {name, false, 0, 2};
  throw dataset::DatasetError("model.events", "unknown event '" + name + "'");
}

// the label(s) of step k of an episode, in the robot frame of pose t where it matters
void label_at(const dataset::Episode& e, const EventInfo& ev, int k, int t, float* out) {
  const std::string& n = ev.name;
  if (n == "terrain") out[0] = static_cast<float>(e.terrain[k]);
  else if (n == "turbulence_class") out[0] = static_cast<float>(e.turbulence_class[k]);
  // leaving the world is a crash too, on the step that left it (the border's wall of trees and rocks)
  else if (n == "collision") out[0] = e.collision[k] || e.out_of_bounds[k];
  else if (n == "stuck") out[0] = e.stuck[k];
  else if (n == "slip") out[0] = e.slip[k];
  else if (n == "turbulence") out[0] = e.turbulence[k];
  else if (n == "traction_deficit") out[0] = e.traction_deficit[k];
  else {
    // change of position during step k, in the robot frame at t
    const double yaw = e.pose[t * 6 + 5], c = std::cos(yaw), s = std::sin(yaw);
    const double dx = e.pose_after[k * 6] - e.pose[k * 6], dy = e.pose_after[k * 6 + 1] - e.pose[k * 6 + 1];
    out[0] = static_cast<float>(c * dx + s * dy);
    out[1] = static_cast<float>(-s * dx + c * dy);
  }
}

}  // namespace

SampleSet build_samples(const dataset::Dataset& data, const ModelConfig& model, Rng& rng) {
  if (data.shards().empty()) throw dataset::DatasetError(data.dir(), "no shards");
  const auto& attrs = data.shards().front().attributes;
  SampleSet s;
  s.horizon = model.horizon;
  s.height = attrs.image_height;
  s.width = attrs.image_width;
  s.camera_K = attrs.camera_K;
  s.camera_T_robot_camera = attrs.camera_T_robot_camera;
  s.class_names = attrs.class_names;
  for (const auto& ev : model.events) s.events.push_back(describe(ev.name, attrs));
  s.labels.resize(s.events.size());
  const int H = model.horizon, P = model.history;
  s.history = P;
  const std::size_t frame_bytes = static_cast<std::size_t>(s.height) * s.width * 3;
  s.images.reserve(static_cast<std::size_t>(data.samples()) * frame_bytes);
  const bool wants_deficit =
      std::any_of(s.events.begin(), s.events.end(), [](const EventInfo& v) { return v.name == "traction_deficit"; });
  for (std::size_t sh = 0; sh < data.shards().size(); ++sh)
    for (std::size_t ei = 0; ei < data.shards()[sh].episode_names.size(); ++ei) {
      dataset::Episode e = data.read_episode(sh, ei);
      const int T = e.steps();
      if (wants_deficit && e.traction_deficit.empty())
        throw dataset::DatasetError(data.shards()[sh].path + ":" + data.shards()[sh].episode_names[ei],
                                    "no 'traction_deficit', which model.events asks for (collected before tcva recorded it; collect again)");
      const auto first_frame = static_cast<std::int64_t>(s.images.size() / frame_bytes);
      s.images.insert(s.images.end(), e.image.begin(), e.image.end());
      const bool crashed = dataset::is_crash(e.end_reason);
      const std::uint8_t kind = !crashed ? 0 : e.end_reason == "out_of_bounds" ? 2 : 1;
      for (int t = 0; t < T; ++t) {
        s.frame.push_back(first_frame + t);
        s.terrain_now.push_back(e.terrain_now[t]);
        s.scenery_now.push_back(e.scenery_class[t]);
        s.crash_kind.push_back(kind);
        const double yaw = e.pose[t * 6 + 5], x0 = e.pose[t * 6], y0 = e.pose[t * 6 + 1];
        // the history network's frames before t and where the vehicle is now in each
        for (int j = 0; j < P; ++j) {
          const int k = std::max(0, t - P + j);
          s.history_frame.push_back(first_frame + k);
          const auto xy = in_robot_frame(e.pose[k * 6], e.pose[k * 6 + 1], e.pose[k * 6 + 5], x0, y0);
          s.history_points.push_back(static_cast<float>(xy[0]));
          s.history_points.push_back(static_cast<float>(xy[1]));
        }
        for (int i = 0; i < H; ++i) {
          const int k = t + i;
          const bool real = k < T;
          const int kk = real ? k : T - 1;
          s.mask.push_back(real ? 1.f : 0.f);
          s.crash_mask.push_back(real || crashed ? 1.f : 0.f);
          if (real) {
            s.actions.insert(s.actions.end(), e.action.begin() + k * 3, e.action.begin() + k * 3 + 3);
          } else {
            // BADGR padding: random actions after the end
            s.actions.push_back(static_cast<float>(rng.uniform(-1, 1)));
            s.actions.push_back(static_cast<float>(rng.uniform(-1, 1)));
            s.actions.push_back(rng.bernoulli(0.5) ? 1.f : 0.f);
          }
          // where the vehicle is after step k, in the robot frame at t
          const auto xy = in_robot_frame(x0, y0, yaw, e.pose_after[kk * 6], e.pose_after[kk * 6 + 1]);
          s.positions.push_back(static_cast<float>(xy[0]));
          s.positions.push_back(static_cast<float>(xy[1]));
          for (std::size_t v = 0; v < s.events.size(); ++v) {
            float out[2] = {0, 0};
            label_at(e, s.events[v], kk, t, out);
            // after a crash the collision label stays 1 to the end of the horizon
            if (!real && s.events[v].name == "collision") out[0] = crashed ? 1.f : 0.f;
            for (int d = 0; d < s.events[v].dims; ++d) s.labels[v].push_back(out[d]);
          }
        }
      }
    }
  return s;
}

void check_compatible(const SampleSet& s, const std::vector<double>& K, const std::vector<double>& T,
                      const std::vector<std::string>& classes) {
  auto differs = [](const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return true;
    for (std::size_t k = 0; k < a.size(); ++k)
      if (std::abs(a[k] - b[k]) > 1e-9) return true;
    return false;
  };
  if (differs(s.camera_K, K)) throw dataset::DatasetError("dataset", "camera_K differs from the model's camera");
  if (differs(s.camera_T_robot_camera, T)) throw dataset::DatasetError("dataset", "camera_T_robot_camera differs from the model's camera mount");
  if (s.class_names != classes) {
    std::ostringstream m;
    m << "class names [";
    for (std::size_t k = 0; k < s.class_names.size(); ++k) m << (k ? ", " : "") << s.class_names[k];
    m << "] differ from the model's [";
    for (std::size_t k = 0; k < classes.size(); ++k) m << (k ? ", " : "") << classes[k];
    m << "]";
    throw dataset::DatasetError("dataset", m.str());
  }
}

}  // namespace tcva::learn
