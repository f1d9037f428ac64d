// `tcva run`: every stage of an experiment into runs/<name>/, each skipped
// when the digest of its inputs matches its stamp, so an interrupted run
// resumes and a finished one is a no-op. The stages, in order: provenance,
// worldgen, collect, inspect, train (per model and seed), evaluate (per model,
// seed and set), overlays, report (experiment_report.cpp).
#include <fmt/format.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "build_info.h"
#include "run_folder.h"
#include "tcva/files/files.h"
#include "tcva/learn/train.h"
#include "tcva/pipelines/collect.h"
#include "tcva/pipelines/inspect.h"
#include "tcva/pipelines/overlays.h"
#include "tcva/pipelines/progress.h"
#include "tcva/pipelines/stages.h"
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

// a run folder's stages: stamps (stages/<stage>.done holds the digest of the
// stage's inputs) and wall times (timing.json: seconds of work per stage,
// summed over the runs that did it)
class Stages {
 public:
  Stages(fs::path dir, bool force) : dir_(std::move(dir)), force_(force) {
    const fs::path t = dir_ / "timing.json";
    if (!force && fs::exists(t)) timing_ = nlohmann::json::parse(files::read(t.string()));
  }
  // runs `work` unless the stage's stamp holds `key`; returns whether it ran
  template <class F>
  bool run(const std::string& stage, const std::string& key, F&& work) {
    history_ += stage + "=" + key + "\n";
    if (!force_ && files::read_if_exists((dir_ / "stages" / (stage + ".done")).string()) == key + "\n") {
      spdlog::info("stage {}: up to date, skipped", stage);
      return false;
    }
    const auto t0 = std::chrono::steady_clock::now();
    work();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    timing_[stage] = timing_.value(stage, 0.0) + s;
    files::write_atomic((dir_ / "timing.json").string(), timing_.dump(2) + "\n");
    files::write_atomic((dir_ / "stages" / (stage + ".done")).string(), key + "\n");
    spdlog::info("stage {}: done in {:.1f} s", stage, s);
    return true;
  }
  // the digest of every stage's inputs so far: a stage that depends on all of them (the report) keys on it
  std::string history() const { return files::digest(history_); }

 private:
  fs::path dir_;
  bool force_;
  nlohmann::json timing_ = nlohmann::json::object();
  std::string history_;
};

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
learn::ModelConfig model_config(const TcvaConfig& c, const std::string& type) {
  learn::ModelConfig mc = c.model;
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

}  // namespace

