#include "tcva/base/error.h"
#include "tcva/plan/rewards.h"

#include <stdexcept>

namespace tcva::plan {

torch::Tensor event_probability(const torch::Tensor& logits, int cls) { return torch::softmax(logits, -1).select(-1, cls); }

torch::Tensor expected_class(const torch::Tensor& logits) {
  torch::Tensor p = torch::softmax(logits, -1);
  torch::Tensor k = torch::arange(p.size(-1), p.options());
  return torch::matmul(p, k);
}

namespace {

struct EventIndex {
  const std::vector<learn::EventInfo>& events;
  std::string term;
  // index of an event in the model's outputs, checked for its kind
  int find(const std::string& name, bool discrete) const { return find_of(name, discrete ? 1 : 0); }
  // of either kind
  int find_any(const std::string& name) const { return find_of(name, -1); }

 private:
  // kind: 1 a class event, 0 a continuous one, -1 either
  int find_of(const std::string& name, int kind) const {
    const bool discrete = kind == 1;
    std::string have;
    for (std::size_t k = 0; k < events.size(); ++k) {
      if (events[k].name == name) {
        if (kind >= 0 && events[k].discrete != discrete)
          throw Error("reward term '" + term + "' needs '" + name + "' as a " +
                                      (discrete ? "class" : "continuous") + " event");
        return static_cast<int>(k);
      }
      have += (have.empty() ? "" : ", ") + events[k].name;
    }
    throw Error("reward term '" + term + "' reads event '" + name + "', which the model does not predict (it predicts: " +
                                have + ")");
  }
};

// probability that any hazard happens at a step, the hazards independent
class Hazards {
 public:
  Hazards(const std::vector<std::string>& names, const EventIndex& index) {
    for (const auto& n : names) idx_.push_back(index.find(n, true));
  }
  torch::Tensor operator()(const learn::Prediction& p) const {
    torch::Tensor safe;
    for (int k : idx_) {
      torch::Tensor s = 1 - event_probability(p.events[k]);
      safe = safe.defined() ? safe * s : s;
    }
    return safe.defined() ? 1 - safe : torch::Tensor();
  }

 private:
  std::vector<int> idx_;
};

// eq. 11: -(1 - c) E[class] - c K, class 0 the smoothest, K the number of classes
class OffroadTerm : public RewardTerm {
 public:
  OffroadTerm(const RewardTermConfig& c, const EventIndex& idx)
      : event_(idx.find(c.event.empty() ? "turbulence_class" : c.event, true)), hazards_(c.hazards, idx),
        classes_(idx.events[event_].classes) {}
  torch::Tensor per_step(const learn::Prediction& p, const RewardContext&) const override {
    torch::Tensor cls = expected_class(p.events[event_]);
    torch::Tensor c = hazards_(p);
    if (!c.defined()) return -cls;
    return -((1 - c) * cls + c * static_cast<double>(classes_));
  }
  std::string name() const override { return "offroad"; }

 private:
  int event_;
  Hazards hazards_;
  int classes_;
};

// eq. 12: (1 - c) (dp . g) - c
class HillTerm : public RewardTerm {
 public:
  HillTerm(const RewardTermConfig& c, const EventIndex& idx)
      : event_(idx.find(c.event.empty() ? "delta_position" : c.event, false)), hazards_(c.hazards, idx) {
    if (idx.events[event_].dims != 2)
      throw Error("reward term 'hill' needs a 2-d displacement event, '" + idx.events[event_].name + "' has " +
                                  std::to_string(idx.events[event_].dims) + " values");
  }
  torch::Tensor per_step(const learn::Prediction& p, const RewardContext& ctx) const override {
    if (!ctx.goal.defined()) throw Error("reward term 'hill' needs a goal, and the world has none");
    torch::Tensor progress = torch::matmul(p.events[event_], ctx.goal.to(p.events[event_].dtype()));
    torch::Tensor c = hazards_(p);
    if (!c.defined()) return progress;
    return (1 - c) * progress - c;
  }
  std::string name() const override { return "hill"; }

 private:
  int event_;
  Hazards hazards_;
};

// a binary event's probability (slip), or a continuous one-value event itself
// (traction_deficit, the driven axles' undelivered share of their demand)
class SlipTerm : public RewardTerm {
 public:
  SlipTerm(const RewardTermConfig& c, const EventIndex& idx)
      : event_(idx.find_any(c.event.empty() ? "slip" : c.event)), discrete_(idx.events[event_].discrete) {
    const learn::EventInfo& e = idx.events[event_];
    if (discrete_ ? e.classes != 2 : e.dims != 1)
      throw Error("reward term 'slip' needs a binary or a one-value event, '" + e.name + "' has " +
                  (discrete_ ? std::to_string(e.classes) + " classes" : std::to_string(e.dims) + " values"));
  }
  torch::Tensor per_step(const learn::Prediction& p, const RewardContext&) const override {
    return discrete_ ? -event_probability(p.events[event_]) : -p.events[event_].select(-1, 0);
  }
  std::string name() const override { return "slip"; }

 private:
  int event_;
  bool discrete_;
};

class LockUsageTerm : public RewardTerm {
 public:
  torch::Tensor per_step(const learn::Prediction&, const RewardContext& c) const override { return -c.actions.select(-1, 2); }
  std::string name() const override { return "lock_usage"; }
};

}  // namespace

Reward::Reward(const std::vector<RewardTermConfig>& terms, const std::vector<learn::EventInfo>& events) {
  if (terms.empty()) throw Error("the planner needs at least one reward term");
  for (const auto& t : terms) {
    EventIndex idx{events, schema::name_of(t.term)};
    switch (t.term) {
      case RewardTermKind::offroad: terms_.push_back(std::make_unique<OffroadTerm>(t, idx)); break;
      case RewardTermKind::hill: terms_.push_back(std::make_unique<HillTerm>(t, idx)), needs_goal_ = true; break;
      case RewardTermKind::slip: terms_.push_back(std::make_unique<SlipTerm>(t, idx)); break;
      case RewardTermKind::lock_usage: terms_.push_back(std::make_unique<LockUsageTerm>()); break;
    }
    weights_.push_back(t.weight);
  }
}

torch::Tensor Reward::operator()(const learn::Prediction& p, const RewardContext& c) const {
  torch::Tensor total;
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    torch::Tensor r = terms_[k]->per_step(p, c).sum(-1) * weights_[k];
    total = total.defined() ? total + r : r;
  }
  return total;
}

}  // namespace tcva::plan
