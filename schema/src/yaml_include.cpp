#include "tcva/schema/yaml_include.h"

#include <filesystem>
#include <sstream>

#include "tcva/schema/errors.h"
#include "tcva/schema/yaml_archive.h"

namespace fs = std::filesystem;

namespace tcva::schema {

namespace {

int line_of(const YAML::Node& n) { return n.Mark().is_null() ? 0 : n.Mark().line + 1; }
int column_of(const YAML::Node& n) { return n.Mark().is_null() ? 0 : n.Mark().column + 1; }

std::string chain_text(const std::vector<std::string>& chain, const std::string& last) {
  std::string s;
  for (const auto& f : chain) s += f + " -> ";
  return s + last;
}

void load(const std::string& path, std::vector<std::string>& chain, std::vector<std::string>& canonical,
          std::vector<YamlLayer>& out) {
  const std::string canon = fs::weakly_canonical(path).string();
  for (const auto& c : canonical)
    if (c == canon) throw ConfigError(chain.back(), 0, 0, "include", "include cycle: " + chain_text(chain, path));
  YAML::Node root = parse_file(path);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw ConfigError(path, line_of(root), column_of(root), "", "a config file must be a mapping");
  const YAML::Node inc = root["include"];
  if (inc.IsDefined() && !inc.IsNull()) {
    if (!inc.IsScalar() && !inc.IsSequence())
      throw ConfigError(path, line_of(inc), column_of(inc), "include", "expected a file name or a list of file names");
    std::vector<YAML::Node> names;
    if (inc.IsScalar()) names.push_back(inc);
    else
      for (const auto& n : inc) names.push_back(n);
    chain.push_back(path);
    canonical.push_back(canon);
    for (const auto& n : names) {
      if (!n.IsScalar()) throw ConfigError(path, line_of(n), column_of(n), "include", "expected a file name");
      const std::string rel = n.as<std::string>();
      const std::string target = (fs::path(path).parent_path() / rel).string();
      if (!fs::exists(target))
        throw ConfigError(path, line_of(n), column_of(n), "include",
                          "'" + rel + "' (" + target + ") does not exist; included by " + chain_text({chain.begin(), chain.end() - 1}, path));
      load(target, chain, canonical, out);
    }
    chain.pop_back();
    canonical.pop_back();
  }
  root.remove("include");
  out.push_back({path, root});
}

}  // namespace

std::vector<YamlLayer> load_layers(const std::string& path) {
  std::vector<YamlLayer> out;
  std::vector<std::string> chain, canonical;
  load(path, chain, canonical, out);
  return out;
}

void merge_into(YAML::Node& into, const YAML::Node& from) {
  for (const auto& kv : from) {
    const std::string key = kv.first.as<std::string>();
    if (kv.second.IsMap()) {
      // a fresh mapping in the merged tree, so that later layers never write into an earlier layer's tree
      YAML::Node existing = into[key];
      if (!existing.IsMap()) {
        into.remove(key);
        into.force_insert(kv.first, YAML::Node(YAML::NodeType::Map));
      }
      YAML::Node sub = into[key];
      merge_into(sub, kv.second);
    } else {
      into.remove(key);
      into.force_insert(kv.first, kv.second);
    }
  }
}

YAML::Node find_path(const YAML::Node& root, const std::string& dotted) {
  std::vector<YAML::Node> chain{root};  // nodes held on a stack: assigning a YAML::Node writes into its referent
  std::stringstream ss(dotted);
  for (std::string part; std::getline(ss, part, '.');) {
    const YAML::Node& cur = chain.back();
    if (cur.IsSequence() && !part.empty() && std::isdigit(static_cast<unsigned char>(part[0]))) {
      const std::size_t i = std::stoul(part);
      if (i >= cur.size()) return YAML::Node(YAML::NodeType::Undefined);
      chain.push_back(cur[i]);
    } else if (cur.IsMap() && cur[part].IsDefined()) {
      chain.push_back(cur[part]);
    } else {
      return YAML::Node(YAML::NodeType::Undefined);
    }
  }
  return chain.back();
}

YAML::Mark mark_of(const YAML::Node& root, const std::string& dotted) {
  const std::size_t dot = dotted.rfind('.');
  const YAML::Node parent = dot == std::string::npos ? root : find_path(root, dotted.substr(0, dot));
  const std::string last = dot == std::string::npos ? dotted : dotted.substr(dot + 1);
  if (parent.IsMap())
    for (const auto& kv : parent)
      if (kv.first.as<std::string>() == last) return kv.first.Mark();
  const YAML::Node n = find_path(root, dotted);
  return n.IsDefined() ? n.Mark() : YAML::Mark::null_mark();
}

const YamlLayer* layer_setting(const std::vector<YamlLayer>& layers, const std::string& dotted) {
  for (auto it = layers.rbegin(); it != layers.rend(); ++it)
    if (find_path(it->root, dotted).IsDefined()) return &*it;
  return nullptr;
}

}  // namespace tcva::schema
