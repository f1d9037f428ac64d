#include "tcva/worldgen/world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "tcva/base/error.h"
#include "tcva/worldgen/noise.h"

namespace tcva::worldgen {

namespace {
constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void invalid(const std::string& id, const std::string& what) {
  throw Error("world '" + id + "': " + what);
}

// separable box blur of a grid field with radius r (clamped at the borders)
std::vector<float> box_blur(const std::vector<float>& in, int nx, int ny, int r) {
  if (r <= 0) return in;
  std::vector<float> tmp(in.size()), out(in.size());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      double s = 0;
      int n = 0;
      for (int k = std::max(0, i - r); k <= std::min(nx - 1, i + r); ++k, ++n) s += in[j * nx + k];
      tmp[j * nx + i] = static_cast<float>(s / n);
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      double s = 0;
      int n = 0;
      for (int k = std::max(0, j - r); k <= std::min(ny - 1, j + r); ++k, ++n) s += tmp[k * nx + i];
      out[j * nx + i] = static_cast<float>(s / n);
    }
  return out;
}
}  // namespace

World::World(WorldData data) : data_(std::move(data)) {
  validate();
  // an unset drivable region means the whole grid less 1 m at the edges
  Bounds& b = data_.bounds;
  if (b.x_min >= b.x_max || b.y_min >= b.y_max) {
    const Grid& g = data_.grid;
    b = Bounds{g.x0 + 1, g.x_max() - 1, g.y0 + 1, g.y_max() - 1};
  }
  // quantise base heights to the 16-bit grid of the heightmap PNG
  auto [lo, hi] = std::minmax_element(data_.base_heights.begin(), data_.base_heights.end());
  base_min_ = *lo;
  base_step_ = (*hi - *lo) / 65535.0;
  for (auto& h : data_.base_heights) {
    double q = base_step_ > 0 ? std::round((h - base_min_) / base_step_) : 0.0;
    h = static_cast<float>(base_min_ + q * base_step_);
  }
  build_heights();
}

void World::validate() const {
  const auto& d = data_;
  const Grid& g = d.grid;
  if (g.nx < 2 || g.ny < 2) {
    std::ostringstream s;
    s << "grid must have at least 2x2 vertices, has " << g.nx << "x" << g.ny;
    invalid(d.id, s.str());
  }
  if (!(g.cell > 0)) invalid(d.id, "grid cell must be positive, is " + std::to_string(g.cell));
  if (d.base_heights.size() != g.size())
    invalid(d.id, "heightfield has " + std::to_string(d.base_heights.size()) + " values, grid " +
                      std::to_string(g.nx) + "x" + std::to_string(g.ny) + " needs " + std::to_string(g.size()));
  if (d.class_map.size() != g.size())
    invalid(d.id, "class map has " + std::to_string(d.class_map.size()) + " values, grid needs " +
                      std::to_string(g.size()));
  if (d.classes.empty()) invalid(d.id, "no terrain classes defined");
  if (d.classes.size() > 255) invalid(d.id, "at most 255 terrain classes, got " + std::to_string(d.classes.size()));
  for (std::size_t k = 0; k < d.class_map.size(); ++k)
    if (d.class_map[k] >= d.classes.size()) {
      std::ostringstream s;
      s << "class map vertex (" << k % g.nx << ", " << k / g.nx << ") has class id " << int(d.class_map[k])
        << " but only " << d.classes.size() << " classes are defined";
      invalid(d.id, s.str());
    }
  for (float h : d.base_heights)
    if (!std::isfinite(h)) invalid(d.id, "heightfield contains a non-finite value");
  for (std::size_t a = 0; a < d.classes.size(); ++a)
    for (std::size_t b = a + 1; b < d.classes.size(); ++b)
      if (d.classes[a].name == d.classes[b].name) invalid(d.id, "terrain class name '" + d.classes[a].name + "' is used twice");
  for (const auto& o : d.obstacles)
    if (!g.contains(o.x, o.y)) {
      std::ostringstream s;
      s << schema::name_of(o.kind) << " at (" << o.x << ", " << o.y << ") lies outside the grid";
      invalid(d.id, s.str());
    }
}

