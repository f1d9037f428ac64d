// `tcva collect` and `tcva dataset inspect`: random exploration into HDF5
// shards, and a look at what a dataset holds
#include <spdlog/spdlog.h>

#include <iostream>
#include <memory>
#include <tuple>

#include "command.h"
#include "tcva/pipelines/config.h"
#include "tcva/pipelines/loop/collect.h"
#include "tcva/pipelines/loop/inspect.h"
#include "tcva/pipelines/loop/worlds.h"

namespace tcva::app {

Command add_collect(CLI::App& app, Shared& shared) {
  struct Options {
    std::string config, out, shard;
    int workers = 0;
    bool verify = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("collect", "random exploration into HDF5 shards, one dataset folder per world");
  cmd->add_option("CONFIG", o->config, "YAML config")->required();
  cmd->add_option("--out", o->out, "output folder; each world's dataset goes to OUT/<world>/")->required();
  cmd->add_option("--workers", o->workers, "worker processes (default: one per core)")->check(CLI::Range(1, 256));
  cmd->add_option("--shard", o->shard, "make only shards k with k % N == I (cluster job arrays): I/N");
  cmd->add_flag("--verify", o->verify, "check every complete shard's SHA-256 too (its size is always checked); a damaged one is made again");
  add_set(cmd, shared);
  return {cmd, [o, &shared] {
            auto cfg = pipelines::load_config(o->config, shared.overrides).config;
            pipelines::CollectOptions co;
            co.out_dir = o->out;
            co.workers = o->workers > 0 ? o->workers : cfg.threads;
            co.verify = o->verify;
            if (!o->shard.empty()) std::tie(co.shard_index, co.shard_count) = pipelines::parse_shard_spec(o->shard);
            auto r = pipelines::collect(cfg, pipelines::build_worlds(cfg), co);
            spdlog::info("collect: {} samples in {} shards written ({} of them damaged shards made again), {} shards already complete, {:.1f} s",
                         r.samples_written, r.shards_written, r.shards_repaired, r.shards_skipped, r.seconds);
            return 0;
          }};
}

Command add_dataset(CLI::App& app, Shared&) {
  struct Options {
    pipelines::InspectOptions inspect;
    std::string dir;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("dataset", "look at datasets");
  cmd->require_subcommand(1);
  auto* inspect = cmd->add_subcommand("inspect", "counts, class balance, event rates, histograms, contact sheet");
  inspect->add_option("DIR", o->dir, "a world's dataset folder (with manifest.json)")->required();
  inspect->add_option("--out", o->inspect.out_dir, "where inspect.json and contact_sheet.png go (default: DIR)");
  inspect->add_flag("--skip-bad", o->inspect.skip_bad, "leave bad shards out with a warning instead of failing");
  return {cmd, [o] {
            std::cout << pipelines::inspect_summary(pipelines::inspect_dataset(o->dir, o->inspect));
            return 0;
          }};
}

}  // namespace tcva::app
