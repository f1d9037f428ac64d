// the report of `tcva run`: results.json (every number, per seed), plots/
// (gnuplot), report.md and a self-contained report.html with the paper's
// table layout, the baselines, the curves and fig. 5's side-by-side overlays
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

#include "tcva/pipelines/build_info.h"
#include "tcva/pipelines/report/drive_report.h"
#include "tcva/pipelines/report/hill_report.h"
#include <yaml-cpp/yaml.h>
#include "tcva/base/error.h"
#include "tcva/base/files.h"
#include "tcva/base/statistics.h"
#include "tcva/pipelines/loop/csv.h"
#include "tcva/pipelines/loop/inspect.h"
#include "tcva/pipelines/report/document.h"
#include "tcva/pipelines/report/experiment_report.h"
#include "tcva/pipelines/report/paper_figures.h"
#include "tcva/pipelines/report/plot.h"
#include "tcva/pipelines/run_folder.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {

namespace {

// whether the run drives towards a goal: its first drive world has one (world.yaml's `goal`)
bool goal_worlds(const TcvaConfig& c, const RunFolder& rf) {
  if (c.experiment.drive_worlds.empty()) return false;
  const fs::path f = rf.worlds() / c.experiment.drive_worlds.front() / "world.yaml";
  if (!fs::exists(f)) return false;
  const YAML::Node goal = YAML::LoadFile(f.string())["goal"];
  return goal.IsDefined() && !goal.IsNull();
}

const char* const kSets[] = {"train", "validation", "test"};

// one model's numbers for one set and one discrete event, over seeds
struct SetResult {
  std::vector<double> accuracy;
  std::vector<std::vector<double>> per_step;  // per seed, per horizon step
  std::vector<double> majority, constant, scenery;
  // where the terrain ahead changes (terrain only; evaluations from before it lack it): per seed, NaN where undefined
  std::map<std::string, std::vector<double>> changed;                    // rule ("model", "baseline_…") -> per seed
  std::map<std::string, std::vector<std::vector<double>>> by_distance;  // rule -> per seed, per bin
  std::vector<std::array<double, 2>> bins;                              // [lo, hi) per bin; {-1, -1}: no change
  std::vector<double> mask_mass;                                        // per seed: steps whose masks hold >= half their mass on ground-only cells
};

// a rare binary event's figures of one model and set (evaluation.json's "binary"), per seed; NaN where undefined
struct BinaryResult {
  std::map<std::string, std::vector<double>> figure;  // "precision", "recall", "auroc", "brier", "positive_rate", and per crash kind
  // calibration pooled over seeds, per bin: steps, the sum of their predictions, their positives
  std::vector<double> steps, predicted, positives;
};

// a value or NaN for JSON null (undefined: nothing was scored)
double value_or_nan(const nlohmann::json& v) { return v.is_null() ? std::nan("") : v.get<double>(); }

// values as JSON, null where undefined (NaN)
nlohmann::json nullable(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x));
  return a;
}

// mean ± sd of the defined values; NaNs (undefined) left out
MeanSd mean_sd_defined(const std::vector<double>& v) {
  std::vector<double> d;
  for (double x : v)
    if (!std::isnan(x)) d.push_back(x);
  return mean_sd(d);
}

// per epoch, per seed: a metrics.csv column
std::vector<std::vector<double>> csv_column(const fs::path& csv, const std::string& column) {
  const CsvTable t = read_csv_table(csv.string());
  const int col = t.column(column);
  if (col < 0) return {};
  std::vector<std::vector<double>> rows;  // [epoch] -> {epoch, value}
  for (const auto& cells : t.rows)
    // an epoch without a test pass (train.test_every) leaves its cell empty
    if (static_cast<int>(cells.size()) > col && !cells[col].empty()) rows.push_back({std::stod(cells[0]), std::stod(cells[col])});
  return rows;
}

// "m ± s" in percent; one value has no spread to show
std::string percent(const MeanSd& m) {
  if (m.n == 0) return "–";
  return m.n == 1 ? fmt::format("{:.1f}", 100 * m.mean) : fmt::format("{:.1f} ± {:.1f}", 100 * m.mean, 100 * m.sd);
}

std::string machine_summary() {
  std::string cpu = "unknown CPU", mem;
  std::ifstream ci("/proc/cpuinfo");
  for (std::string l; std::getline(ci, l);)
    if (l.rfind("model name", 0) == 0) {
      cpu = l.substr(l.find(':') + 2);
      break;
    }
  std::ifstream mi("/proc/meminfo");
  for (std::string l; std::getline(mi, l);)
    if (l.rfind("MemTotal", 0) == 0) {
      std::istringstream ls(l.substr(9));
      double kb = 0;
      ls >> kb;
      mem = fmt::format(", {:.0f} GiB", kb / 1024 / 1024);
    }
  return fmt::format("{} cores of {}{}", std::max(1u, std::thread::hardware_concurrency()), cpu, mem);
}

struct Results {
  std::vector<std::uint64_t> seeds;  // the seeds every model finished
  std::vector<std::string> events;   // discrete events evaluated
  // type -> set -> event -> numbers over seeds
  std::map<std::string, std::map<std::string, std::map<std::string, SetResult>>> sets;
  std::map<std::string, std::vector<int>> best_epoch;
  std::map<std::string, std::vector<int>> epochs_trained;  // metrics.csv's rows: fewer than train.epochs when patience stopped it
  std::vector<std::string> binary_events;  // binary events with precision, recall and AUROC
  // type -> set -> event -> figures over seeds
  std::map<std::string, std::map<std::string, std::map<std::string, BinaryResult>>> binary;
};

// a model's numbers for one set and event, or null when it has none
const SetResult* find_result(const Results& r, const std::string& type, const std::string& set, const std::string& event) {
  const auto t = r.sets.find(type);
  if (t == r.sets.end()) return nullptr;
  const auto s = t->second.find(set);
  if (s == t->second.end()) return nullptr;
  const auto e = s->second.find(event);
  return e == s->second.end() ? nullptr : &e->second;
}

