#include "tcva/pipelines/report/drive_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "tcva/base/error.h"
#include "tcva/base/files.h"
#include "tcva/base/statistics.h"
#include "tcva/pipelines/drivers.h"
#include "tcva/pipelines/loop/csv.h"
#include "tcva/pipelines/loop/drive.h"
#include "tcva/pipelines/report/document.h"
#include "tcva/pipelines/report/paper_figures.h"
#include "tcva/pipelines/report/plot.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {

namespace {

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(files::read(p.string())); }

// a column of table II: a model type, one driver per training seed of
// experiment.drive_seeds, or a reference policy, one driver for every seed
struct Column {
  std::string label;
  std::vector<Driver> drivers;
  bool model = false;
  // the driver that pairs with seed k's models
  const Driver& at(std::size_t k) const { return drivers[model ? k : 0]; }
};

std::vector<Column> columns(const ExperimentPlan& run_plan, const std::vector<std::uint64_t>& seeds) {
  std::vector<Column> out;
  const std::vector<Driver> first = run_plan.models(seeds.front(), 1.0, DriveLock::policy);
  for (std::size_t k = 0; k < first.size(); ++k) {
    Column col{first[k].label, {}, true};
    for (auto seed : seeds) col.drivers.push_back(run_plan.models(seed, 1.0, DriveLock::policy).at(k));
    out.push_back(col);
  }
  for (const auto& r : run_plan.references()) out.push_back({r.label, {r}, false});
  return out;
}

// the columns' drivers of the first training seed, in table II's order (the maps and frame strips show them)
std::vector<Driver> first_seed(const std::vector<Column>& cols) {
  std::vector<Driver> d;
  for (const auto& c : cols) d.push_back(c.drivers.front());
  return d;
}

// every driver of the columns
std::vector<Driver> everyone(const std::vector<Column>& cols) {
  std::vector<Driver> d;
  for (const auto& c : cols) d.insert(d.end(), c.drivers.begin(), c.drivers.end());
  return d;
}

std::string mean_pm(const nlohmann::json& stat, int digits = 1) {
  return format_mean_sd({stat.at("mean").get<double>(), stat.at("std").get<double>(), stat.at("n").get<std::size_t>()}, digits);
}

std::string drive_key(const Driver& d, bool tuned) { return d.who + (tuned ? "_tuned" : ""); }

// every finished drive stage's summary.json, read once: [world][who, or who_tuned]
nlohmann::json read_summaries(const TcvaConfig& c, const RunFolder& rf, const std::vector<Driver>& who) {
  nlohmann::json all;
  for (const auto& world : c.experiment.drive_worlds)
    for (bool tuned : {false, true})
      for (const auto& d : who) {
        if (tuned && !d.model) continue;  // references have nothing to tune
        const fs::path f = rf.drive(world, d.who, tuned) / "summary.json";
        if (fs::exists(f)) all[world][drive_key(d, tuned)] = read_json(f);
      }
  return all;
}

// the summary of one drive (null when it has not run)
nlohmann::json summary(const nlohmann::json& all, const std::string& world, const Driver& d, bool tuned) {
  const std::string key = drive_key(d, tuned);
  return all.contains(world) && all[world].contains(key) ? all[world][key] : nlohmann::json();
}

// return per episode seed from a drive's episodes.csv (empty when it has not run)
std::map<std::uint64_t, double> returns_by_seed(const fs::path& csv) {
  std::map<std::uint64_t, double> out;
  if (!fs::exists(csv)) return out;
  const CsvTable t = read_csv_table(csv.string());
  const int seed = t.column("seed"), ret = t.column("offroad_return");
  if (seed < 0 || ret < 0) throw Error(csv.string() + " has no seed or offroad_return column");
  for (const auto& cells : t.rows) out[std::stoull(cells.at(seed))] = std::stod(cells.at(ret));
  return out;
}

