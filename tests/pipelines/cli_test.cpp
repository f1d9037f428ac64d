// the `tcva` command as a user runs it: exit codes, messages, files written or not
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include "tcva/base/files.h"

namespace fs = std::filesystem;

namespace {

struct Result {
  int code;
  std::string output;    // stdout then stderr
  std::string out, err;  // each alone: results on stdout, logs and errors on stderr
};

// `env`: VAR=value settings for this command only; `cwd`: the folder it runs in
Result tcva(const std::string& args, const std::string& env = "", const std::string& cwd = "") {
  const fs::path err_file = fs::temp_directory_path() / ("tcva_cli_stderr_" + std::to_string(::getpid()));
  std::string cmd = (cwd.empty() ? "" : "cd '" + cwd + "' && ") + (env.empty() ? "" : "env " + env + " ") + std::string(TCVA_BINARY) + " " +
                    args + " 2>'" + err_file.string() + "'";
  Result r{0, "", "", ""};
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err_file, std::ios::binary);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  fs::remove(err_file);
  r.output = r.out + r.err;
  return r;
}

const std::string kTiny = std::string(TCVA_SOURCE_DIR) + "/tests/pipelines/data/tiny.yaml";

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tcva_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Cli, BadConfigExitsTwoNamingFileLineAndKeyAndWritesNothing) {
  std::ofstream(dir_ / "bad.yaml") << "name: x\nvehicle:\n  mass: 10\n  wheel_radus: 0.1\n";
  Result r = tcva("worldgen " + (dir_ / "bad.yaml").string() + " --out " + (dir_ / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:4:3: vehicle.wheel_radus: unknown key (did you mean 'wheel_radius'?)"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  r = tcva("run " + kTiny + " --runs " + dir_.string() + " --set collect.episode_seconds=-1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("collect.episode_seconds: value -1 is outside (0, 36000]"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "tiny"));
  EXPECT_EQ(tcva("frobnicate").code, 2);
  EXPECT_EQ(tcva("config --help").code, 0);
}

// typed choices: an unknown value of an enum key (in a file, in a world's
// generator, or in --set) exits 2 naming the file, line, key and every accepted
// name; `tcva config --explain` lists those names, and `drive --help` the policies
TEST_F(Cli, AnUnknownEnumValueNamesFileLineKeyAndTheAcceptedNames) {
  std::ofstream(dir_ / "bad.yaml") << "name: x\nvehicle:\n  drive: 4wd\n";
  Result r = tcva("config " + (dir_ / "bad.yaml").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:3:3: vehicle.drive: '4wd' is not one of rwd|fwd|awd"), std::string::npos) << r.output;
  std::ofstream(dir_ / "bad_world.yaml") << "name: x\nworlds:\n  - name: train\n    generate:\n      generator: trial\n";
  r = tcva("config " + (dir_ / "bad_world.yaml").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("bad_world.yaml:5:7: worlds[0].generate.generator: 'trial' is not one of trail|patches|hill "
                          "(did you mean 'trail'?)"),
            std::string::npos)
      << r.output;
  r = tcva("config " + kTiny + " --set plan.lock=twostage");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("plan.lock: 'twostage' is not one of off|on|joint|two_stage (did you mean 'two_stage'?)"),
            std::string::npos) << r.output;
  r = tcva("config " + kTiny + " --explain");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("one of planner|random|straight|goal|scripted"), std::string::npos);
  EXPECT_NE(r.output.find("one of off|on|joint|two_stage"), std::string::npos);
  r = tcva("drive --help");
  EXPECT_NE(r.output.find("{planner,random,straight,goal,scripted}"), std::string::npos) << r.output;
}

// the command line's papercuts: a misspelt subcommand is named with the
// nearest one, --version, --log-level after the subcommand, and bench's default
// config found from any folder
TEST_F(Cli, AMisspeltSubcommandIsNamedAndTopOptionsWorkAfterTheSubcommand) {
  Result r = tcva("colect " + kTiny);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("'colect' is not a subcommand (did you mean 'collect'?)"), std::string::npos) << r.err;
  r = tcva("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out.rfind("tcva 0.", 0), 0u) << r.out;
  r = tcva("run " + kTiny + " --runs " + dir_.string() + " --list-jobs --log-level warn");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.out.find("provenance\tworlds"), std::string::npos) << r.out;
  r = tcva("config " + kTiny + " --log-level nonsense");
  EXPECT_EQ(r.code, 2) << r.output;
  r = tcva("bench sim --blocks 1 --steps 10 --json", "", fs::temp_directory_path().string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.out.find("\"world\":\"quickstart/train\""), std::string::npos) << r.out;
}

