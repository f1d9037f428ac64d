#include "tcva/learn/checkpoint.h"

#include <filesystem>

namespace fs = std::filesystem;

namespace tcva::learn {

namespace {

template <class T>
void load_checked(T& into, const std::string& file) {
  try {
    torch::load(into, file);
  } catch (const c10::Error& e) {
    const std::string what = e.what_without_backtrace();
    throw CheckpointError(file, "unreadable by LibTorch (" + what.substr(0, what.find('\n')) +
                                    "): the checkpoint is damaged; remove its folder and train again");
  }
}

}  // namespace

void load_weights(TcvaModel& model, const std::string& file) { load_checked(model, file); }
void load_weights(torch::optim::Adam& optimizer, const std::string& file) { load_checked(optimizer, file); }

Checkpoint load_checkpoint(const std::string& dir) {
  Checkpoint c;
  static_cast<CheckpointState&>(c) = read_checkpoint_state(dir);
  // the weights' size and SHA-256 before LibTorch reads a byte
  verify_checksums(dir, {"model.pt"});
  c.model = TcvaModel(c.config, c.events,
                      CameraGeometry::from(c.camera_K, c.camera_T_robot_camera, c.image_height, c.image_width, c.config));
  load_weights(c.model, (fs::path(dir) / "model.pt").string());
  c.model->eval();
  return c;
}

}  // namespace tcva::learn
