#include "tcva/pipelines/loop/worlds.h"

#include <stdexcept>

#include "tcva/base/error.h"
#include "tcva/worldgen/transforms.h"

namespace tcva::pipelines {

worldgen::WorldGenConfig generator_settings(const TcvaConfig& config, const std::string& world) {
  for (const auto& w : config.worlds) {
    if (w.name != world) continue;
    if (w.from.empty()) {
      if (!w.generate) throw Error("world '" + world + "' has neither 'generate' nor 'from'");
      return *w.generate;
    }
    worldgen::WorldGenConfig g = generator_settings(config, w.from);
    if (w.reseed) g.seed = *w.reseed;
    if (w.palette) g.palette = *w.palette;
    return g;
  }
  throw Error("no world named '" + world + "'");
}

std::vector<NamedWorld> build_worlds(const TcvaConfig& config) {
  std::vector<NamedWorld> out;
  for (std::size_t i = 0; i < config.worlds.size(); ++i) try {
    const WorldSpec& w = config.worlds[i];
    const std::string id = config.name + "/" + w.name;
    if (w.from.empty() || w.reseed || w.palette) {
      worldgen::World world = worldgen::generate(generator_settings(config, w.name), id);
      if (!w.swap_classes.empty()) world = worldgen::swap_classes(world, w.swap_classes, id);
      out.push_back({w.name, std::move(world)});
      continue;
    }
    const worldgen::World* source = nullptr;
    for (const auto& o : out)
      if (o.name == w.from) source = &o.world;
    if (!source) throw Error("world '" + w.name + "' derives from unknown world '" + w.from + "'");
    out.push_back({w.name, worldgen::swap_classes(*source, w.swap_classes, id)});
  } catch (const Error& e) {
    // name the world and its config entry
    throw Error("worlds[" + std::to_string(i) + "] '" + config.worlds[i].name + "': " + e.what());
  }
  return out;
}

worldgen::World with_friction(const worldgen::World& world, const std::string& terrain, double mu, const std::string& id) {
  worldgen::WorldData d = world.data();
  bool found = false;
  for (auto& cls : d.classes)
    if (cls.name == terrain) {
      cls.friction = mu;
      found = true;
    }
  if (!found) throw Error("world '" + world.id() + "' has no terrain class '" + terrain + "' to vary the friction of");
  d.id = id;
  return worldgen::World(std::move(d));
}

}  // namespace tcva::pipelines
