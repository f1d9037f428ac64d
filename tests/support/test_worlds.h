#pragma once
// small hand-built worlds for tests: flat or sloped ground with classes laid
// out by a function of position
#include <functional>
#include <string>
#include <vector>

#include "tcva/worldgen/world.h"

namespace tcva::testing {

inline worldgen::TerrainClass make_class(const std::string& name, double friction, double roughness = 0,
                                         double wavelength = 0.6) {
  worldgen::TerrainClass c;
  c.name = name;
  c.friction = friction;
  c.roughness_amplitude = roughness;
  c.roughness_wavelength = wavelength;
  return c;
}

struct TestWorld {
  double x0 = -10, y0 = -10, width = 60, depth = 20, cell = 0.25;
  double slope_deg = 0;  // ground rises along +x
  std::vector<worldgen::TerrainClass> classes{make_class("dirt", 0.9)};
  std::function<int(double, double)> class_of = [](double, double) { return 0; };
  std::vector<worldgen::Obstacle> obstacles;
  std::vector<worldgen::SceneryObject> scenery;

  worldgen::World build(const std::string& id = "test") const {
    worldgen::WorldData d;
    d.id = id;
    d.generator = "manual";
    d.grid.cell = cell;
    d.grid.nx = static_cast<int>(width / cell) + 1;
    d.grid.ny = static_cast<int>(depth / cell) + 1;
    d.grid.x0 = x0;
    d.grid.y0 = y0;
    double k = std::tan(slope_deg * 3.14159265358979323846 / 180);
    for (int j = 0; j < d.grid.ny; ++j)
      for (int i = 0; i < d.grid.nx; ++i) {
        double x = x0 + i * cell, y = y0 + j * cell;
        d.base_heights.push_back(static_cast<float>(k * (x - x0)));
        d.class_map.push_back(static_cast<std::uint8_t>(class_of(x, y)));
      }
    // keep micro-roughness row-aligned so tests can compare like with like
    d.base_heights.resize(d.grid.size());
    d.classes = classes;
    d.obstacles = obstacles;
    d.scenery = scenery;
    d.roughness_seed = 7;
    d.spawn.cx = 0;
    d.spawn.cy = 0;
    return worldgen::World(std::move(d));
  }
};

}  // namespace tcva::testing