void run(const LoadedConfig& lc, const std::string& runs_dir, bool force) {
  const TcvaConfig& c = lc.config;
  const RunFolder rf(fs::path(runs_dir) / c.name);
  fs::create_directories(rf.dir);
  auto file_log = std::make_shared<spdlog::sinks::basic_file_sink_mt>((rf.dir / "run.log").string());
  spdlog::default_logger()->sinks().push_back(file_log);
  spdlog::info("run '{}' from {} -> {}", c.name, lc.file, rf.dir.string());
  write_provenance(lc, rf.dir);
  if (force) {
    // --force redoes every stage; data of another config is replaced rather than mixed
    spdlog::info("--force: redoing every stage, replacing data/ and models/");
    for (const fs::path& p : {rf.dir / "data", rf.dir / "models", rf.dir / "stages", rf.dir / "timing.json", rf.overlays(),
                             rf.plots(), rf.dir / "results.json"})
      fs::remove_all(p);
  }
  Stages stages(rf.dir, force);

  // worlds
  const std::string world_key = files::digest(std::string(build::kVersion) + c.name + schema::emit(schema::to_yaml(c.worlds)));
  stages.run("worldgen", world_key, [&] { write_worlds(c, rf.worlds().string()); });
  std::vector<NamedWorld> worlds;
  for (const auto& w : c.worlds) worlds.push_back({w.name, worldgen::load_world((rf.worlds() / w.name).string())});

  // labelled trajectories in every world (collect resumes shard by shard by itself)
  std::string collect_key = world_key;
  for (const auto& w : c.worlds) collect_key += collect_config_hash(c, w.name);
  collect_key = files::digest(collect_key);
  stages.run("collect", collect_key, [&] {
    CollectOptions o;
    o.out_dir = rf.data().string();
    o.workers = c.threads;
    CollectResult r = collect(c, worlds, o);
    spdlog::info("collect: {} samples in {} new shards ({} already complete), {:.1f} s", r.samples_written, r.shards_written,
                 r.shards_skipped, r.seconds);
  });
  stages.run("inspect", collect_key, [&] {
    for (const auto& w : worlds)
      if (fs::exists(rf.data(w.name) / "manifest.json")) inspect_dataset(rf.data(w.name).string(), InspectOptions{});
  });

  // every model of every seed, then each evaluated on its training and
  // validation split and on the test world, beside the baselines
  const auto& ex = c.experiment;
  const bool has_test = !c.train.test_world.empty();
  if (!ex.models.empty()) {
    if (ex.seeds.empty()) throw std::invalid_argument("experiment.models names models but experiment.seeds is empty");
    if (!fs::exists(rf.data(c.train.world) / "manifest.json"))
      throw std::invalid_argument("train.world '" + c.train.world + "' has no dataset in " + rf.data().string());
    const std::size_t total = ex.models.size() * ex.seeds.size();
    std::size_t done = 0;
    const auto t0 = std::chrono::steady_clock::now();
    // seed by seed, every model of a seed before the next seed, so that a run cut short
    // still compares all models (over fewer seeds)
    for (auto seed : ex.seeds)
      for (const auto& type : ex.models) {
        const learn::ModelConfig mc = model_config(c, type);
        const learn::TrainConfig tc = train_config(c, seed);
        const fs::path out = rf.model(type, seed);
        const std::string key = files::digest(schema::to_yaml_string(mc) + schema::to_yaml_string(tc) + collect_key);
        const std::string item = fmt::format("train_{}_seed{}", type, seed);
        stages.run(item, key, [&] {
          learn::TrainOptions o;
          o.train_dir = rf.data(c.train.world).string();
          o.test_dir = has_test ? rf.data(c.train.test_world).string() : "";
          o.out_dir = out.string();
          Progress bar(0, true, fmt::format("train {} seed {}", type, seed));
          o.on_batch = [&bar](long long d, long long n) { bar.update(d, n); };
          learn::train(mc, tc, o);
          bar.finish();
        });
        ++done;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        spdlog::info("train: {}/{} models, {:.0f} s elapsed, ETA {:.0f} s", done, total, elapsed,
                     elapsed / static_cast<double>(done) * static_cast<double>(total - done));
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
          if (set.world.empty()) continue;
          stages.run(fmt::format("evaluate_{}_seed{}_{}", type, seed, set.name), best_key,
                     [&] { learn::evaluate(best, rf.data(set.world).string(), (out / set.name).string(), set.subset); });
        }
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
  stages.run("report", files::digest(stages.history() + dump(c) + build::kVersion), [&] { write_experiment_report(lc, rf); });
}

void report(const LoadedConfig& lc, const std::string& runs_dir) {
  const TcvaConfig& c = lc.config;
  const RunFolder rf(fs::path(runs_dir) / c.name);
  if (!fs::exists(rf.worlds())) throw std::invalid_argument("no run folder with worlds at " + rf.dir.string() + " (tcva run first)");
  // fig. 5 as soon as the first seed's models exist (tcva run draws it after the last seed)
  const auto& ex = c.experiment;
  if (ex.overlays > 0 && !ex.seeds.empty() && !ex.models.empty() && !fs::exists(rf.overlays() / "validation.png")) {
    std::vector<LabelledCheckpoint> models;
    for (const auto& type : ex.models) models.push_back({model_label(type), (rf.model(type, ex.seeds.front()) / "best").string()});
    const bool ready = std::all_of(models.begin(), models.end(),
                                   [](const LabelledCheckpoint& m) { return fs::exists(m.checkpoint_dir + "/state.json"); });
    if (ready) write_fig5(c, rf, models);
  }
  write_experiment_report(lc, rf);
}

}  // namespace tcva::pipelines