// one error policy: every subcommand given a missing input file or folder exits
// 2 (bad input, not a bug) with the missing path in its message
TEST_F(Cli, EverySubcommandGivenAMissingInputExitsTwoNamingIt) {
  const std::string missing = (dir_ / "no_such_input").string();
  const std::string runs = " --runs " + dir_.string();
  struct Case {
    std::string what, args;
  };
  const std::vector<Case> cases{
      {"config CONFIG", "config " + missing},
      {"worldgen CONFIG", "worldgen " + missing + " --out " + (dir_ / "w").string()},
      {"sim WORLD_DIR", "sim " + missing + " --actions " + missing + ".csv --out " + (dir_ / "t.csv").string()},
      {"sim --config", "sim " + dir_.string() + " --actions a.csv --out t.csv --config " + missing},
      {"collect CONFIG", "collect " + missing + " --out " + (dir_ / "c").string()},
      {"dataset inspect DIR", "dataset inspect " + missing},
      {"train CONFIG", "train " + missing},
      {"train --data", "train " + kTiny + " --data " + missing + runs},
      {"evaluate --checkpoint", "evaluate " + kTiny + " --checkpoint " + missing + runs},
      {"drive --world", "drive " + kTiny + " --policy straight --world " + missing + runs},
      {"drive --checkpoint", "drive " + kTiny + " --checkpoint " + missing + runs},
      {"drive --include", "drive " + kTiny + " --include " + missing + runs},
      {"tune --checkpoint", "tune " + kTiny + " --checkpoint " + missing + runs},
      {"run CONFIG", "run " + missing + runs},
      {"report CONFIG", "report " + missing + runs},
      {"bench --config", "bench sim --config " + missing},
      {"bench train --data", "bench train --config " + kTiny + " --data " + missing},
  };
  // the run's worlds exist, so that a missing checkpoint is what drive and tune meet
  ASSERT_EQ(tcva("worldgen " + kTiny + " --out " + (dir_ / "tiny" / "worlds").string()).code, 0);
  for (const auto& c : cases) {
    const Result r = tcva(c.args);
    EXPECT_EQ(r.code, 2) << c.what << ": " << r.output;
    EXPECT_NE(r.err.find("no_such_input"), std::string::npos) << c.what << " does not name the missing path on stderr: " << r.output;
    EXPECT_EQ(r.out, "") << c.what << " wrote to stdout";
  }
}

