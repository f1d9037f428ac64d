#include "tcva/worldgen/generate.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "tcva/base/error.h"
#include "tcva/base/rng.h"
#include "tcva/worldgen/noise.h"

namespace tcva::worldgen {

namespace {

// independent random streams of one world seed
enum Stream : std::uint64_t { kHills = 1, kClasses, kObjects, kScenery, kRoughness, kBig, kBorder, kSections };

Grid make_grid(double width, double depth, double cell, double x0, double y0) {
  Grid g;
  g.cell = cell;
  g.nx = static_cast<int>(std::lround(width / cell)) + 1;
  g.ny = static_cast<int>(std::lround(depth / cell)) + 1;
  g.x0 = x0;
  g.y0 = y0;
  return g;
}

std::vector<float> noise_hills(const Grid& g, const HillsParams& p, std::uint64_t seed) {
  std::vector<float> h(g.size());
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      double x = g.x0 + i * g.cell, y = g.y0 + j * g.cell;
      h[g.index(i, j)] = static_cast<float>(p.amplitude * fbm(seed, x / p.wavelength, y / p.wavelength, p.octaves));
    }
  return h;
}

// blobs of K classes: one fractal field cut at the quantiles of the wanted area shares
std::vector<std::uint8_t> quantile_patches(const Grid& g, int K, std::vector<double> fractions,
                                           double wavelength, std::uint64_t seed) {
  if (fractions.empty()) fractions.assign(K, 1.0 / K);
  if (static_cast<int>(fractions.size()) != K) {
    std::ostringstream s;
    s << "fractions has " << fractions.size() << " values but " << K << " classes are defined";
    throw Error(s.str());
  }
  double total = 0;
  for (double f : fractions) total += f;
  if (!(total > 0)) throw Error("fractions must not all be zero");
  std::vector<float> field(g.size());
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      double x = g.x0 + i * g.cell, y = g.y0 + j * g.cell;
      field[g.index(i, j)] = static_cast<float>(fbm(seed, x / wavelength, y / wavelength, 4));
    }
  std::vector<float> sorted = field;
  std::sort(sorted.begin(), sorted.end());
  std::vector<float> cut(K - 1);
  double acc = 0;
  for (int k = 0; k + 1 < K; ++k) {
    acc += fractions[k] / total;
    std::size_t idx = std::min(sorted.size() - 1, static_cast<std::size_t>(acc * sorted.size()));
    cut[k] = sorted[idx];
  }
  std::vector<std::uint8_t> cls(g.size());
  for (std::size_t n = 0; n < g.size(); ++n) {
    int k = 0;
    while (k < K - 1 && field[n] >= cut[k]) ++k;
    cls[n] = static_cast<std::uint8_t>(k);
  }
  return cls;
}

// classes whose area shares change with height: at a vertex of relative
// height t (0 at the base, 1 at the top) class k takes the share
// (1 - t) base[k] + t top[k]; a vertex's class is read off the rank of its
// noise value among all vertices, so that each share is met where it applies
std::vector<std::uint8_t> graded_patches(const Grid& g, int K, std::vector<double> base, const std::vector<double>& top,
                                         const std::vector<float>& relative_height, double wavelength, std::uint64_t seed) {
  if (base.empty()) base.assign(K, 1.0 / K);
  if (static_cast<int>(base.size()) != K || static_cast<int>(top.size()) != K) {
    std::ostringstream s;
    s << "fractions has " << base.size() << " and fractions_top " << top.size() << " values but " << K << " classes are defined";
    throw Error(s.str());
  }
  std::vector<float> field(g.size());
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      double x = g.x0 + i * g.cell, y = g.y0 + j * g.cell;
      field[g.index(i, j)] = static_cast<float>(fbm(seed, x / wavelength, y / wavelength, 4));
    }
  std::vector<std::uint32_t> order(g.size());
  for (std::size_t n = 0; n < order.size(); ++n) order[n] = static_cast<std::uint32_t>(n);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return field[a] < field[b]; });
  std::vector<std::uint8_t> cls(g.size());
  std::vector<double> share(static_cast<std::size_t>(K));
  for (std::size_t r = 0; r < order.size(); ++r) {
    const std::uint32_t n = order[r];
    const double t = std::clamp(static_cast<double>(relative_height[n]), 0.0, 1.0), u = (r + 0.5) / order.size();
    double total = 0;
    for (int k = 0; k < K; ++k) total += share[k] = (1 - t) * base[k] + t * top[k];
    if (!(total > 0)) throw Error("fractions and fractions_top must not both be zero for a class mix");
    int k = 0;
    for (double acc = share[0] / total; k < K - 1 && u >= acc; acc += share[++k] / total) {}
    cls[n] = static_cast<std::uint8_t>(k);
  }
  return cls;
}