// the starts are shared, so policies compare episode by episode: a minus b per
// start and training seed (a reference's episodes pair with every seed's), the
// mean with its 95 % bootstrap interval over seeds and starts
// (seed_start_bootstrap); "–" with fewer than 2 shared starts
PairedInterval paired(const RunFolder& rf, const std::string& world, const Column& a, const Column& b, std::size_t seeds,
                      bool tuned = false) {
  std::vector<std::map<std::uint64_t, double>> ra, rb;
  for (std::size_t k = 0; k < seeds; ++k) {
    ra.push_back(returns_by_seed(rf.drive(world, a.at(k).who, tuned && a.model) / "episodes.csv"));
    rb.push_back(returns_by_seed(rf.drive(world, b.at(k).who, tuned && b.model) / "episodes.csv"));
  }
  // the starts every seed's pair has
  std::vector<std::uint64_t> starts;
  for (const auto& [start, v] : ra.front()) {
    bool all = true;
    for (std::size_t k = 0; k < seeds; ++k) all = all && ra[k].count(start) && rb[k].count(start);
    if (all) starts.push_back(start);
  }
  std::vector<std::vector<double>> d(seeds);
  for (std::size_t k = 0; k < seeds; ++k)
    for (auto start : starts) d[k].push_back(ra[k].at(start) - rb[k].at(start));
  return seed_start_bootstrap(d, 0xd21e);
}

// a table II cell: one seed's mean ± σ over episodes, or several seeds' mean of
// their episode means ± σ over seeds; NaN mean when nothing has been driven
struct Cell {
  double mean = std::nan("");
  std::string text = "–";
};
Cell table_cell(const nlohmann::json& all, const std::string& world, const Column& col, std::size_t seeds, bool tuned, const char* key) {
  std::vector<double> means;
  nlohmann::json one;
  const std::size_t n = col.model ? seeds : 1;
  for (std::size_t k = 0; k < n; ++k) {
    const nlohmann::json s = summary(all, world, col.at(k), tuned);
    if (s.is_null()) continue;
    means.push_back(s.at(key).at("mean").get<double>());
    one = s;
  }
  Cell c;
  if (means.empty()) return c;
  const std::string partial = seeds_driven_note(means.size(), n);
  // one seed driven: its mean ± σ over episodes
  if (means.size() == 1) return {means.front(), mean_pm(one.at(key)) + partial};
  const MeanSd m = mean_sd(means);
  c.mean = m.mean;
  c.text = format_mean_sd(m, 1) + partial;
  return c;
}

}  // namespace

std::string seeds_driven_note(std::size_t driven, std::size_t configured) {
  if (driven >= configured) return "";
  return fmt::format(" ({} of {} seeds{})", driven, configured, driven == 1 ? "; ± over its episodes" : "");
}

