#pragma once
// transforms that derive one world from another
#include <string>
#include <vector>

#include "tcva/worldgen/world.h"

namespace tcva::worldgen {

// the generalisation twin: every vertex of class c becomes class perm[c]; the
// class definitions, base geometry, obstacles, scenery, spawn and goal stay as
// they are (micro-roughness follows the classes to their new places).
// perm must be a permutation of 0..K-1; throws tcva::Error otherwise.
World swap_classes(const World& world, const std::vector<int>& perm, const std::string& new_id);

}  // namespace tcva::worldgen