// dart throwing: up to `count` points in the box, each at least `spacing` from the others
std::vector<std::pair<double, double>> scatter(Rng& rng, int count, double x0, double x1, double y0, double y1,
                                               double spacing,
                                               const std::vector<std::pair<double, double>>& avoid = {}) {
  std::vector<std::pair<double, double>> pts;
  for (int tries = 0; static_cast<int>(pts.size()) < count && tries < count * 30; ++tries) {
    double x = rng.uniform(x0, x1), y = rng.uniform(y0, y1);
    bool ok = true;
    for (const auto& p : pts)
      if (std::hypot(p.first - x, p.second - y) < spacing) { ok = false; break; }
    for (const auto& p : avoid)
      if (ok && std::hypot(p.first - x, p.second - y) < spacing) ok = false;
    if (ok) pts.emplace_back(x, y);
  }
  return pts;
}

Obstacle make_tree(Rng& rng, double x, double y) {
  Obstacle o;
  o.kind = ObstacleKind::tree;
  o.x = x;
  o.y = y;
  o.radius = rng.uniform(0.15, 0.32);
  o.height = rng.uniform(3.0, 5.5);
  o.canopy_radius = rng.uniform(1.4, 2.6);
  o.shade = rng.uniform();
  return o;
}

Obstacle make_rock(Rng& rng, double x, double y, double r_min, double r_max) {
  Obstacle o;
  o.kind = ObstacleKind::rock;
  o.x = x;
  o.y = y;
  o.radius = rng.uniform(r_min, r_max);
  o.height = o.radius * rng.uniform(0.5, 0.9);
  o.shade = rng.uniform();
  return o;
}

SceneryObject make_scenery(Rng& rng, SceneryKind kind, double x, double y) {
  SceneryObject s;
  s.kind = kind;
  s.x = x;
  s.y = y;
  s.shade = rng.uniform();
  if (kind == SceneryKind::foliage) {
    s.rx = rng.uniform(0.5, 1.1);
    s.ry = s.rx * rng.uniform(0.8, 1.2);
    s.rz = s.rx * rng.uniform(0.6, 0.9);
    s.z = s.rz * 0.5;
  } else if (kind == SceneryKind::outcrop) {
    s.rx = rng.uniform(2.0, 4.0);
    s.ry = rng.uniform(2.0, 4.0);
    s.rz = rng.uniform(1.5, 4.0);
    s.z = s.rz * 0.3;
  } else {  // canopy
    s.rx = rng.uniform(2.5, 4.0);
    s.ry = rng.uniform(2.5, 4.0);
    s.rz = rng.uniform(1.0, 1.6);
    s.z = 5.5;
  }
  return s;
}

int class_index(const std::vector<TerrainClass>& classes, const std::string& name) {
  for (std::size_t k = 0; k < classes.size(); ++k)
    if (classes[k].name == name) return static_cast<int>(k);
  std::string names;
  for (const auto& c : classes) names += (names.empty() ? "" : ", ") + c.name;
  throw Error("trail.sections names class '" + name + "', which is not defined (classes: " + names + ")");
}