void drive_tables(ReportDocument& doc, const TcvaConfig& c, const ExperimentPlan& run_plan, const RunFolder& rf) {
  const auto& ex = c.experiment;
  if (ex.drive_worlds.empty() || ex.drive_seeds.empty()) return;
  const std::vector<Column> cols = columns(run_plan, ex.drive_seeds);
  const std::size_t seeds = ex.drive_seeds.size();
  const nlohmann::json all = read_summaries(c, rf, everyone(cols));
  const PaperDriveTable* paper = ex.paper == Paper::none ? nullptr : paper_drive_table(schema::name_of(ex.paper));
  struct Metric {
    const char* key;
    const char* title;
  };
  const std::vector<Metric> metrics{
      {"offroad_return", "Episodic return (+3 smooth … +1 roughest per step driven before an ending event)"},
      {"percent_completed", "Percent of the episode completed before an ending event (a collision, leaving the world, "
                            "flipping or getting stuck)"},
      {"distance_driven", "Distance driven per episode [m] (the paper: ≈ 210 m in 30 s at ≈ 6.9 m/s)"}};
  for (const Metric& m : metrics) {
    doc.heading(3, m.title);
    std::vector<std::string> header{"world"};
    for (const auto& col : cols) header.push_back(col.label);
    std::vector<std::vector<std::string>> rows;
    for (const auto& world : ex.drive_worlds)
      for (bool tuned : {false, true}) {
        std::vector<std::string> row{world + (tuned ? ", tuned CEM" : "")};
        std::vector<Cell> cells;
        double best = -1e300;
        for (const auto& col : cols) {
          cells.push_back(tuned && !col.model ? Cell{std::nan(""), ""} : table_cell(all, world, col, seeds, tuned, m.key));
          if (!std::isnan(cells.back().mean)) best = std::max(best, cells.back().mean);
        }
        bool any = false;
        for (const Cell& cell : cells) {
          any = any || !std::isnan(cell.mean);
          // distance is context, not a score: no bold
          const bool bold = !std::isnan(cell.mean) && cell.mean == best && std::string(m.key) != "distance_driven";
          row.push_back(bold ? "**" + cell.text + "**" : cell.text);
        }
        if (any) rows.push_back(row);
        if (!tuned && paper && paper->cells.count(m.key) && paper->cells.at(m.key).count(world)) {
          std::vector<std::string> prow{world + ", paper (90 episodes)"};
          for (const auto& col : cols)
            prow.push_back(paper->cells.at(m.key).at(world).count(col.drivers.front().type) ? paper->cells.at(m.key).at(world).at(col.drivers.front().type) : "");
          rows.push_back(prow);
        }
      }
    doc.table(header, rows);
  }
  if (seeds > 1) {
    doc.paragraph(fmt::format("With {} training seeds, a model's cell is the mean over seeds of each seed's mean over its episodes, "
                              "± σ over the seeds; a reference policy's is ± σ over its episodes.", seeds));
    // every seed's own row
    doc.heading(3, "Return per training seed (default CEM)");
    std::vector<std::string> header{"world", "seed"};
    for (const auto& col : cols)
      if (col.model) header.push_back(col.label);
    std::vector<std::vector<std::string>> rows;
    for (const auto& world : ex.drive_worlds)
      for (std::size_t k = 0; k < seeds; ++k) {
        std::vector<std::string> row{world, std::to_string(ex.drive_seeds[k])};
        for (const auto& col : cols) {
          if (!col.model) continue;
          const nlohmann::json s = summary(all, world, col.at(k), false);
          row.push_back(s.is_null() ? "–" : mean_pm(s.at("offroad_return")) + ", " + mean_pm(s.at("percent_completed")) + " %");
        }
        rows.push_back(row);
      }
    doc.table(header, rows);
  }

  // paired by start (and seed): the differences the table's means hide in the spread between starts
  doc.heading(3, "Paired differences in return (same starts)");
  doc.paragraph(seeds > 1 ? fmt::format("Episode by episode on the same starts, a minus b, for each of the {} training seeds (a reference "
                                        "policy's episodes pair with every seed's): the mean over seeds and starts with its 95 % "
                                        "bootstrap interval, resampling the seeds and then the starts, so that it holds the "
                                        "seed-to-seed variation too. A difference is measured only where the interval excludes 0.",
                                        seeds)
                          : std::string("Episode by episode on the same starts, a minus b: the mean with its 95 % bootstrap interval "
                                        "over the starts (one training seed: the interval does not hold seed-to-seed variation). "
                                        "A difference is measured only where the interval excludes 0."));
  std::vector<std::pair<const Column*, const Column*>> pairs;
  std::vector<const Column*> models, references;
  for (const auto& col : cols) (col.model ? models : references).push_back(&col);
  for (std::size_t i = models.size(); i-- > 0;)
    for (std::size_t j = 0; j < i; ++j) pairs.push_back({models[i], models[j]});
  for (const Column* r : references)
    for (const Column* m : models) pairs.push_back({m, r});
  std::vector<std::string> pair_header{"a − b"};
  for (const auto& world : ex.drive_worlds) {
    pair_header.push_back(world);
    if (ex.tune) pair_header.push_back(world + ", tuned CEM");
  }
  std::vector<std::vector<std::string>> pair_rows;
  for (const auto& [a, b] : pairs) {
    std::vector<std::string> row{a->label + " − " + b->label};
    for (const auto& world : ex.drive_worlds) {
      row.push_back(format_interval(paired(rf, world, *a, *b, seeds)));
      if (ex.tune) row.push_back(format_interval(paired(rf, world, *a, *b, seeds, true)));
    }
    pair_rows.push_back(row);
  }
  doc.table(pair_header, pair_rows);
}

