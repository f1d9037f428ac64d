#pragma once
// config files that build on others: a top-level `include: [base.yaml, ...]`
// (paths relative to the including file) merges those files first, in order,
// then the including file over them. Merging is key by key through mappings;
// a scalar or a list is replaced whole. Every file keeps its own tree (a
// layer), so that an error can name the file and line that set a key.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace tcva::schema {

struct YamlLayer {
  std::string file;
  YAML::Node root;  // the file's own mapping, without its `include` key
};

// the layers of `path` in merge order: its includes depth first (each before
// the file that includes it), `path` last. Throws ConfigError for an include
// cycle or a missing file, naming the chain of files that led there
std::vector<YamlLayer> load_layers(const std::string& path);

// `from` merged into `into`: mappings key by key, anything else replaced whole
void merge_into(YAML::Node& into, const YAML::Node& from);

// the node at a dotted path ("worlds.2.from"); undefined unless every part exists
YAML::Node find_path(const YAML::Node& root, const std::string& dotted);

// where a dotted path is written in its file: the key's mark in a mapping, the item's in a list (null when absent)
YAML::Mark mark_of(const YAML::Node& root, const std::string& dotted);

// the last layer that sets the dotted path (nullptr when none does)
const YamlLayer* layer_setting(const std::vector<YamlLayer>& layers, const std::string& dotted);

}  // namespace tcva::schema
