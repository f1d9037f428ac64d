// the report's closed-loop section for worlds with a goal (the icy hill):
// table III, the lock-matters check, lock usage per terrain, the lock-rule and
// friction ablations, maps. Episodes are pooled over the worlds of a row;
// table III's cells average the training seeds' means (as table II's), the
// paired tables resample seeds and starts, and the other tables pool every
// seed's drives (DriverGroup).
#include "tcva/pipelines/report/hill_report.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "tcva/base/error.h"
#include "tcva/base/files.h"
#include "tcva/base/statistics.h"
#include "tcva/pipelines/drivers.h"
#include "tcva/pipelines/loop/csv.h"
#include "tcva/pipelines/loop/drive.h"
#include "tcva/pipelines/loop/worlds.h"
#include "tcva/pipelines/report/document.h"
#include "tcva/pipelines/report/drive_report.h"
#include "tcva/pipelines/report/paper_figures.h"
#include "tcva/pipelines/report/plot.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {

namespace {

// a row of the tables: a world group, at one share of the training data
struct Row {
  std::string name;
  std::vector<std::string> worlds;
};

std::vector<Row> rows_of(const TcvaConfig& c) {
  std::vector<Row> rows;
  for (const auto& g : c.experiment.world_groups) rows.push_back({g.name, g.worlds});
  if (rows.empty())
    for (const auto& w : c.experiment.drive_worlds) rows.push_back({w, {w}});
  return rows;
}


// the friction a world's config gives a terrain class
double configured_friction(const TcvaConfig& c, const std::string& world, const std::string& terrain) {
  for (const auto& cls : generator_settings(c, world).classes)
    if (cls.name == terrain) return cls.friction;
  throw Error("world '" + world + "' has no terrain class '" + terrain + "'");
}

std::string share_label(double share) { return fmt::format("{:g} %", 100 * share); }

// one driver over the training seeds of experiment.drive_seeds: a reference
// policy (one drive per world), or a model type at one share and lock rule,
// whose every seed's model drives the same starts
// what results.json names a driver's numbers pooled over the seeds: a
// reference's name, or <type>[_frac<p>][_lock_<rule>]
std::string pooled_key(const Driver& d) {
  if (!d.model) return d.who;
  return d.type + (d.share < 1.0 ? "_frac" + RunFolder::fraction_percent(d.share) : "") +
         (d.lock == DriveLock::policy ? "" : "_lock_" + schema::name_of(d.lock));
}

struct DriverGroup {
  Driver first;                   // the first seed's driver: the label, and the maps
  std::vector<std::string> whos;  // each seed's drive (a reference's one)
  std::string key() const { return pooled_key(first); }
};

// everyone who drives: the references, then the models per share and lock rule, labelled with them
std::vector<DriverGroup> all_drivers(const TcvaConfig& c, const ExperimentPlan& run_plan) {
  std::vector<DriverGroup> everyone;
  for (const Driver& r : run_plan.references()) everyone.push_back({r, {r.who}});
  for (const Driver& d : run_plan.models(c.experiment.drive_seeds.front())) {
    DriverGroup g{d, {}};
    for (auto seed : c.experiment.drive_seeds) g.whos.push_back(driver_name(d.type, seed, d.share, d.lock));
    everyone.push_back(g);
  }
  return everyone;
}

// what a table that pools every seed's drives says about it ("" with one seed)
std::string seeds_pooled(const TcvaConfig& c) {
  const auto& seeds = c.experiment.drive_seeds;
  if (seeds.size() < 2) return "";
  return fmt::format(" A model's row pools the drives of its {} training seeds ({}).", seeds.size(), fmt::join(seeds, ", "));
}

// the first seed's drivers (the maps and frame strips show those)
std::vector<Driver> first_drivers(const std::vector<DriverGroup>& everyone) {
  std::vector<Driver> out;
  for (const auto& g : everyone) out.push_back(g.first);
  return out;
}

// every drive's episodes.csv, each read once however many cells it fills
class Episodes {
 public:
  explicit Episodes(const RunFolder& rf) : rf_(rf) {}
  // one column's values pooled over worlds (empty when none of them has run)
  std::vector<double> pooled(const std::vector<std::string>& worlds, const std::string& who, const std::string& column) {
    std::vector<double> v;
    for (const auto& w : worlds) {
      const CsvTable* t = table(rf_.drive(w, who) / "episodes.csv");
      if (!t) continue;
      const int k = t->column(column);
      if (k < 0) throw Error((rf_.drive(w, who) / "episodes.csv").string() + " has no " + column + " column");
      for (const auto& cells : t->rows) {
        const std::string& x = cells.at(static_cast<std::size_t>(k));
        v.push_back(x.empty() ? 0.0 : std::stod(x));
      }
    }
    return v;
  }
  // the same pooled over several drives (a driver's seeds)
  std::vector<double> pooled(const std::vector<std::string>& worlds, const std::vector<std::string>& whos, const std::string& column) {
    std::vector<double> v;
    for (const auto& who : whos) {
      const std::vector<double> one = pooled(worlds, who, column);
      v.insert(v.end(), one.begin(), one.end());
    }
    return v;
  }