WorldData generate_trail(const WorldGenConfig& c) {
  const TrailParams& p = c.trail;
  if (p.sections.empty()) throw Error("trail.sections is empty");
  WorldData w;
  double half = p.width / 2 + p.margin;
  w.grid = make_grid(p.length + 2 * p.end_margin, 2 * half, c.cell, -p.end_margin, -half);
  const Grid& g = w.grid;
  w.base_heights = noise_hills(g, c.hills, derive_seed(c.seed, kHills));
  // the sections: [start, end) along x and their classes
  std::vector<int> cycle;
  for (const auto& name : p.sections) cycle.push_back(class_index(c.classes, name));
  std::vector<int> section_class;
  std::vector<double> section_start{0.0};
  const auto [lo, hi] = p.section_length;
  if (lo > 0 || hi > 0) {
    if (!(lo > 0 && lo <= hi))
      throw Error("trail.section_length is [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                  "]: it needs 0 < min <= max");
    Rng lengths(derive_seed(c.seed, kSections));
    for (std::size_t k = 0; section_start.back() < p.length; ++k) {
      section_class.push_back(cycle[k % cycle.size()]);
      // the last section takes the rest, however short (the end margins beyond the trail keep the end classes)
      section_start.push_back(std::min(p.length, section_start.back() + lengths.uniform(lo, hi)));
    }
  } else {
    section_class = cycle;
    const double seg = p.length / static_cast<double>(cycle.size());
    for (std::size_t k = 1; k <= cycle.size(); ++k) section_start.push_back(static_cast<double>(k) * seg);
  }
  const int n = static_cast<int>(section_class.size());
  const bool equal = !(lo > 0 || hi > 0);
  auto section_at = [&](double x) {
    if (equal) return std::clamp(static_cast<int>(std::floor(x / (p.length / n))), 0, n - 1);
    const auto it = std::upper_bound(section_start.begin() + 1, section_start.end() - 1, x);
    return static_cast<int>(it - (section_start.begin() + 1));
  };
  w.class_map.resize(g.size());
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      w.class_map[g.index(i, j)] = static_cast<std::uint8_t>(section_class[section_at(g.x0 + i * g.cell)]);

  // roadside scenery announces each section's class
  Rng rng(derive_seed(c.seed, kObjects));
  const double edge = p.width / 2;
  for (int s = 0; s < n; ++s) {
    const ClassScenery kind = c.classes[section_class[s]].scenery;
    const double xa = section_start[s], xb = section_start[s + 1];
    const double seg = equal ? p.length / n : xb - xa;  // equal sections: exactly the length every earlier world used
    for (int side : {-1, 1}) {
      if (kind == ClassScenery::forest) {
        int trees = static_cast<int>(seg * (p.margin - 2.5) / (p.tree_spacing * p.tree_spacing));
        for (auto [x, y] : scatter(rng, trees, xa + 0.5, xb - 0.5, edge + 1.5, half - 1.0, p.tree_spacing * 0.6))
          w.obstacles.push_back(make_tree(rng, x, side * y));
        for (double x = xa + rng.uniform(0, p.canopy_spacing); x < xb; x += p.canopy_spacing * rng.uniform(0.7, 1.3)) {
          SceneryObject o = make_scenery(rng, SceneryKind::canopy, x, side * (edge + rng.uniform(-1.5, 2.5)));
          o.z = p.canopy_height + rng.uniform(-0.5, 1.0);
          w.scenery.push_back(o);
        }
        for (double x = xa + rng.uniform(0, p.foliage_spacing); x < xb; x += p.foliage_spacing * rng.uniform(0.6, 1.4))
          w.scenery.push_back(make_scenery(rng, SceneryKind::foliage, x, side * (edge + rng.uniform(0.8, 5.0))));
      } else if (kind == ClassScenery::rocky) {
        for (double x = xa + rng.uniform(0, p.outcrop_spacing); x < xb - 1; x += p.outcrop_spacing * rng.uniform(0.7, 1.3))
          w.scenery.push_back(make_scenery(rng, SceneryKind::outcrop, x, side * (edge + rng.uniform(5.0, std::max(5.5, p.margin - 4)))));
        for (double x = xa + rng.uniform(0, 12); x < xb - 1; x += 12 * rng.uniform(0.7, 1.3))
          w.obstacles.push_back(make_rock(rng, x, side * (edge + rng.uniform(2.5, 4.0)), 0.4, 0.8));
      }
    }
  }
  w.spawn.shape = SpawnShape::rect;
  w.spawn.cx = p.length / 2;
  w.spawn.cy = 0;
  w.spawn.half_x = std::max(0.0, p.length / 2 - 5);
  w.spawn.half_y = std::max(0.0, edge - 3);
  w.spawn.heading = SpawnHeading::fixed;
  w.spawn.yaw_deg = 0;
  w.spawn.yaw_spread_deg = 25;
  w.spawn.both_ways = true;
  w.bounds = Bounds{-p.end_margin + 2, p.length + p.end_margin - 2, -(edge + 2), edge + 2};
  return w;
}

