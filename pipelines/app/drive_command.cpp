// `tcva drive` and `tcva tune`: closed-loop episodes in a world, and NLopt over
// the CEM's parameters scored by such episodes. Default paths are the run
// folder's (RunFolder): drive/<world>/<who>/ and tune/<who>/, as `tcva run` writes them.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "command.h"
#include "summary_tables.h"
#include "tcva/pipelines/config.h"
#include "tcva/pipelines/loop/drive.h"
#include "tcva/pipelines/run_folder.h"
#include "tcva/worldgen/world_io.h"

namespace fs = std::filesystem;

namespace tcva::app {

namespace {

struct Options {
  std::string config, checkpoint, lock_checkpoint, world, out, policy, actions;
  std::vector<std::string> includes;
  std::optional<int> episodes;
  std::optional<double> seconds;
  bool json = false;  // drive: print summary.json instead of the table
};

// who drives, as the run folder names it: a model's folder (models/<type>_seed<s>/best -> <type>_seed<s>), else the policy
std::string who(const Options& o, pipelines::DrivePolicy policy) {
  if (policy != pipelines::DrivePolicy::planner || o.checkpoint.empty()) return schema::name_of(policy);
  fs::path p = fs::path(o.checkpoint).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename() == "best" ? p.parent_path().filename().string() : p.filename().string();
}

// the world folder (--world, else the run's world of that name) and the model's checkpoints
std::string world_folder(const Options& o, const pipelines::RunFolder& run, const std::string& world) {
  return !o.world.empty() ? o.world : (run.worlds() / world).string();
}
pipelines::DriveOptions model_options(const Options& o) {
  pipelines::DriveOptions d;
  d.checkpoint = o.checkpoint;
  d.lock_checkpoint = o.lock_checkpoint;
  return d;
}

void add_model_options(CLI::App* cmd, Options& o) {
  cmd->add_option("--lock-checkpoint", o.lock_checkpoint, "lock model checkpoint folder (plan.lock two_stage)");
  cmd->add_option("--include", o.includes, "merge a YAML fragment (e.g. tune's best.yaml) before --set (repeatable)");
}

}  // namespace

Command add_drive(CLI::App& app, Shared& shared) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("drive", "closed-loop episodes: render, plan, act, physics; metrics and pictures");
  cmd->add_option("CONFIG", o->config, "YAML config")->required();
  cmd->add_option("--checkpoint", o->checkpoint, "model checkpoint folder (policy planner)");
  add_model_options(cmd, *o);
  cmd->add_option("--world", o->world, "world folder (default: runs/<name>/worlds/<drive.world>)");
  cmd->add_option("--episodes", o->episodes, "episodes (the first N seeds)")->check(CLI::Range(1, 1000000));
  cmd->add_option("--seconds", o->seconds, "episode length [s] (overrides drive.seconds)")->check(CLI::PositiveNumber);
  cmd->add_option("--policy", o->policy, "planner, random, straight, goal (steers at the world's goal) or scripted (overrides drive.policy)")
      ->check(CLI::IsMember(schema::enum_choices<pipelines::DrivePolicy>()));
  cmd->add_option("--actions", o->actions, "policy scripted: CSV with columns t,steer,throttle,lock");
  cmd->add_option("--out", o->out, "output folder (default: runs/<name>/drive/<world>/<who>, who the policy or the checkpoint's model)");
  cmd->add_flag("--json", o->json, "print summary.json instead of the table");
  add_set(cmd, shared);
  add_runs(cmd, shared, "for the default world and output");
  return {cmd, [o, &shared] {
            auto cfg = pipelines::load_config(o->config, shared.overrides, o->includes).config;
            if (!o->policy.empty()) cfg.drive.policy = schema::enum_value<pipelines::DrivePolicy>(o->policy);
            if (o->seconds) cfg.drive.seconds = *o->seconds;
            if (o->episodes) cfg.drive.seeds = pipelines::episode_seeds(cfg.drive, *o->episodes);
            const pipelines::RunFolder run(fs::path(shared.runs_dir) / cfg.name);
            const std::string world_dir = world_folder(*o, run, cfg.drive.world);
            const std::string world_name = fs::path(world_dir).lexically_normal().filename().string();
            pipelines::DriveOptions d = model_options(*o);
            d.threads = cfg.threads;
            d.actions_csv = o->actions;
            d.out_dir = !o->out.empty() ? o->out : run.drive(world_name, who(*o, cfg.drive.policy)).string();
            auto r = pipelines::drive(cfg, worldgen::load_world(world_dir), d);
            if (o->json) std::cout << r.summary.dump(2) << "\n";
            else std::cout << drive_table(r.summary);
            spdlog::info("drive: {} episodes -> {}", r.episodes.size(), d.out_dir);
            return 0;
          }};
}

Command add_tune(CLI::App& app, Shared& shared) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("tune", "NLopt over CEM hyperparameters, scored by closed-loop episodes");
  cmd->add_option("CONFIG", o->config, "YAML config")->required();
  cmd->add_option("--checkpoint", o->checkpoint, "model checkpoint folder")->required();
  add_model_options(cmd, *o);
  cmd->add_option("--world", o->world, "world folder (default: runs/<name>/worlds/<tune.world>)");
  cmd->add_option("--out", o->out, "output folder (default: runs/<name>/tune/<who>, who the checkpoint's model)");
  add_set(cmd, shared);
  add_runs(cmd, shared, "for the default world and output");
  return {cmd, [o, &shared] {
            auto cfg = pipelines::load_config(o->config, shared.overrides, o->includes).config;
            const pipelines::RunFolder run(fs::path(shared.runs_dir) / cfg.name);
            const std::string world_dir = world_folder(*o, run, cfg.tune.world);
            pipelines::DriveOptions d = model_options(*o);
            d.threads = cfg.threads;
            d.out_dir = !o->out.empty() ? o->out : run.tune(who(*o, pipelines::DrivePolicy::planner)).string();
            auto j = pipelines::tune(cfg, worldgen::load_world(world_dir), d);
            std::cout << j.dump(2) << "\n";
            spdlog::info("tune: trace and best.yaml in {}", d.out_dir);
            return 0;
          }};
}

}  // namespace tcva::app
