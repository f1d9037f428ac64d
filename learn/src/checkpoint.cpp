#include "tcva/learn/checkpoint.h"

#include <filesystem>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace fs = std::filesystem;

namespace tcva::learn {

namespace {

// a LibTorch error reading a checkpoint's file, as the CheckpointError naming it
CheckpointError unreadable(const std::string& file, const c10::Error& e) {
  const std::string what = e.what_without_backtrace();
  return CheckpointError(file, "unreadable by LibTorch (" + what.substr(0, what.find('\n')) +
                                   "): the checkpoint is damaged; remove its folder and train again");
}

template <class T>
void load_checked(T& into, const std::string& file) {
  try {
    torch::load(into, file);
  } catch (const c10::Error& e) {
    throw unreadable(file, e);
  }
}

}  // namespace

void load_weights(TcvaModel& model, const std::string& file) { load_checked(model, file); }

namespace {

constexpr const char* kAdamFormat = "tcva adam 1";

// the key torch's Adam files its state under: the parameter's address
std::string torch_key(const torch::Tensor& param) { return c10::guts::to_string(param.unsafeGetTensorImpl()); }

std::string count_key(std::size_t group) { return fmt::format("group{}_params", group); }

std::string state_key(std::size_t group, std::size_t param, const char* what) {
  return fmt::format("group{}_param{}_{}", group, param, what);
}

// save_optimizer's file, read into an optimiser over the same parameters
void read_adam_state(torch::serialize::InputArchive& a, torch::optim::Adam& optimizer, const std::string& file) {
  const auto& groups = optimizer.param_groups();
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto& params = groups[g].params();
    c10::IValue count;
    if (!a.try_read(count_key(g), count) || count.toInt() != static_cast<std::int64_t>(params.size()))
      throw CheckpointError(file, fmt::format("holds another model's optimiser: parameter group {} has {} parameters here, {} in the file", g,
                                              params.size(), count.isInt() ? count.toInt() : -1));
    for (std::size_t i = 0; i < params.size(); ++i) {
      c10::IValue step;
      if (!a.try_read(state_key(g, i, "step"), step)) continue;
      auto s = std::make_unique<torch::optim::AdamParamState>();
      torch::Tensor m, v, v_max;
      a.read(state_key(g, i, "exp_avg"), m, /*is_buffer=*/true);
      a.read(state_key(g, i, "exp_avg_sq"), v, /*is_buffer=*/true);
      if (!m.sizes().equals(params[i].sizes()) || !v.sizes().equals(params[i].sizes()))
        throw CheckpointError(file, fmt::format("parameter {} of group {} is {} in the model, its state {} in the file", i, g,
                                                fmt::join(params[i].sizes(), "x"), fmt::join(m.sizes(), "x")));
      s->step(step.toInt());
      s->exp_avg(m);
      s->exp_avg_sq(v);
      if (a.try_read(state_key(g, i, "max_exp_avg_sq"), v_max, /*is_buffer=*/true)) s->max_exp_avg_sq(v_max);
      optimizer.state()[torch_key(params[i])] = std::move(s);
    }
  }
}

}  // namespace

void save_optimizer(torch::optim::Adam& optimizer, std::ostream& out) {
  torch::serialize::OutputArchive a;
  a.write("format", c10::IValue(std::string(kAdamFormat)));
  const auto& groups = optimizer.param_groups();
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto& params = groups[g].params();
    a.write(count_key(g), c10::IValue(static_cast<std::int64_t>(params.size())));
    for (std::size_t i = 0; i < params.size(); ++i) {
      const auto it = optimizer.state().find(torch_key(params[i]));
      if (it == optimizer.state().end()) continue;  // no step has touched it yet
      const auto& s = static_cast<const torch::optim::AdamParamState&>(*it->second);
      a.write(state_key(g, i, "step"), c10::IValue(s.step()));
      a.write(state_key(g, i, "exp_avg"), s.exp_avg(), /*is_buffer=*/true);
      a.write(state_key(g, i, "exp_avg_sq"), s.exp_avg_sq(), /*is_buffer=*/true);
      if (s.max_exp_avg_sq().defined()) a.write(state_key(g, i, "max_exp_avg_sq"), s.max_exp_avg_sq(), /*is_buffer=*/true);
    }
  }
  a.save_to(out);
}

void load_weights(torch::optim::Adam& optimizer, const std::string& file) {
  // LibTorch's errors anywhere in the file (a missing or mistyped entry too) name it
  try {
    torch::serialize::InputArchive a;
    a.load_from(file);
    c10::IValue format;
    // torch::save's own file (checkpoints written before save_optimizer)
    if (!a.try_read("format", format)) return load_checked(optimizer, file);
    if (!format.isString() || format.toStringRef() != kAdamFormat)
      throw CheckpointError(file, "an optimiser file of format '" + (format.isString() ? format.toStringRef() : std::string("?")) +
                                      "', this build reads '" + kAdamFormat + "'");
    read_adam_state(a, optimizer, file);
  } catch (const c10::Error& e) {
    throw unreadable(file, e);
  }
}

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
