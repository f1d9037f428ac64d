#include "tcva/plan/tuner.h"

#include <fmt/format.h>
#include <nlopt.hpp>

#include <algorithm>
#include <exception>
#include <stdexcept>

#include "tcva/base/error.h"
#include "tcva/schema/parameters.h"

namespace tcva::plan {

void check_tune_config(const TuneConfig& c, const CemConfig& cem) {
  if (c.parameters.empty()) throw Error("tune.parameters is empty: nothing to tune");
  CemConfig probe = cem;
  const auto declared = schema::numeric_parameters(probe);
  for (std::size_t k = 0; k < c.parameters.size(); ++k) {
    const TuneParameter& p = c.parameters[k];
    auto it = std::find_if(declared.begin(), declared.end(), [&](const schema::Parameter& d) { return d.name == p.name; });
    if (it == declared.end())
      throw Error(fmt::format("tune.parameters.{}.name: '{}' is not a numeric key of plan.cem (there are: {})", k, p.name,
                                              schema::parameter_names(declared)));
    if (!(p.lo < p.hi)) throw Error(fmt::format("tune.parameters.{} ({}): lo {} must be below hi {}", k, p.name, p.lo, p.hi));
    if (p.lo < it->lo || p.hi > it->hi)
      throw Error(fmt::format("tune.parameters.{} ({}): bounds [{}, {}] leave the parameter's range [{}, {}]", k, p.name,
                                              p.lo, p.hi, it->lo, it->hi));
    for (std::size_t j = 0; j < k; ++j)
      if (c.parameters[j].name == p.name) throw Error(fmt::format("tune.parameters.{}: '{}' is listed twice", k, p.name));
  }
}

TuneResult tune_cem(const CemConfig& initial, const TuneConfig& c, const std::function<Measurement(const CemConfig&)>& measure) {
  check_tune_config(c, initial);
  const std::size_t n = c.parameters.size();
  const nlopt::algorithm algo = c.algorithm == TuneAlgorithm::LN_SBPLX      ? nlopt::LN_SBPLX
                                : c.algorithm == TuneAlgorithm::GN_DIRECT_L ? nlopt::GN_DIRECT_L
                                                                            : nlopt::LN_BOBYQA;
  // the optimiser works on [0, 1] per parameter, so that bounds of any scale condition alike
  nlopt::opt opt(algo, static_cast<unsigned>(n));
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_maxeval(c.evaluations);
  opt.set_xtol_rel(1e-4);

  TuneResult r;
  auto apply = [&](const std::vector<double>& u, std::vector<double>& applied) {
    CemConfig cem = initial;
    applied.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const TuneParameter& p = c.parameters[k];
      schema::set_parameter(cem, p.name, p.lo + std::clamp(u[k], 0.0, 1.0) * (p.hi - p.lo));
      applied[k] = schema::get_parameter(cem, p.name);
    }
    return cem;
  };
  struct Ctx {
    std::function<CemConfig(const std::vector<double>&, std::vector<double>&)> apply;
    const TuneConfig& c;
    const std::function<Measurement(const CemConfig&)>& measure;
    TuneResult& r;
    std::vector<CemConfig> cems;
    std::exception_ptr failure;  // NLopt turns an exception in the objective into its own: kept here, rethrown below
  } ctx{apply, c, measure, r, {}, nullptr};
  auto f = [](const std::vector<double>& u, std::vector<double>&, void* data) -> double {
    auto& x = *static_cast<Ctx*>(data);
    TuneEvaluation e;
    CemConfig cem = x.apply(u, e.parameters);
    try {
      e.measured = x.measure(cem);
    } catch (...) {
      x.failure = std::current_exception();
      throw nlopt::forced_stop();
    }
    const double over = x.c.budget_ms > 0 ? std::max(0.0, e.measured.ms_per_plan - x.c.budget_ms) : 0.0;
    e.objective = e.measured.value - x.c.penalty_per_ms * over;
    x.r.trace.push_back(e);
    x.cems.push_back(cem);
    return e.objective;
  };
  opt.set_max_objective(f, &ctx);

  std::vector<double> u(n), step(n);
  CemConfig start = initial;
  for (std::size_t k = 0; k < n; ++k) {
    const TuneParameter& p = c.parameters[k];
    u[k] = std::clamp((schema::get_parameter(start, p.name) - p.lo) / (p.hi - p.lo), 0.0, 1.0);
    // BOBYQA moves a start closer to a bound than its first step away from it: keep the
    // step inside the bounds, so that evaluation 0 is the configured CEM
    step[k] = std::max(0.02, std::min({0.25, u[k], 1 - u[k]}));
  }
  if (algo != nlopt::GN_DIRECT_L) opt.set_initial_step(step);
  double best = 0;
  try {
    const nlopt::result res = opt.optimize(u, best);
    r.stop_reason = res == nlopt::MAXEVAL_REACHED ? "maximum evaluations" : res == nlopt::XTOL_REACHED ? "parameter tolerance" : "converged";
  } catch (const nlopt::roundoff_limited&) {
    r.stop_reason = "roundoff limited";
  } catch (const nlopt::forced_stop&) {
    r.stop_reason = "forced stop";
  }
  // an interrupted or failed measurement ends the tuning with its own error
  if (ctx.failure) std::rethrow_exception(ctx.failure);
  if (r.trace.empty()) throw Error("tune: NLopt evaluated nothing");
  for (std::size_t k = 1; k < r.trace.size(); ++k)
    if (r.trace[k].objective > r.trace[r.best].objective) r.best = static_cast<int>(k);
  r.best_cem = ctx.cems[r.best];
  return r;
}

std::string trace_csv(const TuneResult& r, const TuneConfig& c) {
  std::string s = "evaluation";
  for (const auto& p : c.parameters) s += "," + p.name;
  s += ",value,ms_per_plan,objective\n";
  for (std::size_t k = 0; k < r.trace.size(); ++k) {
    s += std::to_string(k);
    for (double v : r.trace[k].parameters) s += fmt::format(",{}", v);
    s += fmt::format(",{},{},{}\n", r.trace[k].measured.value, r.trace[k].measured.ms_per_plan, r.trace[k].objective);
  }
  return s;
}

std::string best_yaml(const TuneResult& r, const TuneConfig& c) {
  std::string s = fmt::format("# tcva tune: best of {} evaluations (objective {}), {}\nplan:\n  cem:\n", r.trace.size(),
                              r.trace[r.best].objective, schema::name_of(c.algorithm));
  for (std::size_t k = 0; k < c.parameters.size(); ++k) s += fmt::format("    {}: {}\n", c.parameters[k].name, r.trace[r.best].parameters[k]);
  return s;
}

}  // namespace tcva::plan
