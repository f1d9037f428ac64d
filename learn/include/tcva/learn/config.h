#pragma once
// what a model predicts and how it is built and trained (YAML sections
// `model` and `train`). Torch-free, so that configs can be loaded anywhere.
#include <string>
#include <vector>

#include "tcva/schema/spec.h"

namespace tcva::learn {

// one predicted event; discrete events are classified, continuous ones regressed
struct EventConfig {
  std::string name = "terrain";  // terrain | turbulence_class | collision | stuck | slip | turbulence | delta_position
  double weight = 1.0;
  template <class V>
  void visit(V& v) {
    v("name", name, "event to predict",
      schema::Spec().one_of({"terrain", "turbulence_class", "collision", "stuck", "slip", "turbulence", "delta_position"}));
    v("weight", weight, "weight of its loss term", schema::Spec().min(0));
  }
};

struct ModelConfig {
  std::string type = "trajectory_attention";  // no_attention | self_attention | trajectory_attention
  int horizon = 12;
  int hidden = 64;            // LSTM width
  int action_embedding = 16;
  int image_embedding = 128;
  std::vector<EventConfig> events{EventConfig{}};
  double sigma_max = 3.0;     // cap on the attention Gaussian's sigma [feature cells]
  double ground_z = -0.19;    // the ground plane in the robot frame [m] (attention points lie on it)
  bool upper_init_from_image = true;  // start the upper LSTM from the image embedding
  double attention_weight = 1.0;      // weight of the trajectory loss (eq. 10)
  template <class V>
  void visit(V& v) {
    v("type", type, "model variant", schema::Spec().one_of({"no_attention", "self_attention", "trajectory_attention"}));
    v("horizon", horizon, "predicted steps H", schema::Spec().range(1, 100));
    v("hidden", hidden, "LSTM hidden size", schema::Spec().range(4, 4096));
    v("action_embedding", action_embedding, "action embedding size", schema::Spec().range(1, 1024));
    v("image_embedding", image_embedding, "image embedding size", schema::Spec().range(4, 4096));
    v("events", events, "events the model predicts");
    v("sigma_max", sigma_max, "cap on the attention sigma [feature cells]", schema::Spec().above(0).max(100));
    v("ground_z", ground_z, "height of the ground plane in the robot frame [m]", schema::Spec().range(-10, 10));
    v("upper_init_from_image", upper_init_from_image, "initialise the upper LSTM from the image embedding");
    v("attention_weight", attention_weight, "weight of the trajectory attention loss", schema::Spec().min(0));
  }
};

}  // namespace tcva::learn