// one table cell per model, the best mean in bold when there is more than one model
std::vector<std::string> model_cells(const std::vector<MeanSd>& stats) {
  double best = -1;
  for (const auto& st : stats)
    if (st.n) best = std::max(best, st.mean);
  std::vector<std::string> cells;
  for (const auto& st : stats) cells.push_back(st.n && st.mean == best && stats.size() > 1 ? "**" + percent(st) + "**" : percent(st));
  return cells;
}

// one evaluation's rare-event figures into r.binary
void gather_binary(Results& r, const std::string& type, const std::string& set, const std::string& event, const nlohmann::json& ej) {
  if (std::find(r.binary_events.begin(), r.binary_events.end(), event) == r.binary_events.end()) r.binary_events.push_back(event);
  BinaryResult& b = r.binary[type][set][event];
  const nlohmann::json& bj = ej.at("binary");
  for (const char* key : {"precision", "recall", "auroc", "brier"}) b.figure[key].push_back(value_or_nan(bj.at(key)));
  const double n = bj.at("positives").get<double>() + bj.at("negatives").get<double>();
  b.figure["positive_rate"].push_back(n > 0 ? bj.at("positives").get<double>() / n : std::nan(""));
  for (const char* kind : {"obstacle", "border"}) {
    const std::string key = std::string("binary_") + kind;
    if (!ej.contains(key)) continue;
    b.figure[std::string("recall_") + kind].push_back(value_or_nan(ej[key].at("recall")));
    b.figure[std::string("auroc_") + kind].push_back(value_or_nan(ej[key].at("auroc")));
    b.figure[std::string("positives_") + kind].push_back(ej[key].at("positives").get<double>());
  }
  const nlohmann::json& cal = bj.at("calibration");
  b.steps.resize(cal.size(), 0.0);
  b.predicted.resize(cal.size(), 0.0);
  b.positives.resize(cal.size(), 0.0);
  for (std::size_t k = 0; k < cal.size(); ++k) {
    const double steps = cal[k].at("steps").get<double>();
    b.steps[k] += steps;
    b.predicted[k] += steps * cal[k].at("mean_predicted").get<double>();
    b.positives[k] += steps * cal[k].at("observed").get<double>();
  }
}

Results gather(const TcvaConfig& c, const RunFolder& rf) {
  Results r;
  // the seeds every model has finished (a report of a run still going, `tcva report`)
  for (auto seed : c.experiment.seeds) {
    bool all = true;
    for (const auto& type : c.experiment.models)
      for (const char* set : kSets)
        all = all && (std::string(set) == "test" && c.train.test_world.empty() ? true
                                                                                 : fs::exists(rf.model(type, seed) / set / "evaluation.json"));
    if (all) r.seeds.push_back(seed);
  }
  for (const auto& type : c.experiment.models)
    for (auto seed : r.seeds) {
      const fs::path dir = rf.model(type, seed);
      const nlohmann::json best = nlohmann::json::parse(files::read((dir / "best" / "state.json").string()));
      r.best_epoch[type].push_back(best.at("epoch").get<int>());
      // metrics.csv has a row per epoch trained
      const int rows = fs::exists(dir / "metrics.csv") ? static_cast<int>(read_csv_table((dir / "metrics.csv").string()).rows.size()) : 0;
      r.epochs_trained[type].push_back(std::max(rows, best.at("epoch").get<int>()));
      for (const char* set : kSets) {
        const fs::path f = dir / set / "evaluation.json";
        if (!fs::exists(f)) continue;  // no test world
        const nlohmann::json j = nlohmann::json::parse(files::read(f.string()));
        for (auto& [name, ej] : j.at("events").items()) {
          if (!ej.contains("accuracy")) continue;
          if (std::find(r.events.begin(), r.events.end(), name) == r.events.end()) r.events.push_back(name);
          SetResult& s = r.sets[type][set][name];
          s.accuracy.push_back(ej["accuracy"].get<double>());
          s.per_step.push_back(ej["accuracy_per_step"].get<std::vector<double>>());
          s.majority.push_back(ej["baseline_majority"].get<double>());
          if (ej.contains("baseline_constant_class")) s.constant.push_back(ej["baseline_constant_class"].get<double>());
          if (ej.contains("baseline_scenery_only")) s.scenery.push_back(ej["baseline_scenery_only"].get<double>());
          if (ej.contains("terrain_change")) {
            const nlohmann::json& tc = ej["terrain_change"];
            s.bins.clear();
            for (const auto& b : tc.at("bins")) s.bins.push_back({b.at("lo").get<double>(), b.at("hi").get<double>()});
            for (auto& [rule, rj] : tc.items()) {
              if (!rj.is_object() || !rj.contains("changed_accuracy")) continue;
              s.changed[rule].push_back(value_or_nan(rj["changed_accuracy"]));
              std::vector<double> per_bin;
              for (const auto& v : rj.at("by_boundary_distance")) per_bin.push_back(value_or_nan(v));
              s.by_distance[rule].push_back(per_bin);
            }
          }
          if (j.contains("steps_reading_ground")) s.mask_mass.push_back(j["steps_reading_ground"].get<double>());
          if (ej.contains("binary")) gather_binary(r, type, set, name, ej);
        }
      }
    }
  return r;
}

