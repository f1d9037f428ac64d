#include "tcva/learn/checkpoint_files.h"

#include <fmt/format.h>

#include <filesystem>

#include "tcva/base/files.h"
#include "tcva/base/json_integer.h"
#include "tcva/dataset/shard.h"
#include "tcva/learn/model_type.h"
#include "tcva/schema/yaml_archive.h"

namespace fs = std::filesystem;

namespace tcva::learn {

void write_checksums(const std::string& dir, const std::vector<std::string>& names) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& name : names) {
    const fs::path p = fs::path(dir) / name;
    if (!fs::exists(p)) continue;
    j[name] = {{"bytes", fs::file_size(p)}, {"sha256", dataset::sha256_file(p.string())}};
  }
  files::write_atomic((fs::path(dir) / "checksums.json").string(), j.dump(2) + "\n");
}

bool verify_checksums(const std::string& dir, const std::vector<std::string>& names) {
  const fs::path sums = fs::path(dir) / "checksums.json";
  if (!fs::exists(sums)) return false;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(files::read(sums.string()));
    if (!j.is_object()) throw std::runtime_error("not an object");
  } catch (const std::exception& e) {
    throw CheckpointError(sums.string(), std::string("unreadable: ") + e.what());
  }
  const std::string advice = "the checkpoint is damaged: remove its folder and train again (tcva train and tcva run redo it)";
  for (const auto& name : names) {
    if (!j.contains(name)) continue;
    const fs::path p = fs::path(dir) / name;
    std::uintmax_t bytes = 0;
    std::string sha;
    try {
      bytes = json_integer<std::uintmax_t>(j.at(name).at("bytes"));
      sha = j.at(name).at("sha256").get<std::string>();
    } catch (const nlohmann::json::exception& e) {
      throw CheckpointError(sums.string(), std::string("malformed: ") + e.what());
    }
    if (!fs::exists(p)) throw CheckpointError(p.string(), "missing (listed in checksums.json); " + advice);
    const std::uintmax_t size = fs::file_size(p);
    if (size != bytes)
      throw CheckpointError(p.string(), fmt::format("is {} bytes, checksums.json says {} (truncated or replaced); {}", size, bytes, advice));
    if (dataset::sha256_file(p.string()) != sha)
      throw CheckpointError(p.string(), "SHA-256 does not match checksums.json (overwritten or corrupted); " + advice);
  }
  return true;
}

nlohmann::json events_json(const std::vector<EventInfo>& events) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& e : events) j.push_back({{"name", e.name}, {"discrete", e.discrete}, {"classes", e.classes}, {"dims", e.dims}});
  return j;
}

CheckpointState read_checkpoint_state(const std::string& dir) {
  const fs::path ck(dir);
  const fs::path state_file = ck / "state.json";
  if (!fs::exists(state_file)) throw CheckpointError(dir, "not a checkpoint (no state.json)");
  if (!fs::exists(ck / "model.pt")) throw CheckpointError(dir, "not a checkpoint (no model.pt)");
  CheckpointState c;
  try {
    c.state = nlohmann::json::parse(files::read(state_file.string()));
    const YAML::Node model_yaml = schema::parse_string(c.state.at("model_config").get<std::string>(), state_file.string() + " model_config");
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
    c.image_height = json_integer<int>(c.state.at("image").at(0));
    c.image_width = json_integer<int>(c.state.at("image").at(1));
    c.class_names = c.state.at("class_names").get<std::vector<std::string>>();
    if (c.state.contains("events")) {
      for (const auto& e : c.state.at("events"))
        c.events.push_back({e.at("name").get<std::string>(), e.at("discrete").get<bool>(), json_integer<int>(e.at("classes")), json_integer<int>(e.at("dims"))});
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
  if (c.camera_K.size() != 9 || c.camera_T_robot_camera.size() != 16 || c.image_height <= 0 || c.image_width <= 0)
    throw CheckpointError(state_file.string(), fmt::format("malformed: camera_K has {} values (9), camera_T_robot_camera {} (16), image {}x{}",
                                                           c.camera_K.size(), c.camera_T_robot_camera.size(), c.image_width, c.image_height));
  return c;
}

}  // namespace tcva::learn
