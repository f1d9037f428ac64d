// `tcva train` and `tcva evaluate`: a model on a collected dataset, and the
// paper's metrics and baselines of a checkpoint. Default paths are the run
// folder's (RunFolder), the same that `tcva run` uses.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "command.h"
#include "summary_tables.h"
#include "tcva/learn/train.h"
#include "tcva/pipelines/config.h"
#include "tcva/pipelines/loop/progress.h"
#include "tcva/pipelines/report/overlays.h"
#include "tcva/pipelines/run_folder.h"
#include "tcva/plan/planner.h"

namespace tcva::app {

Command add_train(CLI::App& app, Shared& shared) {
  struct Options {
    std::string config, model, data, test, out;
    std::optional<std::uint64_t> seed;
    std::optional<double> fraction;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("train", "train a model on a collected dataset");
  cmd->add_option("CONFIG", o->config, "YAML config")->required();
  cmd->add_option("--model", o->model, "model type (overrides model.type)")->check(CLI::IsMember(learn::model_type_names()));
  cmd->add_option("--seed", o->seed, "seed (overrides train.seed)");
  cmd->add_option("--fraction", o->fraction, "share of the training samples (overrides train.fraction)");
  cmd->add_option("--data", o->data, "training dataset (default: runs/<name>/data/<train.world>)");
  cmd->add_option("--test", o->test, "test dataset (default: runs/<name>/data/<train.test_world>, none with --data)");
  cmd->add_option("--out", o->out, "output folder (default: runs/<name>/models/<type>_seed<seed>, _frac<percent> for a share)");
  add_set(cmd, shared);
  add_runs(cmd, shared, "for the default data and output");
  return {cmd, [o, &shared] {
            auto cfg = pipelines::load_config(o->config, shared.overrides).config;
            if (!o->model.empty()) cfg.model.type = o->model;
            if (o->seed) cfg.train.seed = *o->seed;
            if (o->fraction) cfg.train.fraction = *o->fraction;
            const pipelines::RunFolder run(std::filesystem::path(shared.runs_dir) / cfg.name);
            learn::TrainOptions to;
            to.train_dir = !o->data.empty() ? o->data : run.data(cfg.train.world).string();
            // an explicit --data takes no test set from the run folder unless --test names one
            to.test_dir = !o->test.empty()                                ? o->test
                          : !o->data.empty() || cfg.train.test_world.empty() ? ""
                                                                            : run.data(cfg.train.test_world).string();
            to.out_dir = !o->out.empty() ? o->out : run.model(cfg.model.type, cfg.train.seed, cfg.train.fraction).string();
            pipelines::Progress bar(0, true, "train " + cfg.model.type);
            to.on_batch = [&bar](long long done, long long total) { bar.update(done, total); };
            auto r = learn::train(cfg.model, cfg.train, to);
            bar.finish();
            spdlog::info("train: {} epochs, best validation loss {:.4f} at epoch {} -> {}/best", r.epochs_done,
                         r.best_validation_loss, r.best_epoch, to.out_dir);
            return 0;
          }};
}

Command add_evaluate(CLI::App& app, Shared& shared) {
  struct Options {
    std::string config, checkpoint, data, out, subset = "all";
    int overlays = 8;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("evaluate", "the paper's metrics and baselines for a checkpoint on a dataset");
  cmd->add_option("CONFIG", o->config, "YAML config")->required();
  cmd->add_option("--checkpoint", o->checkpoint, "checkpoint folder (e.g. .../best)")->required();
  cmd->add_option("--data", o->data, "dataset folder (default: runs/<name>/data/<train.test_world>, else <train.world>)");
  cmd->add_option("--out", o->out, "where evaluation.json and .csv go (default: the checkpoint's folder)");
  cmd->add_option("--subset", o->subset, "samples: all, or the checkpoint's own train or validation split")
      ->check(CLI::IsMember({"all", "train", "validation"}));
  cmd->add_option("--overlays", o->overlays, "attention overlays to draw (attention models)")->check(CLI::Range(0, 10000));
  cmd->add_flag("--json", o->json, "print evaluation.json instead of the table");
  add_set(cmd, shared);
  add_runs(cmd, shared, "for the default dataset");
  return {cmd, [o, &shared] {
            // the config (with --set) gives the default dataset and the threads
            const auto cfg = pipelines::load_config(o->config, shared.overrides).config;
            const pipelines::RunFolder run(std::filesystem::path(shared.runs_dir) / cfg.name);
            const std::string data =
                !o->data.empty() ? o->data : run.data(cfg.train.test_world.empty() ? cfg.train.world : cfg.train.test_world).string();
            if (cfg.train.threads > 0) plan::set_torch_threads(cfg.train.threads);
            const std::string out = o->out.empty() ? o->checkpoint : o->out;
            const learn::Subset subset = o->subset == "train"        ? learn::Subset::train
                                         : o->subset == "validation" ? learn::Subset::validation
                                                                     : learn::Subset::all;
            auto j = learn::evaluate(o->checkpoint, data, out, subset);
            if (o->overlays > 0)
              pipelines::write_attention_overlays(o->checkpoint, data, (std::filesystem::path(out) / "overlays").string(),
                                                  o->overlays, subset);
            if (o->json) std::cout << j.dump(2) << "\n";
            else std::cout << evaluation_table(j);
            return 0;
          }};
}

}  // namespace tcva::app