nlohmann::json results_json(const TcvaConfig& c, const Results& r) {
  nlohmann::json j;
  j["seeds"] = r.seeds;
  j["seeds_configured"] = c.experiment.seeds;
  j["statistic"] = "mean ± sample standard deviation (n - 1) over seeds";
  for (const auto& [type, sets] : r.sets) {
    j["models"][type]["best_epoch"] = r.best_epoch.at(type);
    for (const auto& [set, events] : sets)
      for (const auto& [event, s] : events) {
        nlohmann::json& e = j["models"][type][set][event];
        e["accuracy"] = s.accuracy;
        e["accuracy_mean"] = mean_sd(s.accuracy).mean;
        e["accuracy_sd"] = mean_sd(s.accuracy).sd;
        e["accuracy_per_step"] = s.per_step;
        e["baseline_majority"] = s.majority;
        if (!s.constant.empty()) e["baseline_constant_class"] = s.constant;
        if (!s.scenery.empty()) e["baseline_scenery_only"] = s.scenery;
        if (!s.changed.empty()) {
          // per seed; null where a seed's set had no changed step (undefined, not 0)
          nlohmann::json& tc = e["terrain_change"];
          for (const auto& b : s.bins) tc["bins"].push_back({b[0], b[1]});
          for (const auto& [rule, v] : s.changed) {
            const std::string key = rule == "model" ? "accuracy" : rule;
            tc["changed_" + key] = nullable(v);
            nlohmann::json per_seed = nlohmann::json::array();
            for (const auto& seed : s.by_distance.at(rule)) per_seed.push_back(nullable(seed));
            tc["by_boundary_distance_" + key] = per_seed;
          }
        }
        if (!s.mask_mass.empty()) e["steps_reading_ground"] = s.mask_mass;
      }
  }
  // rare events: per seed, null where undefined; calibration pooled over seeds
  for (const auto& [type, sets] : r.binary)
    for (const auto& [set, events] : sets)
      for (const auto& [event, b] : events) {
        nlohmann::json& e = j["models"][type][set][event]["binary"];
        for (const auto& [key, v] : b.figure) e[key] = nullable(v);
        e["calibration_pooled"] = {{"steps", b.steps}, {"predicted_sum", b.predicted}, {"positives", b.positives}};
      }
  return j;
}

// a share as a percentage with its seed spread, "–" where no seed defines it
std::string share_cell(const std::vector<double>& v) {
  const MeanSd m = mean_sd_defined(v);
  if (m.n == 0) return "–";
  return m.n > 1 ? fmt::format("{:.1f} ± {:.1f}", 100 * m.mean, 100 * m.sd) : fmt::format("{:.1f}", 100 * m.mean);
}

// precision, recall and AUROC of each rare event per set and model, and collision's
// by what was hit (an obstacle, or the world's border); accuracy cannot show them
void rare_event_tables(ReportDocument& doc, const TcvaConfig& c, const Results& r) {
  for (const auto& event : r.binary_events) {
    doc.heading(3, event + ": precision, recall, AUROC");
    std::vector<std::string> header{"set", "figure"};
    for (const auto& m : c.experiment.models) header.push_back(model_label(m));
    std::vector<std::vector<std::string>> rows;
    std::vector<std::pair<std::string, std::string>> figures{{"positive_rate", "positives [% of scored steps]"},
                                                             {"precision", "precision at 0.5 [%]"},
                                                             {"recall", "recall at 0.5 [%]"},
                                                             {"auroc", "AUROC [%]"}};
    if (event == "collision")
      figures.insert(figures.end(), {{"recall_obstacle", "recall, obstacle crashes [%]"}, {"recall_border", "recall, leaving the world [%]"},
                                     {"auroc_obstacle", "AUROC, obstacle crashes [%]"}, {"auroc_border", "AUROC, leaving the world [%]"}});
    for (const char* set : kSets)
      for (const auto& [key, label] : figures) {
        std::vector<std::string> row{set, label};
        bool any = false;
        for (const auto& m : c.experiment.models) {
          const auto t = r.binary.find(m);
          const BinaryResult* b = nullptr;
          if (t != r.binary.end() && t->second.count(set) && t->second.at(set).count(event)) b = &t->second.at(set).at(event);
          const bool has = b && b->figure.count(key);
          row.push_back(has ? share_cell(b->figure.at(key)) : "–");
          any = any || has;
        }
        if (any) rows.push_back(row);
      }
    doc.table(header, rows);
  }
  if (!r.binary_events.empty())
    doc.paragraph("Over the steps each event's loss counts (for collision: the real steps and the padded steps after a crash, "
                  "so that a crash is a positive from the step it happens to the horizon's end), at each seed's best-validation "
                  "epoch, mean ± σ over seeds. Precision and recall at a predicted probability of 0.5; AUROC is the chance that "
                  "a positive step outranks a negative one (50 % is chance), which is what the planner's ranking of rollouts "
                  "needs. Collision is split by what ended the episode: an obstacle, or the world's border (its wall of trees "
                  "and rocks), each against every negative step. A figure is \"–\" where no seed defines it (no positives, "
                  "or nothing predicted positive).");
}

// the reliability diagram of a binary event: observed rate against predicted probability, per model, pooled over seeds
Panel calibration_panel(const TcvaConfig& c, const Results& r, const std::string& set, const std::string& event) {
  Panel p{fmt::format("{} calibration ({})", event, set), "predicted probability", "observed rate", {}, 0, 1};
  for (const auto& type : c.experiment.models) {
    const auto t = r.binary.find(type);
    if (t == r.binary.end() || !t->second.count(set) || !t->second.at(set).count(event)) continue;
    const BinaryResult& b = t->second.at(set).at(event);
    Series se{model_label(type), {}, {}, {}, false};
    for (std::size_t k = 0; k < b.steps.size(); ++k)
      if (b.steps[k] > 0) {
        se.x.push_back(b.predicted[k] / b.steps[k]);
        se.mean.push_back(b.positives[k] / b.steps[k]);
      }
    p.series.push_back(se);
  }
  if (!p.series.empty()) p.series.push_back(Series{"perfectly calibrated", {0, 1}, {0, 1}, {}, true});
  p.key = "top left";  // the curves run along the bottom, then up the right
  return p;
}

