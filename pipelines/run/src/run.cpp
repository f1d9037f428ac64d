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

// one model of one seed: what trains it. Settings a type does not use are
// left at their defaults, so that changing them retrains only the models that do
learn::ModelConfig model_config(const TcvaConfig& c, const std::string& type, bool lock) {
  learn::ModelConfig mc = lock ? c.lock_model : c.model;
  mc.type = type;
  const learn::ModelConfig defaults;
  if (learn::model_type(type).trajectory_settings) {
    mc.upper_init_from_image = defaults.upper_init_from_image;
    mc.max_sky_fraction = defaults.max_sky_fraction;
  } else {
    mc.trajectory = defaults.trajectory;
    mc.sigma_max = defaults.sigma_max;
    mc.attention_weight = defaults.attention_weight;
  }
  return mc;
}
learn::TrainConfig train_config(const TcvaConfig& c, std::uint64_t seed) {
  learn::TrainConfig tc = c.train;
  tc.seed = seed;
  return tc;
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

// labelled trajectories in every collected world: a job per set of
// cluster.collect_shards shards (collect resumes shard by shard by itself),
// then `collect` writes the manifests once every shard is there
void add_collect_jobs(const std::shared_ptr<RunContext>& ctx, JobGraph& g) {
  const TcvaConfig& c = ctx->config;
  std::vector<std::string> shard_jobs;
  const int n = shard_count(c.collect), per = c.cluster.collect_shards;
  for (const auto& w : c.worlds) {
    if (!c.collect.worlds.empty() && std::find(c.collect.worlds.begin(), c.collect.worlds.end(), w.name) == c.collect.worlds.end())
      continue;
    for (int a = 0; a < n; a += per) {
      const int b = std::min(n, a + per) - 1;
      const std::string world = w.name;
      shard_jobs.push_back(fmt::format("collect_{}_{}-{}", world, a, b));
      g.add({shard_jobs.back(), "collect", {"worldgen"},
             [ctx, world, a, b] { return files::digest(collect_config_hash(ctx->config, world) + fmt::format(" {}-{}", a, b)); },
             [ctx, world, a, b] {
               TcvaConfig one = ctx->config;
               one.collect.worlds = {world};
               CollectOptions o;
               o.out_dir = ctx->folder.data().string();
               o.workers = one.threads;
               o.first_shard = a;
               o.last_shard = b;
               o.manifests = false;
               CollectResult r = collect(one, ctx->worlds(), o);
               spdlog::info("collect {} shards {}-{}: {} samples in {} new shards ({} already complete), {:.1f} s", world, a, b,
                            r.samples_written, r.shards_written, r.shards_skipped, r.seconds);
             }});
    }
  }
  g.add({"collect", "dataset", shard_jobs, [ctx] { return ctx->collect_key; },
         [ctx] { collect_manifests(ctx->config, ctx->worlds(), ctx->folder.data().string(), true); }});
  // beside the trainings: nothing needs it
  g.add({"inspect", "train", {"collect"}, [ctx] { return ctx->collect_key; },
         [ctx] {
           for (const auto& w : ctx->worlds())
             if (fs::exists(ctx->folder.data(w.name) / "manifest.json")) inspect_dataset(ctx->folder.data(w.name).string(), InspectOptions{});
         }});
}

// one network of one seed on a share of the training split, then one job per
// set it is evaluated on (keyed by the best checkpoint it reads)
void add_net_jobs(const std::shared_ptr<RunContext>& ctx, JobGraph& g, const std::string& type, std::uint64_t seed, double fraction,
                  bool train_sets, bool lock) {
  const TcvaConfig& c = ctx->config;
  const fs::path out = ctx->folder.model(type, seed, fraction, lock);
  const std::string item = out.filename().string(), train_id = "train_" + item;
  if (g.find(train_id)) return;  // e.g. a shared lock network of a type no planner has, added once
  g.add({train_id, "train", {"collect"},
         [ctx, type, seed, fraction, lock] {
           const learn::TrainConfig tc = [&] {
             learn::TrainConfig t = train_config(ctx->config, seed);
             t.fraction = fraction;
             return t;
           }();
           read_input(ctx->folder.data(ctx->config.train.world) / "manifest.json", "collect");
           return files::digest(schema::to_yaml_string(model_config(ctx->config, type, lock)) + schema::to_yaml_string(tc) +
                                ctx->collect_key);
         },
         [ctx, type, seed, fraction, lock, out, item] {
           const TcvaConfig& c = ctx->config;
           learn::TrainConfig tc = train_config(c, seed);
           tc.fraction = fraction;
           learn::TrainOptions o;
           o.train_dir = ctx->folder.data(c.train.world).string();
           // the sweep's smaller sets are tested once, by the evaluate job, not per epoch
           o.test_dir = c.train.test_world.empty() || fraction < 1.0 ? "" : ctx->folder.data(c.train.test_world).string();
           o.out_dir = out.string();
           Progress bar(0, true, "train " + item);
           o.on_batch = [&bar](long long d, long long n) { bar.update(d, n); };
           learn::train(model_config(c, type, lock), tc, o);
           bar.finish();
         }});
  struct Set {
    const char* name;
    learn::Subset subset;
    std::string world;
  };
  for (const Set& set : {Set{"train", learn::Subset::train, c.train.world}, Set{"validation", learn::Subset::validation, c.train.world},
                         Set{"test", learn::Subset::all, c.train.test_world}}) {
    if (set.world.empty() || (!train_sets && std::string(set.name) == "train")) continue;
    const std::string best = (out / "best").string();
    g.add({fmt::format("evaluate_{}_{}", item, set.name), "evaluate", {train_id},
           [ctx, best, train_id] { return files::digest(read_input(best + "/state.json", train_id) + ctx->collect_key); },
           [ctx, best, out, set] { learn::evaluate(best, ctx->folder.data(set.world).string(), (out / set.name).string(), set.subset); }});
  }
}

// the model of a type, seed and share, and with plan.lock two_stage and
// experiment.lock_networks each its own lock network (paper IV-F: two networks)
void add_model_jobs(const std::shared_ptr<RunContext>& ctx, JobGraph& g, const std::string& type, std::uint64_t seed, double fraction,
                    bool train_sets) {
  add_net_jobs(ctx, g, type, seed, fraction, train_sets, false);
  if (ctx->config.plan.lock == plan::PlanLock::two_stage && ctx->config.experiment.lock_networks == LockNetworks::each)
    add_net_jobs(ctx, g, type, seed, fraction, train_sets, true);
}

// every model of every seed on the whole training split, each evaluated on
// its training and validation split and on the test world; then fig. 5
void add_training_jobs(const std::shared_ptr<RunContext>& ctx, JobGraph& g) {
  const TcvaConfig& c = ctx->config;
  const auto& ex = c.experiment;
  if (ex.models.empty()) return;
  if (ex.seeds.empty()) throw Error("experiment.models names models but experiment.seeds is empty");
  // seed by seed, every model of a seed before the next seed, so that a serial
  // run cut short still compares all models (over fewer seeds)
  for (auto seed : ex.seeds) {
    for (const auto& type : ex.models) add_model_jobs(ctx, g, type, seed, 1.0, true);
    // experiment.lock_networks shared: the seed's one lock network, on the whole split, for all its planners
    if (c.plan.lock == plan::PlanLock::two_stage && ex.lock_networks == LockNetworks::shared)
      add_net_jobs(ctx, g, RunFolder::shared_lock_type(ex), seed, 1.0, true, true);
  }
  // fig. 5: every model on the same validation and test images, side by side (the first seed)
  if (ex.overlays > 0) {
    std::vector<std::string> deps;
    for (const auto& type : ex.models) deps.push_back("train_" + ctx->folder.model(type, ex.seeds.front()).filename().string());
    g.add({"overlays", "evaluate", deps,
           [ctx] {
             const auto& ex = ctx->config.experiment;
             std::string key = ctx->collect_key + std::to_string(ex.overlays);
             for (const auto& type : ex.models) {
               const fs::path m = ctx->folder.model(type, ex.seeds.front());
               key += read_input(m / "best" / "state.json", "train_" + m.filename().string());
             }
             return files::digest(key);
           },
           [ctx] {
             const auto& ex = ctx->config.experiment;
             std::vector<LabelledCheckpoint> models;
             for (const auto& type : ex.models)
               models.push_back({model_label(type), (ctx->folder.model(type, ex.seeds.front()) / "best").string()});
             write_fig5(ctx->config, ctx->folder, models);
           }});
  }
}

// fig. 6: every model again on smaller shares of the training split, smallest
// first within a seed, each evaluated on validation and the test world
void add_sweep_jobs(const std::shared_ptr<RunContext>& ctx, JobGraph& g) {
  const auto& ex = ctx->config.experiment;
  if (ex.fractions.empty() || ex.models.empty()) return;
  std::vector<double> fractions = ex.fractions;
  std::sort(fractions.begin(), fractions.end());
  for (auto seed : ex.fraction_seeds)
    for (double f : fractions)
      for (const auto& type : ex.models) {
        // the whole split is the main run's model (when that seed is one of the main seeds)
        if (f >= 1.0 && std::find(ex.seeds.begin(), ex.seeds.end(), seed) != ex.seeds.end()) continue;
        add_model_jobs(ctx, g, type, seed, f, false);
      }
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

JobRunOptions job_options(const TcvaConfig& c) {
  JobRunOptions o;
  o.stale_after = std::chrono::duration<double>(c.cluster.stale_after);
  o.wait = true;
  return o;
}

}  // namespace

JobGraph plan_jobs(const std::shared_ptr<RunContext>& ctx) {
  const TcvaConfig& c = ctx->config;
  JobGraph g;
  add_world_jobs(ctx, g);
  // data only for models this run trains
  const bool trains = !c.experiment.models.empty() && c.experiment.models_from.empty();
  if (trains) {
    add_collect_jobs(ctx, g);
    add_training_jobs(ctx, g);
  }
  // the smaller training sets first when some of them drive (table III), else after the drives (table II sooner)
  const bool sweep_drives = !c.experiment.drive_fractions.empty();
  if (trains && sweep_drives) add_sweep_jobs(ctx, g);
  add_drive_jobs(ctx, g);
  if (trains && !sweep_drives) add_sweep_jobs(ctx, g);
  add_report_job(ctx, g);
  return g;
}

void run(const LoadedConfig& lc, const std::string& runs_dir, bool force) {
  const TcvaConfig& c = lc.config;
  const RunFolder rf = RunFolder::of(c, runs_dir);
  fs::create_directories(rf.dir);
  log_to(rf.dir / "run.log");
  spdlog::info("run '{}' from {} -> {}", c.name, lc.file, rf.dir.string());
  if (c.experiment.models.empty() || !c.experiment.models_from.empty()) spdlog::info("no models to train here: no data collected");
  if (!c.experiment.models_from.empty()) spdlog::info("driving the models of run '{}' ({})", c.experiment.models_from, rf.models_dir.string());
  if (force) {
    // --force redoes every job; data of another config is replaced rather than mixed
    spdlog::info("--force: redoing every job, replacing data/, models/, drive/ and tune/");
    for (const fs::path& p : {rf.dir / "data", rf.dir / "models", rf.dir / "stages", rf.dir / "timing.json", rf.overlays(),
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
  const auto& ex = c.experiment;
  if (ex.overlays > 0 && !ex.seeds.empty() && !ex.models.empty() && ex.models_from.empty() &&
      !fs::exists(rf.overlays() / "validation.png")) {
    std::vector<LabelledCheckpoint> models;
    for (const auto& type : ex.models) models.push_back({model_label(type), (rf.model(type, ex.seeds.front()) / "best").string()});
    const bool ready = std::all_of(models.begin(), models.end(),
                                   [](const LabelledCheckpoint& m) { return fs::exists(m.checkpoint_dir + "/state.json"); });
    if (ready) write_fig5(c, rf, models);
  }
  JobFolder(rf.dir).write_timing();
  write_experiment_report(lc, rf);
}

}  // namespace tcva::pipelines
