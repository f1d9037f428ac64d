#pragma once
// one subcommand of `tcva`: what it adds to the command line, and what it does
// once the line is parsed. Each lives in its own file (<name>_command.cpp);
// main.cpp only builds the line, parses it and runs the parsed command.
#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace tcva::app {

// what every subcommand may share: the --set overrides, the parent folder of
// run folders, and the command line itself (to print how to resume)
struct Shared {
  std::vector<std::string> overrides;
  std::string runs_dir = "runs";
  int argc = 0;
  char** argv = nullptr;
};

struct Command {
  CLI::App* cli = nullptr;
  std::function<int()> run;  // its exit code (0: done)
};

// the options every config-taking subcommand has
inline void add_set(CLI::App* cmd, Shared& shared) {
  cmd->add_option("--set", shared.overrides, "override KEY=VALUE (repeatable)");
}
inline void add_runs(CLI::App* cmd, Shared& shared, const std::string& what) {
  cmd->add_option("--runs", shared.runs_dir, "parent folder of run folders" + (what.empty() ? "" : " (" + what + ")"));
}

// the command line that picks up interrupted work: the same one without the
// options in `drop` (--force by default, which would throw away what was kept)
std::string resume_command(int argc, char** argv, const std::vector<std::string>& drop = {"--force"});

// one function per file, each adding its subcommand(s) to `app`
Command add_config(CLI::App& app, Shared& shared);
Command add_worldgen(CLI::App& app, Shared& shared);
Command add_sim(CLI::App& app, Shared& shared);
Command add_collect(CLI::App& app, Shared& shared);
Command add_dataset(CLI::App& app, Shared& shared);
Command add_train(CLI::App& app, Shared& shared);
Command add_evaluate(CLI::App& app, Shared& shared);
Command add_drive(CLI::App& app, Shared& shared);
Command add_tune(CLI::App& app, Shared& shared);
Command add_run(CLI::App& app, Shared& shared);
Command add_report(CLI::App& app, Shared& shared);
Command add_bench(CLI::App& app, Shared& shared);

}  // namespace tcva::app