// table I's layout: rows train / validation / test (and the paper's rows), columns the models, then the baselines
void accuracy_table(ReportDocument& doc, const TcvaConfig& c, const Results& r, const std::string& event) {
  const auto& models = c.experiment.models;
  const PaperTable* paper = c.experiment.paper == Paper::none ? nullptr : paper_table(schema::name_of(c.experiment.paper));
  if (paper && paper->event != event) paper = nullptr;
  std::vector<std::string> header{"set"};
  for (const auto& m : models) header.push_back(model_label(m));
  for (const char* b : {"majority class", "constant class (oracle)", "scenery only"}) header.push_back(b);
  std::vector<std::vector<std::string>> rows;
  for (const char* set : kSets) {
    std::vector<std::string> row{set};
    std::vector<MeanSd> stats;
    for (const auto& m : models) {
      const SetResult* s = find_result(r, m, set, event);
      stats.push_back(s ? mean_sd(s->accuracy) : MeanSd{});
    }
    if (std::none_of(stats.begin(), stats.end(), [](const MeanSd& st) { return st.n > 0; })) continue;
    for (auto& cell : model_cells(stats)) row.push_back(cell);
    // the baselines are the same rule on the same samples for every model: the first model's evaluations
    const SetResult& first = r.sets.at(models.front()).at(set).at(event);
    row.push_back(percent(mean_sd(first.majority)));
    row.push_back(percent(mean_sd(first.constant)));
    row.push_back(percent(mean_sd(first.scenery)));
    rows.push_back(row);
    if (paper && paper->cells.count(set)) {
      std::vector<std::string> prow{std::string(set) + ", paper"};
      for (const auto& m : models) prow.push_back(paper->cells.at(set).count(m) ? paper->cells.at(set).at(m) : "–");
      prow.insert(prow.end(), 3, "");
      rows.push_back(prow);
    }
  }
  doc.table(header, rows);
}

// how many horizon steps' masks hold at least half their mass on cells that see only ground
void reading_table(ReportDocument& doc, const TcvaConfig& c, const Results& r, const std::string& event) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& m : c.experiment.models) {
    std::vector<std::string> row{model_label(m)};
    bool any = false;
    for (const char* set : {"validation", "test"}) {
      const SetResult* s = find_result(r, m, set, event);
      any = any || (s && !s->mask_mass.empty());
      row.push_back(s && !s->mask_mass.empty() ? format_mean_sd(mean_sd(s->mask_mass), 1) : "–");
    }
    if (any) rows.push_back(row);
  }
  if (rows.empty()) return;
  doc.paragraph(fmt::format("Horizon steps (of {}) that read ground: those whose masks, averaged over the samples, hold at "
                            "least half their mass on feature cells whose receptive field lies wholly below the horizon; "
                            "mean ± σ over seeds.",
                            c.model.horizon));
  doc.table({"model", "validation", "test"}, rows);
}

// the same layout on the changed steps only: where the constant-class oracle scores 0 by construction
void changed_table(ReportDocument& doc, const TcvaConfig& c, const Results& r, const std::string& event) {
  const auto& models = c.experiment.models;
  std::vector<std::string> header{"set"};
  for (const auto& m : models) header.push_back(model_label(m));
  for (const char* b : {"majority class", "constant class (oracle)", "scenery only"}) header.push_back(b);
  std::vector<std::vector<std::string>> rows;
  for (const char* set : kSets) {
    const SetResult* first = find_result(r, models.front(), set, event);
    if (!first || first->changed.empty()) continue;
    std::vector<std::string> row{set};
    std::vector<MeanSd> stats;
    for (const auto& m : models) {
      const SetResult* s = find_result(r, m, set, event);
      stats.push_back(s && s->changed.count("model") ? mean_sd_defined(s->changed.at("model")) : MeanSd{});
    }
    for (auto& cell : model_cells(stats)) row.push_back(cell);
    for (const char* rule : {"baseline_majority", "baseline_constant_class", "baseline_scenery_only"})
      row.push_back(first->changed.count(rule) ? percent(mean_sd_defined(first->changed.at(rule))) : "–");
    rows.push_back(row);
  }
  if (rows.empty()) return;
  doc.paragraph("Accuracy on the **changed steps** only: the (sample, step) pairs whose label differs from the class under "
                "the vehicle at t, mean ± σ over seeds. The constant-class rule is an oracle (it reads the label under the "
                "vehicle, which no model is given) and scores 0 here by construction; a model scores here only by reading "
                "the terrain ahead. – where a set has no changed step (undefined, not 0).");
  doc.table(header, rows);
}


// the method against each other model and the oracle, seed by seed: every seed's
// models share its split and the test world's samples, so the differences pair
void paired_table(ReportDocument& doc, const TcvaConfig& c, const Results& r, const std::string& event) {
  const auto& models = c.experiment.models;
  const std::string method =
      std::find(models.begin(), models.end(), learn::method_type_name()) != models.end() ? learn::method_type_name() : models.back();
  const SetResult* m = find_result(r, method, "test", event);
  if (!m || m->accuracy.size() < 2) return;
  struct Against {
    std::string label;
    const std::vector<double>* all;
    const std::vector<double>* changed;
  };
  std::vector<Against> against;
  for (const auto& o : models)
    if (o != method)
      if (const SetResult* s = find_result(r, o, "test", event))
        against.push_back({model_label(o), &s->accuracy, s->changed.count("model") ? &s->changed.at("model") : nullptr});
  const auto oracle_changed = m->changed.find("baseline_constant_class");
  against.push_back({"constant class (oracle)", &m->constant, oracle_changed != m->changed.end() ? &oracle_changed->second : nullptr});
  const std::vector<double>* method_changed = m->changed.count("model") ? &m->changed.at("model") : nullptr;
  // a - b per seed in points, leaving out seeds where either is undefined
  auto cell = [&](const std::vector<double>* a, const std::vector<double>* b, std::uint64_t seed) -> std::string {
    if (!a || !b || a->size() != b->size()) return "–";
    std::vector<double> d;
    for (std::size_t k = 0; k < a->size(); ++k)
      if (!std::isnan((*a)[k]) && !std::isnan((*b)[k])) d.push_back(100 * ((*a)[k] - (*b)[k]));
    return format_interval(paired_bootstrap(d, seed));
  };
  std::vector<std::vector<std::string>> rows;
  std::uint64_t seed = 1;
  for (const auto& a : against) {
    rows.push_back({model_label(method) + " − " + a.label, cell(&m->accuracy, a.all, seed), cell(method_changed, a.changed, seed + 1)});
    seed += 2;
  }
  doc.paragraph(fmt::format(
      "Paired differences on the test world, in points: {} minus each other model and the oracle, seed by seed (each seed's "
      "models share its split and the test samples), the mean over {} seeds with its 95 % percentile bootstrap interval over "
      "seeds (10,000 resamples); a difference is claimed only where the interval excludes 0.",
      model_label(method), m->accuracy.size()));
  doc.table({"difference", "all steps", "changed steps"}, rows);
}

