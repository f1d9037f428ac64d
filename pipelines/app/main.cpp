// tcva: the command line of the project. Every subcommand takes a YAML config
// (see configs/) and `--set key=value` overrides; bad input exits with code 2
// and a message naming the file, line and key. Each subcommand lives in its
// own <name>_command.cpp; this file builds the line, parses it and runs the
// parsed command under the one error policy (base/error.h).
#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <malloc.h>

#include <algorithm>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "command.h"
#include "tcva/base/error.h"
#include "tcva/base/interrupt.h"
#include "tcva/pipelines/build_info.h"
#include "tcva/schema/errors.h"

namespace tcva::app {

std::string resume_command(int argc, char** argv, const std::vector<std::string>& drop) {
  std::string cmd;
  for (int k = 0; k < argc; ++k) {
    const std::string a = argv[k];
    if (std::find(drop.begin(), drop.end(), a) != drop.end()) continue;
    const bool plain = a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=,:") == std::string::npos;
    cmd += (cmd.empty() ? "" : " ") + (plain && !a.empty() ? a : "'" + a + "'");
  }
  return cmd;
}

}  // namespace tcva::app

namespace {

// the options before (or, falling through, after) the subcommand
void top_options(CLI::App& cli, std::string& log_level) {
  cli.require_subcommand(1);
  cli.fallthrough();  // subcommands inherit it: `tcva run X --log-level warn` reaches --log-level
  cli.set_version_flag("--version", std::string("tcva ") + tcva::pipelines::build::version() + " (commit " +
                                        tcva::pipelines::build::git_commit() + ")");
  cli.add_option("--log-level", log_level, "trace, debug, info, warn, error")->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}));
}

// parses the line: -1 to go on, else the exit code (0 for --help and --version, 2 for a bad line)
int parse(CLI::App& cli, int argc, char** argv) {
  // a misspelt subcommand is named, with the nearest one
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const CLI::App* sub : cli.get_subcommands({})) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      const std::string hint = tcva::schema::nearest(argv[1], names);
      std::cerr << "tcva: '" << argv[1] << "' is not a subcommand" << (hint.empty() ? "" : " (did you mean '" + hint + "'?)")
                << "; tcva --help lists them\n";
      return tcva::kExitBadInput;
    }
  }
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : tcva::kExitBadInput;
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tcva;
  // Ctrl-C and SIGTERM stop long work at its next safe point (base/interrupt.h)
  interrupt::install_handlers();
  // large buffers (episodes of images, later tensors) are reused from the heap
  // instead of being mapped and faulted in afresh each time
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  CLI::App cli{"tcva: trajectory-constrained visual attention, from simulated worlds to planning"};
  std::string log_level = "info";
  top_options(cli, log_level);
  app::Shared shared{{}, "runs", argc, argv};
  const std::vector<app::Command> commands{
      app::add_config(cli, shared), app::add_worldgen(cli, shared), app::add_sim(cli, shared),   app::add_collect(cli, shared),
      app::add_dataset(cli, shared), app::add_train(cli, shared),   app::add_evaluate(cli, shared), app::add_drive(cli, shared),
      app::add_tune(cli, shared),    app::add_run(cli, shared),     app::add_report(cli, shared), app::add_bench(cli, shared)};
  if (const int code = parse(cli, argc, argv); code >= 0) return code;
  // logs and errors on stderr, results on stdout (`tcva config X > resolved.yaml` holds YAML only)
  spdlog::set_default_logger(spdlog::stderr_color_mt("tcva"));
  spdlog::set_level(spdlog::level::from_str(log_level));
  spdlog::set_pattern("[%H:%M:%S.%e] %^%l%$ %v");
  try {
    for (const auto& c : commands)
      if (c.cli->parsed()) return c.run();
  } catch (const Interrupted& e) {
    // what is complete stays; the same command goes on from it (run, collect and
    // train resume where they stopped); a drive or tune keeps nothing and starts again
    const bool restarts = cli.got_subcommand("drive") || cli.got_subcommand("tune");
    if (restarts)
      spdlog::warn("{}; a {} keeps nothing of an unfinished attempt and starts again from its first episode. To start again: {}",
                   e.what(), cli.got_subcommand("drive") ? "drive" : "tuning", app::resume_command(argc, argv));
    else
      spdlog::warn("{}; what was complete is kept. To go on: {}", e.what(), app::resume_command(argc, argv));
    return e.exit_code();
  } catch (const Error& e) {
    // config, dataset, checkpoint, divergence: each carries its exit code
    spdlog::error("{}", e.what());
    return e.exit_code();
  } catch (const YAML::Exception& e) {
    spdlog::error("YAML: {}", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return kExitBug;
  }
  return 0;
}
