#pragma once
// procedural world generators, seeded and deterministic: the same config and
// seed give the same World, bit for bit.
//
//   trail   - the paper's toy (IV-C): a straight ~150 m trail of long sections
//             whose class is announced by roadside scenery (forest over smooth,
//             rocky outcrops and open sky by rough), correlation 1.
//   patches - the off-road world (IV-D): noise hills, blobs of K classes,
//             trees and rocks, scenery optionally correlated with the class.
//   hill    - the icy hill (IV-F): a big hill with ice and dirt patches, trees
//             and large rocks, the goal on top and starts around its base.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tcva/schema/spec.h"
#include "tcva/worldgen/terrain_class.h"
#include "tcva/worldgen/world.h"

namespace tcva::worldgen {

struct HillsParams {
  double amplitude = 0.5;   // height of the noise hills [m]
  double wavelength = 40;   // size of one hill [m]
  int octaves = 3;
  template <class V>
  void visit(V& v) {
    v("amplitude", amplitude, "noise hill height [m]", schema::Spec().range(0, 50));
    v("wavelength", wavelength, "noise hill size [m]", schema::Spec().above(1).max(1000));
    v("octaves", octaves, "noise octaves", schema::Spec().range(1, 8));
  }
};

struct TrailParams {
  double length = 150;      // along x [m]
  double width = 20;        // drivable corridor [m]
  double margin = 25;       // scenery band beyond each edge [m]
  double end_margin = 20;   // ground beyond each end [m]
  std::vector<std::string> sections{"smooth", "rough", "smooth"};  // classes along the trail
  std::array<double, 2> section_length{0, 0};  // [min, max] [m]: drawn lengths, classes cycling through `sections` (0: equal)
  double tree_spacing = 4.0;     // mean spacing of roadside trees [m]
  double canopy_spacing = 5.0;   // mean spacing of overhanging canopies [m]
  double canopy_height = 5.5;    // canopy centre above ground [m]
  double outcrop_spacing = 9.0;  // mean spacing of rocky outcrops [m]
  double foliage_spacing = 2.5;  // mean spacing of roadside bushes [m]
  template <class V>
  void visit(V& v) {
    v("length", length, "trail length along x [m]", schema::Spec().range(10, 2000));
    v("width", width, "drivable corridor width [m]", schema::Spec().range(2, 200));
    v("margin", margin, "scenery band beyond each edge [m]", schema::Spec().range(2, 200));
    v("end_margin", end_margin, "ground beyond each end [m]", schema::Spec().range(0, 200));
    v("sections", sections,
      "terrain class names of the sections along the trail: equal-length sections, or with section_length the "
      "cycle of classes that seeded random lengths follow");
    v("section_length", section_length,
      "[min, max] length of a section [m], drawn uniformly per section from the world's seed until the trail is full "
      "(the last one takes the rest, however short); [0, 0]: the listed sections, equal in length", schema::Spec().range(0, 2000));
    v("tree_spacing", tree_spacing, "mean spacing of roadside trees [m]", schema::Spec().range(0.5, 100));
    v("canopy_spacing", canopy_spacing, "mean spacing of overhanging canopies [m]", schema::Spec().range(0.5, 100));
    v("canopy_height", canopy_height, "canopy centre above ground [m]", schema::Spec().range(1, 30));
    v("outcrop_spacing", outcrop_spacing, "mean spacing of rocky outcrops [m]", schema::Spec().range(0.5, 100));
    v("foliage_spacing", foliage_spacing, "mean spacing of roadside bushes [m]", schema::Spec().range(0.5, 100));
  }
};

struct PatchesParams {
  double size = 190;              // square side [m]
  double patch_wavelength = 30;   // typical patch size [m]
  std::vector<double> fractions;  // area share of each class (empty: equal)
  double tree_density = 8;        // trees per hectare
  double rock_density = 6;        // rocks per hectare
  double foliage_density = 30;    // scenery bushes per hectare
  double outcrop_density = 4;     // scenery outcrops per hectare
  double scenery_correlation = 0; // probability a scenery object follows its class's scenery kind
  double border = 0;              // width of the wall of trees and rocks along the edge [m] (0: none)
  double border_spacing = 1.6;    // spacing of the border's trees and rocks [m]
  template <class V>
  void visit(V& v) {
    v("size", size, "side of the square world [m]", schema::Spec().range(10, 2000));
    v("patch_wavelength", patch_wavelength, "typical patch size [m]", schema::Spec().range(1, 1000));
    v("fractions", fractions, "area share of each class, in class order (empty: equal)", schema::Spec().range(0, 1));
    v("tree_density", tree_density, "trees per hectare", schema::Spec().range(0, 1000));
    v("rock_density", rock_density, "rocks per hectare", schema::Spec().range(0, 1000));
    v("foliage_density", foliage_density, "bushes per hectare (scenery)", schema::Spec().range(0, 5000));
    v("outcrop_density", outcrop_density, "rocky outcrops per hectare (scenery)", schema::Spec().range(0, 1000));
    v("scenery_correlation", scenery_correlation, "probability that scenery follows the class under it",
      schema::Spec().range(0, 1));
    v("border", border, "width of a wall of trees and rocks along the edge, the world's visible end: "
      "crossing its inner side leaves the bounds [m] (0: none)", schema::Spec().range(0, 100));
    v("border_spacing", border_spacing, "spacing of the border's trees and rocks [m]", schema::Spec().range(0.5, 20));
  }
};

struct HillParams {
  double size = 190;           // square side [m]
  double height = 14;          // hill top above the base [m]
  double radius = 55;          // Gaussian sigma of the hill [m]
  double patch_wavelength = 18;
  std::vector<double> fractions;  // area share of each class (empty: equal); at the base when fractions_top is set
  std::vector<double> fractions_top;  // share of each class on the top (empty: fractions everywhere)
  double tree_density = 6;
  double rock_density = 5;
  double rock_radius_min = 0.6, rock_radius_max = 1.6;
  double spawn_r_min = 72, spawn_r_max = 82;
  template <class V>
  void visit(V& v) {
    v("size", size, "side of the square world [m]", schema::Spec().range(20, 2000));
    v("height", height, "hill top above its base [m]", schema::Spec().range(0, 200));
    v("radius", radius, "Gaussian sigma of the hill [m]", schema::Spec().range(1, 1000));
    v("patch_wavelength", patch_wavelength, "typical patch size [m]", schema::Spec().range(1, 1000));
    v("fractions", fractions, "area share of each class, in class order (empty: equal); with fractions_top: at the "
      "hill's base", schema::Spec().range(0, 1));
    v("fractions_top", fractions_top, "share of each class on the top, blended with fractions along the hill's profile "
      "(e.g. ice growing with height; empty: fractions everywhere)", schema::Spec().range(0, 1));
    v("tree_density", tree_density, "trees per hectare", schema::Spec().range(0, 1000));
    v("rock_density", rock_density, "large rocks per hectare", schema::Spec().range(0, 1000));
    v("rock_radius_min", rock_radius_min, "smallest rock radius [m]", schema::Spec().range(0.1, 20));
    v("rock_radius_max", rock_radius_max, "largest rock radius [m]", schema::Spec().range(0.1, 20));
    v("spawn_r_min", spawn_r_min, "starts: inner radius of the ring around the hill [m]", schema::Spec().min(0));
    v("spawn_r_max", spawn_r_max, "starts: outer radius of the ring around the hill [m]", schema::Spec().min(0));
  }
};

enum class Generator { trail, patches, hill };
inline constexpr schema::EnumName<Generator> kGeneratorNames[] = {
    {Generator::trail, "trail"}, {Generator::patches, "patches"}, {Generator::hill, "hill"}};
constexpr const auto& enum_names(Generator) { return kGeneratorNames; }

struct WorldGenConfig {
  Generator generator = Generator::trail;
  std::uint64_t seed = 1;
  double cell = 0.25;
  std::vector<TerrainClass> classes;
  HillsParams hills;
  TrailParams trail;
  PatchesParams patches;
  HillParams hill;
  Palette palette;
  template <class V>
  void visit(V& v) {
    v("generator", generator, "world generator");
    v("seed", seed, "generator seed");
    v("cell", cell, "heightfield vertex spacing [m]", schema::Spec().range(0.05, 5));
    v("classes", classes, "terrain classes, in id order");
    v("hills", hills, "noise hills added to every generator's ground");
    v("trail", trail, "parameters of the 'trail' generator");
    v("patches", patches, "parameters of the 'patches' generator");
    v("hill", hill, "parameters of the 'hill' generator");
    v("palette", palette, "colours of objects and sky, and the tree species");
  }
};

// builds a world; throws tcva::Error naming the bad parameter
World generate(const WorldGenConfig& config, const std::string& id);

}  // namespace tcva::worldgen
