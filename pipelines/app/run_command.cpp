// `tcva run` and `tcva report`: every job of a config into runs/<name>/ (whole,
// or one job at a time for many processes), and the report of what a run folder holds
#include <iostream>
#include <memory>

#include "command.h"
#include "tcva/pipelines/config.h"
#include "tcva/pipelines/run/commands.h"

namespace tcva::app {

Command add_run(CLI::App& app, Shared& shared) {
  struct Options {
    std::string config, job;
    bool force = false, list_jobs = false, json = false, wait = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("run", "run every stage of a config into runs/<name>/");
  cmd->add_option("CONFIG", o->config, "YAML config")->required();
  add_runs(cmd, shared, "");
  auto* force = cmd->add_flag("--force", o->force, "redo stages that are up to date");
  // the run as independent jobs (docs/cluster.md)
  auto* list = cmd->add_flag("--list-jobs", o->list_jobs, "print the run's jobs in dependency order: ID, phase, needs, state, command");
  cmd->add_flag("--json", o->json, "with --list-jobs: as JSON, with each phase's resources")->needs(list);
  auto* job = cmd->add_option("--job", o->job, "run one job of --list-jobs (claimed, so that any number of processes can share the run)");
  cmd->add_flag("--wait", o->wait, "with --job: wait while the jobs it needs are in hand elsewhere")->needs(job);
  job->excludes(list);
  force->excludes(job)->excludes(list);
  add_set(cmd, shared);
  return {cmd, [o, &shared] {
            const pipelines::LoadedConfig lc = pipelines::load_config(o->config, shared.overrides);
            if (o->list_jobs)
              std::cout << pipelines::list_jobs(lc, shared.runs_dir, resume_command(shared.argc, shared.argv, {"--list-jobs", "--json"}),
                                                o->json);
            else if (!o->job.empty())
              pipelines::run_one_job(lc, shared.runs_dir, o->job, o->wait);
            else
              pipelines::run(lc, shared.runs_dir, o->force);
            return 0;
          }};
}

Command add_report(CLI::App& app, Shared& shared) {
  auto config = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("report", "write report.md and report.html from what a run folder holds now");
  cmd->add_option("CONFIG", *config, "YAML config")->required();
  add_runs(cmd, shared, "");
  add_set(cmd, shared);
  return {cmd, [config, &shared] {
            pipelines::report(pipelines::load_config(*config, shared.overrides), shared.runs_dir);
            return 0;
          }};
}

}  // namespace tcva::app
