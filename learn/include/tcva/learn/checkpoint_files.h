#pragma once
// a checkpoint folder's files before LibTorch reads a byte of them (torch-free,
// so the fuzz target links it without LibTorch). train() writes checksums.json
// beside the weights: each file's size and SHA-256. A truncated or overwritten
// model.pt is then named and refused (exit 2) instead of crashing LibTorch.
// state.json is read into what the model is built from.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "tcva/base/error.h"
#include "tcva/learn/config.h"
#include "tcva/learn/samples.h"

namespace tcva::learn {

// a folder that is not a checkpoint, a damaged one, or one this version must not load (exit code 2)
class CheckpointError : public Error {
 public:
  CheckpointError(const std::string& where, const std::string& what) : Error(where + ": " + what) {}
};

// the checkpoint's files that checksums.json covers (optimizer.pt only in an epoch checkpoint)
inline const std::vector<std::string> kCheckpointFiles = {"model.pt", "optimizer.pt"};

// writes dir/checksums.json for those of `names` that exist in dir
void write_checksums(const std::string& dir, const std::vector<std::string>& names);

// throws CheckpointError naming the first of `names` that checksums.json lists
// and that is missing, of another size or another SHA-256, with what to do.
// A checkpoint from before checksums.json is passed unchecked (false returned)
bool verify_checksums(const std::string& dir, const std::vector<std::string>& names);

// what state.json says: everything a model is built from, without its weights
struct CheckpointState {
  ModelConfig config;
  std::vector<EventInfo> events;
  std::vector<double> camera_K, camera_T_robot_camera;
  int image_height = 0, image_width = 0;
  std::vector<std::string> class_names;
  nlohmann::json state;  // state.json as written
};

// dir/state.json read and checked (model.pt must be there too); throws
// CheckpointError naming the folder or file
CheckpointState read_checkpoint_state(const std::string& dir);

// state.json's description of the events (name, discrete, classes, dims)
nlohmann::json events_json(const std::vector<EventInfo>& events);

}  // namespace tcva::learn
