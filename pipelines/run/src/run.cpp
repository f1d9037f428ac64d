// `tcva run`: every job of an experiment into runs/<name>/ (run_jobs.h), each
// skipped when the digest of its inputs matches its stamp, so an interrupted
// run resumes and a finished one is a no-op. The jobs, in order: provenance,
// worldgen, collect (per world and set of shards, then the manifests),
// inspect, train (per model, seed and share), evaluate (per model, seed and
// set), overlays, drive and tune (table II, run_drive.cpp), the training-set
// sweep (fig. 6), report (experiment_report.cpp).
#include <fmt/format.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <thread>

#include "tcva/base/error.h"
#include "tcva/base/files.h"
#include "tcva/base/interrupt.h"
#include "tcva/learn/train.h"
#include "tcva/pipelines/build_info.h"
#include "tcva/pipelines/loop/collect.h"
#include "tcva/pipelines/loop/inspect.h"
#include "tcva/pipelines/loop/progress.h"
#include "tcva/pipelines/loop/worlds.h"
#include "tcva/pipelines/report/experiment_report.h"
#include "tcva/pipelines/report/overlays.h"
#include "tcva/pipelines/run/commands.h"
#include "tcva/pipelines/run/jobs.h"
#include "tcva/pipelines/run_folder.h"
#include "tcva/schema/yaml_archive.h"
#include "tcva/worldgen/world_io.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {

