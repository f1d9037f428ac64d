// `tcva run`: every stage of an experiment into runs/<name>/, each skipped
// when the digest of its inputs matches its stamp, so an interrupted run
// resumes and a finished one is a no-op. The stages, in order: provenance,
// worldgen, collect, inspect, train (per model and seed), evaluate (per model,
// seed and set), overlays, drive and tune (table II, run_drive.cpp), the
// training-set sweep (fig. 6), report (experiment_report.cpp).
#include <fmt/format.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "build_info.h"
#include "run_folder.h"
#include "run_stages.h"
#include "tcva/base/files.h"
#include "tcva/learn/train.h"
#include "tcva/pipelines/collect.h"
#include "tcva/pipelines/inspect.h"
#include "tcva/pipelines/overlays.h"
#include "tcva/pipelines/progress.h"
#include "tcva/pipelines/stages.h"
#include "tcva/pipelines/worlds.h"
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
  // the commit the binary was configured at, and the source tree's now (they differ after an un-reconfigured pull)
  const std::string source_commit = shell_output(std::string("git -C '") + build::kSourceDir + "' rev-parse --short=12 HEAD 2>/dev/null");
  files::write_atomic((run / "provenance.yaml").string(),
                      fmt::format("tcva_version: {}\nbuild_commit: {}\nsource_commit: {}\nconfig_file: {}\nconfig_digest: {}\n",
                                  build::kVersion, build::kGitCommit, source_commit.empty() ? "unknown" : source_commit, lc.file,
                                  files::digest(resolved)));
  if (fs::exists(fs::path(build::kSourceDir) / ".git"))
    files::write_atomic((run / "git.diff").string(), shell_output(std::string("git -C '") + build::kSourceDir + "' diff HEAD 2>/dev/null") + "\n");
}