// a matched ablation beside its base run (experiment.compare_with), seed by seed
// over the seeds both finished: the base's method minus each model of this run,
// and each model of this run minus the same type in the base (what the variant
// changes). Both read the results.json layout, so the base is read as written.
void comparison_table(ReportDocument& doc, const TcvaConfig& c, const RunFolder& rf, const nlohmann::json& here,
                      const std::string& event) {
  const std::string& base_name = c.experiment.compare_with;
  if (base_name.empty() || !here.contains("models")) return;
  const fs::path base_file = rf.dir.parent_path() / base_name / "results.json";
  doc.heading(3, "Matched comparison with " + base_name);
  if (!fs::exists(base_file)) {
    doc.paragraph(fmt::format("`{}` is not there yet: run `{}` (and its report) first, then `tcva report` on this run.",
                              base_file.string(), base_name));
    return;
  }
  nlohmann::json base;
  try {
    base = nlohmann::json::parse(files::read(base_file.string()));
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("{}: not a results.json this tcva writes ({})", base_file.string(), e.what()));
  }
  // one model's per-seed test accuracy in % (all steps, changed steps) by seed; NaN where undefined
  struct PerSeed {
    std::map<std::uint64_t, double> all, changed;
  };
  auto per_seed = [&](const nlohmann::json& j, const std::string& type) -> std::optional<PerSeed> {
    const nlohmann::json* e = nullptr;
    if (j.contains("models") && j["models"].contains(type) && j["models"][type].contains("test") &&
        j["models"][type]["test"].contains(event))
      e = &j["models"][type]["test"][event];
    if (!e || !j.contains("seeds")) return std::nullopt;
    PerSeed p;
    const auto seeds = j["seeds"].get<std::vector<std::uint64_t>>();
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      p.all[seeds[k]] = 100 * (*e)["accuracy"].at(k).get<double>();
      if (e->contains("terrain_change")) p.changed[seeds[k]] = 100 * value_or_nan((*e)["terrain_change"]["changed_accuracy"].at(k));
    }
    return p;
  };
  std::uint64_t resample_seed = 101;
  auto cell = [&](const std::map<std::uint64_t, double>& a, const std::map<std::uint64_t, double>& b, std::size_t* n) {
    const PairedInterval p = paired_by_seed(a, b, resample_seed++);
    if (n) *n = std::max(*n, p.n);
    return format_interval(p);
  };
  const std::string method = learn::method_type_name();
  const auto base_method = per_seed(base, method);
  std::vector<std::vector<std::string>> rows;
  std::size_t n = 0;
  for (const auto& type : c.experiment.models) {
    const auto mine = per_seed(here, type);
    if (!mine) continue;
    const std::string label = model_label(type) + " (this run)";
    if (base_method)
      rows.push_back({model_label(method) + " (" + base_name + ") − " + label, cell(base_method->all, mine->all, &n),
                      cell(base_method->changed, mine->changed, nullptr)});
    // the same type in the base (the paper-faithful method's row is the one above, negated)
    if (const auto same = per_seed(base, type); same && (type != method || !base_method))
      rows.push_back({label + " − " + model_label(type) + " (" + base_name + ")", cell(mine->all, same->all, &n),
                      cell(mine->changed, same->changed, nullptr)});
  }
  if (rows.empty()) {
    doc.paragraph(fmt::format("`{}` has no test-world {} results for these models.", base_file.string(), event));
    return;
  }
  doc.paragraph(fmt::format(
      "This run beside `{}` on the same worlds and data: paired differences on the test world in points, seed by seed over "
      "the seeds both runs finished (up to {}; a seed's models share its split and the test samples), the mean with its 95 % "
      "percentile bootstrap interval over seeds (10,000 resamples). Where the base's trajectory attention beats a row, the "
      "row's change does not explain its gain; a difference is claimed only where the interval excludes 0.",
      base_name, n));
  doc.table({"difference", "all steps", "changed steps"}, rows);
}

// accuracy against the distance along the driven path to the next section boundary
Panel boundary_panel(const TcvaConfig& c, const Results& r, const std::string& set, const std::string& event) {
  Panel p{fmt::format("{} accuracy by distance to the next boundary ({})", event, set), "distance along the path to the boundary [m]",
          "accuracy [%]", {}, 0, 100};
  const SetResult* any = nullptr;
  auto series = [&](const std::string& label, const std::vector<std::vector<double>>& per_seed, const std::vector<std::array<double, 2>>& bins,
                    bool dashed) {
    Series se{label, {}, {}, {}, dashed};
    for (std::size_t b = 0; b < bins.size(); ++b) {
      if (bins[b][0] < 0 || bins[b][1] < 0) continue;  // no change within the horizon, or the open-ended last bin
      std::vector<double> v;
      for (const auto& seed : per_seed)
        if (b < seed.size() && !std::isnan(seed[b])) v.push_back(100 * seed[b]);
      if (v.empty()) continue;
      se.x.push_back(0.5 * (bins[b][0] + bins[b][1]));
      se.mean.push_back(mean_sd(v).mean);
      se.sd.push_back(dashed ? 0.0 : mean_sd(v).sd);
    }
    if (dashed) se.sd.clear();
    if (!se.x.empty()) p.series.push_back(se);
  };
  for (const auto& type : c.experiment.models) {
    const SetResult* s = find_result(r, type, set, event);
    if (!s || !s->by_distance.count("model")) continue;
    any = s;
    series(model_label(type), s->by_distance.at("model"), s->bins, false);
  }
  if (any)
    for (const auto& [rule, label] : std::vector<std::pair<std::string, std::string>>{
             {"baseline_majority", "majority class"}, {"baseline_constant_class", "constant class (oracle)"},
             {"baseline_scenery_only", "scenery only"}})
      if (any->by_distance.count(rule)) series(label, any->by_distance.at(rule), any->bins, true);
  return p;
}