namespace {

std::string shell_output(const std::string& cmd) {
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    ::pclose(p);
  }
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

void write_provenance(const LoadedConfig& lc, const fs::path& run) {
  // the resolved config, the code version and its uncommitted changes
  const std::string resolved = dump(lc.config);
  files::write_atomic((run / "config.yaml").string(), resolved);
  // the commit the binary was built at, and the source tree's now (they differ when
  // the binary predates the last commit or pull)
  const std::string source_commit = shell_output(std::string("git -C '") + build::source_dir() + "' rev-parse --short=12 HEAD 2>/dev/null");
  files::write_atomic((run / "provenance.yaml").string(),
                      fmt::format("tcva_version: {}\nbuild_commit: {}\nsource_commit: {}\nconfig_file: {}\nconfig_digest: {}\n",
                                  build::version(), build::git_commit(), source_commit.empty() ? "unknown" : source_commit, lc.file,
                                  files::digest(resolved)));
  if (fs::exists(fs::path(build::source_dir()) / ".git"))
    files::write_atomic((run / "git.diff").string(), shell_output(std::string("git -C '") + build::source_dir() + "' diff HEAD 2>/dev/null") + "\n");
}

// fig. 5's models as the overlays draw them
std::vector<LabelledCheckpoint> overlay_checkpoints(const std::vector<PlannedOverlayModel>& models) {
  std::vector<LabelledCheckpoint> out;
  for (const auto& m : models) out.push_back({m.label, m.checkpoint.string()});
  return out;
}

// fig. 5: the models on the same validation images and test-world images, side by side
void write_fig5(const TcvaConfig& c, const RunFolder& rf, const std::vector<LabelledCheckpoint>& models) {
  write_side_by_side_overlays(models, rf.data(c.train.world).string(), learn::Subset::validation, c.experiment.overlays,
                              (rf.overlays() / "validation.png").string());
  if (!c.train.test_world.empty())
    write_side_by_side_overlays(models, rf.data(c.train.test_world).string(), learn::Subset::all, c.experiment.overlays,
                                (rf.overlays() / "test.png").string());
}

// a file a key reads: NotReady naming the job that makes it when it is not there
std::string read_input(const fs::path& p, const std::string& maker) {
  if (!fs::exists(p)) throw NotReady(fmt::format("{} is not there yet (job {} makes it)", p.string(), maker));
  return files::read(p.string());
}

// the worlds, with the friction sweep's copies written beside them
// (worlds/<world>_<terrain><mu>/, for the record and for comparison)
void add_world_jobs(const std::shared_ptr<RunContext>& ctx, JobGraph& g) {
  const TcvaConfig& c = ctx->config;
  g.add({"provenance", "worlds", {},
         [ctx] { return files::digest(dump(ctx->config) + ctx->loaded.file + build::version() + build::git_commit()); },
         [ctx] { write_provenance(ctx->loaded, ctx->folder.dir); }});
  const FrictionSweep& sweep = c.experiment.friction_sweep;
  const bool friction = !sweep.values.empty() && !c.experiment.drive_worlds.empty();
  g.add({"worldgen", "worlds", {},
         [ctx, friction] {
           const auto& sw = ctx->config.experiment.friction_sweep;
           return friction ? files::digest(ctx->world_key + schema::to_yaml_string(sw)) : ctx->world_key;
         },
         [ctx] {
           write_worlds(ctx->config, ctx->folder.worlds().string());
           for (const auto& w : ctx->worlds())
             if (!std::any_of(ctx->config.worlds.begin(), ctx->config.worlds.end(), [&](const WorldSpec& s) { return s.name == w.name; }))
               worldgen::save_world(w.world, (ctx->folder.worlds() / w.name).string());
         }});
}

// what a world's collect jobs collect with: the run's config with
// collect.worlds set to that world (the config hash of its shards)
TcvaConfig collect_job_config(const TcvaConfig& c, const std::string& world) {
  TcvaConfig one = c;
  one.collect.worlds = {world};
  return one;
}

// one collection's jobs (collect's, or the lock networks' own, lock_data):
// a job per world and set of cluster.collect_shards shards (collect resumes
// shard by shard by itself), then job `id` writes the manifests once every
// shard is there. `config` is what collects, `root` its folder of world datasets
void add_collection(const std::shared_ptr<RunContext>& ctx, JobGraph& g, const std::string& id, const TcvaConfig& config,
                    const fs::path& root, const std::string& key) {
  std::vector<std::string> shard_jobs;
  const int n = shard_count(config.collect), per = config.cluster.collect_shards;
  for (const auto& w : config.worlds) {
    if (!config.collect.worlds.empty() &&
        std::find(config.collect.worlds.begin(), config.collect.worlds.end(), w.name) == config.collect.worlds.end())
      continue;
    for (int a = 0; a < n; a += per) {
      const int b = std::min(n, a + per) - 1;
      const std::string world = w.name;
      shard_jobs.push_back(fmt::format("{}_{}_{}-{}", id, world, a, b));
      Job& job = g.add({shard_jobs.back(), "collect", {"worldgen"},
             [ctx, &config, world, a, b] { return files::digest(collect_config_hash(config, world) + fmt::format(" {}-{}", a, b)); },
             [ctx, &config, root, id, world, a, b] {
               const TcvaConfig one = collect_job_config(config, world);
               CollectOptions o;
               o.out_dir = root.string();
               o.workers = one.threads;
               o.first_shard = a;
               o.last_shard = b;
               o.manifests = false;
               CollectResult r = collect(one, ctx->worlds(), o);
               spdlog::info("{} {} shards {}-{}: {} samples in {} new shards ({} already complete), {:.1f} s", id, world, a, b,
                            r.samples_written, r.shards_written, r.shards_skipped, r.seconds);
             }});
      // a shard damaged since it was made (missing, or of another size): the job is not done, and its rerun makes it again
      job.intact = [root, world, a, b] { return !damaged_shards((root / world).string(), a, b); };
    }
  }
  g.add({id, "dataset", shard_jobs, [key] { return key; },
         [ctx, &config, root] { collect_manifests(config, ctx->worlds(), root.string(), true); }});
}

// labelled trajectories in every collected world, and the lock networks' own
// data when a training reads it
void add_collect_jobs(const std::shared_ptr<RunContext>& ctx, JobGraph& g) {
  add_collection(ctx, g, "collect", ctx->config, ctx->folder.data(), ctx->collect_key);
  if (ctx->lock_collect) add_collection(ctx, g, PlannedTraining::kLockDataJob, *ctx->lock_collect, ctx->folder.lock_data(), ctx->lock_collect_key);
  // beside the trainings: nothing needs it
  g.add({"inspect", "train", {"collect"}, [ctx] { return ctx->collect_key; },
         [ctx] {
           for (const auto& w : ctx->worlds())
             if (fs::exists(ctx->folder.data(w.name) / "manifest.json")) inspect_dataset(ctx->folder.data(w.name).string(), InspectOptions{});
         }});
}

// a planned network's training, then one job per set it is evaluated on
// (keyed by the best checkpoint it reads). The training's key is the digest of
// what learn::train receives: its model and training settings, and the data
void add_training(const std::shared_ptr<RunContext>& ctx, JobGraph& g, const PlannedTraining& t) {
  g.add({t.id, "train", {t.collect_job},
         [ctx, &t] {
           read_input(t.data / t.train_world / "manifest.json", t.collect_job);
           return files::digest(schema::to_yaml_string(t.model) + schema::to_yaml_string(t.train) + ctx->data_key(t));
         },
         [&t] {
           learn::TrainOptions o;
           o.train_dir = (t.data / t.train_world).string();
           o.test_dir = t.test_world.empty() ? "" : (t.data / t.test_world).string();
           o.out_dir = t.folder.string();
           Progress bar(0, true, "train " + t.folder.filename().string());
           o.on_batch = [&bar](long long d, long long n) { bar.update(d, n); };
           learn::train(t.model, t.train, o);
           bar.finish();
         }});
  for (const PlannedEvaluation& e : t.evaluations)
    g.add({e.id, "evaluate", {t.id},
           [ctx, &t] { return files::digest(read_input(t.best() / "state.json", t.id) + ctx->data_key(t)); },
           [&t, &e] { learn::evaluate(t.best().string(), (t.data / e.world).string(), e.out.string(), e.subset); }});
}

// every planned model of every seed on the whole training split; then fig. 5
void add_training_jobs(const std::shared_ptr<RunContext>& ctx, JobGraph& g) {
  for (const PlannedTraining& t : ctx->plan.trainings) add_training(ctx, g, t);
  const std::vector<PlannedOverlayModel>& models = ctx->plan.overlays;
  if (models.empty()) return;
  std::vector<std::string> deps;
  for (const auto& m : models) deps.push_back(m.training);
  g.add({"overlays", "evaluate", deps,
         [ctx, &models] {
           std::string key = ctx->collect_key + std::to_string(ctx->config.experiment.overlays);
           for (const auto& m : models) key += read_input(m.checkpoint / "state.json", m.training);
           return files::digest(key);
         },
         [ctx, &models] { write_fig5(ctx->config, ctx->folder, overlay_checkpoints(models)); }});
}

// fig. 6: every model again on smaller shares of the training split, each
// evaluated on validation and the test world
void add_sweep_jobs(const std::shared_ptr<RunContext>& ctx, JobGraph& g) {
  for (const PlannedTraining& t : ctx->plan.sweep) add_training(ctx, g, t);
}

// the report reads everything: it needs every other job, and is keyed by their stamps
void add_report_job(const std::shared_ptr<RunContext>& ctx, JobGraph& g) {
  std::vector<std::string> deps;
  for (const auto& j : g.jobs()) deps.push_back(j.id);
  g.add({"report", "report", deps,
         [ctx, deps] {
           const JobFolder folder(ctx->folder.dir);
           std::string stamps;
           for (const auto& d : deps) stamps += d + "=" + folder.stamp(d);
           // a matched ablation's report reads its base run's results too
           const std::string& base = ctx->config.experiment.compare_with;
           const fs::path base_results = ctx->folder.dir.parent_path() / base / "results.json";
           if (!base.empty() && fs::exists(base_results)) stamps += "compare_with=" + files::digest(files::read(base_results.string()));
           return files::digest(stamps + dump(ctx->config) + build::version());
         },
         [ctx] {
           JobFolder(ctx->folder.dir).write_timing();
           write_experiment_report(ctx->loaded, ctx->folder);
         }});
}

// the run's log: run.log for a whole run, logs/<job>.log for one job
void log_to(const fs::path& file) {
  fs::create_directories(file.parent_path());
  spdlog::default_logger()->sinks().push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(file.string()));
  spdlog::default_logger()->flush_on(spdlog::level::info);  // a log others watch (tail -f, a scheduler's) is never behind
}