nlohmann::json drive_section(ReportDocument& doc, const TcvaConfig& c, const ExperimentPlan& run_plan, const RunFolder& rf) {
  const auto& ex = c.experiment;
  if (ex.drive_worlds.empty() || ex.drive_seeds.empty()) return nullptr;
  const std::vector<Column> cols = columns(run_plan, ex.drive_seeds);
  const std::vector<Driver> who = first_seed(cols);
  // everything that has been driven so far
  const nlohmann::json all = read_summaries(c, rf, everyone(cols));
  if (all.is_null()) return nullptr;

  const int episodes = static_cast<int>(episode_seeds(c.drive).size());
  const PaperDriveTable* paper = ex.paper == Paper::none ? nullptr : paper_drive_table(schema::name_of(ex.paper));
  doc.heading(2, fmt::format("Closed loop{} ({} episodes of {:g} s per world)", paper ? " — table II" : "", episodes, c.drive.seconds));
  // what the planner optimises, and whether tuning saw any of these episodes
  std::string reward;
  for (const auto& r : c.plan.rewards) reward += fmt::format("{}{}", reward.empty() ? "" : " + ", r.term == plan::RewardTermKind::offroad ? "eq. 11" : schema::name_of(r.term));
  const std::vector<std::uint64_t> drive_seeds = episode_seeds(c.drive);
  bool shared = false;
  for (auto k : c.tune.seeds) shared = shared || std::find(drive_seeds.begin(), drive_seeds.end(), k) != drive_seeds.end();
  doc.paragraph(fmt::format(
      "Every policy drives the same {} episodes per world: start poses and all randomness come from the episode seed "
      "alone, so each model and reference policy meets the same starts. Models of training seed{} {}. The planner is CEM "
      "with N = {} rollouts and {} iterations over {} (eq. 11: the predicted turbulence class weighted by no-collision, a "
      "collision counted as the worst class); *tuned* rows use the CEM parameters NLopt found on the `{}` world's "
      "episodes ({}). The reference policies: *random exploration* is the collection's policy, *straight ahead* holds "
      "the wheel straight at the same throttle. Mean ± σ over episodes (σ the sample standard deviation); best per row in bold.",
      episodes, ex.drive_seeds.size() > 1 ? "s" : "", [&] {
        std::string t;
        for (auto k : ex.drive_seeds) t += (t.empty() ? "" : ", ") + std::to_string(k);
        return t;
      }(), c.plan.cem.samples, c.plan.cem.iterations, reward, c.tune.world,
      shared ? "**some of them also drive here**" : "other episode seeds than these"));
  drive_tables(doc, c, run_plan, rf);

  // how the episodes ended, and what the planner cost
  doc.heading(3, "How the episodes ended; distance; planner time");
  std::vector<std::vector<std::string>> end_rows;
  for (const auto& world : ex.drive_worlds)
    for (bool tuned : {false, true})
      for (const auto& d : everyone(cols)) {
        const nlohmann::json s = summary(all, world, d, tuned);
        if (s.is_null()) continue;
        std::string ends;
        for (auto& [name, n] : s.at("ends").items()) ends += fmt::format("{}{} {}", ends.empty() ? "" : ", ", name, n.get<int>());
        const std::string label = d.model && ex.drive_seeds.size() > 1 ? fmt::format("{}, seed {}", d.label, d.seed) : d.label;
        end_rows.push_back({world + (tuned ? ", tuned" : ""), label, ends, mean_pm(s.at("distance_driven"), 0),
                            s.contains("plan_ms") ? mean_pm(s.at("plan_ms")) : ""});
      }
  doc.table({"world", "policy", "episodes ended by (collision: an obstacle; out_of_bounds: the world's border)", "distance [m]",
             "planner ms per step"},
            end_rows);

  // top-down maps and first-person frame strips (the paper's fig. 7)
  drive_pictures(doc, c, rf, who,
                 "Top-down, every episode of a policy on one world (default CEM): the start (dot), the path, and a red cross "
                 "where an event ended it. The class colours are the world preview's.");
  return all;
}

