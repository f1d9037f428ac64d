#pragma once
// TerrainClass: what a patch of ground is made of. Physics reads the friction
// and the micro-roughness; the renderer reads the appearance. Classes are
// defined in YAML per world, so experiments can add ice, mud, gravel, ...
#include <array>
#include <string>

#include "tcva/schema/spec.h"

namespace tcva::worldgen {

// the structure of a ground texture
enum class Pattern { noise, speckle, stripes, cobble };
inline constexpr schema::EnumName<Pattern> kPatternNames[] = {
    {Pattern::noise, "noise"}, {Pattern::speckle, "speckle"}, {Pattern::stripes, "stripes"}, {Pattern::cobble, "cobble"}};
constexpr const auto& enum_names(Pattern) { return kPatternNames; }

// the scenery the correlated generators place over a class
enum class ClassScenery { none, forest, rocky };
inline constexpr schema::EnumName<ClassScenery> kClassSceneryNames[] = {
    {ClassScenery::none, "none"}, {ClassScenery::forest, "forest"}, {ClassScenery::rocky, "rocky"}};
constexpr const auto& enum_names(ClassScenery) { return kClassSceneryNames; }

// a procedural ground texture. Patterns modulate brightness around the same
// base colour, so classes differ by texture (structure, scale, contrast) rather
// than by mean colour, as a real ground would.
struct Appearance {
  std::array<double, 3> color{0.45, 0.42, 0.36};  // linear RGB in [0, 1]
  Pattern pattern = Pattern::noise;
  double scale = 0.5;     // feature size [m]
  double contrast = 0.3;  // relative brightness modulation

  template <class V>
  void visit(V& v) {
    v("color", color, "mean linear RGB of the ground, each in [0, 1]", schema::Spec().range(0, 1));
    v("pattern", pattern, "texture structure");
    v("scale", scale, "size of one texture feature [m]", schema::Spec().above(0.01).max(20));
    v("contrast", contrast, "brightness modulation around the mean colour", schema::Spec().range(0, 1));
  }
};

struct TerrainClass {
  std::string name;
  double friction = 0.9;               // tyre-ground friction coefficient mu
  double roughness_amplitude = 0.0;    // micro-roughness peak height [m]
  double roughness_wavelength = 0.8;   // micro-roughness feature size [m]
  ClassScenery scenery = ClassScenery::none;  // what the correlated generators place over this class
  Appearance appearance;

  template <class V>
  void visit(V& v) {
    v("name", name, "class name, used in labels and reports", schema::Spec().required());
    v("friction", friction, "tyre-ground friction coefficient mu", schema::Spec().above(0).max(3));
    v("roughness_amplitude", roughness_amplitude, "micro-roughness height added to the ground [m]",
      schema::Spec().range(0, 0.5));
    v("roughness_wavelength", roughness_wavelength, "micro-roughness feature size [m]",
      schema::Spec().range(0.1, 20));
    v("scenery", scenery, "scenery placed over this class by correlated generators");
    v("appearance", appearance, "procedural ground texture");
  }
};

}  // namespace tcva::worldgen