Panel per_epoch_panel(const TcvaConfig& c, const Results& r, const RunFolder& rf, const std::string& set, const std::string& event) {
  // train.test_samples: the per-epoch test pass read a fixed subsample, say so
  const std::string on = set == "test" && c.train.test_samples > 0 ? fmt::format("test, {} samples", c.train.test_samples) : set;
  Panel p{fmt::format("{} accuracy per epoch ({})", event, on), "epoch", "accuracy [%]", {}, 0, 100};
  p.xtics = std::max(1.0, std::ceil(c.train.epochs / 10.0));  // whole epochs
  for (const auto& type : c.experiment.models) {
    std::vector<std::vector<double>> by_epoch;  // [epoch] -> values over seeds
    for (auto seed : r.seeds)
      for (const auto& row : csv_column(rf.model(type, seed) / "metrics.csv", fmt::format("{}_{}_accuracy", set, event))) {
        const auto e = static_cast<std::size_t>(row[0]);
        if (by_epoch.size() < e) by_epoch.resize(e);
        by_epoch[e - 1].push_back(100 * row[1]);
      }
    Series s{model_label(type), {}, {}, {}, false};
    for (std::size_t e = 0; e < by_epoch.size(); ++e) {
      if (by_epoch[e].empty()) continue;
      const MeanSd m = mean_sd(by_epoch[e]);
      s.x.push_back(static_cast<double>(e + 1));
      s.mean.push_back(m.mean);
      s.sd.push_back(m.sd);
    }
    if (!s.x.empty()) p.series.push_back(s);
  }
  return p;
}

Panel per_step_panel(const TcvaConfig& c, const Results& r, const std::string& set, const std::string& event) {
  Panel p{fmt::format("{} accuracy per horizon step ({})", event, set), "horizon step", "accuracy [%]", {}, 0, 100};
  p.xtics = std::max(1.0, std::ceil(c.model.horizon / 12.0));  // whole steps
  const SetResult* any = nullptr;
  for (const auto& type : c.experiment.models) {
    const SetResult* found = find_result(r, type, set, event);
    if (!found) continue;
    const SetResult& s = *found;
    any = &s;
    Series se{model_label(type), {}, {}, {}, false};
    for (std::size_t t = 0; t < s.per_step.front().size(); ++t) {
      std::vector<double> v;
      for (const auto& seed : s.per_step) v.push_back(100 * seed[t]);
      se.x.push_back(static_cast<double>(t + 1));
      se.mean.push_back(mean_sd(v).mean);
      se.sd.push_back(mean_sd(v).sd);
    }
    p.series.push_back(se);
  }
  if (any) {
    Series major{"majority class", {}, {}, {}, true};
    for (std::size_t t = 0; t < any->per_step.front().size(); ++t) {
      major.x.push_back(static_cast<double>(t + 1));
      major.mean.push_back(100 * mean_sd(any->majority).mean);
    }
    p.series.push_back(major);
  }
  return p;
}

// the panels that have a curve, drawn into plots/<stem>.{svg,png} and shown
// with the caption (nothing when none has)
void figure(ReportDocument& doc, const RunFolder& rf, std::vector<Panel> panels, const std::string& stem, const std::string& caption) {
  panels.erase(std::remove_if(panels.begin(), panels.end(), [](const Panel& p) { return p.series.empty(); }), panels.end());
  if (panels.empty()) return;
  plot(panels, (rf.plots() / stem).string());
  doc.image("plots/" + stem + ".svg", caption);
}

// the worlds, and which served which purpose (trains, tests, driven, unused)
void worlds_section(ReportDocument& doc, const TcvaConfig& c, const RunFolder& rf) {
  doc.heading(2, "Worlds");
  std::vector<std::vector<std::string>> world_rows;
  const auto& ex = c.experiment;
  const bool trains = !ex.models.empty() && ex.models_from.empty();
  for (const auto& w : c.worlds) {
    const bool collected = trains && (c.collect.worlds.empty() || std::find(c.collect.worlds.begin(), c.collect.worlds.end(), w.name) != c.collect.worlds.end());
    const bool driven = std::find(ex.drive_worlds.begin(), ex.drive_worlds.end(), w.name) != ex.drive_worlds.end();
    std::string role = collected ? "collected, not used for training" : driven ? "" : "not used";
    if (trains && w.name == c.train.world) role = fmt::format("trains: {:.0f}/{:.0f} train/validation split, reshuffled per seed",
                                                              100 * (1 - c.train.validation_fraction), 100 * c.train.validation_fraction);
    else if (trains && w.name == c.train.test_world) role = "tests generalisation only (never used to choose a model or an epoch)";
    if (driven) role += std::string(role.empty() ? "driven" : "; driven") + (trains && w.name != c.train.world ? " (a test world)" : "");
    std::string how = w.from.empty() ? fmt::format("generated ({})", w.generate ? schema::name_of(w.generate->generator) : std::string("?"))
                                     : (w.swap_classes.empty() ? "reseeded from " : "classes swapped from ") + w.from;
    if (w.palette) how += ", its own colours and tree species";
    world_rows.push_back({w.name, how, role});
  }
  doc.table({"world", "how", "purpose"}, world_rows);
  for (const auto& w : c.worlds)
    if (fs::exists(rf.worlds() / w.name / "preview.png"))
      doc.image("worlds/" + w.name + "/preview.png", "world " + w.name + ": classes, trees, rocks, scenery, spawn region");
}

// what each collected dataset holds (tcva dataset inspect), with its contact sheet
void datasets_section(ReportDocument& doc, const TcvaConfig& c, const RunFolder& rf) {
  const auto& ex = c.experiment;
  const bool trains = !ex.models.empty() && ex.models_from.empty();
  if (trains) doc.heading(2, "Datasets");
  for (const auto& w : c.worlds) {
    const fs::path j = rf.data(w.name) / "inspect.json";
    if (!fs::exists(j)) continue;
    doc.heading(3, w.name);
    // an inspect.json of another tcva version (a committed run's) names itself instead of escaping as a bug
    try {
      doc.preformatted(inspect_summary(nlohmann::json::parse(files::read(j.string()))));
    } catch (const nlohmann::json::exception& e) {
      throw Error(fmt::format("{}: not the inspect summary this tcva writes ({}); rerun its inspect job", j.string(), e.what()));
    }
    if (fs::exists(rf.data(w.name) / "contact_sheet.png"))
      doc.image("data/" + w.name + "/contact_sheet.png", "frames of " + w.name + ", spread evenly over the dataset");
  }
}

