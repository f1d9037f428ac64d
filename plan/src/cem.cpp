#include "tcva/base/error.h"
#include "tcva/plan/cem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace tcva::plan {

Cem::Cem(const CemConfig& config, int horizon, std::vector<ActionDim> dims)
    : config_(config), H_(horizon), dims_(std::move(dims)) {
  if (H_ < 1) throw Error("CEM horizon must be at least 1, got " + std::to_string(H_));
  if (dims_.empty()) throw Error("CEM needs at least one action dimension");
  for (const auto& d : dims_)
    if (d.kind == ActionDim::Kind::gaussian && !(d.lo <= d.hi))
      throw Error("CEM bounds [" + std::to_string(d.lo) + ", " + std::to_string(d.hi) + "] are empty");
}

void Cem::reset() { previous_.clear(); }

void Cem::set_fixed(int dim, double value) {
  if (dim < 0 || dim >= dims() || dims_[dim].kind != ActionDim::Kind::fixed)
    throw Error("CEM dimension " + std::to_string(dim) + " is not a fixed one");
  dims_[dim].value = dims_[dim].lo = dims_[dim].hi = value;
}

std::vector<float> Cem::start_mean() const {
  const int D = dims();
  std::vector<float> m(static_cast<std::size_t>(H_) * D);
  const bool warm = config_.warm_start && !previous_.empty();
  for (int t = 0; t < H_; ++t)
    for (int d = 0; d < D; ++d) {
      const ActionDim& a = dims_[d];
      float& out = m[t * D + d];
      // warm start: the previous plan one step on, its last step repeated
      const float prev = warm ? previous_[std::min(t + 1, H_ - 1) * D + d] : 0.f;
      switch (a.kind) {
        case ActionDim::Kind::gaussian: out = warm ? prev : static_cast<float>(std::clamp(0.0, a.lo, a.hi)); break;
        case ActionDim::Kind::bernoulli: out = warm ? prev : static_cast<float>(config_.lock_init_prob); break;
        case ActionDim::Kind::fixed: out = static_cast<float>(a.value); break;
      }
    }
  return m;
}

CemResult Cem::optimize(const Objective& objective, Rng& rng, int keep_top) {
  const int N = config_.samples, D = dims(), HD = H_ * D;
  const double alpha = config_.smoothing;
  const double pmin = config_.lock_min_prob, pmax = 1.0 - config_.lock_min_prob;
  const int elites = std::clamp(static_cast<int>(std::lround(config_.elite_fraction * N)), 1, N);
  const std::vector<float> m0 = start_mean();
  std::vector<double> mean(m0.begin(), m0.end()), sd(HD, 0.0);
  for (int j = 0; j < HD; ++j)
    if (dims_[j % D].kind == ActionDim::Kind::gaussian) sd[j] = config_.init_std;

  CemResult r;
  r.best_reward = -std::numeric_limits<float>::infinity();
  std::vector<float> actions(static_cast<std::size_t>(N) * HD), rewards;
  std::vector<int> order(N);
  for (int it = 0; it < config_.iterations; ++it) {
    // sample N sequences from the current distribution
    for (int k = 0; k < N; ++k)
      for (int j = 0; j < HD; ++j) {
        const ActionDim& a = dims_[j % D];
        float& out = actions[static_cast<std::size_t>(k) * HD + j];
        switch (a.kind) {
          case ActionDim::Kind::gaussian: out = static_cast<float>(std::clamp(mean[j] + sd[j] * rng.normal(), a.lo, a.hi)); break;
          case ActionDim::Kind::bernoulli: out = rng.bernoulli(mean[j]) ? 1.f : 0.f; break;
          case ActionDim::Kind::fixed: out = static_cast<float>(a.value); break;
        }
      }
    rewards.assign(N, 0.f);
    objective(actions, N, rewards);
    if (static_cast<int>(rewards.size()) != N)
      throw Error("CEM objective returned " + std::to_string(rewards.size()) + " rewards for " + std::to_string(N) + " sequences");
    r.evaluations += N;
    // NaN scores rank last; ties go to the earlier sample, so the order is deterministic
    auto score = [&](int k) { return std::isnan(rewards[k]) ? -std::numeric_limits<float>::infinity() : rewards[k]; };
    std::iota(order.begin(), order.end(), 0);
    const int ranked = std::max(elites, std::min(keep_top, N));
    std::partial_sort(order.begin(), order.begin() + ranked, order.end(),
                      [&](int a, int b) { return score(a) > score(b) || (score(a) == score(b) && a < b); });
    if (score(order[0]) > r.best_reward || r.best.empty()) {
      r.best_reward = score(order[0]);
      r.best.assign(actions.begin() + static_cast<std::ptrdiff_t>(order[0]) * HD,
                    actions.begin() + static_cast<std::ptrdiff_t>(order[0] + 1) * HD);
    }
    // refit to the elite set, blended with the previous distribution
    for (int j = 0; j < HD; ++j) {
      const ActionDim::Kind kind = dims_[j % D].kind;
      if (kind == ActionDim::Kind::fixed) continue;
      double s = 0, s2 = 0;
      for (int e = 0; e < elites; ++e) {
        const double x = actions[static_cast<std::size_t>(order[e]) * HD + j];
        s += x;
        s2 += x * x;
      }
      const double m = s / elites, var = std::max(0.0, s2 / elites - m * m);
      if (kind == ActionDim::Kind::gaussian) {
        mean[j] = alpha * mean[j] + (1 - alpha) * m;
        sd[j] = std::max(config_.min_std, alpha * sd[j] + (1 - alpha) * std::sqrt(var));
      } else {
        mean[j] = std::clamp(alpha * mean[j] + (1 - alpha) * m, pmin, pmax);
      }
    }
    if (it + 1 == config_.iterations)
      for (int e = 0; e < std::min(keep_top, N); ++e) {
        r.top.emplace_back(actions.begin() + static_cast<std::ptrdiff_t>(order[e]) * HD,
                           actions.begin() + static_cast<std::ptrdiff_t>(order[e] + 1) * HD);
        r.top_rewards.push_back(score(order[e]));
      }
  }
  r.mean.assign(mean.begin(), mean.end());
  if (config_.warm_start) previous_ = r.mean;
  return r;
}

}  // namespace tcva::plan
