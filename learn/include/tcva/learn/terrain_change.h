#pragma once
// where the terrain ahead differs from the terrain under the vehicle now: the
// steps that separate reading the path from assuming "it stays the same".
// Torch-free: evaluate() fills it from a model's predictions and the
// baselines' rules, and tests fill it by hand.
//
// A *changed step* is a (sample, step) pair whose label differs from the class
// under the vehicle at t. The constant-class rule (that class for the whole
// horizon, an oracle: it reads a label no model is given) scores 0 there by
// construction. The *boundary distance* of a sample is the length of the driven
// path from the vehicle at t to the first future position whose label differs
// from the class at t (the position at step k: |x_1| + |x_2 - x_1| + ... + |x_k -
// x_{k-1}|); samples with no change within the horizon form their own group.
#include <cstdint>
#include <optional>
#include <vector>

namespace tcva::learn {

// the labels of some samples over the horizon, the class under each at t, and the driven path
struct HorizonLabels {
  int horizon = 0;
  std::vector<std::int32_t> label;  // [n, H] true class; < 0 for padded steps (no label)
  std::vector<std::int32_t> now;    // [n] the class under the vehicle at t
  std::vector<float> positions;     // [n, H, 2] future positions in the robot frame at t
  std::size_t size() const { return now.size(); }
};

// correct / scored; accuracy is undefined (empty) when nothing was scored
struct Score {
  std::int64_t correct = 0, scored = 0;
  std::optional<double> accuracy() const {
    if (scored == 0) return std::nullopt;
    return static_cast<double>(correct) / static_cast<double>(scored);
  }
};

struct DistanceBin {
  double lo = 0, hi = 0;  // [m]; hi = -1: no upper bound; lo = hi = -1: no change within the horizon
  Score score;            // over every real step of the samples in the bin
};

struct TerrainChangeScore {
  Score changed;                 // over the changed steps
  std::vector<DistanceBin> bins; // by boundary distance, bin_m wide up to max_m, then [max_m, inf), then the no-change group
};

// one rule's predictions [n, H] (class ids) scored on changed steps and by boundary distance
TerrainChangeScore score_terrain_change(const HorizonLabels& truth, const std::vector<std::int32_t>& predicted,
                                        double bin_m = 2.0, double max_m = 16.0);

// the boundary distance of sample i [m], empty when its label does not change within the horizon
std::optional<double> boundary_distance(const HorizonLabels& truth, std::size_t i);

}  // namespace tcva::learn