 private:
  const CsvTable* table(const fs::path& csv) {
    auto it = tables_.find(csv.string());
    if (it == tables_.end())
      it = tables_.emplace(csv.string(), fs::exists(csv) ? std::optional<CsvTable>(read_csv_table(csv.string())) : std::nullopt).first;
    return it->second ? &*it->second : nullptr;
  }
  const RunFolder& rf_;
  std::map<std::string, std::optional<CsvTable>> tables_;
};

std::string cell(const std::vector<double>& v, int digits) { return v.empty() ? "–" : format_mean_sd(mean_sd(v), digits); }

// steps, locked steps and slip steps per terrain class, pooled over worlds from the drives' summaries
struct TerrainUse {
  long long steps = 0;
  double locked = 0, slips = 0;
};
// each summary of a driver's drives (its seeds') over the worlds that have one:
// fn(name, entry) for every entry of its section `key` (by_terrain, by_axle_ground)
template <class Fn>
void for_each_summary_entry(const RunFolder& rf, const std::vector<std::string>& worlds, const std::vector<std::string>& whos,
                            const char* key, Fn fn) {
  for (const auto& who : whos)
    for (const auto& w : worlds) {
      const fs::path f = rf.drive(w, who) / "summary.json";
      if (!fs::exists(f)) continue;
      const nlohmann::json s = nlohmann::json::parse(files::read(f.string()));
      if (!s.contains(key)) continue;
      for (auto& [name, entry] : s.at(key).items()) fn(name, entry);
    }
}

std::map<std::string, TerrainUse> terrain_use(const RunFolder& rf, const std::vector<std::string>& worlds,
                                              const std::vector<std::string>& whos) {
  std::map<std::string, TerrainUse> out;
  for_each_summary_entry(rf, worlds, whos, "by_terrain", [&](const std::string& name, const nlohmann::json& t) {
    const long long n = t.at("steps").get<long long>();
    out[name].steps += n;
    out[name].locked += n * t.at("lock_usage").get<double>();
    out[name].slips += n * t.at("slip_rate").get<double>();
  });
  return out;
}

// per ground under the driven axles (drive's axle_grounds), pooled over worlds from the drives' summaries
struct GroundUse {
  long long steps = 0;
  double locked = 0, slips = 0, deficit_locked = 0, deficit_open = 0;  // counts and the deficit's sums
};
std::map<std::string, GroundUse> ground_use(const RunFolder& rf, const std::vector<std::string>& worlds,
                                            const std::vector<std::string>& whos) {
  std::map<std::string, GroundUse> out;
  for_each_summary_entry(rf, worlds, whos, "by_axle_ground", [&](const std::string& name, const nlohmann::json& g) {
    const long long n = g.at("steps").get<long long>();
    const double locked = n * g.at("lock_usage").get<double>();
    GroundUse& u = out[name];
    u.steps += n;
    u.locked += locked;
    u.slips += n * g.at("slip_rate").get<double>();
    u.deficit_locked += locked * g.at("deficit_locked").get<double>();
    u.deficit_open += (n - locked) * g.at("deficit_open").get<double>();
  });
  return out;
}

// where the lock is used and what it does there, by the ground under the driven
// axles: a lock helps on split friction and not on uniform ground (docs/physics.md)
void axle_ground_tables(ReportDocument& doc, const TcvaConfig& c, const std::vector<Row>& rows, const std::vector<DriverGroup>& everyone,
                        const RunFolder& rf, nlohmann::json& out) {
  doc.heading(3, "Lock use and traction deficit by the ground under the driven axles (pooled steps)");
  doc.paragraph("The ground under the driven wheels at the end of each step: one class under every driven wheel, *split* "
                "where an axle's two wheels stand on classes of different friction (where a locked differential can pass "
                "the grip of one wheel to the other), *mixed* where no axle is split but the driven wheels stand on "
                "more than one class, *airborne* where a driven wheel is off the ground. The first table gives the share of steps driven "
                "locked (and the steps); the second the mean traction deficit (the driven axles' undelivered share of "
                "their demand) of the locked and of the open steps, the lock label the lock networks predict." +
                seeds_pooled(c));
  std::vector<std::vector<std::string>> use_rows, deficit_rows;
  // the columns in drive's order (the classes, split, mixed, airborne), of the first row's first world
  const std::vector<std::string> names = axle_grounds(generator_settings(c, rows.front().worlds.front()).classes);
  for (const auto& row : rows)
    for (const auto& d : everyone) {
      const auto use = ground_use(rf, row.worlds, d.whos);
      if (use.empty()) continue;
      std::vector<std::string> locked{row.name, d.first.label}, deficit{row.name, d.first.label};
      for (const auto& name : names) {
        const auto found = use.find(name);
        const GroundUse u = found == use.end() ? GroundUse{} : found->second;
        const double open = static_cast<double>(u.steps) - u.locked;
        locked.push_back(u.steps == 0 ? "–" : fmt::format("{:.2f} ({})", u.locked / u.steps, u.steps));
        deficit.push_back(u.steps == 0 ? "–"
                                       : fmt::format("{} / {}", u.locked > 0 ? fmt::format("{:.2f}", u.deficit_locked / u.locked) : "–",
                                                     open > 0 ? fmt::format("{:.2f}", u.deficit_open / open) : "–"));
        out[row.name][d.key()]["by_axle_ground"][name] = {
            {"steps", u.steps}, {"lock_usage", u.steps > 0 ? u.locked / u.steps : 0.0}, {"slip_rate", u.steps > 0 ? u.slips / u.steps : 0.0},
            {"deficit_locked", u.locked > 0 ? u.deficit_locked / u.locked : 0.0}, {"deficit_open", open > 0 ? u.deficit_open / open : 0.0}};
      }
      use_rows.push_back(locked);
      deficit_rows.push_back(deficit);
    }
  if (use_rows.empty()) return;
  std::vector<std::string> use_header{"world", "driver"}, deficit_header{"world", "driver"};
  for (const auto& n : names) {
    use_header.push_back(n + ": share locked (steps)");
    deficit_header.push_back(n + ": deficit locked / open");
  }
  doc.table(use_header, use_rows);
  doc.table(deficit_header, deficit_rows);
}

// the lock networks' predicted benefit of locking against the measured one
// (learn/lock_benefit.h), on validation and the test world, for each lock
// network of the whole training split
void lock_benefit_section(ReportDocument& doc, const ExperimentPlan& run_plan, const RunFolder& rf, nlohmann::json& out) {
  std::vector<std::vector<std::string>> rows;
  std::vector<Panel> panels;
  for (const char* set : {"validation", "test"}) {
    Panel panel{fmt::format("lock benefit ({})", set), "predicted benefit (deficit open − locked)", "measured benefit", {}, 0, 0};
    double lo = 0, hi = 0;
    for (const PlannedTraining& t : run_plan.trainings) {
      if (!t.lock || t.share < 1.0) continue;
      const fs::path f = t.folder / set / "evaluation.json";
      if (!fs::exists(f)) continue;
      const nlohmann::json j = nlohmann::json::parse(files::read(f.string()));
      const nlohmann::json* b = nullptr;
      if (j.contains("events") && j["events"].contains("traction_deficit") && j["events"]["traction_deficit"].contains("lock_benefit"))
        b = &j["events"]["traction_deficit"]["lock_benefit"];
      if (!b) continue;
      const std::string who = fmt::format("lock network, {} seed {}", model_label(t.type), t.seed);
      out["lock_benefit"][t.folder.filename().string()][set] = *b;
      auto measured = [](const nlohmann::json& bin) {
        if (bin["measured"].is_null()) return std::string("–");
        return bin["measured_se"].is_null() ? fmt::format("{:.3f}", bin["measured"].get<double>())
                                            : fmt::format("{:.3f} ± {:.3f}", bin["measured"].get<double>(), bin["measured_se"].get<double>());
      };
      Series se{who, {}, {}, {}, false};
      int k = 0;
      for (const auto& bin : (*b)["bins"]) {
        rows.push_back({who, set, fmt::format("{} ({:.3f} to {:.3f})", ++k, bin["predicted_lo"].get<double>(), bin["predicted_hi"].get<double>()),
                        fmt::format("{:.3f}", bin["mean_predicted"].get<double>()), measured(bin),
                        fmt::format("{} / {}", bin["open"].get<long long>(), bin["locked"].get<long long>())});
        if (bin["measured"].is_null()) continue;
        se.x.push_back(bin["mean_predicted"].get<double>());
        se.mean.push_back(bin["measured"].get<double>());
        se.sd.push_back(bin["measured_se"].is_null() ? 0.0 : bin["measured_se"].get<double>());
        lo = std::min({lo, se.x.back(), se.mean.back()});
        hi = std::max({hi, se.x.back(), se.mean.back()});
      }
      const nlohmann::json& all = (*b)["all"];
      rows.push_back({who, set, "all", fmt::format("{:.3f}", all["mean_predicted"].get<double>()), measured(all),
                      fmt::format("{} / {}", all["open"].get<long long>(), all["locked"].get<long long>())});
      if (!se.x.empty()) panel.series.push_back(se);
    }
    if (panel.series.empty()) continue;
    panel.series.push_back(Series{"measured = predicted", {lo, hi}, {lo, hi}, {}, true});
    panel.key = "top left";
    panels.push_back(panel);
  }
  if (rows.empty()) return;
  doc.heading(3, "Lock networks: predicted benefit of locking against the measured one");
  const bool randomised = std::any_of(run_plan.trainings.begin(), run_plan.trainings.end(),
                                      [](const PlannedTraining& t) { return t.lock && t.reads_lock_data(); });
  doc.paragraph(std::string("Each lock network predicts the traction deficit of a sample's first step with the lock open and with it "
                            "locked over its horizon (the recorded steering and throttle kept); their difference is the benefit it "
                            "predicts. The samples are binned into equal counts by that prediction. In each bin the measured benefit "
                            "is the mean recorded deficit of the steps driven open minus that of the steps driven locked, ± its "
                            "standard error. ") +
                (randomised ? "That is the lock's effect, because in the lock networks' data (`lock_data`) the lock was a fair "
                              "coin whatever the state. "
                            : "**Confounded**: these networks were evaluated on the steering data, where the lock follows the "
                              "exploration's rule (the expert locks after a slip), so the measured column mixes the lock's "
                              "effect with where it was used (`lock_data.samples` > 0 gives them data with a random lock). ") +
                "A network that knows where the lock helps shows a measured benefit that grows with its prediction; the "
                "lock stage locks where the prediction exceeds the lock's price.");
  doc.table({"network", "set", "bin (predicted)", "mean predicted", "measured", "steps open / locked"}, rows);
  if (!panels.empty()) {
    plot(panels, (rf.plots() / "lock_benefit").string());
    doc.image("plots/lock_benefit.svg", "measured against predicted benefit of locking, per bin of the prediction, ± standard error "
                                        "(band); on the dashed diagonal the prediction means what it says");
  }
}

// a driver's route per start (world, episode seed) over a row's worlds
std::map<std::pair<std::string, double>, double> route_by_start(Episodes& episodes, const std::vector<std::string>& worlds,
                                                               const std::string& who) {
  std::map<std::pair<std::string, double>, double> out;
  for (const auto& w : worlds) {
    const std::vector<double> seeds = episodes.pooled({w}, who, "seed"), route = episodes.pooled({w}, who, "route_percent");
    for (std::size_t k = 0; k < seeds.size(); ++k) out[{w, seeds[k]}] = route[k];
  }
  return out;
}

// a's route minus b's, start by start over a row's worlds, for each training
// seed (who_a(seed) of a's run, who_b(seed) of b's): the 95 % bootstrap
// interval over the seeds and the starts that every seed's pair has
// (seed_start_bootstrap); nullopt where no start has both
template <class WhoA, class WhoB>
std::optional<PairedInterval> paired_route(Episodes& a, Episodes& b, const std::vector<std::string>& worlds,
                                           const std::vector<std::uint64_t>& seeds, WhoA who_a, WhoB who_b) {
  if (seeds.empty()) return std::nullopt;
  std::vector<std::map<std::pair<std::string, double>, double>> ra, rb;
  for (auto seed : seeds) {
    ra.push_back(route_by_start(a, worlds, who_a(seed)));
    rb.push_back(route_by_start(b, worlds, who_b(seed)));
  }
  // d[seed][start]
  std::vector<std::vector<double>> d(ra.size());
  for (const auto& [start, v] : ra.front()) {
    bool all = true;
    for (std::size_t k = 0; k < ra.size(); ++k) all = all && ra[k].count(start) && rb[k].count(start);
    if (!all) continue;
    for (std::size_t k = 0; k < ra.size(); ++k) d[k].push_back(ra[k].at(start) - rb[k].at(start));
  }
  if (d.front().empty()) return std::nullopt;
  return seed_start_bootstrap(d, 0x10c4);
}

// a paired difference as results.json records it: the (seed, start) pairs, of how many seeds and starts
nlohmann::json interval_json(const PairedInterval& p, std::size_t seeds) {
  return {{"mean", p.mean}, {"lo", p.lo}, {"hi", p.hi}, {"pairs", p.n}, {"seeds", seeds}, {"starts", p.n / seeds}};
}

// a paired difference in a table, marked where fewer starts than every row's
// world times drive.episodes were shared (a drive missing episodes)
std::string interval_cell(const PairedInterval& p, std::size_t seeds, std::size_t expected_starts) {
  const std::size_t starts = p.n / seeds;
  return format_interval(p) + (starts < expected_starts ? fmt::format(" ({} of {} starts)", starts, expected_starts) : "");
}

// each row, then its friction-sweep copies (the same starts on worlds that differ only in one class's friction)
std::vector<Row> rows_with_sweep(const TcvaConfig& c) {
  const ExperimentConfig& ex = c.experiment;
  std::vector<Row> groups = rows_of(c);
  for (const Row& row : rows_of(c))
    for (double mu : ex.friction_sweep.values) {
      Row copy{fmt::format("{}, μ_{} {:g}", row.name, ex.friction_sweep.terrain, mu), {}};
      for (const auto& w : row.worlds) copy.worlds.push_back(friction_world(w, ex.friction_sweep.terrain, mu));
      groups.push_back(copy);
    }
  return groups;
}

// table III's models paired by start: each pair of model types under the first
// lock rule, per row and share of the data (the order of table II's pairs:
// the later model in experiment.models minus each earlier one)
void paired_model_table(ReportDocument& doc, const TcvaConfig& c, Episodes& episodes, nlohmann::json& out) {
  const ExperimentConfig& ex = c.experiment;
  if (ex.models.size() < 2 || ex.model_locks.empty()) return;
  const DriveLock lock = ex.model_locks.front();
  const std::size_t per_world = episode_seeds(c.drive).size();
  std::vector<std::vector<std::string>> rows;
  for (const Row& row : rows_of(c))
    for (double share : drive_shares(ex))
      for (std::size_t i = ex.models.size(); i-- > 0;)
        for (std::size_t j = 0; j < i; ++j) {
          const std::string &a = ex.models[i], &b = ex.models[j];
          const auto p = paired_route(
              episodes, episodes, row.worlds, ex.drive_seeds, [&](std::uint64_t s) { return driver_name(a, s, share, lock); },
              [&](std::uint64_t s) { return driver_name(b, s, share, lock); });
          if (!p) continue;
          rows.push_back({fmt::format("{} ({} data)", row.name, share_label(share)), model_label(a) + " − " + model_label(b),
                          interval_cell(*p, ex.drive_seeds.size(), row.worlds.size() * per_world)});
          out[row.name][pooled_key(model_driver(a, ex.drive_seeds.front(), share, lock))]["paired_route"][b] =
              interval_json(*p, ex.drive_seeds.size());
        }
  if (rows.empty()) return;
  doc.heading(3, "Paired differences in route (same starts)");
  doc.paragraph(fmt::format(
      "Table III's models, a minus b, start by start (the same start poses for every driver), each under the lock rule "
      "{}: the mean difference in route (percentage points) with its 95 % bootstrap interval, resampling the training "
      "seeds ({}) and then the starts, so that it holds the seed-to-seed variation too. A difference is measured only "
      "where the interval excludes 0.",
      schema::name_of(lock), ex.drive_seeds.size()));
  doc.table({"world", "pair (a − b)", "difference [95 % interval]"}, rows);
}

// the lock rules paired by start: each model's planner under its lock rule
// (the two-stage planner, with its lock network) against the same steering
// network under the other lock rules, and against the reference drivers; per
// row and share, the mean difference in route with its 95 % bootstrap
// interval over the starts and the training seeds (paired_route)
void paired_lock_table(ReportDocument& doc, const TcvaConfig& c, Episodes& episodes, nlohmann::json& out) {
  const ExperimentConfig& ex = c.experiment;
  if (ex.models.empty() || ex.model_locks.empty()) return;
  const DriveLock first = ex.model_locks.front();
  struct Against {
    std::string key, label;
    DriveLock lock = DriveLock::policy;
    bool reference = false;
  };
  std::vector<Against> against;
  for (DriveLock l : ex.model_locks)
    if (l != first) against.push_back({"lock_" + schema::name_of(l), "the same steering, lock " + schema::name_of(l), l, false});
  for (Reference r : ex.references) against.push_back({schema::name_of(r), model_label(schema::name_of(r)), first, true});
  const std::size_t per_world = episode_seeds(c.drive).size();
  std::vector<std::vector<std::string>> rows;
  for (const Row& row : rows_with_sweep(c))
    for (double share : drive_shares(ex))
      for (const auto& type : ex.models)
        for (const Against& b : against) {
          const auto p = paired_route(
              episodes, episodes, row.worlds, ex.drive_seeds, [&](std::uint64_t s) { return driver_name(type, s, share, first); },
              [&](std::uint64_t s) { return b.reference ? b.key : driver_name(type, s, share, b.lock); });
          if (!p) continue;
          const Driver a = model_driver(type, ex.drive_seeds.front(), share, first);
          rows.push_back({row.name, driver_label(a), b.label, interval_cell(*p, ex.drive_seeds.size(), row.worlds.size() * per_world)});
          out[row.name][pooled_key(a)]["paired_route"][b.key] = interval_json(*p, ex.drive_seeds.size());
        }
  if (rows.empty()) return;
  doc.heading(3, "The lock rules paired by start (route, percentage points)");
  doc.paragraph(fmt::format(
      "Each model's planner under its lock rule ({}) minus the same steering network under another lock rule, and minus "
      "each reference driver, start by start (the same start poses for every driver): the mean difference in route "
      "with its 95 % bootstrap interval, resampling the training seeds ({}) and then the starts. A difference is measured "
      "only where the interval excludes 0.",
      schema::name_of(first), ex.drive_seeds.size()));
  doc.table({"world", "a", "b", "a − b [95 % interval]"}, rows);
}

// a matched ablation against its base run (experiment.compare_with), start by
// start: each planner here, under each of its lock rules, minus the planner of
// the same type, training seed and share in the base run under the base's own
// lock network. What the ablation's change is worth, with the bootstrap over
// the seeds both runs drove and the starts (the same episode seeds in both)
void paired_base_table(ReportDocument& doc, const TcvaConfig& c, const RunFolder& rf, Episodes& episodes, nlohmann::json& out) {
  const ExperimentConfig& ex = c.experiment;
  if (ex.compare_with.empty() || ex.models.empty() || ex.model_locks.empty()) return;
  const RunFolder base(rf.dir.parent_path() / ex.compare_with);
  Episodes theirs(base);
  const std::size_t per_world = episode_seeds(c.drive).size();
  std::vector<std::vector<std::string>> rows;
  for (const Row& row : rows_of(c))
    for (double share : drive_shares(ex))
      for (const auto& type : ex.models)
        for (DriveLock l : ex.model_locks) {
          const auto here = [&](std::uint64_t s) { return driver_name(type, s, share, l); };
          const auto there = [&](std::uint64_t s) { return driver_name(type, s, share, DriveLock::policy); };
          // the seeds whose drives both runs have on every world of the row
          std::vector<std::uint64_t> seeds;
          for (auto s : ex.drive_seeds) {
            bool both = true;
            for (const auto& w : row.worlds)
              both = both && !episodes.pooled({w}, here(s), "seed").empty() && !theirs.pooled({w}, there(s), "seed").empty();
            if (both) seeds.push_back(s);
          }
          const auto p = paired_route(episodes, theirs, row.worlds, seeds, here, there);
          if (!p) continue;
          const Driver a = model_driver(type, seeds.front(), share, l);
          rows.push_back({row.name, driver_label(a), interval_cell(*p, seeds.size(), row.worlds.size() * per_world),
                          std::to_string(seeds.size())});
          out[row.name][pooled_key(a)]["paired_with_base"] = interval_json(*p, seeds.size());
        }
  doc.heading(3, fmt::format("Paired with {}'s planners (route, percentage points)", ex.compare_with));
  if (rows.empty()) {
    doc.paragraph(fmt::format("No drive of `{}` shares a training seed and starts with this run's yet: run it first, then "
                              "`tcva report` on this run.",
                              (base.dir / "drive").string()));
    return;
  }
  doc.paragraph(fmt::format(
      "Each planner of this run minus the planner of the same type, training seed and share of the data in `{}` (with "
      "its own lock network), start by start (both runs drive the same start poses): what this run's change is worth. "
      "The mean difference in route with its 95 % bootstrap interval, resampling the training seeds both runs drove and "
      "then the starts. A difference is measured only where the interval excludes 0.",
      ex.compare_with));
  doc.table({"world", "this run's planner", "minus the base's planner with its own lock [95 % interval]", "seeds"}, rows);
}

// the lock: does it matter (the reference drivers), and what it does for everyone
void lock_table(ReportDocument& doc, const TcvaConfig& c, const ExperimentPlan& run_plan, Episodes& episodes) {
  const std::vector<Row> rows = rows_of(c);
  const std::vector<DriverGroup> everyone = all_drivers(c, run_plan);
  doc.heading(3, "The differential lock: route, use and slip");
  doc.paragraph("The reference drivers steer towards the goal (steer = gain × bearing, `drive.goal_gain`) at the exploration's "
                "throttle and lock never, always, or by the expert rule (lock while a driven axle slips and for "
                "`collect.exploration.lock.expert_hold_steps` steps after). *Lock use* is the share of steps driven locked; "
                "*slips per 100 m* counts slip steps over the distance driven. Mean ± σ over episodes." + seeds_pooled(c));
  std::vector<std::vector<std::string>> lock_rows;
  for (const auto& row : rows)
    for (const auto& d : everyone) {
      const std::vector<double> route = episodes.pooled(row.worlds, d.whos, "route_percent");
      if (route.empty()) continue;
      lock_rows.push_back({row.name, d.first.label, cell(route, 1), cell(episodes.pooled(row.worlds, d.whos, "rate_to_goal"), 2),
                           cell(episodes.pooled(row.worlds, d.whos, "lock_usage"), 2),
                           cell(episodes.pooled(row.worlds, d.whos, "slips_per_100m"), 0)});
    }
  doc.table({"world", "driver", "route [%]", "rate to goal [m/s]", "lock use", "slips per 100 m"}, lock_rows);

}

// the friction ablation: route versus mu, a curve per driver (into *out when given)
void friction_table(ReportDocument& doc, const TcvaConfig& c, const ExperimentPlan& run_plan, const RunFolder& rf, Episodes& episodes,
                    nlohmann::json* out) {
  const auto& ex = c.experiment;
  const std::vector<Row> rows = rows_of(c);
  const std::vector<DriverGroup> everyone = all_drivers(c, run_plan);
  const FrictionSweep& sweep = ex.friction_sweep;
  if (!sweep.values.empty()) {
    // the columns: the swept values and the configured one
    std::set<double> mus(sweep.values.begin(), sweep.values.end());
    mus.insert(configured_friction(c, rows.front().worlds.front(), sweep.terrain));
    doc.heading(3, fmt::format("Friction of '{}' varied", sweep.terrain));
    doc.paragraph(fmt::format("Every driver again in copies of the worlds that differ only in the friction of '{}' "
                              "(worlds/<world>_{}<μ>/; the configured μ {:g} is the worlds themselves), with the models "
                              "trained on the configured worlds: only driving is redone. Mean ± σ over episodes.{}",
                              sweep.terrain, sweep.terrain, configured_friction(c, rows.front().worlds.front(), sweep.terrain),
                              seeds_pooled(c)));
    std::vector<Panel> panels;
    std::vector<std::vector<std::string>> sweep_rows;
    for (const auto& row : rows) {
      Panel p{"route on " + row.name, "μ of " + sweep.terrain, "route [%]", {}, 0, 100};
      for (const auto& d : everyone) {
        std::map<double, std::vector<double>> by_mu;
        // the worlds as configured, at their own mu (one value for the row: the first world's)
        const double base_mu = configured_friction(c, row.worlds.front(), sweep.terrain);
        if (std::vector<double> v = episodes.pooled(row.worlds, d.whos, "route_percent"); !v.empty()) by_mu[base_mu] = v;
        for (double mu : sweep.values) {
          std::vector<std::string> worlds;
          for (const auto& w : row.worlds) worlds.push_back(friction_world(w, sweep.terrain, mu));
          std::vector<double> v = episodes.pooled(worlds, d.whos, "route_percent");
          if (!v.empty()) by_mu[mu] = v;
        }
        if (by_mu.empty()) continue;
        Series s{d.first.label, {}, {}, {}, !d.first.model};
        std::vector<std::string> cells{row.name, d.first.label};
        for (const auto& [mu, v] : by_mu) {
          s.x.push_back(mu);
          s.mean.push_back(mean_sd(v).mean);
          s.sd.push_back(mean_sd(v).sd / std::sqrt(static_cast<double>(v.size())));
          if (out) (*out)[row.name][d.key()]["friction_sweep"][fmt::format("{:g}", mu)] = mean_sd(v).mean;
        }
        for (double mu : mus) cells.push_back(by_mu.count(mu) ? cell(by_mu.at(mu), 1) : "–");
        sweep_rows.push_back(cells);
        p.series.push_back(s);
      }
      if (!p.series.empty()) panels.push_back(p);
    }
    std::vector<std::string> header{"world", "driver"};
    for (double mu : mus) header.push_back(fmt::format("μ {:g}", mu));
    doc.table(header, sweep_rows);
    if (!panels.empty()) {
      fs::create_directories(rf.plots());
      plot(panels, (rf.plots() / "friction_sweep").string());
      doc.image("plots/friction_sweep.svg", "route versus friction, mean ± standard error (band) per driver; references dashed");
    }
  }

}

// a table III cell: with one training seed its episodes' mean ± σ; with several,
// the mean over seeds of each seed's mean over its episodes, ± σ over the seeds
// (as table II's). A seed counts once it has driven every world of the row (a
// run resumed across sessions may have driven some); NaN mean where none has
struct SeedCell {
  double mean = std::nan("");
  std::string text = "–";
};
SeedCell seed_cell(Episodes& episodes, const std::vector<std::string>& worlds, const std::vector<std::string>& whos,
                   const std::string& key, int digits) {
  std::vector<double> means, one;
  for (const auto& who : whos) {
    std::vector<double> v;
    bool every_world = true;
    for (const auto& w : worlds) {
      const std::vector<double> on_w = episodes.pooled({w}, who, key);
      every_world = every_world && !on_w.empty();
      v.insert(v.end(), on_w.begin(), on_w.end());
    }
    if (!every_world) continue;
    means.push_back(mean_sd(v).mean);
    one = std::move(v);
  }
  if (means.empty()) return {};
  const std::string partial = seeds_driven_note(means.size(), whos.size());
  if (whos.size() == 1 || means.size() == 1) return {means.front(), cell(one, digits) + partial};
  return {mean_sd(means).mean, format_mean_sd(mean_sd(means), digits) + partial};
}

// table III: route and rate to goal per row of worlds and share of the data, beside the paper's
void table_iii(ReportDocument& doc, const TcvaConfig& c, Episodes& episodes) {
  const auto& ex = c.experiment;
  const std::vector<Row> rows = rows_of(c);
  const std::vector<double> shares = drive_shares(ex);
  const PaperDriveTable* paper = ex.paper == Paper::none ? nullptr : paper_drive_table(schema::name_of(ex.paper));
  struct Metric {
    const char* key;
    const char* title;
    int digits;
  };
  for (const Metric m : {Metric{"route_percent", "Percent of the route to the goal completed", 1},
                         Metric{"rate_to_goal", "Rate to goal (m/s): distance to the goal gained per second", 2}}) {
    doc.heading(3, m.title);
    std::vector<std::string> header{"world"};
    for (const auto& t : ex.models) header.push_back(model_label(t));
    std::vector<std::vector<std::string>> table;
    for (double share : shares)
      for (const auto& row : rows) {
        const std::string name = fmt::format("{} ({} data)", row.name, share_label(share));
        std::vector<std::string> cells{name};
        std::vector<SeedCell> values;
        double best = -1e300;
        for (const auto& type : ex.models) {
          std::vector<std::string> whos;
          for (auto seed : ex.drive_seeds) whos.push_back(driver_name(type, seed, share, ex.model_locks.front()));
          values.push_back(seed_cell(episodes, row.worlds, whos, m.key, m.digits));
          if (!std::isnan(values.back().mean)) best = std::max(best, values.back().mean);
        }
        bool any = false;
        for (const SeedCell& v : values) {
          any = any || !std::isnan(v.mean);
          cells.push_back(!std::isnan(v.mean) && v.mean == best ? "**" + v.text + "**" : v.text);
        }
        if (any) table.push_back(cells);
        const std::string paper_row = fmt::format("{}, {:g}", row.name, 100 * share);
        if (paper && paper->cells.count(m.key) && paper->cells.at(m.key).count(paper_row)) {
          std::vector<std::string> prow{name + ", paper"};
          for (const auto& t : ex.models)
            prow.push_back(paper->cells.at(m.key).at(paper_row).count(t) ? paper->cells.at(m.key).at(paper_row).at(t) : "");
          table.push_back(prow);
        }
      }
    doc.table(header, table);
  }
  if (ex.drive_seeds.size() > 1)
    doc.paragraph(fmt::format("With {} training seeds, a model's cell is the mean over seeds of each seed's mean over its "
                              "episodes, ± σ over the seeds.", ex.drive_seeds.size()));
}

}  // namespace

