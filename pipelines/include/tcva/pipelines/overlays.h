#pragma once
// attention overlays like the paper's fig. 5: the true trajectory (white) and
// the predicted masks summed over the horizon (red), drawn on the input image
#include <string>

namespace tcva::pipelines {

// writes out_dir/attention_NNN.png for `count` samples and one overview sheet; returns how many
// (validation_only: samples of the checkpoint's validation split of data_dir)
int write_attention_overlays(const std::string& checkpoint_dir, const std::string& data_dir, const std::string& out_dir,
                             int count, bool validation_only = false);

}  // namespace tcva::pipelines
