#pragma once
// attention overlays like the paper's fig. 5: the true trajectory (white),
// the predicted masks summed over the horizon (red) and trajectory
// attention's predicted points (yellow), drawn on the input image
#include <string>
#include <vector>

#include "tcva/learn/train.h"

namespace tcva::pipelines {

// writes out_dir/attention_NNN.png for `count` samples of a subset of data_dir
// and one overview sheet; returns how many
int write_attention_overlays(const std::string& checkpoint_dir, const std::string& data_dir, const std::string& out_dir,
                             int count, learn::Subset subset = learn::Subset::all);

// fig. 5 side by side: one row per sample, one column per model (labelled),
// every model on the same images; the checkpoints must share the subset's
// samples (the same data, and for the validation split the same seed)
struct LabelledCheckpoint {
  std::string label, checkpoint_dir;
};
void write_side_by_side_overlays(const std::vector<LabelledCheckpoint>& models, const std::string& data_dir,
                                 learn::Subset subset, int count, const std::string& out_png);

}  // namespace tcva::pipelines