// what docs/results/ablations/README.md shows: an ablation's friction sweep (its configured column is
// the worlds themselves), else table III, else the reference drivers' lock table
void hill_tables(ReportDocument& doc, const TcvaConfig& c, const ExperimentPlan& run_plan, const RunFolder& rf) {
  if (c.experiment.drive_worlds.empty()) return;
  Episodes episodes(rf);
  if (!c.experiment.friction_sweep.values.empty()) friction_table(doc, c, run_plan, rf, episodes, nullptr);
  else if (!c.experiment.models.empty()) {
    table_iii(doc, c, episodes);
    nlohmann::json unused;
    paired_model_table(doc, c, episodes, unused);
    paired_lock_table(doc, c, episodes, unused);
    paired_base_table(doc, c, rf, episodes, unused);
  } else {
    lock_table(doc, c, run_plan, episodes);
  }
}

nlohmann::json hill_section(ReportDocument& doc, const TcvaConfig& c, const ExperimentPlan& run_plan, const RunFolder& rf) {
  const auto& ex = c.experiment;
  if (ex.drive_worlds.empty()) return nullptr;
  Episodes episodes(rf);
  const std::vector<Row> rows = rows_of(c);
  const std::vector<DriverGroup> everyone = all_drivers(c, run_plan);
  nlohmann::json out;
  // every drive's own numbers (each seed's), per row
  for (const auto& row : rows)
    for (const auto& d : everyone)
      for (const auto& who : d.whos)
        for (const char* key : {"route_percent", "rate_to_goal", "lock_usage", "slips_per_100m"}) {
          const std::vector<double> v = episodes.pooled(row.worlds, who, key);
          if (!v.empty()) out[row.name][who][key] = {{"mean", mean_sd(v).mean}, {"std", mean_sd(v).sd}, {"n", v.size()}};
        }
  if (out.is_null()) return nullptr;

  const int per_world = static_cast<int>(episode_seeds(c.drive).size());
  const PaperDriveTable* paper = ex.paper == Paper::none ? nullptr : paper_drive_table(schema::name_of(ex.paper));
  doc.heading(2, fmt::format("Closed loop on the hill{} ({} episodes of {:g} s per world)", paper ? " — table III" : "", per_world,
                             c.drive.seconds));
  std::string row_text;
  for (const auto& r : rows) {
    std::string ws;
    for (const auto& w : r.worlds) ws += (ws.empty() ? "" : ", ") + w;
    row_text += fmt::format("{}*{}*: {}", row_text.empty() ? "" : "; ", r.name, ws);
  }
  doc.paragraph(fmt::format(
      "Every policy drives the same {} episodes per world from starts on a ring around the hill's base, facing the top "
      "(start poses and all randomness come from the episode seed alone). A row pools its worlds' episodes ({}). "
      "*Route* is the share of the start's distance to the goal that was covered when the episode ended (100 % at the "
      "goal); *rate to goal* that distance gained per second.{} Mean ± σ over episodes (in table III with several training "
      "seeds: over the seeds' means).",
      per_world, row_text,
      ex.models.empty() ? std::string()
                        : fmt::format(" The planner: CEM with N = {} and {} iterations over the steering network's reward "
                                      "(eq. 12), lock {}; best model per row in bold.",
                                      c.plan.cem.samples, c.plan.cem.iterations,
                                      c.plan.lock == plan::PlanLock::two_stage ? "planned by the lock network over H = 2 given the planned steering (two-stage)"
                                                                 : "'" + schema::name_of(c.plan.lock) + "'")));
  if (!ex.models.empty()) table_iii(doc, c, episodes);
  paired_model_table(doc, c, episodes, out);
  lock_table(doc, c, run_plan, episodes);
  paired_lock_table(doc, c, episodes, out);
  paired_base_table(doc, c, rf, episodes, out);
  doc.heading(3, "Lock use and slip per terrain class (pooled steps)");
  std::vector<std::vector<std::string>> terrain_rows;
  for (const auto& row : rows)
    for (const auto& d : everyone) {
      const auto use = terrain_use(rf, row.worlds, d.whos);
      if (use.empty()) continue;
      std::string locked, slipped;
      for (const auto& [name, u] : use) {
        if (u.steps == 0) continue;
        locked += fmt::format("{}{} {:.2f}", locked.empty() ? "" : ", ", name, u.locked / u.steps);
        slipped += fmt::format("{}{} {:.2f}", slipped.empty() ? "" : ", ", name, u.slips / u.steps);
        out[row.name][d.key()]["by_terrain"][name] = {{"steps", u.steps}, {"lock_usage", u.locked / u.steps}, {"slip_rate", u.slips / u.steps}};
      }
      terrain_rows.push_back({row.name, d.first.label, locked, slipped});
    }
  if (const std::string pooled = seeds_pooled(c); !pooled.empty()) doc.paragraph(pooled.substr(1));
  doc.table({"world", "driver", "share of steps locked, per class under the chassis", "share of steps slipping"}, terrain_rows);
  axle_ground_tables(doc, c, rows, everyone, rf, out);
  lock_benefit_section(doc, run_plan, rf, out);
  friction_table(doc, c, run_plan, rf, episodes, &out);

  // how the episodes ended
  doc.heading(3, "How the episodes ended");
  std::vector<std::vector<std::string>> end_rows;
  for (const auto& world : drive_world_names(c))
    for (const auto& d : everyone)
      for (std::size_t k = 0; k < d.whos.size(); ++k) {
        const fs::path f = rf.drive(world, d.whos[k]) / "summary.json";
        if (!fs::exists(f)) continue;
        const nlohmann::json s = nlohmann::json::parse(files::read(f.string()));
        std::string ends;
        for (auto& [name, n] : s.at("ends").items()) ends += fmt::format("{}{} {}", ends.empty() ? "" : ", ", name, n.get<int>());
        const std::string label = d.whos.size() > 1 ? fmt::format("{}, seed {}", d.first.label, ex.drive_seeds[k]) : d.first.label;
        end_rows.push_back({world, label, ends, s.contains("plan_ms") ? fmt::format("{:.1f}", s["plan_ms"]["mean"].get<double>()) : ""});
      }
  doc.table({"world", "driver", "episodes ended by", "planner ms per step"}, end_rows);

  drive_pictures(doc, c, rf, first_drivers(everyone),
                 "Top-down, every episode of a driver on one world: the start (dot), the path coloured by the lock (orange "
                 "where locked), and a red cross where an event ended it." +
                     (ex.drive_seeds.size() > 1 ? fmt::format(" The models of training seed {}.", ex.drive_seeds.front()) : ""));
  return out;
}

}  // namespace tcva::pipelines
