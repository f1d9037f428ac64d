#include "tcva/base/error.h"
#include "tcva/learn/terrain_change.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tcva::learn {

std::optional<double> boundary_distance(const HorizonLabels& t, std::size_t i) {
  const std::size_t H = static_cast<std::size_t>(t.horizon);
  double path = 0, px = 0, py = 0;
  for (std::size_t k = 0; k < H; ++k) {
    const float x = t.positions[(i * H + k) * 2], y = t.positions[(i * H + k) * 2 + 1];
    path += std::hypot(x - px, y - py);
    px = x;
    py = y;
    const std::int32_t l = t.label[i * H + k];
    if (l >= 0 && l != t.now[i]) return path;
  }
  return std::nullopt;
}

TerrainChangeScore score_terrain_change(const HorizonLabels& t, const std::vector<std::int32_t>& predicted, double bin_m,
                                        double max_m) {
  const std::size_t n = t.size(), H = static_cast<std::size_t>(t.horizon);
  if (t.label.size() != n * H || t.positions.size() != n * H * 2 || predicted.size() != n * H)
    throw Error("score_terrain_change: " + std::to_string(n) + " samples of horizon " + std::to_string(H) +
                                " need " + std::to_string(n * H) + " labels and predictions; got " +
                                std::to_string(t.label.size()) + " and " + std::to_string(predicted.size()));
  if (!(bin_m > 0) || !(max_m >= bin_m)) throw Error("score_terrain_change: bins need 0 < bin_m <= max_m");
  TerrainChangeScore s;
  const auto bins = static_cast<std::size_t>(std::ceil(max_m / bin_m));
  for (std::size_t b = 0; b < bins; ++b) s.bins.push_back({b * bin_m, std::min(max_m, (b + 1) * bin_m), {}});
  s.bins.push_back({max_m, -1, {}});  // boundaries at max_m or beyond
  s.bins.push_back({-1, -1, {}});
  for (std::size_t i = 0; i < n; ++i) {
    const std::optional<double> d = boundary_distance(t, i);
    DistanceBin& bin = !d ? s.bins.back() : *d >= max_m ? s.bins[bins] : s.bins[static_cast<std::size_t>(*d / bin_m)];
    for (std::size_t k = 0; k < H; ++k) {
      const std::int32_t l = t.label[i * H + k];
      if (l < 0) continue;
      const bool hit = predicted[i * H + k] == l;
      bin.score.correct += hit;
      bin.score.scored += 1;
      if (l != t.now[i]) {
        s.changed.correct += hit;
        s.changed.scored += 1;
      }
    }
  }
  return s;
}

}  // namespace tcva::learn
