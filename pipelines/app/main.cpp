// tcva: the command line of the project. Every subcommand takes a YAML config
// (see configs/) and `--set key=value` overrides; bad input exits with code 2
// and a message naming the file, line and key.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <malloc.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <iostream>
#include <sstream>

#include "tcva/base/error.h"
#include "tcva/base/interrupt.h"
#include "tcva/dataset/dataset.h"
#include "tcva/learn/train.h"
#include "tcva/pipelines/config.h"
#include "tcva/pipelines/loop/collect.h"
#include "tcva/pipelines/loop/drive.h"
#include "tcva/pipelines/loop/inspect.h"
#include "tcva/pipelines/loop/progress.h"
#include "tcva/pipelines/loop/worlds.h"
#include "tcva/pipelines/report/overlays.h"
#include "tcva/pipelines/run/commands.h"
#include "tcva/plan/planner.h"
#include "tcva/schema/errors.h"
#include "tcva/schema/yaml_archive.h"
#include "tcva/worldgen/world_io.h"

namespace {

using namespace tcva;

int explain_config() {
  for (const auto& r : schema::explain(pipelines::TcvaConfig{})) {
    if (r.type == "section" || r.type == "list")
      fmt::print("\n{}  ({})  {}\n", r.key, r.type, r.doc);
    else
      fmt::print("  {:<48} {:<16} {:<12} {:<18} {}\n", r.key, r.type, r.value, r.accepts, r.doc);
  }
  return 0;
}

std::optional<worldgen::Pose2> parse_start(const std::string& s) {
  if (s.empty()) return std::nullopt;
  std::stringstream ss(s);
  worldgen::Pose2 p;
  char c1 = 0, c2 = 0;
  if (!(ss >> p.x >> c1 >> p.y >> c2 >> p.yaw) || c1 != ',' || c2 != ',' || !ss.eof())
    throw schema::ConfigError("--start", 0, 0, "", "expected X,Y,YAW (metres, metres, radians), got '" + s + "'");
  return p;
}

// the command line that picks up interrupted work: the same one, without
// --force (which would throw away what was kept)
std::string resume_command(int argc, char** argv, const std::vector<std::string>& drop = {"--force"}) {
  std::string cmd;
  for (int k = 0; k < argc; ++k) {
    const std::string a = argv[k];
    if (std::find(drop.begin(), drop.end(), a) != drop.end()) continue;
    const bool plain = a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=,:") == std::string::npos;
    cmd += (cmd.empty() ? "" : " ") + (plain && !a.empty() ? a : "'" + a + "'");
  }
  return cmd;
}

}  // namespace

