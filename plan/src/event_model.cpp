#include "tcva/plan/event_model.h"

#include "tcva/base/error.h"
#include "tcva/learn/checkpoint.h"
#include "tcva/learn/inference.h"

namespace tcva::plan {

namespace {

class LearnedModel : public EventModel {
 public:
  LearnedModel(learn::TcvaModel model, int image_height, int image_width)
      : engine_((model->eval(), std::move(model))), height_(image_height), width_(image_width) {}
  const std::vector<learn::EventInfo>& events() const override { return engine_.model()->events(); }
  int horizon() const override { return engine_.model()->config().horizon; }
  int history() const override { return engine_.model()->config().history; }
  void observe(const torch::Tensor& image, const learn::History& history) override {
    if (image.size(1) != height_ || image.size(2) != width_)
      throw Error("the camera gives " + std::to_string(image.size(2)) + "x" + std::to_string(image.size(1)) +
                                  " images but the model was made for " + std::to_string(width_) + "x" + std::to_string(height_));
    engine_.encode(image, history);
    image_ = image.clone();
    if (history.defined()) history_ = {history.images.clone(), history.points.clone()};
  }
  learn::Prediction rollout(const torch::Tensor& actions) override { return engine_.rollout(actions); }
  learn::Prediction explain(const torch::Tensor& actions) override {
    torch::NoGradGuard no_grad;
    learn::TcvaModel m = engine_.model();
    return m->rollout(m->encode(image_, history_), actions);
  }
  std::array<int, 2> attention_grid() const override {
    const auto& m = engine_.model();
    if (!learn::model_type(m->config().type).attends()) return {0, 0};
    return {m->camera().grid_h, m->camera().grid_w};
  }
  std::array<double, 2> attention_cells() const override {
    const auto& g = engine_.model()->camera();
    return {static_cast<double>(g.stride), learn::cell_origin_px(g)};
  }

 private:
  learn::RolloutEngine engine_;
  torch::Tensor image_;
  learn::History history_;
  int height_, width_;
};

}  // namespace

std::unique_ptr<EventModel> wrap_model(learn::TcvaModel model, int image_height, int image_width) {
  return std::make_unique<LearnedModel>(std::move(model), image_height, image_width);
}

std::unique_ptr<EventModel> load_event_model(const std::string& checkpoint_dir) {
  learn::Checkpoint c = learn::load_checkpoint(checkpoint_dir);
  return wrap_model(c.model, c.image_height, c.image_width);
}

}  // namespace tcva::plan
