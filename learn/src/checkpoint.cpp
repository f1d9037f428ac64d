#include "tcva/learn/checkpoint.h"

#include <filesystem>

#include "tcva/dataset/dataset.h"
#include "tcva/base/files.h"
#include "tcva/schema/yaml_archive.h"

namespace fs = std::filesystem;

namespace tcva::learn {

nlohmann::json events_json(const std::vector<EventInfo>& events) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& e : events) j.push_back({{"name", e.name}, {"discrete", e.discrete}, {"classes", e.classes}, {"dims", e.dims}});
  return j;
}

Checkpoint load_checkpoint(const std::string& dir) {
  const fs::path ck(dir);
  const fs::path state_file = ck / "state.json";
  if (!fs::exists(state_file)) throw CheckpointError(dir, "not a checkpoint (no state.json)");
  if (!fs::exists(ck / "model.pt")) throw CheckpointError(dir, "not a checkpoint (no model.pt)");
  Checkpoint c;
  try {
    c.state = nlohmann::json::parse(files::read(state_file.string()));
    const YAML::Node model_yaml = YAML::Load(c.state.at("model_config").get<std::string>());
    c.config = schema::load_node<ModelConfig>(model_yaml, state_file.string());
    // a trajectory model trained before model.trajectory existed computed other masks from other inputs:
    // loading it with today's defaults would run a function it was never trained as
    if (model_type(c.config.type).trajectory_settings && !model_yaml["trajectory"])
      throw CheckpointError(state_file.string(),
                                  "a trajectory_attention checkpoint from before model.trajectory (its masks and initial "
                                  "states differ from today's model); retrain it");
    // keys added since a checkpoint was written take the value its model was trained with, not today's default
    if (model_yaml["trajectory"] && !model_yaml["trajectory"]["max_sky_fraction"]) c.config.trajectory.max_sky_fraction = 1.0;
    if (!model_yaml["cells_at_receptive_fields"]) c.config.cells_at_receptive_fields = false;
    c.camera_K = c.state.at("camera_K").get<std::vector<double>>();
    c.camera_T_robot_camera = c.state.at("camera_T_robot_camera").get<std::vector<double>>();
    c.image_height = c.state.at("image").at(0).get<int>();
    c.image_width = c.state.at("image").at(1).get<int>();
    c.class_names = c.state.at("class_names").get<std::vector<std::string>>();
    if (c.state.contains("events")) {
      for (const auto& e : c.state.at("events"))
        c.events.push_back({e.at("name").get<std::string>(), e.at("discrete").get<bool>(), e.at("classes").get<int>(), e.at("dims").get<int>()});
    } else {
      // checkpoints from before "events" was recorded: class counts from the priors
      for (const auto& ev : c.config.events) {
        if (c.state.at("priors").contains(ev.name))
          c.events.push_back({ev.name, true, static_cast<int>(c.state.at("priors").at(ev.name).size()), 1});
        else
          c.events.push_back({ev.name, false, 0, ev.name == "delta_position" ? 2 : 1});
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw CheckpointError(state_file.string(), std::string("malformed: ") + e.what());
  }
  c.model = TcvaModel(c.config, c.events,
                      CameraGeometry::from(c.camera_K, c.camera_T_robot_camera, c.image_height, c.image_width, c.config));
  torch::load(c.model, (ck / "model.pt").string());
  c.model->eval();
  return c;
}

}  // namespace tcva::learn