// runs a job, waiting while another process has it in hand (it is done when
// this returns), taking its claim over if that process dies
JobOutcome run_until_done(const JobGraph& g, const Job& job, const JobFolder& folder, const JobRunOptions& o) {
  bool said = false;
  for (;;) {
    const JobOutcome r = run_job(g, job, folder, o);
    if (r != JobOutcome::busy) return r;
    if (!said) spdlog::info("job {}: waiting for the process that has it", job.id);
    said = true;
    interrupt::check(("waiting for job " + job.id).c_str());
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
}

// the collect jobs' shards (made with collect.worlds set to their one world)
// of another config, refused before a run writes anything
void refuse_data_of_another_config(const TcvaConfig& c, const RunFolder& rf) {
  for (const auto& w : c.worlds) refuse_shards_of_another_config(collect_job_config(c, w.name), w.name, rf.data(w.name).string());
  if (c.lock_data.samples > 0) {
    const TcvaConfig lock = lock_data_collect(c);
    for (const auto& w : c.worlds)
      refuse_shards_of_another_config(collect_job_config(lock, w.name), w.name, (rf.lock_data() / w.name).string());
  }
}

JobRunOptions job_options(const TcvaConfig& c) {
  JobRunOptions o;
  o.stale_after = std::chrono::duration<double>(c.cluster.stale_after);
  o.wait = true;
  return o;
}

}  // namespace

