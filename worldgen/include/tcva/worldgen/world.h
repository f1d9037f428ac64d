#pragma once
// World: an immutable description of one off-road world. It holds geometry
// (a heightfield), what the ground is made of (a terrain-class map over the same
// grid), static obstacles that collide (trees, rocks), scenery that does not
// (canopies, foliage, outcrops), where episodes may start and, optionally, a
// goal. Physics and render build their own structures from it and never change
// it; a running simulation's mutable state lives in physics::VehicleSim.
//
// Frames: world frame is Z-up, x east, y north, metres. The grid has nx by ny
// vertices; vertex (i, j) sits at (x0 + i*cell, y0 + j*cell) and carries a
// height and a class id. Heights are quantised to 16 bits at construction so
// that a world saved to PNG and loaded back is bit-identical.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tcva/schema/spec.h"
#include "tcva/base/rng.h"
#include "tcva/worldgen/terrain_class.h"

namespace tcva::worldgen {

struct Grid {
  int nx = 0, ny = 0;       // vertices along x and y
  double cell = 0.25;       // vertex spacing [m]
  double x0 = 0, y0 = 0;    // position of vertex (0, 0)

  double width() const { return (nx - 1) * cell; }
  double depth() const { return (ny - 1) * cell; }
  double x_max() const { return x0 + width(); }
  double y_max() const { return y0 + depth(); }
  std::size_t size() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * nx + i; }
  bool contains(double x, double y) const { return x >= x0 && y >= y0 && x <= x_max() && y <= y_max(); }

  template <class V>
  void visit(V& v) {
    v("nx", nx, "vertices along x", schema::Spec().min(2).max(16384));
    v("ny", ny, "vertices along y", schema::Spec().min(2).max(16384));
    v("cell", cell, "vertex spacing [m]", schema::Spec().above(0).max(10));
    v("x0", x0, "x of vertex (0, 0) [m]");
    v("y0", y0, "y of vertex (0, 0) [m]");
  }
};

enum class ObstacleKind { tree, rock };
inline constexpr schema::EnumName<ObstacleKind> kObstacleKindNames[] = {{ObstacleKind::tree, "tree"}, {ObstacleKind::rock, "rock"}};
constexpr const auto& enum_names(ObstacleKind) { return kObstacleKindNames; }

// a colliding static object, standing on the ground at (x, y)
struct Obstacle {
  ObstacleKind kind = ObstacleKind::tree;
  double x = 0, y = 0;
  double radius = 0.2;         // trunk radius (tree) or rock radius [m]
  double height = 4.0;         // trunk height (tree) [m]; rock: height of its top above ground
  double canopy_radius = 0.0;  // tree canopy (visual only) [m]
  double shade = 0.5;          // colour variation in [0, 1]

  template <class V>
  void visit(V& v) {
    v("kind", kind, "obstacle type");
    v("x", x, "position [m]");
    v("y", y, "position [m]");
    v("radius", radius, "trunk or rock radius [m]", schema::Spec().above(0).max(20));
    v("height", height, "trunk height or rock top above ground [m]", schema::Spec().above(0).max(50));
    v("canopy_radius", canopy_radius, "tree canopy radius, visual only [m]", schema::Spec().range(0, 30));
    v("shade", shade, "colour variation", schema::Spec().range(0, 1));
  }
};

// non-colliding scenery: an ellipsoid (canopy, foliage, outcrop) with centre
// z above the ground at (x, y)
enum class SceneryKind { canopy, foliage, outcrop };
inline constexpr schema::EnumName<SceneryKind> kSceneryKindNames[] = {
    {SceneryKind::canopy, "canopy"}, {SceneryKind::foliage, "foliage"}, {SceneryKind::outcrop, "outcrop"}};
constexpr const auto& enum_names(SceneryKind) { return kSceneryKindNames; }

struct SceneryObject {
  SceneryKind kind = SceneryKind::foliage;
  double x = 0, y = 0, z = 0;
  double rx = 1, ry = 1, rz = 1;
  double shade = 0.5;

