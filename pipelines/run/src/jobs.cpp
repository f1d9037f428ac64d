// the job graph of `tcva run` and the running of one job: see run_jobs.h
#include "tcva/pipelines/run/jobs.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <thread>

#include "tcva/base/claim.h"
#include "tcva/base/files.h"
#include "tcva/base/interrupt.h"
#include "tcva/pipelines/build_info.h"
#include "tcva/pipelines/loop/collect.h"
#include "tcva/schema/yaml_archive.h"
#include "tcva/worldgen/world_io.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {

RunContext::RunContext(const LoadedConfig& lc, RunFolder rf)
    : loaded(lc), config(lc.config), folder(std::move(rf)), plan(plan_experiment(config, folder)) {
  const TcvaConfig& c = config;
  world_key = files::digest(std::string(build::version()) + c.name + schema::emit(schema::to_yaml(c.worlds)));
  // a collection's key: the worlds', then every world's collect config hash under what collects it
  auto key_of = [&](const TcvaConfig& collecting) {
    std::string k = world_key;
    for (const auto& w : c.worlds) k += collect_config_hash(collecting, w.name);
    return files::digest(k);
  };
  collect_key = key_of(c);
  auto reads_lock_data = [](const PlannedTraining& t) { return t.reads_lock_data(); };
  if (std::any_of(plan.trainings.begin(), plan.trainings.end(), reads_lock_data) ||
      std::any_of(plan.sweep.begin(), plan.sweep.end(), reads_lock_data)) {
    lock_collect = lock_data_collect(c);
    lock_collect_key = key_of(*lock_collect);
  }
}

const std::vector<NamedWorld>& RunContext::worlds() {
  if (worlds_) return *worlds_;
  std::vector<NamedWorld> out;
  for (const auto& w : config.worlds) {
    const fs::path dir = folder.worlds() / w.name;
    if (!fs::exists(dir / "world.yaml")) throw NotReady(fmt::format("no world at {} (job worldgen makes it)", dir.string()));
    out.push_back({w.name, worldgen::load_world(dir.string())});
  }
  // the friction sweep's copies of the drive worlds: built in memory, cheap
  const FrictionSweep& sweep = config.experiment.friction_sweep;
  for (const auto& name : config.experiment.drive_worlds)
    for (double mu : sweep.values) {
      const worldgen::World* base = nullptr;
      for (const auto& w : out)
        if (w.name == name) base = &w.world;
      if (!base) continue;  // the config check names it
      const std::string variant = friction_world(name, sweep.terrain, mu);
      out.push_back({variant, with_friction(*base, sweep.terrain, mu, config.name + "/" + variant)});
    }
  worlds_ = std::move(out);
  return *worlds_;
}

Job& JobGraph::add(Job job) {
  if (index_.count(job.id)) throw std::logic_error("two jobs named " + job.id);
  const auto phase = std::find(kPhases.begin(), kPhases.end(), job.phase);
  if (phase == kPhases.end()) throw std::logic_error("job " + job.id + " has no phase '" + job.phase + "'");
  for (const auto& d : job.deps) {
    const Job* dep = find(d);
    if (!dep) throw std::logic_error(fmt::format("job {} needs {}, which comes later or not at all", job.id, d));
    if (std::find(kPhases.begin(), kPhases.end(), dep->phase) >= phase)
      throw std::logic_error(fmt::format("job {} ({}) needs {} of phase {}: not an earlier phase", job.id, job.phase, d, dep->phase));
  }
  index_[job.id] = jobs_.size();
  jobs_.push_back(std::move(job));
  return jobs_.back();
}

const Job* JobGraph::find(const std::string& id) const {
  auto it = index_.find(id);
  return it == index_.end() ? nullptr : &jobs_[it->second];
}

const Job& JobGraph::at(const std::string& id) const {
  if (const Job* j = find(id)) return *j;
  throw Error(fmt::format("no job '{}' in this run (tcva run CONFIG --list-jobs lists them)", id));
}

std::string JobFolder::stamp(const std::string& id) const { return files::read_if_exists(file(id, ".done").string()); }

bool JobFolder::done(const Job& job, const JobGraph& graph) const {
  if (!job.covered_by.empty() && done(graph.at(job.covered_by), graph)) return true;
  return done(job);
}

bool JobFolder::done(const Job& job) const {
  const std::string s = stamp(job.id);
  if (s.empty()) return false;
  try {
    return s == job.key() + "\n" && (!job.intact || job.intact());
  } catch (const NotReady&) {
    return false;
  }
}

void JobFolder::write_timing() const {
  // a run folder from before jobs kept its stages' seconds only here: they stay
  nlohmann::json timing = nlohmann::json::object();
  try {
    const std::string before = files::read_if_exists((dir_ / "timing.json").string());
    if (!before.empty()) timing = nlohmann::json::parse(before);
  } catch (const std::exception&) {
    timing = nlohmann::json::object();
  }
  const fs::path stages = dir_ / "stages";
  if (fs::exists(stages))
    for (const auto& e : fs::directory_iterator(stages))
      if (e.path().extension() == ".seconds") {
        const std::string text = files::read_if_exists(e.path().string());
        if (!text.empty()) timing[e.path().stem().string()] = std::stod(text);
      }
  files::write_atomic((dir_ / "timing.json").string(), timing.dump(2) + "\n");
}

namespace {
// a file another process may remove at any moment: "" when it is gone
std::string read_or_empty(const fs::path& p) {
  try {
    return files::read_if_exists(p.string());
  } catch (const std::exception&) {
    return "";
  }
}
}  // namespace