// every kind of input a subcommand reads (config, world, shard, manifest,
// checkpoint, actions CSV), truncated or corrupted: exit 2, the damaged path
// named on stderr, nothing on stdout, and the input left as it was
TEST_F(Cli, EverySubcommandGivenADamagedInputExitsTwoNamingIt) {
  ASSERT_EQ(tcva("run " + kTiny + " --runs " + dir_.string() + " --set train.epochs=1 --set experiment.seeds=[1] "
                 "--set experiment.models=[trajectory_attention]").code, 0);
  const fs::path run = dir_ / "tiny";
  const std::string runs = " --runs " + dir_.string();
  fs::create_directories(dir_ / "csv");
  std::ofstream(dir_ / "csv" / "ok.csv") << "t,steer,throttle,lock\n0,0,1,0\n";
  // a damaged copy of a file or folder of the run: `damage` turns a good file into a bad one
  auto damaged = [&](const std::string& name, const fs::path& from, const std::string& file, const std::function<std::string(std::string)>& damage) {
    const fs::path to = dir_ / name;
    fs::copy(from, to, fs::copy_options::recursive);
    const fs::path f = to / file;
    const std::string good = tcva::files::read(f.string());
    std::ofstream(f, std::ios::binary | std::ios::trunc) << damage(good);
    return std::pair<fs::path, fs::path>{to, f};
  };
  auto truncate = [](std::string s) { return s.substr(0, s.size() / 2); };
  const auto [config_dir, config] = damaged("config", kTiny.substr(0, kTiny.rfind('/')), "tiny.yaml", truncate);
  const auto [world, world_yaml] = damaged("world", run / "worlds" / "train", "world.yaml", [](std::string) { return std::string("size: [[\n"); });
  const auto [shards, shard] = damaged("shards", run / "data" / "train", "shard_00000.h5", truncate);
  const auto [listed, manifest] = damaged("listed", run / "data" / "train", "manifest.json", truncate);
  const fs::path best = run / "models" / "trajectory_attention_seed1" / "best";
  const auto [model, model_pt] = damaged("model", best, "model.pt", truncate);
  const auto [csvs, actions] = damaged("csvs", dir_ / "csv", "ok.csv", [](std::string) { return std::string("\x89PNG\r\n\x1a\n\0\0", 10); });
  struct Case {
    std::string what, args;
    fs::path damaged;
  };
  const std::vector<Case> cases{
      {"config: truncated", "config " + config.string(), config},
      {"run: truncated config", "run " + config.string() + runs, config},
      {"sim: corrupted world", "sim " + world.string() + " --actions " + (dir_ / "csv" / "ok.csv").string() + " --out " + (dir_ / "t.csv").string(), world_yaml},
      {"drive: corrupted world", "drive " + kTiny + " --policy straight --world " + world.string() + runs, world_yaml},
      {"dataset inspect: corrupted shard", "dataset inspect " + shards.string(), shard},
      {"train: corrupted shard", "train " + kTiny + " --data " + shards.string() + " --out " + (dir_ / "t").string(), shard},
      {"dataset inspect: truncated manifest", "dataset inspect " + listed.string(), manifest},
      {"evaluate: truncated manifest", "evaluate " + kTiny + " --checkpoint " + best.string() + " --data " + listed.string() + runs, manifest},
      {"evaluate: truncated checkpoint", "evaluate " + kTiny + " --checkpoint " + model.string() + runs, model_pt},
      {"drive: truncated checkpoint", "drive " + kTiny + " --checkpoint " + model.string() + runs, model_pt},
      {"tune: truncated checkpoint", "tune " + kTiny + " --checkpoint " + model.string() + runs, model_pt},
      {"sim: binary actions", "sim " + (run / "worlds" / "train").string() + " --actions " + actions.string() + " --out " + (dir_ / "t.csv").string(), actions},
      {"drive: binary actions", "drive " + kTiny + " --policy scripted --actions " + actions.string() + runs, actions},
  };
  for (const auto& c : cases) {
    const std::string before = tcva::files::read(c.damaged.string());
    const Result r = tcva(c.args);
    EXPECT_EQ(r.code, 2) << c.what << ": " << r.output;
    EXPECT_NE(r.err.find(c.damaged.filename().string()), std::string::npos) << c.what << " does not name " << c.damaged << " on stderr: " << r.err;
    EXPECT_EQ(r.out, "") << c.what << " wrote to stdout";
    EXPECT_EQ(tcva::files::read(c.damaged.string()), before) << c.what << " changed its input";
  }
}

TEST_F(Cli, SimRejectsBadActionsWithTheirLineAndKeepsAnExistingOutput) {
  ASSERT_EQ(tcva("worldgen " + kTiny + " --out " + (dir_ / "w").string()).code, 0);
  std::ofstream(dir_ / "bad.csv") << "t,steer,throttle,lock\n0,0,1,0\n0.1666667,0,one,0\n";
  std::ofstream(dir_ / "traj.csv") << "previous result\n";
  Result r = tcva("sim " + (dir_ / "w" / "train").string() + " --actions " + (dir_ / "bad.csv").string() + " --out " +
                  (dir_ / "traj.csv").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("bad.csv:3:3: throttle: 'one' is not a number"), std::string::npos) << r.output;
  std::ifstream f(dir_ / "traj.csv");
  std::string kept((std::istreambuf_iterator<char>(f)), {});
  EXPECT_EQ(kept, "previous result\n");
  r = tcva("sim " + (dir_ / "nowhere").string() + " --actions " + (dir_ / "bad.csv").string() + " --out x.csv");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("not a world folder"), std::string::npos);
}

