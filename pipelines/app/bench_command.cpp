// `tcva bench`: speed of simulation, collection, training and planning, as
// medians over repeated blocks (docs/speed.md)
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "command.h"
#include "tcva/learn/train.h"
#include "tcva/pipelines/build_info.h"
#include "tcva/pipelines/config.h"
#include "tcva/pipelines/loop/drive.h"
#include "tcva/pipelines/run/commands.h"
#include "tcva/pipelines/run_folder.h"

namespace tcva::app {

namespace {

void print_sim(const nlohmann::json& r) {
  fmt::print("world {} ({} obstacles), {} at {} Hz physics / {} Hz control, {} on one core\n", r["world"].get<std::string>(),
             r["obstacles"].get<int>(), r["image"].get<std::string>(), r["physics_rate_hz"].get<double>(),
             r["control_rate_hz"].get<double>(), r["statistic"].get<std::string>());
  fmt::print("  control steps/s (render + physics): {:.0f}\n", r["control_steps_per_s"].get<double>());
  fmt::print("  frames/s (render only):             {:.0f}\n", r["frames_per_s"].get<double>());
  fmt::print("  physics steps/s:                    {:.0f}\n", r["physics_steps_per_s"].get<double>());
}

}  // namespace

Command add_bench(CLI::App& app, Shared& shared) {
  struct Options {
    std::string target, world, config, data;
    bool json = false;
    int blocks = 5, steps = 300, samples = 600, threads = 2;
    std::vector<int> hidden{64, 128};
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("bench", "measure speed; prints medians over repeated blocks");
  cmd->add_option("TARGET", o->target, "what to measure")->required()->check(CLI::IsMember({"sim", "collect", "train", "plan"}));
  cmd->add_option("--config", o->config, "config whose world, vehicle and camera are used (default: the source tree's configs/quickstart.yaml)");
  cmd->add_option("--world", o->world, "world of the config (default: the first)");
  cmd->add_option("--blocks", o->blocks, "timed blocks")->check(CLI::Range(1, 1000));
  cmd->add_option("--steps", o->steps, "control steps per block")->check(CLI::Range(10, 1000000));
  cmd->add_option("--samples", o->samples, "collect: samples per worker")->check(CLI::Range(10, 10000000));
  cmd->add_option("--data", o->data, "train: dataset folder (default: runs/<name>/data/<train.world>); "
                  "the config's train.precision applies (--set train.precision=fp32 for fp32)");
  cmd->add_flag("--json", o->json, "print one JSON object");
  add_runs(cmd, shared, "train: for the default data");
  cmd->add_option("--hidden", o->hidden, "plan: LSTM widths to measure")->delimiter(',');
  cmd->add_option("--threads", o->threads, "plan: torch threads")->check(CLI::Range(1, 256));
  add_set(cmd, shared);
  return {cmd, [o, &shared] {
            if (o->json) spdlog::set_level(spdlog::level::warn);
            // the default config from any folder: the source tree's the binary was built from
            if (o->config.empty()) o->config = (std::filesystem::path(pipelines::build::source_dir()) / "configs" / "quickstart.yaml").string();
            auto cfg = pipelines::load_config(o->config, shared.overrides).config;
            nlohmann::json result;
            if (o->target == "train") {
              const pipelines::RunFolder run(std::filesystem::path(shared.runs_dir) / cfg.name);
              const std::string data = !o->data.empty() ? o->data : run.data(cfg.train.world).string();
              result = learn::bench_train(cfg.model, data, cfg.train.batch, cfg.train.threads > 0 ? cfg.train.threads : 2, o->steps / 10,
                                          cfg.train.precision);
            } else if (o->target == "plan") {
              result = pipelines::bench_plan(cfg, o->hidden, o->threads, o->blocks * 4);
            } else if (o->target == "collect") {
              result = pipelines::bench_collect(cfg, o->samples);
            } else {
              result = pipelines::bench_sim(cfg, o->world, o->blocks, o->steps);
              if (!o->json) {
                print_sim(result);
                return 0;
              }
            }
            std::cout << (o->json ? result.dump() : result.dump(2)) << "\n";
            return 0;
          }};
}

}  // namespace tcva::app