// one model of one seed: what trains it. Settings a type does not use are
// left at their defaults, so that changing them retrains only the models that do
learn::ModelConfig model_config(const TcvaConfig& c, const std::string& type, bool lock) {
  learn::ModelConfig mc = lock ? c.lock_model : c.model;
  mc.type = type;
  const learn::ModelConfig defaults;
  if (type == "trajectory_attention") {
    mc.upper_init_from_image = defaults.upper_init_from_image;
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

// the friction sweep's copies of the drive worlds, added to the run's worlds
// (built in memory, cheap) and written beside the others by a stamped stage
// (worlds/<world>_<terrain><mu>/, for the record and for comparison)
void add_friction_worlds(const TcvaConfig& c, const RunFolder& rf, const std::string& world_key, Stages& stages,
                         std::vector<NamedWorld>& worlds) {
  const std::size_t first = worlds.size();
  const FrictionSweep& sweep = c.experiment.friction_sweep;
  for (const auto& name : c.experiment.drive_worlds)
    for (double mu : sweep.values) {
      const worldgen::World* base = nullptr;
      for (const auto& w : worlds)
        if (w.name == name) base = &w.world;
      const std::string variant = friction_world(name, sweep.terrain, mu);
      worlds.push_back({variant, with_friction(*base, sweep.terrain, mu, c.name + "/" + variant)});
    }
  if (worlds.size() == first) return;
  stages.run("friction_worlds", files::digest(world_key + schema::to_yaml_string(sweep)), [&] {
    for (std::size_t k = first; k < worlds.size(); ++k) worldgen::save_world(worlds[k].world, (rf.worlds() / worlds[k].name).string());
  });
}

// trains one model of one seed on a share of the training split, then
// evaluates it on each set, each step a stamped stage
void train_and_evaluate_net(const TcvaConfig& c, const RunFolder& rf, const std::string& collect_key, Stages& stages,
                            const std::string& type, std::uint64_t seed, double fraction, bool train_sets, bool lock) {
  const learn::ModelConfig mc = model_config(c, type, lock);
  learn::TrainConfig tc = train_config(c, seed);
  tc.fraction = fraction;
  const fs::path out = rf.model(type, seed, fraction, lock);
  const std::string key = files::digest(schema::to_yaml_string(mc) + schema::to_yaml_string(tc) + collect_key);
  const std::string item = out.filename().string();
  stages.run("train_" + item, key, [&] {
    learn::TrainOptions o;
    o.train_dir = rf.data(c.train.world).string();
    // the sweep's smaller sets are tested once, by the evaluate stage, not per epoch
    o.test_dir = c.train.test_world.empty() || fraction < 1.0 ? "" : rf.data(c.train.test_world).string();
    o.out_dir = out.string();
    Progress bar(0, true, "train " + item);
    o.on_batch = [&bar](long long d, long long n) { bar.update(d, n); };
    learn::train(mc, tc, o);
    bar.finish();
  });
  // evaluation per set, keyed by the best checkpoint it reads
  const std::string best = (out / "best").string();
  const std::string best_key = files::digest(files::read(best + "/state.json") + collect_key);
  struct Set {
    const char* name;
    learn::Subset subset;
    std::string world;
  };
  for (const Set& set : {Set{"train", learn::Subset::train, c.train.world}, Set{"validation", learn::Subset::validation, c.train.world},
                         Set{"test", learn::Subset::all, c.train.test_world}}) {
    if (set.world.empty() || (!train_sets && std::string(set.name) == "train")) continue;
    stages.run(fmt::format("evaluate_{}_{}", item, set.name), best_key,
               [&] { learn::evaluate(best, rf.data(set.world).string(), (out / set.name).string(), set.subset); });
  }
}

// the model of a type, seed and share, and with plan.lock two_stage and
// experiment.lock_networks each its own lock network (paper IV-F: two networks)
void train_and_evaluate_one(const TcvaConfig& c, const RunFolder& rf, const std::string& collect_key, Stages& stages,
                            const std::string& type, std::uint64_t seed, double fraction, bool train_sets) {
  train_and_evaluate_net(c, rf, collect_key, stages, type, seed, fraction, train_sets, false);
  if (c.plan.lock == "two_stage" && c.experiment.lock_networks == "each")
    train_and_evaluate_net(c, rf, collect_key, stages, type, seed, fraction, train_sets, true);
}

// every model of every seed on the whole training split, each evaluated on
// its training and validation split and on the test world; then fig. 5
void train_and_evaluate(const TcvaConfig& c, const RunFolder& rf, const std::string& collect_key, Stages& stages) {
  const auto& ex = c.experiment;
  if (ex.models.empty()) return;
  if (ex.seeds.empty()) throw std::invalid_argument("experiment.models names models but experiment.seeds is empty");
  if (!fs::exists(rf.data(c.train.world) / "manifest.json"))
    throw std::invalid_argument("train.world '" + c.train.world + "' has no dataset in " + rf.data().string());
  const std::size_t total = ex.models.size() * ex.seeds.size();
  std::size_t done = 0;
  const auto t0 = std::chrono::steady_clock::now();
  // seed by seed, every model of a seed before the next seed, so that a run cut short
  // still compares all models (over fewer seeds)
  for (auto seed : ex.seeds) {
    for (const auto& type : ex.models) {
      train_and_evaluate_one(c, rf, collect_key, stages, type, seed, 1.0, true);
      ++done;
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      spdlog::info("train: {}/{} models, {:.0f} s elapsed, ETA {:.0f} s", done, total, elapsed,
                   elapsed / static_cast<double>(done) * static_cast<double>(total - done));
    }
    // experiment.lock_networks shared: the seed's one lock network, on the whole split, for all its planners
    if (c.plan.lock == "two_stage" && ex.lock_networks == "shared")
      train_and_evaluate_net(c, rf, collect_key, stages, RunFolder::shared_lock_type(ex), seed, 1.0, true, true);
  }
  // fig. 5: every model on the same validation and test images, side by side (the first seed)
  if (ex.overlays > 0) {
    std::vector<LabelledCheckpoint> models;
    std::string key = collect_key + std::to_string(ex.overlays);
    for (const auto& type : ex.models) {
      models.push_back({model_label(type), (rf.model(type, ex.seeds.front()) / "best").string()});
      key += files::read(models.back().checkpoint_dir + "/state.json");
    }
    stages.run("overlays", files::digest(key), [&] { write_fig5(c, rf, models); });
  }
}

// fig. 6: every model again on smaller shares of the training split, smallest
// first within a seed, each evaluated on validation and the test world
void sweep_training_sets(const TcvaConfig& c, const RunFolder& rf, const std::string& collect_key, Stages& stages) {
  const auto& ex = c.experiment;
  if (ex.fractions.empty() || ex.models.empty()) return;
  std::vector<double> fractions = ex.fractions;
  std::sort(fractions.begin(), fractions.end());
  // the whole split is the main run's model (when that seed is one of the main seeds)
  auto is_main = [&](std::uint64_t seed, double f) {
    return f >= 1.0 && std::find(ex.seeds.begin(), ex.seeds.end(), seed) != ex.seeds.end();
  };
  std::size_t total = 0;
  for (auto seed : ex.fraction_seeds)
    for (double f : fractions) total += is_main(seed, f) ? 0 : ex.models.size();
  std::size_t done = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto seed : ex.fraction_seeds)
    for (double f : fractions)
      for (const auto& type : ex.models) {
        if (is_main(seed, f)) continue;
        train_and_evaluate_one(c, rf, collect_key, stages, type, seed, f, false);
        ++done;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        spdlog::info("sweep: {}/{} models, {:.0f} s elapsed, ETA {:.0f} s", done, total, elapsed,
                     elapsed / static_cast<double>(done) * static_cast<double>(total - done));
      }
}

}  // namespace

