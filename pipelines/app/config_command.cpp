// `tcva config`: the resolved config, or every key documented (--explain)
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "command.h"
#include "tcva/pipelines/config.h"
#include "tcva/schema/errors.h"
#include "tcva/schema/yaml_archive.h"

namespace tcva::app {

Command add_config(CLI::App& app, Shared& shared) {
  struct Options {
    std::string config;
    bool explain = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("config", "print the resolved config, or document every key with --explain");
  cmd->add_option("CONFIG", o->config, "YAML config");
  cmd->add_flag("--explain", o->explain, "list every key with its type, default, range and meaning");
  add_set(cmd, shared);
  return {cmd, [o, &shared] {
            if (o->explain) {
              for (const auto& r : schema::explain(pipelines::TcvaConfig{})) {
                if (r.type == "section" || r.type == "list")
                  fmt::print("\n{}  ({})  {}\n", r.key, r.type, r.doc);
                else
                  fmt::print("  {:<48} {:<16} {:<12} {:<18} {}\n", r.key, r.type, r.value, r.accepts, r.doc);
              }
              return 0;
            }
            if (o->config.empty()) throw schema::ConfigError("", 0, 0, "", "tcva config needs a CONFIG (or --explain)");
            std::cout << pipelines::dump(pipelines::load_config(o->config, shared.overrides).config);
            return 0;
          }};
}

}  // namespace tcva::app