JobFolder::State JobFolder::state(const Job& job, const JobGraph& graph, std::chrono::duration<double> stale_after) const {
  if (done(job, graph)) return {"done", ""};
  if (auto holder = Claim::read(file(job.id, ".claim").string()); holder && !Claim::stale(*holder, stale_after))
    return {"running", fmt::format("on {} pid {}", holder->host, holder->pid)};
  if (const std::string failed = read_or_empty(file(job.id, ".failed")); !failed.empty())
    return {"failed", failed.substr(0, failed.find('\n'))};
  return {"todo", ""};
}

std::vector<std::string> missing_deps(const JobGraph& graph, const Job& job, const JobFolder& folder,
                                      std::chrono::duration<double> stale_after) {
  std::vector<std::string> out;
  for (const auto& d : job.deps) {
    const JobFolder::State st = folder.state(graph.at(d), graph, stale_after);
    if (st.name == "running") out.push_back(d + " (running " + st.detail + ")");
    else if (st.name == "failed") out.push_back(d + " (failed: " + st.detail + ")");
    else if (st.name == "todo") out.push_back(d);
  }
  return out;
}

namespace {

bool any_contains(const std::vector<std::string>& v, const char* what) {
  return std::any_of(v.begin(), v.end(), [&](const std::string& s) { return s.find(what) != std::string::npos; });
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// waits while the deps are in hand somewhere (a process waiting for a dep's
// own deps holds its claim, so it counts). A dep that failed (and stays
// failed for a few seconds: a rerun may be about to claim it), or that nobody
// takes up within max(60 s, stale_after), ends the wait with NotReady
void wait_for_deps(const JobGraph& graph, const Job& job, const JobFolder& folder, const JobRunOptions& o) {
  using clock = std::chrono::steady_clock;
  auto idle_since = clock::now();
  bool failing = false;  // a dep has been seen failed since failed_since
  clock::time_point failed_since = idle_since;
  bool said = false;
  for (;;) {
    const std::vector<std::string> missing = missing_deps(graph, job, folder, o.stale_after);
    if (missing.empty()) return;
    const std::string what = fmt::format("job {} needs {} first", job.id, joined(missing));
    if (!o.wait) throw NotReady(what);
    if (!any_contains(missing, "(failed: ")) {
      failing = false;
    } else if (!failing) {
      failing = true;
      failed_since = clock::now();
    }
    if (failing && clock::now() - failed_since > std::chrono::seconds(5)) {
      // the jobs waiting on this one learn it at once
      files::write_atomic(folder.file(job.id, ".failed").string(), what + "\n");
      throw NotReady(what);
    }
    if (any_contains(missing, "(running on ")) idle_since = clock::now();
    // a job not yet taken up: its process may still be starting; one that nobody starts ends the wait
    const auto grace = std::max(o.stale_after, std::chrono::duration<double>(60.0));
    if (clock::now() - idle_since > grace)
      throw NotReady(what + fmt::format(", and no process took them up in {:g} s", grace.count()));
    if (!said) spdlog::info("{}: waiting", what);
    said = true;
    interrupt::check(("waiting for the jobs job " + job.id + " needs").c_str());
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
}

}  // namespace

JobOutcome run_job(const JobGraph& graph, const Job& job, const JobFolder& folder, const JobRunOptions& o) {
  if (!o.force && folder.done(job, graph)) return JobOutcome::up_to_date;
  if (!o.wait) wait_for_deps(graph, job, folder, o);  // throws NotReady naming what is missing
  std::optional<ClaimInfo> holder;
  bool took_over = false;
  std::unique_ptr<Claim> claim = Claim::try_take(folder.file(job.id, ".claim").string(), o.stale_after, &holder, &took_over);
  if (!claim) {
    if (holder) spdlog::info("job {}: in hand on {} pid {}", job.id, holder->host, holder->pid);
    return JobOutcome::busy;
  }
  if (took_over)
    spdlog::warn("job {}: took over a stale claim (its process is gone, or sent no heartbeat for {:g} s)", job.id, o.stale_after.count());
  // a new attempt; while it waits for its deps, its claim tells the jobs waiting on it that it is in hand
  fs::remove(folder.file(job.id, ".failed"));
  wait_for_deps(graph, job, folder, o);
  const std::string key = job.key();
  // another process may have finished it between the look and the claim
  if (!o.force && folder.stamp(job.id) == key + "\n" && (!job.intact || job.intact())) return JobOutcome::up_to_date;
  interrupt::check(("job " + job.id).c_str());
  const auto t0 = std::chrono::steady_clock::now();
  try {
    job.work();
  } catch (const Interrupted&) {
    throw;
  } catch (const std::exception& e) {
    files::write_atomic(folder.file(job.id, ".failed").string(), std::string(e.what()) + "\n");
    throw;
  }
  if (!claim->verify())
    throw Error(fmt::format("job {}: another process took its claim over while it ran; its result is not published", job.id));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // seconds of work, summed over the attempts that finished (a redo after a change adds its part)
  const std::string before = files::read_if_exists(folder.file(job.id, ".seconds").string());
  files::write_atomic(folder.file(job.id, ".seconds").string(), fmt::format("{}\n", s + (before.empty() ? 0.0 : std::stod(before))));
  files::write_atomic(folder.file(job.id, ".done").string(), key + "\n");
  folder.write_timing();
  spdlog::info("job {}: done in {:.1f} s", job.id, s);
  return JobOutcome::ran;
}

}  // namespace tcva::pipelines