int main(int argc, char** argv) {
  // Ctrl-C and SIGTERM stop long work at its next safe point (base/interrupt.h)
  interrupt::install_handlers();
  // large buffers (episodes of images, later tensors) are reused from the heap
  // instead of being mapped and faulted in afresh each time
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  CLI::App app{"tcva: trajectory-constrained visual attention, from simulated worlds to planning"};
  app.require_subcommand(1);
  std::vector<std::string> overrides;
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}));

  std::string config_path;
  auto* config_cmd = app.add_subcommand("config", "print the resolved config, or document every key with --explain");
  bool explain = false;
  config_cmd->add_option("CONFIG", config_path, "YAML config");
  config_cmd->add_flag("--explain", explain, "list every key with its type, default, range and meaning");
  config_cmd->add_option("--set", overrides, "override KEY=VALUE (repeatable)");

  std::string out_dir, only_world;
  auto* worldgen_cmd = app.add_subcommand("worldgen", "generate the config's worlds into folders");
  worldgen_cmd->add_option("CONFIG", config_path, "YAML config")->required();
  worldgen_cmd->add_option("--out", out_dir, "output folder; each world goes to OUT/<world>/")->required();
  worldgen_cmd->add_option("--world", only_world, "only this world");
  worldgen_cmd->add_option("--set", overrides, "override KEY=VALUE (repeatable)");

  pipelines::SimOptions sim_opts;
  std::string start;
  auto* sim_cmd = app.add_subcommand("sim", "drive a scripted action sequence through a world folder");
  sim_cmd->add_option("WORLD_DIR", sim_opts.world_dir, "world folder written by `tcva worldgen`")->required();
  sim_cmd->add_option("--actions", sim_opts.actions_csv, "CSV with columns t,steer,throttle,lock")->required();
  sim_cmd->add_option("--out", sim_opts.out_csv, "trajectory CSV to write")->required();
  sim_cmd->add_option("--frames", sim_opts.frames_dir, "also write the camera frame seen before each step here");
  sim_cmd->add_option("--config", config_path, "vehicle, sim and camera settings (default: built-in defaults)");
  sim_cmd->add_option("--start", start, "start pose X,Y,YAW (default: the spawn region's centre)");
  sim_cmd->add_option("--set", overrides, "override KEY=VALUE (repeatable)");

  std::string collect_out, shard_spec;
  int workers = 0;
  auto* collect_cmd = app.add_subcommand("collect", "random exploration into HDF5 shards, one dataset folder per world");
  collect_cmd->add_option("CONFIG", config_path, "YAML config")->required();
  collect_cmd->add_option("--out", collect_out, "output folder; each world's dataset goes to OUT/<world>/")->required();
  collect_cmd->add_option("--workers", workers, "worker processes (default: one per core)")->check(CLI::Range(1, 256));
  collect_cmd->add_option("--shard", shard_spec, "make only shards k with k % N == I (cluster job arrays): I/N");
  collect_cmd->add_option("--set", overrides, "override KEY=VALUE (repeatable)");

  std::string inspect_dir, inspect_out;
  bool skip_bad = false;
  auto* dataset_cmd = app.add_subcommand("dataset", "look at datasets");
  dataset_cmd->require_subcommand(1);
  auto* inspect_cmd = dataset_cmd->add_subcommand("inspect", "counts, class balance, event rates, histograms, contact sheet");
  inspect_cmd->add_option("DIR", inspect_dir, "a world's dataset folder (with manifest.json)")->required();
  inspect_cmd->add_option("--out", inspect_out, "where inspect.json and contact_sheet.png go (default: DIR)");
  inspect_cmd->add_flag("--skip-bad", skip_bad, "leave bad shards out with a warning instead of failing");

  // training and evaluation; datasets default to the run folder's
  std::string train_data, test_data, train_out, model_type, checkpoint, eval_data, eval_out;
  std::optional<std::uint64_t> train_seed;
  std::optional<double> train_fraction;
  auto* train_cmd = app.add_subcommand("train", "train a model on a collected dataset");
  train_cmd->add_option("CONFIG", config_path, "YAML config")->required();
  train_cmd->add_option("--model", model_type, "model type (overrides model.type)")
      ->check(CLI::IsMember(learn::kModelTypes));
  train_cmd->add_option("--seed", train_seed, "seed (overrides train.seed)");
  train_cmd->add_option("--fraction", train_fraction, "share of the training samples (overrides train.fraction)");
  train_cmd->add_option("--data", train_data, "training dataset (default: runs/<name>/data/<train.world>)");
  train_cmd->add_option("--test", test_data, "test dataset (default: runs/<name>/data/<train.test_world>, none with --data)");
  train_cmd->add_option("--out", train_out, "output folder (default: runs/<name>/models/<type>_seed<seed>_frac<fraction>)");
  train_cmd->add_option("--set", overrides, "override KEY=VALUE (repeatable)");
  auto* eval_cmd = app.add_subcommand("evaluate", "the paper's metrics and baselines for a checkpoint on a dataset");
  eval_cmd->add_option("CONFIG", config_path, "YAML config")->required();
  eval_cmd->add_option("--checkpoint", checkpoint, "checkpoint folder (e.g. .../best)")->required();
  eval_cmd->add_option("--data", eval_data, "dataset folder (default: runs/<name>/data/<train.test_world>, else <train.world>)");
  eval_cmd->add_option("--out", eval_out, "where evaluation.json and .csv go (default: the checkpoint's folder)");
  std::string eval_subset = "all";
  eval_cmd->add_option("--subset", eval_subset, "samples: all, or the checkpoint's own train or validation split")
      ->check(CLI::IsMember({"all", "train", "validation"}));
  int overlays = 8;
  eval_cmd->add_option("--overlays", overlays, "attention overlays to draw (attention models)")->check(CLI::Range(0, 10000));
  eval_cmd->add_option("--set", overrides, "override KEY=VALUE (repeatable)");

  // closed-loop driving and tuning; the world defaults to the run folder's
  std::string drive_world, drive_ckpt, lock_ckpt, drive_out, drive_policy, drive_actions;
  std::vector<std::string> includes;
  std::optional<int> drive_episodes;
  std::optional<double> drive_seconds;
  auto* drive_cmd = app.add_subcommand("drive", "closed-loop episodes: render, plan, act, physics; metrics and pictures");
  drive_cmd->add_option("CONFIG", config_path, "YAML config")->required();
  drive_cmd->add_option("--checkpoint", drive_ckpt, "model checkpoint folder (policy planner)");
  drive_cmd->add_option("--lock-checkpoint", lock_ckpt, "lock model checkpoint folder (plan.lock two_stage)");
  drive_cmd->add_option("--world", drive_world, "world folder (default: runs/<name>/worlds/<drive.world>)");
  drive_cmd->add_option("--episodes", drive_episodes, "episodes (the first N seeds)")->check(CLI::Range(1, 1000000));
  drive_cmd->add_option("--seconds", drive_seconds, "episode length [s] (overrides drive.seconds)")->check(CLI::PositiveNumber);
  drive_cmd->add_option("--policy", drive_policy, "planner, random, straight, goal (steers at the world's goal) or scripted (overrides drive.policy)")
      ->check(CLI::IsMember({"planner", "random", "straight", "goal", "scripted"}));
  drive_cmd->add_option("--actions", drive_actions, "policy scripted: CSV with columns t,steer,throttle,lock");
  drive_cmd->add_option("--out", drive_out, "output folder (default: runs/<name>/drive/<policy>)");
  drive_cmd->add_option("--include", includes, "merge a YAML fragment (e.g. tune's best.yaml) before --set (repeatable)");
  drive_cmd->add_option("--set", overrides, "override KEY=VALUE (repeatable)");
  auto* tune_cmd = app.add_subcommand("tune", "NLopt over CEM hyperparameters, scored by closed-loop episodes");
  tune_cmd->add_option("CONFIG", config_path, "YAML config")->required();
  tune_cmd->add_option("--checkpoint", drive_ckpt, "model checkpoint folder")->required();
  tune_cmd->add_option("--lock-checkpoint", lock_ckpt, "lock model checkpoint folder (plan.lock two_stage)");
  tune_cmd->add_option("--world", drive_world, "world folder (default: runs/<name>/worlds/<tune.world>)");
  tune_cmd->add_option("--out", drive_out, "output folder (default: runs/<name>/tune)");
  tune_cmd->add_option("--include", includes, "merge a YAML fragment before --set (repeatable)");
  tune_cmd->add_option("--set", overrides, "override KEY=VALUE (repeatable)");

  std::string runs_dir = "runs";
  bool force = false, json_jobs = false;
  auto* run_cmd = app.add_subcommand("run", "run every stage of a config into runs/<name>/");
  run_cmd->add_option("CONFIG", config_path, "YAML config")->required();
  run_cmd->add_option("--runs", runs_dir, "parent folder of run folders");
  drive_cmd->add_option("--runs", runs_dir, "parent folder of run folders (for the default world and output)");
  tune_cmd->add_option("--runs", runs_dir, "parent folder of run folders (for the default world and output)");
  eval_cmd->add_option("--runs", runs_dir, "parent folder of run folders (for the default dataset)");
  train_cmd->add_option("--runs", runs_dir, "parent folder of run folders (for the default data and output)");
  run_cmd->add_flag("--force", force, "redo stages that are up to date");
  // the run as independent jobs (docs/cluster.md)
  bool list_jobs = false, wait = false;
  std::string job_id;
  auto* list_opt = run_cmd->add_flag("--list-jobs", list_jobs, "print the run's jobs in dependency order: ID, phase, needs, state, command");
  run_cmd->add_flag("--json", json_jobs, "with --list-jobs: as JSON, with each phase's resources")->needs(list_opt);
  auto* job_opt = run_cmd->add_option("--job", job_id, "run one job of --list-jobs (claimed, so that any number of processes can share the run)");
  run_cmd->add_flag("--wait", wait, "with --job: wait while the jobs it needs are in hand elsewhere")->needs(job_opt);
  job_opt->excludes(list_opt);
  run_cmd->get_option("--force")->excludes(job_opt)->excludes(list_opt);
  auto* report_cmd = app.add_subcommand("report", "write report.md and report.html from what a run folder holds now");
  report_cmd->add_option("CONFIG", config_path, "YAML config")->required();
  report_cmd->add_option("--runs", runs_dir, "parent folder of run folders");
  report_cmd->add_option("--set", overrides, "override KEY=VALUE (repeatable)");
  run_cmd->add_option("--set", overrides, "override KEY=VALUE (repeatable)");

  std::string bench_target, bench_world, bench_config;
  bool json = false;
  int blocks = 5, steps = 300, bench_samples = 600;
  auto* bench_cmd = app.add_subcommand("bench", "measure speed; prints medians over repeated blocks");
  bench_cmd->add_option("TARGET", bench_target, "what to measure")->required()->check(CLI::IsMember({"sim", "collect", "train", "plan"}));
  bench_cmd->add_option("--config", bench_config, "config whose world, vehicle and camera are used")->default_val("configs/quickstart.yaml");
  bench_cmd->add_option("--world", bench_world, "world of the config (default: the first)");
  bench_cmd->add_option("--blocks", blocks, "timed blocks")->check(CLI::Range(1, 1000));
  bench_cmd->add_option("--steps", steps, "control steps per block")->check(CLI::Range(10, 1000000));
  bench_cmd->add_option("--samples", bench_samples, "collect: samples per worker")->check(CLI::Range(10, 10000000));
  bench_cmd->add_option("--data", train_data, "train: dataset folder (default: runs/<name>/data/<train.world>)");
  bench_cmd->add_flag("--json", json, "print one JSON object");
  bench_cmd->add_option("--runs", runs_dir, "train: parent folder of run folders (for the default data)");
  std::vector<int> bench_hidden{64, 128};
  int bench_threads = 2;
  bench_cmd->add_option("--hidden", bench_hidden, "plan: LSTM widths to measure")->delimiter(',');
  bench_cmd->add_option("--threads", bench_threads, "plan: torch threads")->check(CLI::Range(1, 256));
  bench_cmd->add_option("--set", overrides, "override KEY=VALUE (repeatable)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  spdlog::set_level(spdlog::level::from_str(log_level));
  spdlog::set_pattern("[%H:%M:%S.%e] %^%l%$ %v");

  try {
    if (config_cmd->parsed()) {
      if (explain) return explain_config();
      if (config_path.empty()) throw schema::ConfigError("", 0, 0, "", "tcva config needs a CONFIG (or --explain)");
      std::cout << pipelines::dump(pipelines::load_config(config_path, overrides).config);
    } else if (worldgen_cmd->parsed()) {
      pipelines::write_worlds(pipelines::load_config(config_path, overrides).config, out_dir, only_world);
    } else if (sim_cmd->parsed()) {
      // built-in defaults without --config, checked as a file's would be
      const pipelines::TcvaConfig cfg =
          (config_path.empty() ? pipelines::load_defaults("sim", overrides) : pipelines::load_config(config_path, overrides)).config;
      sim_opts.start = parse_start(start);
      pipelines::simulate(cfg, sim_opts);
    } else if (collect_cmd->parsed()) {
      auto cfg = pipelines::load_config(config_path, overrides).config;
      pipelines::CollectOptions o;
      o.out_dir = collect_out;
      o.workers = workers > 0 ? workers : cfg.threads;
      if (!shard_spec.empty()) std::tie(o.shard_index, o.shard_count) = pipelines::parse_shard_spec(shard_spec);
      auto r = pipelines::collect(cfg, pipelines::build_worlds(cfg), o);
      spdlog::info("collect: {} samples in {} shards written, {} shards already complete, {:.1f} s", r.samples_written,
                   r.shards_written, r.shards_skipped, r.seconds);
    } else if (inspect_cmd->parsed()) {
      pipelines::InspectOptions o;
      o.out_dir = inspect_out;
      o.skip_bad = skip_bad;
      std::cout << pipelines::inspect_summary(pipelines::inspect_dataset(inspect_dir, o));
    } else if (train_cmd->parsed()) {
      auto cfg = pipelines::load_config(config_path, overrides).config;
      if (!model_type.empty()) cfg.model.type = model_type;
      if (train_seed) cfg.train.seed = *train_seed;
      if (train_fraction) cfg.train.fraction = *train_fraction;
      const std::filesystem::path run = std::filesystem::path(runs_dir) / cfg.name;
      learn::TrainOptions o;
      o.train_dir = !train_data.empty() ? train_data : (run / "data" / cfg.train.world).string();
      // an explicit --data takes no test set from the run folder unless --test names one
      o.test_dir = !test_data.empty()                                ? test_data
                   : !train_data.empty() || cfg.train.test_world.empty() ? ""
                                                                     : (run / "data" / cfg.train.test_world).string();
      o.out_dir = !train_out.empty() ? train_out
                                     : (run / "models" / fmt::format("{}_seed{}_frac{}", cfg.model.type, cfg.train.seed, cfg.train.fraction)).string();
      pipelines::Progress bar(0, true, "train " + cfg.model.type);
      o.on_batch = [&bar](long long done, long long total) { bar.update(done, total); };
      auto r = learn::train(cfg.model, cfg.train, o);
      bar.finish();
      spdlog::info("train: {} epochs, best validation loss {:.4f} at epoch {} -> {}/best", r.epochs_done, r.best_validation_loss,
                   r.best_epoch, o.out_dir);
    } else if (eval_cmd->parsed()) {
      // the config (with --set) gives the default dataset and the threads
      const auto cfg = pipelines::load_config(config_path, overrides).config;
      if (eval_data.empty())
        eval_data = (std::filesystem::path(runs_dir) / cfg.name / "data" / (cfg.train.test_world.empty() ? cfg.train.world : cfg.train.test_world)).string();
      if (cfg.train.threads > 0) plan::set_torch_threads(cfg.train.threads);
      const std::string out = eval_out.empty() ? checkpoint : eval_out;
      const learn::Subset subset = eval_subset == "train"        ? learn::Subset::train
                                   : eval_subset == "validation" ? learn::Subset::validation
                                                                 : learn::Subset::all;
      auto j = learn::evaluate(checkpoint, eval_data, out, subset);
      if (overlays > 0)
        pipelines::write_attention_overlays(checkpoint, eval_data, (std::filesystem::path(out) / "overlays").string(), overlays, subset);
      std::cout << j.dump(2) << "\n";
    } else if (drive_cmd->parsed() || tune_cmd->parsed()) {
      auto cfg = pipelines::load_config(config_path, overrides, includes).config;
      const bool tuning = tune_cmd->parsed();
      if (!drive_policy.empty()) cfg.drive.policy = drive_policy;
      if (drive_seconds) cfg.drive.seconds = *drive_seconds;
      if (drive_episodes) cfg.drive.seeds = pipelines::episode_seeds(cfg.drive, *drive_episodes);
      const std::filesystem::path run = std::filesystem::path(runs_dir) / cfg.name;
      const std::string world_dir = !drive_world.empty() ? drive_world : (run / "worlds" / (tuning ? cfg.tune.world : cfg.drive.world)).string();
      worldgen::World world = worldgen::load_world(world_dir);
      pipelines::DriveOptions o;
      o.checkpoint = drive_ckpt;
      o.lock_checkpoint = lock_ckpt;
      o.actions_csv = drive_actions;
      if (tuning) {
        o.out_dir = !drive_out.empty() ? drive_out : (run / "tune").string();
        auto j = pipelines::tune(cfg, world, o);
        std::cout << j.dump(2) << "\n";
        spdlog::info("tune: trace and best.yaml in {}", o.out_dir);
      } else {
        o.out_dir = !drive_out.empty() ? drive_out : (run / "drive" / cfg.drive.policy).string();
        auto r = pipelines::drive(cfg, world, o);
        std::cout << r.summary.dump(2) << "\n";
        spdlog::info("drive: {} episodes -> {}", r.episodes.size(), o.out_dir);
      }
    } else if (run_cmd->parsed()) {
      const pipelines::LoadedConfig lc = pipelines::load_config(config_path, overrides);
      if (list_jobs) std::cout << pipelines::list_jobs(lc, runs_dir, resume_command(argc, argv, {"--list-jobs", "--json"}), json_jobs);
      else if (!job_id.empty()) pipelines::run_one_job(lc, runs_dir, job_id, wait);
      else pipelines::run(lc, runs_dir, force);
    } else if (report_cmd->parsed()) {
      pipelines::report(pipelines::load_config(config_path, overrides), runs_dir);
    } else if (bench_cmd->parsed()) {
      if (json) spdlog::set_level(spdlog::level::warn);
      auto cfg = pipelines::load_config(bench_config, overrides).config;
      if (bench_target == "train") {
        const std::string data = !train_data.empty() ? train_data : (std::filesystem::path(runs_dir) / cfg.name / "data" / cfg.train.world).string();
        nlohmann::json result = learn::bench_train(cfg.model, data, cfg.train.batch, cfg.train.threads > 0 ? cfg.train.threads : 2, steps / 10);
        std::cout << (json ? result.dump() : result.dump(2)) << "\n";
        return 0;
      }
      if (bench_target == "plan") {
        nlohmann::json result = pipelines::bench_plan(cfg, bench_hidden, bench_threads, blocks * 4);
        std::cout << (json ? result.dump() : result.dump(2)) << "\n";
        return 0;
      }
      if (bench_target == "collect") {
        nlohmann::json result = pipelines::bench_collect(cfg, bench_samples);
        std::cout << (json ? result.dump() : result.dump(2)) << "\n";
        return 0;
      }
      nlohmann::json result = pipelines::bench_sim(cfg, bench_world, blocks, steps);
      if (json) {
        std::cout << result.dump() << "\n";
      } else {
        fmt::print("world {} ({} obstacles), {} at {} Hz physics / {} Hz control, {} on one core\n",
                   result["world"].get<std::string>(), result["obstacles"].get<int>(), result["image"].get<std::string>(),
                   result["physics_rate_hz"].get<double>(), result["control_rate_hz"].get<double>(), result["statistic"].get<std::string>());
        fmt::print("  control steps/s (render + physics): {:.0f}\n", result["control_steps_per_s"].get<double>());
        fmt::print("  frames/s (render only):             {:.0f}\n", result["frames_per_s"].get<double>());
        fmt::print("  physics steps/s:                    {:.0f}\n", result["physics_steps_per_s"].get<double>());
      }
    }
  } catch (const Interrupted& e) {
    // what is complete stays; the same command goes on from it (run, collect and
    // train resume where they stopped, a drive or tune starts again)
    spdlog::warn("{}; what was complete is kept. To go on: {}", e.what(), resume_command(argc, argv));
    return e.exit_code();
  } catch (const Error& e) {
    // config, dataset, checkpoint, divergence: each carries its exit code
    spdlog::error("{}", e.what());
    return e.exit_code();
  } catch (const std::invalid_argument& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  } catch (const YAML::Exception& e) {
    spdlog::error("YAML: {}", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return kExitBug;
  }
  return 0;
}
