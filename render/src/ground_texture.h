#pragma once
// CPU-baked, tileable ground textures: one brightness-modulation layer per
// terrain class, mipmapped by GL, so distant ground averages to the class's
// mean colour the way a real texture would.
#include <cstdint>
#include <string>
#include <vector>

#include "tcva/worldgen/terrain_class.h"

namespace tcva::render {

// texels per tile side and pattern features per tile side
inline constexpr int kTextureSize = 256;
inline constexpr int kFeaturesPerTile = 8;

// modulation in [-1, 1] encoded as 0..255, kTextureSize^2 texels, row-major;
// deterministic in (pattern, seed); tiles seamlessly
std::vector<std::uint8_t> bake_pattern(worldgen::Pattern pattern, std::uint32_t seed);

}  // namespace tcva::render