// a folder that is not a checkpoint is bad input (a tcva::Error, exit 2) named
// by its path, and the drive writes no output folder
TEST_F(Cli, DriveWithAFolderThatIsNotACheckpointExitsTwoNamingIt) {
  ASSERT_EQ(tcva("worldgen " + kTiny + " --out " + (dir_ / "w").string()).code, 0);
  fs::create_directories(dir_ / "empty");
  Result r = tcva("drive " + kTiny + " --checkpoint " + (dir_ / "empty").string() + " --world " + (dir_ / "w" / "train").string() +
                  " --episodes 1 --out " + (dir_ / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find((dir_ / "empty").string() + ": not a checkpoint (no state.json)"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// without --config the built-in defaults take the same checks as a file: the
// checks across fields too, and a good sequence still runs
TEST_F(Cli, SimWithoutAConfigChecksWhatSpansFields) {
  ASSERT_EQ(tcva("worldgen " + kTiny + " --out " + (dir_ / "w").string()).code, 0);
  std::ofstream(dir_ / "a.csv") << "t,steer,throttle,lock\n0,0,1,0\n0.1666667,0,1,0\n";
  const std::string args = "sim " + (dir_ / "w" / "train").string() + " --actions " + (dir_ / "a.csv").string() + " --out " +
                           (dir_ / "traj.csv").string();
  Result r = tcva(args + " --set 'sim.sensors.turbulence_bins=[0.5, 0.2]'");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("sim.sensors.turbulence_bins"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("class edges must increase"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "traj.csv"));
  r = tcva(args);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "traj.csv"));
}

// a machine that cannot render (no EGL vendor library; no GL driver) exits 2
// naming the packages to install, and writes nothing
TEST_F(Cli, NoEglDriverExitsTwoNamingThePackagesToInstall) {
  ASSERT_EQ(tcva("worldgen " + kTiny + " --out " + (dir_ / "w").string()).code, 0);
  std::ofstream(dir_ / "a.csv") << "t,steer,throttle,lock\n0,0,1,0\n";
  const std::string args = "sim " + (dir_ / "w" / "train").string() + " --actions " + (dir_ / "a.csv").string() + " --out " +
                           (dir_ / "traj.csv").string() + " --frames " + (dir_ / "frames").string();
  for (const char* env : {"__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json", "LIBGL_DRIVERS_PATH=/nonexistent"}) {
    Result r = tcva(args, env);
    EXPECT_EQ(r.code, 2) << env << ": " << r.output;
    EXPECT_NE(r.output.find("install libegl-mesa0 and libgl1-mesa-dri"), std::string::npos) << env << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "traj.csv"));
  }
}

