#pragma once
// a trained model read back from its checkpoint folder (model.pt + state.json,
// as train() writes them), with everything needed to use it without its dataset:
// the model config, the events it predicts, the camera it was trained for.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "tcva/base/error.h"
#include "tcva/learn/model.h"

namespace tcva::learn {

// a folder that is not a checkpoint, or one this version must not load (exit code 2)
class CheckpointError : public Error {
 public:
  CheckpointError(const std::string& where, const std::string& what) : Error(where + ": " + what) {}
};

struct Checkpoint {
  ModelConfig config;
  std::vector<EventInfo> events;
  std::vector<double> camera_K, camera_T_robot_camera;
  int image_height = 0, image_width = 0;
  std::vector<std::string> class_names;
  nlohmann::json state;  // state.json as written
  TcvaModel model{nullptr};
};

// throws CheckpointError naming the folder or file when it is not a checkpoint
Checkpoint load_checkpoint(const std::string& dir);

// state.json's description of the events (name, discrete, classes, dims)
nlohmann::json events_json(const std::vector<EventInfo>& events);

}  // namespace tcva::learn