  template <class V>
  void visit(V& v) {
    v("kind", kind, "scenery type");
    v("x", x, "centre x [m]");
    v("y", y, "centre y [m]");
    v("z", z, "centre height above the ground [m]");
    v("rx", rx, "semi-axis along x [m]", schema::Spec().above(0).max(100));
    v("ry", ry, "semi-axis along y [m]", schema::Spec().above(0).max(100));
    v("rz", rz, "semi-axis along z [m]", schema::Spec().above(0).max(100));
    v("shade", shade, "colour variation", schema::Spec().range(0, 1));
  }
};

// the colours of a world's objects and sky (linear RGB) and its tree species:
// a visually distinct test world changes these and keeps the physics
struct Palette {
  std::array<double, 3> trunk{0.24, 0.16, 0.09};
  std::array<double, 3> canopy{0.09, 0.25, 0.07};          // tree crowns
  double canopy_shape = 0.85;                              // crown height / crown radius (0.85 broadleaf, 2+ conifer)
  std::array<double, 3> rock{0.33, 0.32, 0.30};
  std::array<double, 3> scenery_canopy{0.08, 0.24, 0.06};  // overhanging canopies
  std::array<double, 3> foliage{0.14, 0.34, 0.10};
  std::array<double, 3> outcrop{0.36, 0.31, 0.26};
  std::array<double, 3> sky_zenith{0.33, 0.52, 0.82};
  std::array<double, 3> sky_horizon{0.74, 0.80, 0.86};     // also the fog colour

  template <class V>
  void visit(V& v) {
    const auto rgb = schema::Spec().range(0, 1);
    v("trunk", trunk, "tree trunk colour", rgb);
    v("canopy", canopy, "tree crown colour", rgb);
    v("canopy_shape", canopy_shape, "tree crown height over its radius (0.85 broadleaf, 2 and up conifer)",
      schema::Spec().range(0.2, 5));
    v("rock", rock, "rock colour", rgb);
    v("scenery_canopy", scenery_canopy, "overhanging canopy colour (scenery)", rgb);
    v("foliage", foliage, "bush colour (scenery)", rgb);
    v("outcrop", outcrop, "rocky outcrop colour (scenery)", rgb);
    v("sky_zenith", sky_zenith, "sky colour overhead", rgb);
    v("sky_horizon", sky_horizon, "sky colour at the horizon, and the fog colour", rgb);
  }
};

struct Pose2 {
  double x = 0, y = 0, yaw = 0;  // yaw [rad], counter-clockwise from +x
};

enum class SpawnShape { rect, ring };
inline constexpr schema::EnumName<SpawnShape> kSpawnShapeNames[] = {{SpawnShape::rect, "rect"}, {SpawnShape::ring, "ring"}};
constexpr const auto& enum_names(SpawnShape) { return kSpawnShapeNames; }

// a start's heading: fixed (yaw_deg), towards the region's centre, or uniform
enum class SpawnHeading { fixed, toward_centre, random };
inline constexpr schema::EnumName<SpawnHeading> kSpawnHeadingNames[] = {
    {SpawnHeading::fixed, "fixed"}, {SpawnHeading::toward_centre, "toward_centre"}, {SpawnHeading::random, "random"}};
constexpr const auto& enum_names(SpawnHeading) { return kSpawnHeadingNames; }

// where episodes start: a rectangle or a ring, with a heading rule
struct SpawnRegion {
  SpawnShape shape = SpawnShape::rect;
  double cx = 0, cy = 0;
  double half_x = 1, half_y = 1;     // rect half sizes [m]
  double r_min = 0, r_max = 1;       // ring radii [m]
  SpawnHeading heading = SpawnHeading::fixed;
  double yaw_deg = 0;                // fixed heading
  double yaw_spread_deg = 0;         // uniform +- spread around the heading
  bool both_ways = false;            // also the opposite heading, half the time
  double clearance = 2.0;            // minimum distance to any obstacle [m]

