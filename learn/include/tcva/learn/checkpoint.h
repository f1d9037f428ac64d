#pragma once
// a trained model read back from its checkpoint folder (model.pt + state.json,
// as train() writes them, with checksums.json beside them), with everything
// needed to use it without its dataset: the model config, the events it
// predicts, the camera it was trained for.
#include <ostream>
#include <string>

#include "tcva/learn/checkpoint_files.h"
#include "tcva/learn/model.h"

namespace tcva::learn {

struct Checkpoint : CheckpointState {
  TcvaModel model{nullptr};
};

// throws CheckpointError naming the folder or file when it is not a checkpoint,
// or a damaged one (checksums.json is checked before LibTorch reads model.pt)
Checkpoint load_checkpoint(const std::string& dir);

// torch::load of a checkpoint's file, its errors as CheckpointError naming the file
// (a checkpoint from before checksums.json can still hold a truncated file)
void load_weights(TcvaModel& model, const std::string& file);

// the optimiser's state, parameter by parameter in the model's order. torch::save
// keys each parameter's state by its address, so the same training wrote other
// bytes on every run; this file is the same bytes for the same config and seed.
// load_weights reads it, and torch::save's files of older checkpoints too.
void save_optimizer(torch::optim::Adam& optimizer, std::ostream& out);
void load_weights(torch::optim::Adam& optimizer, const std::string& file);

}  // namespace tcva::learn
