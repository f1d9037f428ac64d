#pragma once
// training samples (o_t, a_{t:t+H-1}, e_{t+1:t+H}, x_r_{t+1:t+H}) built from
// recorded episodes. Torch-free; images stay uint8 in one buffer.
//
// Step k of an episode carries the events of [k, k+1), i.e. e_{k+1}. A sample
// at t uses steps t .. t+H-1. Past the episode's end it is padded the BADGR
// way: `mask` is 0, actions are random (drawn once, from the Rng passed in, so
// samples are reproducible), and after a crash (dataset::is_crash: a collision,
// or leaving the world) the collision label stays 1 with `crash_mask` 1, so
// the collision loss learns that a crashed vehicle stays crashed; every other
// event stays masked past the end (BADGR's cost: gkahn13/badgr).
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "tcva/dataset/dataset.h"
#include "tcva/learn/config.h"
#include "tcva/base/rng.h"

namespace tcva::learn {

// how an event is represented
struct EventInfo {
  std::string name;
  bool discrete = true;
  int classes = 0;  // discrete: number of classes
  int dims = 1;     // continuous: values per step
};

struct SampleSet {
  int horizon = 0, height = 0, width = 0;
  std::vector<std::uint8_t> images;        // one per frame [F, H, W, 3]
  std::vector<std::int64_t> frame;         // sample -> frame index
  std::vector<float> actions;              // [N, H, 3]
  std::vector<float> mask;                 // [N, H] 1 for real steps
  std::vector<float> crash_mask;           // [N, H] 1 for real steps and for the padded steps after a crash
  std::vector<float> positions;            // [N, H, 2] future positions in the robot frame at t
  int history = 0;                         // P past frames per sample (model.history)
  std::vector<std::int64_t> history_frame; // [N, P] frames of steps t-P .. t-1, oldest first (clamped at the episode's start)
  std::vector<float> history_points;       // [N, P, 2] the position at t in the robot frame of each of those steps
  std::vector<EventInfo> events;
  std::vector<std::vector<float>> labels;  // per event: [N, H] class ids or [N, H, dims] values
  std::vector<std::int32_t> terrain_now;   // [N] class under the vehicle at t (constant-class baseline)
  std::vector<std::int32_t> scenery_now;   // [N] class the scenery at t announces, -1 if none (scenery-only baseline)
  // [N] how the sample's episode ended: 0 not in a crash, 1 against an obstacle,
  // 2 out of the world (its border); the evaluation splits collision recall by it
  std::vector<std::uint8_t> crash_kind;
  // the camera and class names, from the dataset's attributes
  std::vector<double> camera_K, camera_T_robot_camera;
  std::vector<std::string> class_names;
  std::size_t size() const { return frame.size(); }
};

// a world point (x, y) in the robot frame of a pose (px, py, pyaw): x forward, y left
inline std::array<double, 2> in_robot_frame(double px, double py, double pyaw, double x, double y) {
  const double c = std::cos(pyaw), s = std::sin(pyaw), dx = x - px, dy = y - py;
  return {c * dx + s * dy, -s * dx + c * dy};
}

// every sample of a dataset; throws dataset::DatasetError when the dataset
// cannot provide an event the config asks for
SampleSet build_samples(const dataset::Dataset& data, const ModelConfig& model, Rng& rng);

// checks that a dataset matches what a model was built for (camera, classes, events)
void check_compatible(const SampleSet& samples, const std::vector<double>& camera_K,
                      const std::vector<double>& camera_T_robot_camera, const std::vector<std::string>& class_names);

}  // namespace tcva::learn
