#include "tcva/pipelines/config.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "tcva/base/error.h"
#include "tcva/base/rng.h"
#include "tcva/schema/yaml_archive.h"

namespace tcva::pipelines {

namespace {

// the child of a node by key or list index; an undefined node when absent
// (yaml-cpp nodes are only ever constructed here: assigning one writes into its referent)
YAML::Node child_of(const YAML::Node& cur, const std::string& part) {
  if (cur.IsSequence()) {
    std::size_t idx = std::stoul(part);
    return idx < cur.size() ? cur[idx] : YAML::Node(YAML::NodeType::Undefined);
  }
  if (cur.IsMap()) {
    const YAML::Node n = cur[part];
    if (n.IsDefined()) return n;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

// the node at a dotted path ("worlds.2.from"), or the deepest existing parent
YAML::Node node_at(const YAML::Node& root, const std::string& path) {
  std::vector<YAML::Node> chain{root};
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) {
    YAML::Node next = child_of(chain.back(), part);
    if (!next.IsDefined()) break;
    chain.push_back(next);
  }
  return chain.back();
}

// the file and line that set a dotted path: the last layer holding it (or its
// deepest parent that some layer holds)
struct Location {
  std::string file;
  int line = 0, col = 0;
};
Location locate(const LoadedConfig& lc, std::string path) {
  for (;;) {
    if (const schema::YamlLayer* layer = schema::layer_setting(lc.layers, path)) {
      const YAML::Mark m = schema::mark_of(layer->root, path);
      return {layer->file, m.is_null() ? 0 : m.line + 1, m.is_null() ? 0 : m.column + 1};
    }
    const std::size_t dot = path.rfind('.');
    if (dot == std::string::npos) break;
    path.resize(dot);
  }
  const YAML::Node n = node_at(lc.root, path);
  return {lc.file, n.Mark().is_null() ? 0 : n.Mark().line + 1, n.Mark().is_null() ? 0 : n.Mark().column + 1};
}

// whether a --set KEY=VALUE made the dotted path: it sets the path, a part
// of it (a value under a key the file does not have), or a mapping holding it
bool sets(const std::string& assignment, const std::string& path) {
  const std::string key = assignment.substr(0, assignment.find('='));
  auto under = [](const std::string& a, const std::string& b) { return a.size() > b.size() && a.compare(0, b.size() + 1, b + ".") == 0; };
  return key == path || under(key, path) || under(path, key);
}

// whether seeds[k] is one of seeds[0, k)
bool seen_before(const std::vector<std::uint64_t>& seeds, std::size_t k) {
  return std::find(seeds.begin(), seeds.begin() + static_cast<std::ptrdiff_t>(k), seeds[k]) != seeds.begin() + static_cast<std::ptrdiff_t>(k);
}

[[noreturn]] void fail(const LoadedConfig& lc, const std::string& path, const std::string& what) {
  Location where = locate(lc, path);
  std::string file = where.file;
  int line = where.line, col = where.col;
  // a value that came from the command line has no line in the file
  for (std::size_t k = 0; k < lc.overrides.size(); ++k)
    if (sets(lc.overrides[k], path)) {
      file = lc.sources[k];
      line = col = 0;
    }
  // show list indices the way the loader does: worlds[2].from
  std::string key;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');)
    key += (!part.empty() && std::isdigit(static_cast<unsigned char>(part[0]))) ? "[" + part + "]" : (key.empty() ? "" : ".") + part;
  throw schema::ConfigError(file, line, col, key, what);
}

bool safe_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

// the lock data's jobs are collect_lock_<world>_<a>-<b>: the names of the
// collection jobs of a world lock_<world>, were both collected
void validate_lock_data_names(const LoadedConfig& lc) {
  const TcvaConfig& c = lc.config;
  if (c.lock_data.samples == 0) return;
  auto collected = [&](const std::string& n) {
    const bool defined = std::any_of(c.worlds.begin(), c.worlds.end(), [&](const WorldSpec& w) { return w.name == n; });
    return defined && (c.collect.worlds.empty() || std::count(c.collect.worlds.begin(), c.collect.worlds.end(), n));
  };
  for (std::size_t i = 0; i < c.worlds.size(); ++i) {
    const std::string& n = c.worlds[i].name;
    if (n.rfind("lock_", 0) == 0 && collected(n) && collected(n.substr(5)))
      fail(lc, "worlds." + std::to_string(i) + ".name",
           fmt::format("'{}' would give its collection the job names of the lock data of world '{}' (collect_lock_{}_<shards>); "
                       "rename it",
                       n, n.substr(5), n.substr(5)));
  }
}

bool has_world(const TcvaConfig& c, const std::string& name) {
  return std::any_of(c.worlds.begin(), c.worlds.end(), [&](const WorldSpec& w) { return w.name == name; });
}

// what tcva run drives: its worlds, seeds and shares, checked at load rather than hours into a run
void validate_drives(const LoadedConfig& lc) {
  const TcvaConfig& c = lc.config;
  const auto& ex = c.experiment;
  for (std::size_t k = 0; k < ex.drive_worlds.size(); ++k)
    if (!has_world(c, ex.drive_worlds[k]))
      fail(lc, "experiment.drive_worlds." + std::to_string(k), "'" + ex.drive_worlds[k] + "' is not a world of the run");
  if (!ex.drive_worlds.empty()) {
    if (ex.drive_seeds.empty()) fail(lc, "experiment.drive_seeds", "give at least one training seed whose models drive");
    for (std::size_t k = 0; k < ex.drive_seeds.size(); ++k) {
      if (std::find(ex.seeds.begin(), ex.seeds.end(), ex.drive_seeds[k]) == ex.seeds.end())
        fail(lc, "experiment.drive_seeds." + std::to_string(k), fmt::format("seed {} is not one of experiment.seeds", ex.drive_seeds[k]));
      if (seen_before(ex.drive_seeds, k))
        fail(lc, "experiment.drive_seeds." + std::to_string(k), fmt::format("seed {} appears twice", ex.drive_seeds[k]));
    }
    if (ex.tune && !has_world(c, c.tune.world)) fail(lc, "tune.world", "'" + c.tune.world + "' is not a world of the run");
  }
  for (std::size_t k = 0; k < ex.drive_fractions.size(); ++k)
    if (std::find(ex.fractions.begin(), ex.fractions.end(), ex.drive_fractions[k]) == ex.fractions.end())
      fail(lc, "experiment.drive_fractions." + std::to_string(k),
           fmt::format("{} is not one of experiment.fractions (only trained shares can drive)", ex.drive_fractions[k]));
  // a drive seed's smaller shares drive too: they must be trained (else the drive fails hours into a run)
  if (!ex.drive_fractions.empty() && !ex.drive_worlds.empty() && !ex.models.empty())
    for (std::size_t k = 0; k < ex.drive_seeds.size(); ++k)
      if (std::find(ex.fraction_seeds.begin(), ex.fraction_seeds.end(), ex.drive_seeds[k]) == ex.fraction_seeds.end())
        fail(lc, "experiment.drive_seeds." + std::to_string(k),
             fmt::format("seed {} drives at experiment.drive_fractions but is not one of experiment.fraction_seeds "
                         "(only trained shares can drive)", ex.drive_seeds[k]));
  for (std::size_t g = 0; g < ex.world_groups.size(); ++g) {
    if (ex.world_groups[g].worlds.empty()) fail(lc, fmt::format("experiment.world_groups.{}.worlds", g), "a world group needs a world");
    for (std::size_t k = 0; k < ex.world_groups[g].worlds.size(); ++k) {
      const std::string& w = ex.world_groups[g].worlds[k];
      if (std::find(ex.drive_worlds.begin(), ex.drive_worlds.end(), w) == ex.drive_worlds.end())
        fail(lc, fmt::format("experiment.world_groups.{}.worlds.{}", g, k), "'" + w + "' is not one of experiment.drive_worlds");
    }
  }
}

void validate(const LoadedConfig& lc) {
  const TcvaConfig& c = lc.config;
  if (!safe_name(c.name)) fail(lc, "name", "'" + c.name + "' must be letters, digits, '-' or '_' (it names a folder)");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < c.worlds.size(); ++i) {
    const WorldSpec& w = c.worlds[i];
    const std::string at = "worlds." + std::to_string(i);
    if (!safe_name(w.name)) fail(lc, at + ".name", "'" + w.name + "' must be letters, digits, '-' or '_' (it names a folder)");
    if (seen.count(w.name)) fail(lc, at + ".name", "world '" + w.name + "' is defined twice");
    if (!w.from.empty()) {
      if (!seen.count(w.from)) fail(lc, at + ".from", "'" + w.from + "' is not a world defined before '" + w.name + "'");
      if (w.generate) fail(lc, at + ".generate", "a world derived with 'from' takes no 'generate' section");
      if (w.swap_classes.empty() && !w.reseed && !w.palette)
        fail(lc, at + ".from", "a derived world needs swap_classes, reseed or palette");
    } else {
      if (!w.swap_classes.empty()) fail(lc, at + ".swap_classes", "swap_classes needs 'from'");
      if (w.reseed) fail(lc, at + ".reseed", "reseed needs 'from'");
      if (w.palette) fail(lc, at + ".palette", "a generated world sets its palette in generate.palette");
      if (!w.generate) fail(lc, at, "world '" + w.name + "' needs a 'generate' section or 'from'");
      if (w.generate->classes.empty()) fail(lc, at + ".generate.classes", "a generated world needs at least one terrain class");
    }
    seen.insert(w.name);
  }
  // the encoder has feature maps at strides 4 and 8 only
  for (const auto& [section, mc] : {std::pair<const char*, const learn::ModelConfig&>{"model", c.model}, {"lock_model", c.lock_model}})
    if (mc.feature_stride != 4 && mc.feature_stride != 8)
      fail(lc, std::string(section) + ".feature_stride", fmt::format("{} is not 4 or 8 (the encoder's feature maps)", mc.feature_stride));
  for (const auto& [section, mc] : {std::pair<const char*, const learn::ModelConfig&>{"model", c.model}, {"lock_model", c.lock_model}})
    for (std::size_t k = 0; k < mc.events.size(); ++k) {
      const std::string& n = mc.events[k].name;
      if (mc.events[k].positive_weight != 1.0 && n != "collision" && n != "stuck" && n != "slip")
        fail(lc, fmt::format("{}.events.{}.positive_weight", section, k),
             fmt::format("{} is set on '{}', which is not a binary event (collision, stuck, slip)", mc.events[k].positive_weight, n));
    }
  // what tcva run drives and tunes, checked now rather than after hours of training
  const auto& ex = c.experiment;
  // the worlds the stages read, named now rather than when a stage looks for their data
  if (!c.worlds.empty()) {
    if (!has_world(c, c.train.world)) fail(lc, "train.world", "'" + c.train.world + "' is not a world of the run");
    if (!c.train.test_world.empty() && !has_world(c, c.train.test_world))
      fail(lc, "train.test_world", "'" + c.train.test_world + "' is not a world of the run");
    for (std::size_t k = 0; k < c.collect.worlds.size(); ++k)
      if (!has_world(c, c.collect.worlds[k])) fail(lc, "collect.worlds." + std::to_string(k), "'" + c.collect.worlds[k] + "' is not a world of the run");
    if (!has_world(c, c.drive.world)) fail(lc, "drive.world", "'" + c.drive.world + "' is not a world of the run");
    validate_lock_data_names(lc);
  }
  validate_drives(lc);
  if (!ex.models_from.empty() && (!safe_name(ex.models_from) || ex.models_from == c.name))
    fail(lc, "experiment.models_from", "'" + ex.models_from + "' must name another run (letters, digits, '-' or '_')");
  if (!ex.friction_sweep.values.empty() && ex.friction_sweep.terrain.empty())
    fail(lc, "experiment.friction_sweep.terrain", "friction_sweep.values is given but no terrain class");
  if (c.plan.lock == plan::PlanLock::two_stage && !ex.models.empty()) {
    // the lock stage's reward reads what the lock network predicts
    const auto& ev = c.lock_model.events;
    const auto& terms = c.plan.lock_stage.rewards;
    for (std::size_t k = 0; k < terms.size(); ++k) {
      if (terms[k].term != plan::RewardTermKind::slip) continue;
      const std::string want = terms[k].event.empty() ? "slip" : terms[k].event;
      if (std::none_of(ev.begin(), ev.end(), [&](const learn::EventConfig& e) { return e.name == want; }))
        fail(lc, "lock_model.events",
             fmt::format("plan.lock two_stage plans the lock on predicted {} (plan.lock_stage.rewards.{}): the lock model must predict it",
                         want, k));
    }
  }
  if (!ex.lock_network_type.empty() && ex.lock_networks != LockNetworks::shared)
    fail(lc, "experiment.lock_network_type", "'" + ex.lock_network_type + "' names a shared lock network's type, but "
         "experiment.lock_networks is '" + schema::name_of(ex.lock_networks) + "' (each model trains its own)");
  if (!ex.fractions.empty() && ex.fraction_seeds.empty())
    fail(lc, "experiment.fraction_seeds", "experiment.fractions asks for a sweep but no seed is given");
  // an episode seed twice would count one episode twice
  for (const auto& [key, seeds] : {std::pair{"drive.seeds", &c.drive.seeds}, std::pair{"tune.seeds", &c.tune.seeds}})
    for (std::size_t k = 0; k < seeds->size(); ++k)
      if (seen_before(*seeds, k)) fail(lc, key, fmt::format("episode seed {} appears twice", (*seeds)[k]));
  double ratio = c.sim.physics_rate / c.sim.control_rate;
  if (std::abs(ratio - std::round(ratio)) > 1e-9)
    fail(lc, "sim.physics_rate",
         fmt::format("physics_rate {} must be a whole multiple of control_rate {}", c.sim.physics_rate, c.sim.control_rate));
  const auto& bins = c.sim.sensors.turbulence_bins;
  for (std::size_t k = 1; k < bins.size(); ++k)
    if (!(bins[k] > bins[k - 1])) fail(lc, "sim.sensors.turbulence_bins", "class edges must increase");
  int cells = c.render.chunk_cells;
  if (cells & (cells - 1)) fail(lc, "render.chunk_cells", fmt::format("{} is not a power of two", cells));
  if (c.render.fog_start > c.render.fog_end) fail(lc, "render.fog_start", "fog_start exceeds fog_end");
  if (c.camera.near >= c.camera.far) fail(lc, "camera.near", "near must be below far");
  if (c.plan.steer_min > c.plan.steer_max) fail(lc, "plan.steer_min", fmt::format("{} exceeds plan.steer_max {}", c.plan.steer_min, c.plan.steer_max));
  try {
    plan::check_tune_config(c.tune, c.plan.cem);
  } catch (const Error& e) {
    fail(lc, "tune.parameters", e.what());
  }
}

}  // namespace

namespace {

// the merged root with the overrides applied, loaded into the struct and checked
// across fields: the one path every command's config takes
void resolve(LoadedConfig& lc, const std::vector<std::string>& overrides) {
  const std::string& path = lc.file;
  for (const auto& o : overrides) {
    lc.overrides.push_back(o);
    lc.sources.push_back("--set " + o);
  }
  for (const auto& o : lc.overrides) schema::apply_override(lc.root, o);
  try {
    lc.config = schema::load_node<TcvaConfig>(lc.root, path);
  } catch (const schema::ConfigError& e) {
    // name the file (or --set) that set the key: "worlds[0].seed" is looked up as "worlds.0.seed"
    std::string dotted;
    for (char ch : e.key()) dotted += ch == '[' ? '.' : ch == ']' ? '\0' : ch;
    dotted.erase(std::remove(dotted.begin(), dotted.end(), '\0'), dotted.end());
    for (std::size_t k = lc.overrides.size(); k-- > 0;)
      if (sets(lc.overrides[k], dotted)) throw schema::ConfigError(lc.sources[k], 0, 0, e.key(), e.reason());
    if (!dotted.empty()) {
      const Location where = locate(lc, dotted);
      throw schema::ConfigError(where.file, where.line, where.col, e.key(), e.reason());
    }
    throw;
  }
  validate(lc);
}

}  // namespace

LoadedConfig load_config(const std::string& path, const std::vector<std::string>& overrides, const std::vector<std::string>& includes) {
  LoadedConfig lc;
  lc.file = path;
  // the file over its includes, then each extra include (with its own includes) over that
  lc.layers = schema::load_layers(path);
  for (const auto& inc : includes)
    for (auto& layer : schema::load_layers(inc)) lc.layers.push_back(std::move(layer));
  lc.root = YAML::Node(YAML::NodeType::Map);
  for (const auto& layer : lc.layers) schema::merge_into(lc.root, layer.root);
  resolve(lc, overrides);
  return lc;
}

LoadedConfig load_defaults(const std::string& name, const std::vector<std::string>& overrides) {
  LoadedConfig lc;
  lc.file = "--set";
  lc.root = YAML::Node(YAML::NodeType::Map);
  lc.root["name"] = name;
  resolve(lc, overrides);
  return lc;
}

std::string dump(const TcvaConfig& config) { return schema::to_yaml_string(config); }

TcvaConfig lock_data_collect(const TcvaConfig& config) {
  TcvaConfig c = config;
  c.collect.samples = config.lock_data.samples;
  c.collect.exploration.lock = config.lock_data.lock;
  c.seed = derive_seed(config.seed, 0x10C4DA7A);  // the lock data's stream
  return c;
}

}  // namespace tcva::pipelines