void scatter_scenery(WorldData& w, const WorldGenConfig& c, Rng& rng, double foliage_density,
                     double outcrop_density, double correlation) {
  const Grid& g = w.grid;
  double hectares = g.width() * g.depth() / 1e4;
  int foliage = static_cast<int>(foliage_density * hectares), outcrops = static_cast<int>(outcrop_density * hectares);
  int total = foliage + outcrops;
  double p_foliage = total > 0 ? static_cast<double>(foliage) / total : 0;
  for (int k = 0; k < total; ++k) {
    double x = rng.uniform(g.x0 + 2, g.x_max() - 2), y = rng.uniform(g.y0 + 2, g.y_max() - 2);
    const ClassScenery pref = c.classes[w.class_map[g.index(static_cast<int>(std::lround((x - g.x0) / g.cell)),
                                                            static_cast<int>(std::lround((y - g.y0) / g.cell)))]]
                                  .scenery;
    SceneryKind kind = rng.uniform() < p_foliage ? SceneryKind::foliage : SceneryKind::outcrop;
    if (pref != ClassScenery::none && rng.uniform() < correlation)
      kind = pref == ClassScenery::forest ? SceneryKind::foliage : SceneryKind::outcrop;
    w.scenery.push_back(make_scenery(rng, kind, x, y));
  }
}

// a wall of trees and rocks filling the band between `inner` and `outer` half sizes of a square
void border_wall(WorldData& w, Rng& rng, double inner, double outer, double spacing) {
  const double depth = outer - inner;
  const int rows = std::max(1, static_cast<int>(std::floor(depth / spacing)));
  for (int r = 0; r < rows; ++r) {
    const double d = inner + (r + 0.5) * depth / rows;  // half size of this row's square
    const int per_side = static_cast<int>(std::ceil(2 * d / spacing));
    for (int side = 0; side < 4; ++side)
      for (int k = 0; k < per_side; ++k) {
        // along the side, staggered by row so the rows close each other's gaps
        const double a = -d + (k + 0.5 * (r % 2) + rng.uniform(-0.15, 0.15)) * 2 * d / per_side;
        const double x = side == 0 ? a : side == 1 ? d : side == 2 ? -a : -d;
        const double y = side == 0 ? -d : side == 1 ? a : side == 2 ? d : -a;
        if (rng.uniform() < 0.6) w.obstacles.push_back(make_tree(rng, x, y));
        else w.obstacles.push_back(make_rock(rng, x, y, 0.5, 0.9));
      }
  }
}

WorldData generate_patches(const WorldGenConfig& c) {
  const PatchesParams& p = c.patches;
  if (p.border > 0 && p.border > p.size / 2 - 15) {
    std::ostringstream s;
    s << "patches.border " << p.border << " leaves no room inside a world of size " << p.size;
    throw Error(s.str());
  }
  if (p.border > 0 && p.border < p.border_spacing + 1.8) {
    std::ostringstream s;
    s << "patches.border " << p.border << " is too thin for one row of its objects (at least border_spacing + 1.8 = "
      << p.border_spacing + 1.8 << " m)";
    throw Error(s.str());
  }
  WorldData w;
  w.grid = make_grid(p.size, p.size, c.cell, -p.size / 2, -p.size / 2);
  const Grid& g = w.grid;
  w.base_heights = noise_hills(g, c.hills, derive_seed(c.seed, kHills));
  w.class_map = quantile_patches(g, static_cast<int>(c.classes.size()), p.fractions, p.patch_wavelength,
                                 derive_seed(c.seed, kClasses));
  Rng rng(derive_seed(c.seed, kObjects));
  // inside the border: the drivable square
  const double inner = p.size / 2 - (p.border > 0 ? p.border : 0);
  double hectares = 4 * inner * inner / 1e4, lo = -inner + 3, hi = inner - 3;
  auto trees = scatter(rng, static_cast<int>(p.tree_density * hectares), lo, hi, lo, hi, 4.0);
  for (auto [x, y] : trees) w.obstacles.push_back(make_tree(rng, x, y));
  for (auto [x, y] : scatter(rng, static_cast<int>(p.rock_density * hectares), lo, hi, lo, hi, 4.0, trees))
    w.obstacles.push_back(make_rock(rng, x, y, 0.4, 1.2));
  if (p.border > 0) {
    Rng brng(derive_seed(c.seed, kBorder));
    border_wall(w, brng, inner + 0.8, p.size / 2 - 1, p.border_spacing);
    w.bounds = Bounds{-inner, inner, -inner, inner};
  }
  Rng srng(derive_seed(c.seed, kScenery));
  scatter_scenery(w, c, srng, p.foliage_density, p.outcrop_density, p.scenery_correlation);
  w.spawn.shape = SpawnShape::rect;
  w.spawn.half_x = w.spawn.half_y = inner - 12;
  w.spawn.heading = SpawnHeading::random;
  w.spawn.clearance = 3.0;
  return w;
}