void drive_pictures(ReportDocument& doc, const TcvaConfig& c, const RunFolder& rf, const std::vector<Driver>& who,
                    const std::string& maps_text) {
  const auto& ex = c.experiment;
  doc.heading(3, "Maps of the episodes");
  doc.paragraph(maps_text);
  for (const auto& world : ex.drive_worlds)
    for (const auto& d : who) {
      const fs::path p = rf.drive(world, d.who) / "paths.png";
      if (fs::exists(p)) doc.image(fs::relative(p, rf.dir).string(), fmt::format("{} on the {} world", d.label, world));
    }
  if (std::none_of(who.begin(), who.end(), [](const Driver& d) { return d.model; })) return;  // strips are the models'
  doc.heading(3, "Frame strips (fig. 7)");
  doc.paragraph("The first episode of each model, a frame every " + std::to_string(c.drive.strip_every) +
                " control steps: the camera image with the best planned rollouts projected into it (green: the chosen one; "
                "yellow: the next best; trajectory attention's own predicted ground points when it has them) and, in red, "
                "the chosen rollout's attention mask summed over the horizon (the attention models).");
  for (const auto& world : ex.drive_worlds)
    for (const auto& d : who) {
      const fs::path p = rf.drive(world, d.who) / "frames_000.png";
      if (d.model && fs::exists(p)) doc.image(fs::relative(p, rf.dir).string(), fmt::format("{} on the {} world", d.label, world));
    }
}

nlohmann::json tune_section(ReportDocument& doc, const TcvaConfig& c, const ExperimentPlan& run_plan, const RunFolder& rf) {
  const auto& ex = c.experiment;
  if (!ex.tune || ex.drive_seeds.empty()) return nullptr;
  nlohmann::json out;
  std::vector<Series> series;
  std::vector<std::vector<std::string>> rows;
  for (const PlannedDrive& tuning : run_plan.drives) {
    if (!tuning.tune || std::find(ex.drive_seeds.begin(), ex.drive_seeds.end(), tuning.driver.seed) == ex.drive_seeds.end()) continue;
    const std::string who = tuning.driver.who, type = tuning.driver.type;
    const fs::path dir = tuning.out;
    if (!fs::exists(dir / "tune.json")) continue;
    const nlohmann::json t = read_json(dir / "tune.json");
    out[who] = t;
    // trace.csv: evaluation, the parameters..., value, ms_per_plan, objective
    const CsvTable trace = read_csv_table((dir / "trace.csv").string());
    const int evaluation = trace.column("evaluation"), objective = trace.column("objective");
    if (evaluation < 0 || objective < 0) throw Error((dir / "trace.csv").string() + " has no evaluation or objective column");
    const std::string label = model_label(type) + (ex.drive_seeds.size() > 1 ? fmt::format(", seed {}", tuning.driver.seed) : "");
    Series s{label, {}, {}, {}, false}, best{label + ", best so far", {}, {}, {}, true};
    for (const auto& cells : trace.rows) {
      const double x = std::stod(cells.at(evaluation)), y = std::stod(cells.at(objective));
      s.x.push_back(x);
      s.mean.push_back(y);
      best.x.push_back(x);
      best.mean.push_back(best.mean.empty() ? y : std::max(best.mean.back(), y));
    }
    series.push_back(s);
    series.push_back(best);
    std::string initial, chosen;
    for (std::size_t k = 0; k < c.tune.parameters.size(); ++k) {
      initial += fmt::format("{}{} {:.3g}", k ? ", " : "", c.tune.parameters[k].name, t["initial"]["parameters"][k].get<double>());
      chosen += fmt::format("{}{} {:.3g}", k ? ", " : "", c.tune.parameters[k].name, t["best"]["parameters"][k].get<double>());
    }
    rows.push_back({label, initial, fmt::format("{:.1f}", t["initial"]["objective"].get<double>()), chosen,
                    fmt::format("{:.1f}", t["best"]["objective"].get<double>()), std::to_string(t["evaluations"].get<int>())});
  }
  if (out.is_null()) return nullptr;
  doc.heading(2, "Tuning CEM (NLopt)");
  doc.paragraph(fmt::format(
      "{} over {} on the `{}` world only: each evaluation drives the same {} episodes of {:g} s (seeds {}, common random "
      "numbers) and scores them by their mean return (route percent on a world with a goal) less any planning-time "
      "penalty (`tune.budget_ms`). The first evaluation is NLopt's starting point: the configured CEM for BOBYQA and "
      "SBPLX when it lies inside the bounds, the centre of the box for DIRECT.",
      schema::name_of(c.tune.algorithm), [&] {
        std::string s;
        for (const auto& p : c.tune.parameters) s += fmt::format("{}{} ∈ [{:g}, {:g}]", s.empty() ? "" : ", ", p.name, p.lo, p.hi);
        return s;
      }(),
      c.tune.world, c.tune.seeds.size(), c.tune.seconds, [&] {
        std::string s;
        for (auto k : c.tune.seeds) s += (s.empty() ? "" : ", ") + std::to_string(k);
        return s;
      }()));
  doc.table({"model", "first evaluation", "its objective", "tuned", "tuned objective", "evaluations"}, rows);
  fs::create_directories(rf.plots());
  plot({Panel{"NLopt trace on the " + c.tune.world + " world", "evaluation", "objective (mean return of the tuning episodes)", series, 0, 0}},
       (rf.plots() / "tune_trace").string());
  doc.image("plots/tune_trace.svg", "tuning objective per evaluation (solid) and the best so far (dashed), per model");
  return out;
}