  template <class V>
  void visit(V& v) {
    v("shape", shape, "region shape");
    v("cx", cx, "centre x [m]");
    v("cy", cy, "centre y [m]");
    v("half_x", half_x, "rect half size along x [m]", schema::Spec().min(0));
    v("half_y", half_y, "rect half size along y [m]", schema::Spec().min(0));
    v("r_min", r_min, "ring inner radius [m]", schema::Spec().min(0));
    v("r_max", r_max, "ring outer radius [m]", schema::Spec().min(0));
    v("heading", heading, "heading rule");
    v("yaw_deg", yaw_deg, "heading for 'fixed' [deg]");
    v("yaw_spread_deg", yaw_spread_deg, "uniform spread around the heading [deg]", schema::Spec().range(0, 180));
    v("both_ways", both_ways, "use the opposite heading half of the time");
    v("clearance", clearance, "minimum distance from an obstacle [m]", schema::Spec().min(0));
  }
};

struct Bounds {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  bool contains(double x, double y) const { return x >= x_min && x <= x_max && y >= y_min && y <= y_max; }
  template <class V>
  void visit(V& v) {
    v("x_min", x_min, "[m]");
    v("x_max", x_max, "[m]");
    v("y_min", y_min, "[m]");
    v("y_max", y_max, "[m]");
  }
};

struct Goal {
  double x = 0, y = 0;
  double radius = 3.0;
  template <class V>
  void visit(V& v) {
    v("x", x, "[m]");
    v("y", y, "[m]");
    v("radius", radius, "reached within this distance [m]", schema::Spec().above(0));
  }
};

// the mutable recipe for a World; World validates and freezes it
struct WorldData {
  std::string id;                  // name of the world, e.g. "quickstart/train"
  std::uint64_t seed = 0;          // generator seed
  std::string generator;           // which generator made it (or "manual")
  Grid grid;
  std::vector<float> base_heights;        // grid.size() heights before micro-roughness [m]
  std::vector<std::uint8_t> class_map;    // grid.size() class ids
  std::vector<TerrainClass> classes;
  std::vector<Obstacle> obstacles;
  std::vector<SceneryObject> scenery;
  SpawnRegion spawn;
  Bounds bounds;                   // leaving it ends an episode (out_of_bounds)
  std::optional<Goal> goal;
  std::uint64_t roughness_seed = 0;  // seed of the micro-roughness field
  Palette palette;                 // colours of objects and sky (render only)
};

class World {
 public:
  // validates (sizes agree, class ids defined, ...) and throws tcva::Error
  // with the offending values; quantises base heights to 16 bits
  explicit World(WorldData data);

  const WorldData& data() const { return data_; }
  const Grid& grid() const { return data_.grid; }
  const std::vector<TerrainClass>& classes() const { return data_.classes; }
  const std::vector<Obstacle>& obstacles() const { return data_.obstacles; }
  const std::vector<SceneryObject>& scenery() const { return data_.scenery; }
  const std::string& id() const { return data_.id; }

  // final heights: base + micro-roughness of each vertex's class [m]
  const std::vector<float>& heights() const { return heights_; }
  float height_min() const { return height_min_; }
  float height_max() const { return height_max_; }
  // quantisation used for the heightmap PNG: base = base_min + q * base_step
  double base_min() const { return base_min_; }
  double base_step() const { return base_step_; }

  // bilinear height of the final heightfield at (x, y), clamped to the grid
  double height_at(double x, double y) const;
  // class id of the vertex nearest (x, y), clamped to the grid
  int class_at(double x, double y) const;
  // ground normal from the heightfield (unit, z > 0)
  void normal_at(double x, double y, double n[3]) const;

  // a start pose from the spawn region, clear of obstacles; deterministic in rng
  Pose2 sample_spawn(Rng& rng) const;
  // distance from (x, y) to the nearest obstacle surface (infinity when none)
  double obstacle_clearance(double x, double y) const;

 private:
  void validate() const;
  void build_heights();

  WorldData data_;
  std::vector<float> heights_;
  float height_min_ = 0, height_max_ = 0;
  double base_min_ = 0, base_step_ = 0;
};

}  // namespace tcva::worldgen