WorldData generate_hill(const WorldGenConfig& c) {
  const HillParams& p = c.hill;
  if (p.rock_radius_min > p.rock_radius_max)
    throw Error("hill.rock_radius_min exceeds hill.rock_radius_max");
  if (p.spawn_r_min > p.spawn_r_max) throw Error("hill.spawn_r_min exceeds hill.spawn_r_max");
  if (p.spawn_r_max > p.size / 2 - 3) {
    std::ostringstream s;
    s << "hill.spawn_r_max " << p.spawn_r_max << " leaves the world of half size " << p.size / 2;
    throw Error(s.str());
  }
  WorldData w;
  w.grid = make_grid(p.size, p.size, c.cell, -p.size / 2, -p.size / 2);
  const Grid& g = w.grid;
  w.base_heights = noise_hills(g, c.hills, derive_seed(c.seed, kHills));
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      double x = g.x0 + i * g.cell, y = g.y0 + j * g.cell;
      w.base_heights[g.index(i, j)] += static_cast<float>(p.height * std::exp(-(x * x + y * y) / (2 * p.radius * p.radius)));
    }
  const int K = static_cast<int>(c.classes.size());
  if (p.fractions_top.empty()) {
    w.class_map = quantile_patches(g, K, p.fractions, p.patch_wavelength, derive_seed(c.seed, kClasses));
  } else {
    // the mix follows the hill's own profile (not the noise hills): 0 at the base, 1 on top
    std::vector<float> t(g.size());
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        double x = g.x0 + i * g.cell, y = g.y0 + j * g.cell;
        t[g.index(i, j)] = static_cast<float>(std::exp(-(x * x + y * y) / (2 * p.radius * p.radius)));
      }
    w.class_map = graded_patches(g, K, p.fractions, p.fractions_top, t, p.patch_wavelength, derive_seed(c.seed, kClasses));
  }
  Rng rng(derive_seed(c.seed, kObjects));
  double hectares = p.size * p.size / 1e4, lo = g.x0 + 3, hi = g.x_max() - 3;
  // keep the hill top clear so the goal is reachable
  std::vector<std::pair<double, double>> top{{0.0, 0.0}};
  auto trees = scatter(rng, static_cast<int>(p.tree_density * hectares), lo, hi, lo, hi, 5.0, top);
  for (auto [x, y] : trees) w.obstacles.push_back(make_tree(rng, x, y));
  trees.push_back({0.0, 0.0});
  for (auto [x, y] : scatter(rng, static_cast<int>(p.rock_density * hectares), lo, hi, lo, hi, 5.0, trees))
    w.obstacles.push_back(make_rock(rng, x, y, p.rock_radius_min, p.rock_radius_max));
  Rng srng(derive_seed(c.seed, kScenery));
  scatter_scenery(w, c, srng, 15, 2, 0);
  w.goal = Goal{0, 0, 4};
  w.spawn.shape = SpawnShape::ring;
  w.spawn.r_min = p.spawn_r_min;
  w.spawn.r_max = p.spawn_r_max;
  w.spawn.heading = SpawnHeading::toward_centre;
  w.spawn.yaw_spread_deg = 30;
  w.spawn.clearance = 3.0;
  return w;
}

}  // namespace

World generate(const WorldGenConfig& c, const std::string& id) {
  if (c.classes.empty()) throw Error("world '" + id + "': no terrain classes defined");
  WorldData w;
  switch (c.generator) {
    case Generator::trail: w = generate_trail(c); break;
    case Generator::patches: w = generate_patches(c); break;
    case Generator::hill: w = generate_hill(c); break;
  }
  w.id = id;
  w.seed = c.seed;
  w.generator = schema::name_of(c.generator);
  w.classes = c.classes;
  w.palette = c.palette;
  w.roughness_seed = derive_seed(c.seed, kRoughness);
  return World(std::move(w));
}

}  // namespace tcva::worldgen