void World::build_heights() {
  const Grid& g = data_.grid;
  const int K = static_cast<int>(data_.classes.size());
  heights_ = data_.base_heights;
  // blend class indicators over ~0.5 m so borders carry no roughness step
  int r = static_cast<int>(std::ceil(0.5 / g.cell));
  for (int c = 0; c < K; ++c) {
    const TerrainClass& tc = data_.classes[c];
    if (tc.roughness_amplitude <= 0) continue;
    std::vector<float> w(g.size());
    for (std::size_t k = 0; k < g.size(); ++k) w[k] = data_.class_map[k] == c ? 1.f : 0.f;
    w = box_blur(w, g.nx, g.ny, r);
    std::uint64_t seed = derive_seed(data_.roughness_seed, static_cast<std::uint64_t>(c));
    double f = 1.0 / tc.roughness_wavelength;
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        std::size_t k = g.index(i, j);
        if (w[k] <= 0) continue;
        double x = g.x0 + i * g.cell, y = g.y0 + j * g.cell;
        double n = (value_noise(seed, x * f, y * f) + 0.5 * value_noise(seed + 1, 2 * x * f, 2 * y * f)) / 1.5;
        heights_[k] += static_cast<float>(w[k] * tc.roughness_amplitude * n);
      }
  }
  auto [lo, hi] = std::minmax_element(heights_.begin(), heights_.end());
  height_min_ = *lo;
  height_max_ = *hi;
}

double World::height_at(double x, double y) const {
  const Grid& g = data_.grid;
  double fx = std::clamp((x - g.x0) / g.cell, 0.0, g.nx - 1.0);
  double fy = std::clamp((y - g.y0) / g.cell, 0.0, g.ny - 1.0);
  int i = std::min(static_cast<int>(fx), g.nx - 2), j = std::min(static_cast<int>(fy), g.ny - 2);
  double tx = fx - i, ty = fy - j;
  double a = heights_[g.index(i, j)], b = heights_[g.index(i + 1, j)];
  double c = heights_[g.index(i, j + 1)], d = heights_[g.index(i + 1, j + 1)];
  return (a * (1 - tx) + b * tx) * (1 - ty) + (c * (1 - tx) + d * tx) * ty;
}

int World::class_at(double x, double y) const {
  const Grid& g = data_.grid;
  int i = static_cast<int>(std::lround(std::clamp((x - g.x0) / g.cell, 0.0, g.nx - 1.0)));
  int j = static_cast<int>(std::lround(std::clamp((y - g.y0) / g.cell, 0.0, g.ny - 1.0)));
  return data_.class_map[g.index(i, j)];
}

void World::normal_at(double x, double y, double n[3]) const {
  double e = data_.grid.cell;
  double dx = (height_at(x + e, y) - height_at(x - e, y)) / (2 * e);
  double dy = (height_at(x, y + e) - height_at(x, y - e)) / (2 * e);
  double len = std::sqrt(dx * dx + dy * dy + 1);
  n[0] = -dx / len;
  n[1] = -dy / len;
  n[2] = 1 / len;
}

double World::obstacle_clearance(double x, double y) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& o : data_.obstacles)
    best = std::min(best, std::hypot(o.x - x, o.y - y) - o.radius);
  return best;
}

Pose2 World::sample_spawn(Rng& rng) const {
  const SpawnRegion& s = data_.spawn;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    Pose2 p;
    if (s.shape == SpawnShape::ring) {
      double a = rng.uniform(0, 2 * kPi);
      double r = std::sqrt(rng.uniform(s.r_min * s.r_min, s.r_max * s.r_max));
      p.x = s.cx + r * std::cos(a);
      p.y = s.cy + r * std::sin(a);
    } else {
      p.x = s.cx + rng.uniform(-s.half_x, s.half_x);
      p.y = s.cy + rng.uniform(-s.half_y, s.half_y);
    }
    double heading = s.yaw_deg * kPi / 180;
    if (s.heading == SpawnHeading::toward_centre) heading = std::atan2(s.cy - p.y, s.cx - p.x);
    if (s.heading == SpawnHeading::random) heading = rng.uniform(-kPi, kPi);
    heading += rng.uniform(-1, 1) * s.yaw_spread_deg * kPi / 180;
    if (s.both_ways && rng.bernoulli(0.5)) heading += kPi;
    p.yaw = std::atan2(std::sin(heading), std::cos(heading));
    if (obstacle_clearance(p.x, p.y) >= s.clearance && data_.bounds.contains(p.x, p.y)) return p;
  }
  throw Error("world '" + data_.id + "': no spawn pose clear of obstacles after 1000 tries");
}

}  // namespace tcva::worldgen
