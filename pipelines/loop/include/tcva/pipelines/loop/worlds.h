#pragma once
// builds the run's worlds in order: generated ones from their settings,
// derived ones from the world they name
#include <string>
#include <utility>
#include <vector>

#include "tcva/pipelines/config.h"
#include "tcva/worldgen/world.h"

namespace tcva::pipelines {

struct NamedWorld {
  std::string name;
  worldgen::World world;
};

// world ids are "<run name>/<world name>"
std::vector<NamedWorld> build_worlds(const TcvaConfig& config);

// the settings a world was (or would be) generated from, following `from` chains
worldgen::WorldGenConfig generator_settings(const TcvaConfig& config, const std::string& world);

// a copy of a world that differs only in one terrain class's friction (the friction-sweep ablation)
worldgen::World with_friction(const worldgen::World& world, const std::string& terrain, double mu, const std::string& id);

}  // namespace tcva::pipelines