// an event's table heading: the run's own seeds and epochs, and the paper's caption for its rows
std::string event_heading(const TcvaConfig& c, const Results& r, const std::string& event, const PaperTable* paper) {
  std::string h = fmt::format("{} — this run: {} seed{}, {} epoch{}", event, r.seeds.size(), r.seeds.size() == 1 ? "" : "s", c.train.epochs,
                              c.train.epochs == 1 ? "" : "s");
  if (paper && paper->event == event) h += "; the paper's rows: " + paper->caption;
  return h;
}

// a run whose every model was still improving at its last epoch says so beside the table
void scale_caveat(ReportDocument& doc, const TcvaConfig& c, const Results& r, bool paper_rows) {
  bool all_last = !r.best_epoch.empty();
  for (const auto& [type, epochs] : r.best_epoch)
    for (int e : epochs) all_last = all_last && e == c.train.epochs;
  if (!all_last) return;
  doc.paragraph(fmt::format("**Under-trained**: every model's best validation epoch is its last of {} (still improving){}.", c.train.epochs,
                            paper_rows ? ", so these numbers are not comparable with the paper's rows, which come from fully trained models"
                                       : ""));
}

// table I and its figures per event (in the report), and the headline tables
// (table I, the changed steps, the paired differences) of a prediction experiment
void accuracy_sections(ReportDocument& doc, ReportDocument& headline, const TcvaConfig& c, const RunFolder& rf,
                       const Results& r, const nlohmann::json& results) {
  const PaperTable* paper = c.experiment.paper == Paper::none ? nullptr : paper_table(schema::name_of(c.experiment.paper));
  for (const auto& event : r.events) {
    // the run's own scale in the heading; the paper's caption names only its rows
    const std::string heading = event_heading(c, r, event, paper);
    doc.heading(3, heading);
    accuracy_table(doc, c, r, event);
    scale_caveat(doc, c, r, paper && paper->event == event);
    // a prediction experiment's headline is table I (a closed-loop one's is its drive table)
    if (c.experiment.drive_worlds.empty()) {
      headline.heading(3, heading);
      accuracy_table(headline, c, r, event);
      scale_caveat(headline, c, r, paper && paper->event == event);
      changed_table(headline, c, r, event);
      paired_table(headline, c, r, event);
      comparison_table(headline, c, rf, results, event);
    }
    const bool has_test = !c.train.test_world.empty();
    // validation beside the test world, where there is one
    auto sets = [&](auto panel) {
      std::vector<Panel> v{panel("validation")};
      if (has_test) v.push_back(panel("test"));
      return v;
    };
    figure(doc, rf, sets([&](const char* set) { return per_epoch_panel(c, r, rf, set, event); }), event + "_accuracy_per_epoch",
           "accuracy per training epoch, mean ± σ over seeds (band): validation cannot reveal a model that learned the scenery, the test world can");
    figure(doc, rf, sets([&](const char* set) { return per_step_panel(c, r, set, event); }), event + "_accuracy_per_step",
           "accuracy per horizon step at the best-validation epoch, mean ± σ over seeds");
    changed_table(doc, c, r, event);
    paired_table(doc, c, r, event);
    comparison_table(doc, c, rf, results, event);
    figure(doc, rf, sets([&](const char* set) { return boundary_panel(c, r, set, event); }), event + "_accuracy_by_boundary_distance",
           "accuracy over the horizon against the distance along the driven path from the vehicle to the first "
           "position on other terrain (2 m bins; samples without a change within the horizon are left out), "
           "mean ± σ over seeds; the rules dashed");
    reading_table(doc, c, r, event);
  }
}

// every model's best epoch and accuracy, seed by seed
void per_seed_section(ReportDocument& doc, const TcvaConfig& c, const Results& r) {
  std::vector<std::vector<std::string>> seed_rows;
  for (const auto& type : c.experiment.models)
    for (std::size_t k = 0; k < r.seeds.size(); ++k) {
      const int trained = r.epochs_trained.at(type)[k];
      std::vector<std::string> row{model_label(type), std::to_string(r.seeds[k]), std::to_string(r.best_epoch.at(type)[k]),
                                   trained < c.train.epochs ? fmt::format("{} (stopped: {} without a better validation loss)", trained,
                                                                          c.train.patience)
                                                            : std::to_string(trained)};
      for (const char* set : {"validation", "test"})
        for (const auto& event : r.events) {
          const auto& m = r.sets.at(type);
          row.push_back(m.count(set) && m.at(set).count(event) ? fmt::format("{:.1f}", 100 * m.at(set).at(event).accuracy[k]) : "–");
        }
      seed_rows.push_back(row);
    }
  std::vector<std::string> header{"model", "seed", "best epoch", fmt::format("epochs trained (of {})", c.train.epochs)};
  for (const char* set : {"validation", "test"})
    for (const auto& event : r.events) header.push_back(std::string(set) + " " + event);
  doc.heading(3, "Per seed");
  doc.table(header, seed_rows);

}

// fig. 5: every model's masks on the same images
void attention_section(ReportDocument& doc, const TcvaConfig& c, const RunFolder& rf) {
  doc.heading(2, "Attention (fig. 5)");
  doc.paragraph("The same images for every model (seed " + std::to_string(c.experiment.seeds.front()) +
                "): the true future trajectory (white), the masks summed over the horizon (red) and trajectory "
                "attention's predicted ground points (yellow). No-attention has no mask.");
  for (const char* set : {"validation", "test"})
    if (fs::exists(rf.overlays() / (std::string(set) + ".png")))
      doc.image("overlays/" + std::string(set) + ".png", std::string(set) + " images, models side by side");
}

