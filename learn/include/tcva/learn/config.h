#pragma once
// what a model predicts and how it is built and trained (YAML sections
// `model` and `train`). Torch-free, so that configs can be loaded anywhere.
#include <string>
#include <vector>

#include "tcva/learn/model_type.h"
#include "tcva/schema/spec.h"

namespace tcva::learn {


// one predicted event; discrete events are classified, continuous ones regressed
struct EventConfig {
  std::string name = "terrain";  // terrain | turbulence_class | collision | stuck | slip | turbulence | traction_deficit | delta_position
  double weight = 1.0;
  // a binary event's positives weigh this much in its cross-entropy (BADGR rebalances
  // its rare collisions); 1 = unweighted
  double positive_weight = 1.0;
  template <class V>
  void visit(V& v) {
    v("name", name, "event to predict",
      schema::Spec().one_of({"terrain", "turbulence_class", "collision", "stuck", "slip", "turbulence", "traction_deficit", "delta_position"}));
    v("weight", weight, "weight of its loss term", schema::Spec().min(0));
    v("positive_weight", positive_weight,
      "binary events (collision, stuck, slip): weight of a positive step in the cross-entropy against a negative's 1 "
      "(rebalances rare events; the probabilities then overstate them, evaluation.json's calibration shows by how much)",
      schema::Spec().above(0).max(100000));
  }
};

// which of trajectory attention's LSTMs start from the image embedding
enum class ImageInit { none, lower, upper, both };
inline constexpr schema::EnumName<ImageInit> kImageInitNames[] = {
    {ImageInit::none, "none"}, {ImageInit::lower, "lower"}, {ImageInit::upper, "upper"}, {ImageInit::both, "both"}};
constexpr const auto& enum_names(ImageInit) { return kImageInitNames; }

// a trajectory mask's sigma: predicted, the predicted one capped at the footprint's projection, or that projection
enum class SigmaRule { predicted, footprint_cap, footprint };
inline constexpr schema::EnumName<SigmaRule> kSigmaRuleNames[] = {
    {SigmaRule::predicted, "predicted"}, {SigmaRule::footprint_cap, "footprint_cap"}, {SigmaRule::footprint, "footprint"}};
constexpr const auto& enum_names(SigmaRule) { return kSigmaRuleNames; }

// what only the trajectory-attention model has: how it is kept to the ground
// along the path (docs/attention.md, measured on development worlds). By
// default nothing but its masks reads the image: neither LSTM starts from the
// image embedding; every mask has compact support; sigma is capped at the
// vehicle's footprint on the ground projected at each step's depth, so far
// steps get small masks instead of the horizon band; and feature cells whose
// receptive field reaches above the horizon are never attended, since at this
// resolution their features carry the scenery (far steps then rely on what the
// upper LSTM carries over from the near ones).
struct TrajectoryAttentionConfig {
  ImageInit image_init = ImageInit::none;
  SigmaRule sigma = SigmaRule::footprint_cap;
  double footprint = 0.45;          // ground footprint of a mask [m] (sigma = footprint * fx / (depth * stride))
  double mask_cutoff = 0.005;       // cells with less mask mass than this are zero: compact support
  double max_sky_fraction = 0.0;    // cells whose receptive field is more above the horizon than this are never attended (1: off)
  template <class V>
  void visit(V& v) {
    v("image_init", image_init,
      "LSTMs of trajectory attention started from the image embedding (the paper's fig. 2: lower; each is a route for the scenery)");
    v("sigma", sigma,
      "mask sigma: predicted (capped at model.sigma_max), footprint_cap (predicted, capped at the footprint's projection) "
      "or footprint (the footprint's projection)");
    v("footprint", footprint, "ground footprint of a mask [m]: sigma = footprint * fx / (depth * stride) [cells]",
      schema::Spec().above(0).max(100));
    v("mask_cutoff", mask_cutoff, "cells with less mask mass are zero (compact support; 0 = off)", schema::Spec().range(0, 0.5));
    v("max_sky_fraction", max_sky_fraction,
      "feature cells whose receptive field lies more than this share above the horizon are never attended (1 = off)",
      schema::Spec().range(0, 1));
  }
};

struct ModelConfig {
  std::string type = "trajectory_attention";  // a name of model_types() (model_type.h)
  int horizon = 12;
  int hidden = 64;            // LSTM width
  int action_embedding = 16;
  int image_embedding = 128;
  std::vector<EventConfig> events{EventConfig{}};
  double sigma_max = 3.0;     // cap on a predicted attention sigma [feature cells]
  double ground_z = -0.19;    // the ground plane in the robot frame [m] (attention points lie on it)
  bool upper_init_from_image = true;  // no_attention, self_attention: start the upper LSTM from the image embedding
  double max_sky_fraction = 1.0;      // no_attention, self_attention: pool / attend only cells this much above the horizon (1: all)
  int feature_stride = 8;             // the attended feature map: conv3 (stride 8, 9x12 at 96x72) or conv2 (stride 4, 18x24)
  bool cells_at_receptive_fields = true;  // a point belongs to the cell whose receptive field is centred nearest to it
  double attention_weight = 1.0;      // weight of the trajectory loss (eq. 10)
  TrajectoryAttentionConfig trajectory;
  int history = 0;            // past images fed to the history network (0: none; the hill's paper model: 3)
  int history_hidden = 256;   // its LSTM width
  template <class V>
  void visit(V& v) {
    v("type", type, "model variant", schema::Spec().one_of(model_type_names()));
    v("horizon", horizon, "predicted steps H", schema::Spec().range(1, 100));
    v("hidden", hidden, "LSTM hidden size", schema::Spec().range(4, 4096));
    v("action_embedding", action_embedding, "action embedding size", schema::Spec().range(1, 1024));
    v("image_embedding", image_embedding, "image embedding size", schema::Spec().range(4, 4096));
    v("events", events, "events the model predicts");
    v("sigma_max", sigma_max, "cap on a predicted attention sigma [feature cells]", schema::Spec().above(0).max(100));
    v("ground_z", ground_z, "height of the ground plane in the robot frame [m]", schema::Spec().range(-10, 10));
    v("upper_init_from_image", upper_init_from_image,
      "no_attention and self_attention: initialise the upper LSTM from the image embedding (BADGR)");
    v("max_sky_fraction", max_sky_fraction,
      "no_attention and self_attention: pool (no-attention) or attend (self-attention) only feature cells whose "
      "receptive field lies at most this share above the horizon, as trajectory attention does (1 = every cell; the "
      "matched ablation sets 0)", schema::Spec().range(0, 1));
    v("feature_stride", feature_stride,
      "output stride of the feature map every variant attends or pools, 4 or 8: 8 (conv3, receptive field 17 px) or 4 (conv2, "
      "receptive field 9 px: cells wholly below the horizon reach further along the path)", schema::Spec().range(4, 8));
    v("cells_at_receptive_fields", cells_at_receptive_fields,
      "a projected point belongs to the feature cell whose receptive field is centred nearest to it (false: the "
      "cell grid offset by half a cell, as checkpoints before this key were trained)");
    v("attention_weight", attention_weight, "weight of the trajectory attention loss", schema::Spec().min(0));
    v("trajectory", trajectory, "trajectory_attention only: what keeps it on the ground along the path");
    v("history", history, "history network (paper IV-F): the last N images through the same encoder, pooled by the "
      "variant's attention (self: learned mask; trajectory: the vehicle's current location; none: mean), an LSTM "
      "over them whose final state starts both LSTMs (0: off)", schema::Spec().range(0, 16));
    v("history_hidden", history_hidden, "history network's LSTM width", schema::Spec().range(4, 4096));
  }
};

// the one rule for which LSTMs start from the image embedding: self-attention's
// lower LSTM always (its masks are read off the image), the baselines' upper
// LSTM by upper_init_from_image, trajectory attention's by trajectory.image_init
inline bool lower_init_from_image(const ModelConfig& c) {
  const ModelType& t = model_type(c.type);
  if (t.trajectory_settings) return c.trajectory.image_init == ImageInit::lower || c.trajectory.image_init == ImageInit::both;
  return t.attention == AttentionKind::cells;
}
inline bool upper_init_from_image(const ModelConfig& c) {
  if (model_type(c.type).trajectory_settings)
    return c.trajectory.image_init == ImageInit::upper || c.trajectory.image_init == ImageInit::both;
  return c.upper_init_from_image;
}

}  // namespace tcva::learn
