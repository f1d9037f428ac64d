// `tcva worldgen` and `tcva sim`: world folders, and a scripted drive through one
#include <memory>
#include <optional>
#include <sstream>

#include "command.h"
#include "tcva/pipelines/config.h"
#include "tcva/pipelines/run/commands.h"
#include "tcva/schema/errors.h"

namespace tcva::app {

namespace {

std::optional<worldgen::Pose2> parse_start(const std::string& s) {
  if (s.empty()) return std::nullopt;
  std::stringstream ss(s);
  worldgen::Pose2 p;
  char c1 = 0, c2 = 0;
  if (!(ss >> p.x >> c1 >> p.y >> c2 >> p.yaw) || c1 != ',' || c2 != ',' || !ss.eof())
    throw schema::ConfigError("--start", 0, 0, "", "expected X,Y,YAW (metres, metres, radians), got '" + s + "'");
  return p;
}

}  // namespace

Command add_worldgen(CLI::App& app, Shared& shared) {
  struct Options {
    std::string config, out, world;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("worldgen", "generate the config's worlds into folders");
  cmd->add_option("CONFIG", o->config, "YAML config")->required();
  cmd->add_option("--out", o->out, "output folder; each world goes to OUT/<world>/")->required();
  cmd->add_option("--world", o->world, "only this world");
  add_set(cmd, shared);
  return {cmd, [o, &shared] {
            pipelines::write_worlds(pipelines::load_config(o->config, shared.overrides).config, o->out, o->world);
            return 0;
          }};
}

Command add_sim(CLI::App& app, Shared& shared) {
  struct Options {
    pipelines::SimOptions sim;
    std::string config, start;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("sim", "drive a scripted action sequence through a world folder");
  cmd->add_option("WORLD_DIR", o->sim.world_dir, "world folder written by `tcva worldgen`")->required();
  cmd->add_option("--actions", o->sim.actions_csv, "CSV with columns t,steer,throttle,lock")->required();
  cmd->add_option("--out", o->sim.out_csv, "trajectory CSV to write")->required();
  cmd->add_option("--frames", o->sim.frames_dir, "also write the camera frame seen before each step here");
  cmd->add_option("--config", o->config, "vehicle, sim and camera settings (default: built-in defaults)");
  cmd->add_option("--start", o->start, "start pose X,Y,YAW (default: the spawn region's centre)");
  add_set(cmd, shared);
  return {cmd, [o, &shared] {
            // built-in defaults without --config, checked as a file's would be
            const pipelines::TcvaConfig cfg = (o->config.empty() ? pipelines::load_defaults("sim", shared.overrides)
                                                                 : pipelines::load_config(o->config, shared.overrides))
                                                  .config;
            o->sim.start = parse_start(o->start);
            pipelines::simulate(cfg, o->sim);
            return 0;
          }};
}

}  // namespace tcva::app
