#pragma once
// one recorded episode in memory: per control step t the camera image o_t, the
// action a_t, the pose at t, and the events of the step [t, t+1). docs/dataset.md
// describes the file layout these become.
#include <cstdint>
#include <string>
#include <vector>

namespace tcva::dataset {

inline constexpr int kActionDims = 3;  // steer, throttle, lock
inline constexpr int kPoseDims = 6;    // x, y, z, roll, pitch, yaw

struct Episode {
  int height = 0, width = 0;
  std::vector<std::uint8_t> image;       // [T, H, W, 3]
  std::vector<float> action;             // [T, 3]
  std::vector<float> pose;               // [T, 6] at the observation
  std::vector<float> pose_after;         // [T, 6] at the end of the step
  std::vector<float> speed;              // [T] forward speed at the end of the step
  std::vector<std::int32_t> terrain;     // [T] class under the chassis at the end of the step
  std::vector<std::int32_t> terrain_now; // [T] class under the chassis at the observation
  std::vector<std::int32_t> scenery_class;  // [T] class the nearest scenery announces at the observation, -1 if none
  std::vector<float> turbulence;         // [T]
  std::vector<std::int32_t> turbulence_class;  // [T]
  std::vector<std::uint8_t> collision, stuck, slip, out_of_bounds, flipped;  // [T]
  std::vector<float> slip_fraction;      // [T]
  std::vector<float> traction_deficit;   // [T] driven axles' undelivered share of their demand; empty in shards made before it
  std::vector<std::uint8_t> done;        // [T] 1 on the last step when an event ended the episode
  // episode attributes
  std::int64_t index = 0;
  double start_x = 0, start_y = 0, start_yaw = 0;
  std::string end_reason;                // collision | stuck | out_of_bounds | flipped | time_limit | budget

  int steps() const { return static_cast<int>(speed.size()); }
};

}  // namespace tcva::dataset