JobGraph plan_jobs(const std::shared_ptr<RunContext>& ctx) {
  JobGraph g;
  add_world_jobs(ctx, g);
  // data only for models this run trains
  const ExperimentPlan& p = ctx->plan;
  if (!p.trainings.empty()) {
    add_collect_jobs(ctx, g);
    add_training_jobs(ctx, g);
  }
  // the smaller training sets first when some of them drive (table III), else after the drives (table II sooner)
  if (p.sweep_before_drives) add_sweep_jobs(ctx, g);
  add_drive_jobs(ctx, g);
  if (!p.sweep_before_drives) add_sweep_jobs(ctx, g);
  add_report_job(ctx, g);
  return g;
}

void run(const LoadedConfig& lc, const std::string& runs_dir, bool force) {
  const TcvaConfig& c = lc.config;
  const RunFolder rf = RunFolder::of(c, runs_dir);
  // a run refused for its data is refused before it writes anything
  if (!force) refuse_data_of_another_config(c, rf);
  fs::create_directories(rf.dir);
  log_to(rf.dir / "run.log");
  spdlog::info("run '{}' from {} -> {}", c.name, lc.file, rf.dir.string());
  if (c.experiment.models.empty() || !c.experiment.models_from.empty()) spdlog::info("no models to train here: no data collected");
  if (!c.experiment.models_from.empty()) spdlog::info("driving the models of run '{}' ({})", c.experiment.models_from, rf.models_dir.string());
  if (force) {
    // --force redoes every job; data of another config is replaced rather than mixed
    spdlog::info("--force: redoing every job, replacing data/, lock_data/, models/, drive/ and tune/");
    for (const fs::path& p : {rf.dir / "data", rf.lock_data(), rf.dir / "models", rf.dir / "stages", rf.dir / "timing.json", rf.overlays(),
                             rf.plots(), rf.dir / "results.json", rf.dir / "drive", rf.dir / "tune"})
      fs::remove_all(p);
  }
  auto ctx = std::make_shared<RunContext>(lc, rf);
  const JobGraph g = plan_jobs(ctx);
  const JobFolder folder(rf.dir);
  const JobRunOptions o = job_options(c);
  for (const Job& job : g.jobs())
    if (run_until_done(g, job, folder, o) == JobOutcome::up_to_date) spdlog::info("job {}: up to date, skipped", job.id);
}