nlohmann::json sweep_section(ReportDocument& doc, const TcvaConfig& c, const RunFolder& rf) {
  const auto& ex = c.experiment;
  if (ex.fractions.empty() || ex.models.empty()) return nullptr;
  std::vector<double> fractions = ex.fractions;
  if (std::find(fractions.begin(), fractions.end(), 1.0) == fractions.end()) fractions.push_back(1.0);
  std::sort(fractions.begin(), fractions.end());
  // event -> set -> type -> fraction -> accuracies over seeds
  std::map<std::string, std::map<std::string, std::map<std::string, std::map<double, std::vector<double>>>>> acc;
  for (const auto& type : ex.models)
    for (double f : fractions)
      for (auto seed : ex.fraction_seeds)
        for (const char* set : {"validation", "test"}) {
          const fs::path e = rf.model(type, seed, f) / set / "evaluation.json";
          if (!fs::exists(e)) continue;
          const nlohmann::json evaluation = read_json(e);
          for (auto& [event, ej] : evaluation.at("events").items())
            if (ej.contains("accuracy")) acc[event][set][type][f].push_back(100 * ej["accuracy"].get<double>());
        }
  if (acc.empty()) return nullptr;
  nlohmann::json out;
  doc.heading(2, ex.paper == Paper::table_III ? "Data efficiency (fig. 9)" : "Data efficiency (fig. 6)");
  doc.paragraph(fmt::format(
      "Every model retrained on a share of the training split (the same split per seed; the smaller sets are subsets "
      "drawn with the seed), then scored on the validation split and the test world: accuracy averaged over the "
      "horizon, mean ± σ over training seeds {}. 100 % is the main run's model.",
      [&] {
        std::string s;
        for (auto k : ex.fraction_seeds) s += (s.empty() ? "" : ", ") + std::to_string(k);
        return s;
      }()));
  fs::create_directories(rf.plots());
  for (const auto& [event, sets] : acc) {
    std::vector<Panel> panels;
    for (const auto& [set, types] : sets) {
      Panel p{fmt::format("{} ({})", event, set), "training set [% of the train split]", "accuracy [%]", {}, 0, 100};
      for (const auto& type : ex.models) {
        if (!types.count(type)) continue;
        Series s{model_label(type), {}, {}, {}, false};
        for (const auto& [f, v] : types.at(type)) {
          const MeanSd m = mean_sd(v);
          s.x.push_back(100 * f);
          s.mean.push_back(m.mean);
          s.sd.push_back(m.sd);
          out[event][set][type][RunFolder::fraction_percent(f)] = v;
        }
        p.series.push_back(s);
      }
      panels.push_back(p);
    }
    // validation first, then test
    std::sort(panels.begin(), panels.end(), [](const Panel& a, const Panel& b) { return a.title.find("validation") != std::string::npos && b.title.find("validation") == std::string::npos; });
    plot(panels, (rf.plots() / (event + "_data_efficiency")).string());
    doc.image("plots/" + event + "_data_efficiency.svg", event + " accuracy versus training-set size, mean ± σ over seeds (band)");
  }
  return out;
}

}  // namespace tcva::pipelines
