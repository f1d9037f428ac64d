#pragma once
// what the planner asks of a model: encode the camera frame once, then
// predict the events of many action sequences from that encoding. The learned
// network (learn::TcvaModel from a checkpoint) is one EventModel; tests use
// hand-written ones whose predictions are known functions of the actions.
// Includes LibTorch: only plan/ sources and tests include it.
#include <torch/torch.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "tcva/learn/model.h"
#include "tcva/learn/samples.h"

namespace tcva::plan {

class EventModel {
 public:
  virtual ~EventModel() = default;
  virtual const std::vector<learn::EventInfo>& events() const = 0;
  virtual int horizon() const = 0;
  // image uint8 [1, H, W, 3], and the images before it when history() > 0 (learn::History, batch 1)
  virtual void observe(const torch::Tensor& image, const learn::History& history = {}) = 0;
  // how many past images observe() needs (model.history)
  virtual int history() const { return 0; }
  // actions [N, H, 3] (steer, throttle, lock) -> events of the last observed image
  virtual learn::Prediction rollout(const torch::Tensor& actions) = 0;
  // the same with the attention masks [N, H, G] filled in (the slow path, for
  // pictures of a few rollouts); models without masks return rollout()
  virtual learn::Prediction explain(const torch::Tensor& actions) { return rollout(actions); }
  // the attention grid, rows x columns (0 x 0: no attention)
  virtual std::array<int, 2> attention_grid() const { return {0, 0}; }
  // the grid's cell size and the pixel coordinate of cell 0's centre (learn::cell_origin_px)
  virtual std::array<double, 2> attention_cells() const { return {8, 0.5}; }
};

// a network in memory, for images of this size
std::unique_ptr<EventModel> wrap_model(learn::TcvaModel model, int image_height, int image_width);
// a trained checkpoint folder (e.g. models/<...>/best), evaluated without gradients
std::unique_ptr<EventModel> load_event_model(const std::string& checkpoint_dir);

}  // namespace tcva::plan
