#pragma once
// the model types (paper III), one entry each: how the tables name a type, how
// its upper LSTM gets each step's feature, and which settings it reads. Code
// asks a type's entry, never its name: a new type that attends like an existing
// one is one entry here; one that attends in a new way adds its AttentionKind's
// masks (learn/src/model.cpp) and the planner's fast path for them
// (learn/src/inference.cpp). Torch-free, like the configs that name the types.
#include <string>
#include <vector>

#include "tcva/base/error.h"

namespace tcva::learn {

// how each horizon step's attended feature is made
enum class AttentionKind {
  mean,    // no attention: the mean over the attendable cells, the same every step
  cells,   // a softmax over the feature cells, from the lower LSTM (self-attention)
  points,  // a Gaussian around each step's predicted ground point (trajectory attention)
};

struct ModelType {
  const char* name;   // model.type, experiment.models, the models/<type>_seed<s>/ folders
  const char* label;  // as the paper's tables name it
  AttentionKind attention = AttentionKind::mean;
  // the settings it reads: trajectory attention model.trajectory, sigma_max and
  // attention_weight, the others upper_init_from_image and max_sky_fraction (a
  // run keys a type's training on these alone, so changing the others does not retrain it)
  bool trajectory_settings = false;
  bool own_weight_decay = false;  // train.weight_decay_no_attention in place of train.weight_decay
  bool method = false;            // the paper's method: reports give every other model's difference from it

  bool attends() const { return attention != AttentionKind::mean; }  // a lower LSTM and an attention head
  bool position_loss() const { return attention == AttentionKind::points; }  // supervised ground points
};

// every type, in the tables' column order
inline const std::vector<ModelType>& model_types() {
  static const std::vector<ModelType> types{
      {"no_attention", "no-attention", AttentionKind::mean, false, true, false},
      {"self_attention", "self-attention", AttentionKind::cells, false, false, false},
      {"trajectory_attention", "trajectory attention", AttentionKind::points, true, false, true},
  };
  return types;
}

inline std::vector<std::string> model_type_names() {
  std::vector<std::string> names;
  for (const auto& t : model_types()) names.emplace_back(t.name);
  return names;
}

// the paper's method (the entry with `method`)
inline std::string method_type_name() {
  for (const auto& t : model_types())
    if (t.method) return t.name;
  return model_types().back().name;
}

// the entry of a type's name; a name no entry has throws Error listing the names
inline const ModelType& model_type(const std::string& name) {
  std::string names;
  for (const auto& t : model_types()) {
    if (name == t.name) return t;
    names += (names.empty() ? "" : ", ") + std::string(t.name);
  }
  throw Error("model type '" + name + "' is none of " + names);
}

}  // namespace tcva::learn
