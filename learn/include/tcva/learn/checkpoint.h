#pragma once
// a trained model read back from its checkpoint folder (model.pt + state.json,
// as train() writes them), with everything needed to use it without its dataset:
// the model config, the events it predicts, the camera it was trained for.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "tcva/learn/model.h"

namespace tcva::learn {

struct Checkpoint {
  ModelConfig config;
  std::vector<EventInfo> events;
  std::vector<double> camera_K, camera_T_robot_camera;
  int image_height = 0, image_width = 0;
  std::vector<std::string> class_names;
  nlohmann::json state;  // state.json as written
  TcvaModel model{nullptr};
};

// throws dataset::DatasetError naming the folder when it is not a checkpoint
Checkpoint load_checkpoint(const std::string& dir);

// state.json's description of the events (name, discrete, classes, dims)
nlohmann::json events_json(const std::vector<EventInfo>& events);

}  // namespace tcva::learn
