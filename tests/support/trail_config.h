#pragma once
// a small trail world config for tests (the quickstart's classes)
#include "tcva/worldgen/generate.h"

namespace tcva::testing {

inline worldgen::WorldGenConfig small_trail(std::uint64_t seed = 3) {
  worldgen::WorldGenConfig c;
  c.generator = worldgen::Generator::trail;
  c.seed = seed;
  c.cell = 0.25;
  worldgen::TerrainClass smooth;
  smooth.name = "smooth";
  smooth.friction = 0.9;
  smooth.scenery = worldgen::ClassScenery::forest;
  smooth.appearance.pattern = worldgen::Pattern::noise;
  smooth.appearance.scale = 1.5;
  smooth.appearance.contrast = 0.15;
  worldgen::TerrainClass rough = smooth;
  rough.name = "rough";
  rough.friction = 0.8;
  rough.roughness_amplitude = 0.04;
  rough.roughness_wavelength = 0.6;
  rough.scenery = worldgen::ClassScenery::rocky;
  rough.appearance.pattern = worldgen::Pattern::cobble;
  rough.appearance.scale = 0.35;
  rough.appearance.contrast = 0.45;
  c.classes = {smooth, rough};
  c.trail.length = 90;
  c.trail.width = 14;
  c.trail.margin = 12;
  c.trail.end_margin = 8;
  return c;
}

}  // namespace tcva::testing