void run_one_job(const LoadedConfig& lc, const std::string& runs_dir, const std::string& id, bool wait) {
  const RunFolder rf = RunFolder::of(lc.config, runs_dir);
  refuse_data_of_another_config(lc.config, rf);
  auto ctx = std::make_shared<RunContext>(lc, rf);
  const JobGraph g = plan_jobs(ctx);
  const Job& job = g.at(id);
  log_to(rf.dir / "logs" / (id + ".log"));
  JobRunOptions o = job_options(lc.config);
  o.wait = wait;
  if (run_until_done(g, job, JobFolder(rf.dir), o) == JobOutcome::up_to_date) spdlog::info("job {}: up to date, skipped", id);
}

std::string list_jobs(const LoadedConfig& lc, const std::string& runs_dir, const std::string& command, bool json) {
  const RunFolder rf = RunFolder::of(lc.config, runs_dir);
  auto ctx = std::make_shared<RunContext>(lc, rf);
  const JobGraph g = plan_jobs(ctx);
  const JobFolder folder(rf.dir);
  const std::chrono::duration<double> stale(lc.config.cluster.stale_after);
  nlohmann::json out = nlohmann::json::array();
  std::string text;
  // phase by phase (a dependency order too): a pool that starts jobs in list
  // order then has a phase's jobs side by side, not a training beside its own
  // evaluations, which wait for it
  std::vector<const Job*> order;
  for (const Job& j : g.jobs()) order.push_back(&j);
  auto phase_index = [](const Job* j) { return std::find(kPhases.begin(), kPhases.end(), j->phase) - kPhases.begin(); };
  std::stable_sort(order.begin(), order.end(), [&](const Job* a, const Job* b) { return phase_index(a) < phase_index(b); });
  for (const Job* jp : order) {
    const Job& j = *jp;
    const std::string state = folder.state(j, g, stale).name;
    const std::string cmd = command + " --job " + j.id;
    std::string deps;
    for (const auto& d : j.deps) deps += (deps.empty() ? "" : ",") + d;
    text += fmt::format("{}\t{}\t{}\t{}\t{}\n", j.id, j.phase, deps.empty() ? "-" : deps, state, cmd);
    const JobResources& r = phase_resources(lc.config.cluster, j.phase);
    out.push_back({{"id", j.id}, {"phase", j.phase}, {"deps", j.deps}, {"state", state}, {"command", cmd},
                   {"resources", {{"cpus", r.cpus}, {"memory_mb", r.memory_mb}, {"minutes", r.minutes}}}});
  }
  return json ? nlohmann::json{{"run", fs::absolute(rf.dir).string()}, {"name", lc.config.name}, {"partition", lc.config.cluster.partition}, {"phases", kPhases}, {"jobs", out}}.dump(2) + "\n" : text;
}

const JobResources& phase_resources(const ClusterConfig& c, const std::string& phase) {
  if (phase == "collect") return c.collect;
  if (phase == "train") return c.train;
  if (phase == "evaluate") return c.evaluate;
  if (phase == "drive" || phase == "tuned_drive") return c.drive;
  if (phase == "tune") return c.tune;
  return c.small;
}

void report(const LoadedConfig& lc, const std::string& runs_dir) {
  const TcvaConfig& c = lc.config;
  const RunFolder rf = RunFolder::of(c, runs_dir);
  if (!fs::exists(rf.worlds())) throw Error("no run folder with worlds at " + rf.dir.string() + " (tcva run first)");
  // fig. 5 as soon as the first seed's models exist (tcva run draws it after the last seed);
  // a re-drive ablation (models_from) has no data of its own to draw them on
  const ExperimentPlan plan = plan_experiment(c, rf);
  if (!plan.overlays.empty() && !fs::exists(rf.overlays() / "validation.png")) {
    const bool ready = std::all_of(plan.overlays.begin(), plan.overlays.end(),
                                   [](const PlannedOverlayModel& m) { return fs::exists(m.checkpoint / "state.json"); });
    if (ready) write_fig5(c, rf, overlay_checkpoints(plan.overlays));
  }
  JobFolder(rf.dir).write_timing();
  write_experiment_report(lc, rf);
}

}  // namespace tcva::pipelines