TEST_F(Cli, RunWritesARunFolderAndResumesBySkippingFinishedStages) {
  Result r = tcva("run " + kTiny + " --runs " + dir_.string());
  ASSERT_EQ(r.code, 0) << r.output;
  // the train log gives each event's validation accuracy beside the losses
  EXPECT_NE(r.err.find("(best), terrain "), std::string::npos) << r.err;
  for (const char* f : {"config.yaml", "provenance.yaml", "run.log", "report.md", "worlds/train/world.yaml",
                        "worlds/test/preview.png", "data/train/manifest.json", "data/test/shard_00000.h5",
                        "data/test/contact_sheet.png", "data/train/inspect.json"})
    EXPECT_TRUE(fs::exists(dir_ / "tiny" / f)) << f;
  // tcva evaluate takes its default dataset from the config, and --set changes it
  const std::string ckpt = (dir_ / "tiny" / "models" / "trajectory_attention_seed1" / "best").string();
  r = tcva("evaluate " + kTiny + " --runs " + dir_.string() + " --checkpoint " + ckpt + " --overlays 0 --json --out " + (dir_ / "eval_test").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"data\": \"" + (dir_ / "tiny" / "data" / "test").string() + "\""), std::string::npos) << r.output;
  r = tcva("evaluate " + kTiny + " --runs " + dir_.string() + " --checkpoint " + ckpt + " --overlays 0 --json --set train.test_world=train --out " +
           (dir_ / "eval_train").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"data\": \"" + (dir_ / "tiny" / "data" / "train").string() + "\""), std::string::npos) << r.output;
  // outputs a person reads: evaluate's and drive's tables (--json for machines), the confusion
  // matrix with the classes named, inspect's turbulence classes by their range
  r = tcva("evaluate " + kTiny + " --runs " + dir_.string() + " --checkpoint " + ckpt + " --overlays 0 --out " + (dir_ / "eval_table").string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* line : {"accuracy  majority  constant class", "terrain confusion", "label \\ predicted   smooth    rough"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << " not in: " << r.out;
  r = tcva("drive " + kTiny + " --runs " + dir_.string() + " --policy straight --episodes 1 --seconds 1 --out " + (dir_ / "drive_table").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.out.find("offroad_return"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ended by: time_limit 1"), std::string::npos) << r.out;
  r = tcva("dataset inspect " + (dir_ / "tiny" / "data" / "train").string() + " --out " + (dir_ / "inspect").string());
  EXPECT_NE(r.out.find("turbulence classes (by turbulence): < "), std::string::npos) << r.out;
  r = tcva("run " + kTiny + " --runs " + dir_.string());
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("job worldgen: up to date, skipped"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("job collect: up to date, skipped"), std::string::npos) << r.output;
  // a changed setting redoes the stages that depend on it, and only those
  const std::vector<std::string> metadata{"config.yaml", "provenance.yaml", "git.diff", "stages/provenance.done", "report.md"};
  std::map<std::string, std::string> before;
  for (const auto& f : metadata)
    if (fs::exists(dir_ / "tiny" / f)) before[f] = tcva::files::read((dir_ / "tiny" / f).string());
  r = tcva("run " + kTiny + " --runs " + dir_.string() + " --set collect.episode_seconds=3");
  EXPECT_EQ(r.code, 2) << "a changed collect config must not mix with the existing shards: " << r.output;
  EXPECT_NE(r.output.find("belongs to another config"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "tiny" / "data" / "train" / "manifest.json")) << "the old data is kept";
  // ... and nothing of the run folder was rewritten before the refusal
  for (const auto& [f, text] : before) EXPECT_EQ(tcva::files::read((dir_ / "tiny" / f).string()), text) << f << " was rewritten by a refused run";
  EXPECT_GE(before.size(), 3u);
  // a shard damaged since: the rerun makes it again (its collect job is not done) and says so
  const fs::path shard = dir_ / "tiny" / "data" / "train" / "shard_00000.h5";
  const std::string good = tcva::files::read(shard.string());
  std::ofstream(shard, std::ios::binary | std::ios::trunc) << good.substr(0, 100);
  r = tcva("run " + kTiny + " --runs " + dir_.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.err.find(shard.string() + " is 100 bytes, its sidecar says " + std::to_string(good.size()) + ": making it again"),
            std::string::npos) << r.err;
  EXPECT_EQ(tcva::files::read(shard.string()), good);
  EXPECT_NE(r.err.find("job train_trajectory_attention_seed1: up to date, skipped"), std::string::npos) << "the same shard: no retraining";
  r = tcva("run " + kTiny + " --runs " + dir_.string() + " --set collect.episode_seconds=3 --force");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("replacing"), std::string::npos) << r.output;
}

// the run as jobs (docs/cluster.md): options that make no sense together are
// refused, a bad cluster setting names its key, an unknown job is refused, and
// a job whose inputs are missing exits 4 naming the jobs to run first
TEST_F(Cli, JobOptionsAreCheckedAndAJobWithoutItsInputsNamesThem) {
  const std::string run = "run " + kTiny + " --runs " + dir_.string();
  EXPECT_EQ(tcva(run + " --job worldgen --force").code, 2);
  EXPECT_EQ(tcva(run + " --wait").code, 2) << "--wait without --job";
  EXPECT_EQ(tcva(run + " --json").code, 2) << "--json without --list-jobs";
  EXPECT_EQ(tcva(run + " --list-jobs --job worldgen").code, 2);
  Result r = tcva(run + " --list-jobs --set cluster.collect_shards=0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("cluster.collect_shards: value 0 is outside [1, 1e+06]"), std::string::npos) << r.output;
  r = tcva(run + " --job nonesuch");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("no job 'nonesuch' in this run"), std::string::npos) << r.output;
  r = tcva(run + " --job collect");
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("job collect needs collect_train_0-2, collect_test_0-2 first"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "tiny" / "data")) << "nothing was collected";
  // the list: one line per job, the first needing nothing, the report needing every other job
  r = tcva(run + " --list-jobs");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("provenance\tworlds\t-\ttodo\t", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("\nreport\treport\tprovenance,worldgen,collect_train_0-2,"), std::string::npos) << r.output;
  // one job at a time: worldgen alone writes the worlds, and is skipped once done
  r = tcva(run + " --job worldgen");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "tiny" / "worlds" / "test" / "world.yaml"));
  EXPECT_FALSE(fs::exists(dir_ / "tiny" / "data"));
  EXPECT_TRUE(fs::exists(dir_ / "tiny" / "logs" / "worldgen.log"));
  EXPECT_NE(tcva(run + " --job worldgen").output.find("job worldgen: up to date, skipped"), std::string::npos);
}

TEST_F(Cli, ConfigPrintsTheResolvedConfigAndExplainsEveryKey) {
  Result r = tcva("config " + kTiny + " --set vehicle.mass=12");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("mass: 12"), std::string::npos);
  r = tcva("config --explain");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("sim.sensors.slip_skid_threshold"), std::string::npos);
  EXPECT_NE(r.output.find("camera.mount.pitch_deg"), std::string::npos);
  // the world generators' keys too (an optional section per world)
  for (const char* key : {"worlds[].generate.generator", "worlds[].generate.trail.length", "worlds[].generate.classes[].friction",
                          "worlds[].generate.hills.amplitude", "worlds[].palette.canopy"})
    EXPECT_NE(r.out.find(std::string("\n  ") + key + " "), std::string::npos) << key << " is not explained";
}

}  // namespace