void run(const LoadedConfig& lc, const std::string& runs_dir, bool force) {
  const TcvaConfig& c = lc.config;
  const RunFolder rf = RunFolder::of(c, runs_dir);
  fs::create_directories(rf.dir);
  auto file_log = std::make_shared<spdlog::sinks::basic_file_sink_mt>((rf.dir / "run.log").string());
  spdlog::default_logger()->sinks().push_back(file_log);
  spdlog::info("run '{}' from {} -> {}", c.name, lc.file, rf.dir.string());
  write_provenance(lc, rf.dir);
  if (force) {
    // --force redoes every stage; data of another config is replaced rather than mixed
    spdlog::info("--force: redoing every stage, replacing data/, models/, drive/ and tune/");
    for (const fs::path& p : {rf.dir / "data", rf.dir / "models", rf.dir / "stages", rf.dir / "timing.json", rf.overlays(),
                             rf.plots(), rf.dir / "results.json", rf.dir / "drive", rf.dir / "tune"})
      fs::remove_all(p);
  }
  Stages stages(rf.dir, force);

  // worlds
  const std::string world_key = files::digest(std::string(build::kVersion) + c.name + schema::emit(schema::to_yaml(c.worlds)));
  stages.run("worldgen", world_key, [&] { write_worlds(c, rf.worlds().string()); });
  std::vector<NamedWorld> worlds;
  for (const auto& w : c.worlds) worlds.push_back({w.name, worldgen::load_world((rf.worlds() / w.name).string())});
  add_friction_worlds(c, rf, world_key, stages, worlds);

  // labelled trajectories in every world (collect resumes shard by shard by itself)
  std::string collect_key = world_key;
  for (const auto& w : c.worlds) collect_key += collect_config_hash(c, w.name);
  collect_key = files::digest(collect_key);
  // data only for models this run trains
  const bool trains = !c.experiment.models.empty() && c.experiment.models_from.empty();
  if (!trains) spdlog::info("no models to train here: no data collected");
  if (!c.experiment.models_from.empty()) spdlog::info("driving the models of run '{}' ({})", c.experiment.models_from, rf.models_dir.string());
  if (trains) stages.run("collect", collect_key, [&] {
    CollectOptions o;
    o.out_dir = rf.data().string();
    o.workers = c.threads;
    CollectResult r = collect(c, worlds, o);
    spdlog::info("collect: {} samples in {} new shards ({} already complete), {:.1f} s", r.samples_written, r.shards_written,
                 r.shards_skipped, r.seconds);
  });
  if (trains) stages.run("inspect", collect_key, [&] {
    for (const auto& w : worlds)
      if (fs::exists(rf.data(w.name) / "manifest.json")) inspect_dataset(rf.data(w.name).string(), InspectOptions{});
  });

  if (trains) train_and_evaluate(c, rf, collect_key, stages);
  // the smaller training sets first when some of them drive (table III), else after the drives (table II sooner)
  const bool sweep_drives = !c.experiment.drive_fractions.empty();
  if (trains && sweep_drives) sweep_training_sets(c, rf, collect_key, stages);
  run_drive_stages(lc, rf, worlds, world_key, stages);
  if (trains && !sweep_drives) sweep_training_sets(c, rf, collect_key, stages);
  stages.run("report", files::digest(stages.history() + dump(c) + build::kVersion), [&] { write_experiment_report(lc, rf); });
}

void report(const LoadedConfig& lc, const std::string& runs_dir) {
  const TcvaConfig& c = lc.config;
  const RunFolder rf = RunFolder::of(c, runs_dir);
  if (!fs::exists(rf.worlds())) throw std::invalid_argument("no run folder with worlds at " + rf.dir.string() + " (tcva run first)");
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
  write_experiment_report(lc, rf);
}

}  // namespace tcva::pipelines