// seconds of work per kind of stage (timing.json), as table rows with the total
std::vector<std::vector<std::string>> time_rows(const RunFolder& rf) {
  std::vector<std::vector<std::string>> rows;
  if (fs::exists(rf.dir / "timing.json")) {
    std::map<std::string, double> by_stage;
    double total = 0;
    const nlohmann::json timing = nlohmann::json::parse(files::read((rf.dir / "timing.json").string()));
    for (auto& [stage, s] : timing.items()) {
      // a kind of stage: train, evaluate, drive, tune, ...; the sweep's and the tuned drives apart
      std::string kind = stage.substr(0, stage.find('_'));
      if (stage.find("_frac") != std::string::npos) kind += " (fig. 6 sweep)";
      if (stage.size() > 6 && stage.compare(stage.size() - 6, 6, "_tuned") == 0) kind += " (tuned CEM)";
      by_stage[kind] += s.get<double>();
      total += s.get<double>();
    }
    for (const auto& [stage, s] : by_stage) rows.push_back({stage, fmt::format("{:.0f}", s), fmt::format("{:.1f}", s / 60)});
    rows.push_back({"**total**", fmt::format("**{:.0f}**", total), fmt::format("**{:.1f}**", total / 60)});
  }
  return rows;
}

}  // namespace

void write_experiment_report(const LoadedConfig& lc, const RunFolder& rf) {
  const TcvaConfig& c = lc.config;
  // the report opens with its result: the title, then the headline tables (the summary), then every section
  ReportDocument top, doc;
  top.heading(1, c.name);
  top.paragraph(fmt::format("Config `{}`, tcva {} (commit `{}`); resolved config in `config.yaml`, provenance in "
                            "`provenance.yaml`.",
                            lc.file, build::version(), build::git_commit()));
  if (!c.experiment.about.empty()) top.paragraph(c.experiment.about);
  worlds_section(doc, c, rf);
  datasets_section(doc, c, rf);

  // headline.md: the headline tables and the wall time alone, for the experiment page and the README (scripts/readme_table.py pastes it)
  ReportDocument headline;
  const Results r = c.experiment.models.empty() ? Results{} : gather(c, rf);
  nlohmann::json results = r.seeds.empty() ? nlohmann::json::object() : results_json(c, r);
  if (!r.seeds.empty()) {
    fs::create_directories(rf.plots());
    doc.heading(2, fmt::format("Predictive accuracy ({} seed{}, {} epoch{}, horizon {})", r.seeds.size(),
                               r.seeds.size() == 1 ? "" : "s", c.train.epochs, c.train.epochs == 1 ? "" : "s", c.model.horizon));
    if (r.seeds.size() < c.experiment.seeds.size())
      doc.paragraph(fmt::format("**Partial**: {} of the {} configured seeds have finished for every model; the numbers below are "
                                "over those seeds only.",
                                r.seeds.size(), c.experiment.seeds.size()));
    doc.paragraph(
        "Accuracy of each discrete event, averaged over the horizon's steps and the samples, at each seed's "
        "best-validation epoch (chosen on validation only), as mean ± σ over seeds, σ the sample standard deviation. "
        "train and validation are the two parts of the training world's data; test is the test world. Baselines on the "
        "same samples: the training split's majority class; the constant class (the class under the vehicle now, "
        "for the whole horizon: an oracle, since it reads the label under the vehicle, which no model is given); the scenery-only rule (the class the nearest scenery announces now). Best model per row in bold.");
    accuracy_sections(doc, headline, c, rf, r, results);
    rare_event_tables(doc, c, r);
    for (const auto& event : r.binary_events) {
      std::vector<Panel> panels{calibration_panel(c, r, "validation", event)};
      if (!c.train.test_world.empty()) panels.push_back(calibration_panel(c, r, "test", event));
      figure(doc, rf, panels, event + "_calibration",
             "reliability diagram: the observed rate of " + event + " in each 0.1 bin of predicted probability, pooled over "
             "seeds (bins without steps left out); on the dashed diagonal a predicted probability means what it says");
    }
    per_seed_section(doc, c, r);
    attention_section(doc, c, rf);
  }

  // table II, the tuning, fig. 6
  // a world with a goal is driven to the goal (table III), any other for the off-road return (table II)
  const bool hill = goal_worlds(c, rf);
  const ExperimentPlan run_plan = plan_experiment(c, rf);
  if (nlohmann::json d = hill ? hill_section(doc, c, run_plan, rf) : drive_section(doc, c, run_plan, rf); !d.is_null()) results["drive"] = d;
  if (nlohmann::json t = tune_section(doc, c, run_plan, rf); !t.is_null()) results["tune"] = t;
  if (nlohmann::json s = sweep_section(doc, c, rf); !s.is_null()) results["sweep"] = s;
  if (!results.empty()) files::write_atomic((rf.dir / "results.json").string(), results.dump(2) + "\n");

  // where the time went
  doc.heading(2, "Machine and wall time");
  const std::vector<std::vector<std::string>> times = time_rows(rf);
  const std::string time_note = machine_summary() + ". Seconds of work per stage, summed over the runs that did it (a resumed run "
                                "adds its part; a skipped stage adds nothing).";
  doc.paragraph(time_note);
  doc.table({"stage", "seconds", "minutes"}, times);

  if (results.contains("drive") || (!r.seeds.empty() && c.experiment.drive_worlds.empty())) {
    if (results.contains("drive")) {
      if (hill) hill_tables(headline, c, run_plan, rf);
      else drive_tables(headline, c, run_plan, rf);
    }
    top.heading(2, "Summary");
    top.paragraph("The headline tables (the experiment page's); the sections below give every table and figure, with the "
                  "worlds, the data and the wall time.");
    top.append(headline);
    headline.paragraph(time_note);
    headline.table({"stage", "seconds", "minutes"}, times);
    files::write_atomic((rf.dir / "headline.md").string(), headline.markdown());
  }

  top.append(doc);
  files::write_atomic((rf.dir / "report.md").string(), top.markdown());
  files::write_atomic((rf.dir / "report.html").string(), top.html(rf.dir.string(), c.name));
  spdlog::info("report: {} and report.html", (rf.dir / "report.md").string());
}

}  // namespace tcva::pipelines
