#pragma once
// `tcva tune`: derivative-free, bounded search (NLopt) over named CEM
// hyperparameters. The objective is whatever the caller measures for a CEM
// config -- `tcva tune` drives closed-loop episodes on a fixed list of seeds
// (common random numbers, so that evaluations are comparable) -- minus an
// optional penalty per millisecond of planning above a budget. Torch-free.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tcva/plan/config.h"
#include "tcva/schema/spec.h"

namespace tcva::plan {

struct TuneParameter {
  std::string name;  // a numeric field of plan.cem, e.g. samples, init_std
  double lo = 0, hi = 1;
  template <class V>
  void visit(V& v) {
    v("name", name, "CEM parameter (a numeric key of plan.cem)", schema::Spec().required());
    v("lo", lo, "lower bound");
    v("hi", hi, "upper bound");
  }
};

// NLopt's local derivative-free BOBYQA and Subplex, and global DIRECT-L
enum class TuneAlgorithm { LN_BOBYQA, LN_SBPLX, GN_DIRECT_L };
inline constexpr schema::EnumName<TuneAlgorithm> kTuneAlgorithmNames[] = {
    {TuneAlgorithm::LN_BOBYQA, "LN_BOBYQA"}, {TuneAlgorithm::LN_SBPLX, "LN_SBPLX"}, {TuneAlgorithm::GN_DIRECT_L, "GN_DIRECT_L"}};
constexpr const auto& enum_names(TuneAlgorithm) { return kTuneAlgorithmNames; }

struct TuneConfig {
  TuneAlgorithm algorithm = TuneAlgorithm::LN_BOBYQA;
  std::vector<TuneParameter> parameters{{"samples", 64, 2048}, {"elite_fraction", 0.01, 0.3}, {"init_std", 0.1, 1.5}};
  int evaluations = 20;                        // objective evaluations at most
  std::string world = "train";                 // world of the run whose episodes score a config
  std::vector<std::uint64_t> seeds{1, 2, 3};   // episode seeds of every evaluation
  double seconds = 15;                         // episode length [s]
  double budget_ms = 0;                        // planning time allowed per step (0: no penalty)
  double penalty_per_ms = 0;                   // objective lost per ms above the budget
  template <class V>
  void visit(V& v) {
    v("algorithm", algorithm, "NLopt algorithm");
    v("parameters", parameters, "CEM parameters searched, with bounds");
    v("evaluations", evaluations, "objective evaluations at most", schema::Spec().range(1, 100000));
    v("world", world, "world whose episodes score each config");
    v("seeds", seeds, "episode seeds of every evaluation (the same for all)");
    v("seconds", seconds, "episode length [s]", schema::Spec().above(0).max(36000));
    v("budget_ms", budget_ms, "planning time per step without penalty [ms], 0 = no penalty", schema::Spec().min(0));
    v("penalty_per_ms", penalty_per_ms, "objective lost per ms of planning above the budget", schema::Spec().min(0));
  }
};

// what one evaluation measured
struct Measurement {
  double value = 0;        // e.g. mean closed-loop return (higher is better)
  double ms_per_plan = 0;  // mean planning time
};

struct TuneEvaluation {
  std::vector<double> parameters;  // in TuneConfig::parameters order, as applied (integers rounded)
  Measurement measured;
  double objective = 0;            // value minus the time penalty
};

struct TuneResult {
  std::vector<TuneEvaluation> trace;
  int best = 0;                    // index into trace
  CemConfig best_cem;
  std::string stop_reason;
};

// checks names and bounds against plan.cem's declared parameters; throws
// tcva::Error naming the parameter
void check_tune_config(const TuneConfig& config, const CemConfig& cem);

// maximises objective(cem) over the parameters from `initial` (clamped into the bounds)
TuneResult tune_cem(const CemConfig& initial, const TuneConfig& config, const std::function<Measurement(const CemConfig&)>& measure);

// every evaluation: index, parameters, value, ms per plan, objective
std::string trace_csv(const TuneResult& result, const TuneConfig& config);
// the best parameters as a YAML fragment (plan: cem: ...) that `--include` merges into a config
std::string best_yaml(const TuneResult& result, const TuneConfig& config);

}  // namespace tcva::plan
