#include "tcva/pipelines/config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tcva/pipelines/loop/worlds.h"
#include "tcva/schema/errors.h"
#include "tcva/schema/yaml_archive.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {
namespace {

const std::string kSource = TCVA_SOURCE_DIR;

std::string write_temp(const std::string& name, const std::string& text) {
  fs::path p = fs::temp_directory_path() / ("tcva_cfg_" + name + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

std::string error_of(const std::string& path, const std::vector<std::string>& overrides = {}) {
  try {
    load_config(path, overrides);
  } catch (const schema::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

// every ablation includes its experiment's config and loads alone: the hill's
// with its four hills (a development probe that drives the train hill alone
// may hold that one only), the toys' (toy_*.yaml) with the trail and its swapped
// twin, the off-road ones (offroad_*.yaml) with the train and test worlds
TEST(Config, EveryAblationConfigLoads) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kSource + "/configs/ablations")) {
    if (e.path().extension() != ".yaml") continue;
    const LoadedConfig lc = load_config(e.path().string());
    EXPECT_GT(lc.layers.size(), 1u) << e.path() << " includes nothing";
    const std::string file = e.path().filename().string();
    const bool two_worlds = file.rfind("toy_", 0) == 0 || file.rfind("offroad_", 0) == 0;
    const bool train_hill_only = lc.config.experiment.drive_worlds == std::vector<std::string>{"train"};
    if (train_hill_only && lc.config.worlds.size() == 1) EXPECT_EQ(lc.config.worlds.front().name, "train") << e.path();
    else EXPECT_EQ(lc.config.worlds.size(), two_worlds ? 2u : 4u) << e.path();
    ++n;
  }
  EXPECT_GE(n, 19);
}

TEST(Config, ShippedConfigsLoadAndResolve) {
  for (const char* f : {"configs/quickstart.yaml", "configs/toy_swap.yaml", "configs/offroad.yaml", "configs/offroad_tiny.yaml",
                        "configs/icy_hill.yaml", "configs/toy_short.yaml", "configs/toy_short_tiny.yaml",
                        "configs/ablations/toy_short_paper_trajectory.yaml", "configs/ablations/toy_swap_self_attention_ground.yaml",
                        "configs/ablations/toy_swap_no_attention_ground.yaml", "tests/pipelines/data/tiny.yaml"}) {
    LoadedConfig lc = load_config(kSource + "/" + f);
    EXPECT_FALSE(lc.config.worlds.empty()) << f;
    // the dump is itself a valid config that resolves to the same text
    std::string text = dump(lc.config);
    LoadedConfig again = load_config(write_temp("dump", text));
    EXPECT_EQ(dump(again.config), text) << f;
  }
}

TEST(Config, QuickstartDerivesItsSwappedTwin) {
  TcvaConfig c = load_config(kSource + "/tests/pipelines/data/tiny.yaml").config;
  auto worlds = build_worlds(c);
  ASSERT_EQ(worlds.size(), 2u);
  EXPECT_EQ(worlds[1].world.id(), "tiny/test");
  EXPECT_EQ(worlds[0].world.obstacles().size(), worlds[1].world.obstacles().size());
  EXPECT_EQ(worlds[0].world.class_at(5, 0), 0);
  EXPECT_EQ(worlds[1].world.class_at(5, 0), 1);
  // reseeding gives another world with the same settings
  c.worlds[1].swap_classes.clear();
  c.worlds[1].reseed = 99;
  auto reseeded = build_worlds(c);
  EXPECT_NE(reseeded[0].world.heights(), reseeded[1].world.heights());
}

TEST(Config, SemanticErrorsNameTheFileLineAndKey) {
  const std::string base = kSource + "/tests/pipelines/data/tiny.yaml";
  std::string e = error_of(base, {"worlds.1.from=nowhere"});
  EXPECT_NE(e.find("--set worlds.1.from=nowhere: worlds[1].from: 'nowhere' is not a world defined before 'test'"),
            std::string::npos) << e;
  std::string dup = write_temp("dup", "name: x\nworlds:\n  - name: a\n    generate: {classes: [{name: c}]}\n  - name: a\n"
                                      "    from: a\n    swap_classes: [0]\n");
  e = error_of(dup);
  EXPECT_NE(e.find(":5:"), std::string::npos) << e;
  EXPECT_NE(e.find("worlds[1].name: world 'a' is defined twice"), std::string::npos) << e;
  // a world lock_<w> beside w would share job names with w's lock data; without lock data it is fine
  std::string lock = write_temp("lock", "name: x\nworlds:\n  - name: a\n    generate: {classes: [{name: c}]}\n  - name: lock_a\n"
                                        "    from: a\n    swap_classes: [0]\ntrain: {world: a}\ndrive: {world: a}\n");
  e = error_of(lock, {"lock_data.samples=100"});
  EXPECT_NE(e.find("worlds[1].name: 'lock_a' would give its collection the job names of the lock data of world 'a'"), std::string::npos) << e;
  EXPECT_EQ(error_of(lock), "no error");
  EXPECT_EQ(error_of(lock, {"lock_data.samples=100", "collect.worlds=[lock_a]"}), "no error");
  const std::string hill = kSource + "/configs/icy_hill_tiny.yaml";
  e = error_of(hill, {"experiment.seeds=[1, 2]", "experiment.drive_seeds=[1, 2]"});
  EXPECT_NE(e.find("experiment.drive_seeds[1]: seed 2 drives at experiment.drive_fractions but is not one of "
                   "experiment.fraction_seeds"), std::string::npos) << e;
  EXPECT_EQ(error_of(hill, {"experiment.seeds=[1, 2]", "experiment.drive_seeds=[1, 2]", "experiment.fraction_seeds=[1, 2]"}), "no error");
  EXPECT_EQ(error_of(hill, {"experiment.seeds=[1, 2]", "experiment.drive_seeds=[1, 2]", "experiment.drive_fractions=[]"}), "no error");
  e = error_of(hill, {"experiment.world_groups=[{name: g, worlds: []}]"});
  EXPECT_NE(e.find("experiment.world_groups[0].worlds: a world group needs a world"), std::string::npos) << e;
  std::string gen = write_temp("gen", "name: x\nworlds:\n  - name: a\n    generate: {classes: [{name: c}]}\n  - name: b\n"
                                      "    from: a\n    swap_classes: [0]\n    generate: {seed: 3}\n");
  EXPECT_NE(error_of(gen).find("worlds[1].generate: a world derived with 'from' takes no 'generate' section"), std::string::npos);
  std::string nogen = write_temp("nogen", "name: x\nworlds:\n  - name: a\n");
  EXPECT_NE(error_of(nogen).find("worlds[0]: world 'a' needs a 'generate' section or 'from'"), std::string::npos) << error_of(nogen);
  std::string noclass = write_temp("noclass", "name: x\nworlds:\n  - name: a\n    generate: {seed: 2}\n");
  EXPECT_NE(error_of(noclass).find("needs at least one terrain class"), std::string::npos);
  EXPECT_NE(error_of(base, {"sim.physics_rate=100"}).find("must be a whole multiple of control_rate"), std::string::npos);
  EXPECT_NE(error_of(base, {"name=my run"}).find("names a folder"), std::string::npos);
  EXPECT_NE(error_of(base, {"camera.hfov_deg=200"}).find("camera.hfov_deg: value 200 is outside [10, 170]"), std::string::npos);
  e = error_of(base, {"vehicle.mas=3"});
  EXPECT_NE(e.find("did you mean 'mass'"), std::string::npos) << e;
  EXPECT_NE(error_of(kSource + "/configs/missing.yaml").find("cannot open file"), std::string::npos);
  e = error_of(base, {"drive.seeds=[4, 7, 4]"});
  EXPECT_NE(e.find("drive.seeds: episode seed 4 appears twice"), std::string::npos) << e;
  EXPECT_NE(error_of(base, {"tune.seeds=[1, 1]"}).find("tune.seeds: episode seed 1 appears twice"), std::string::npos);
  // tcva run's drive and tune settings fail at load, not after the training
  const std::string offroad = kSource + "/configs/offroad_tiny.yaml";
  e = error_of(offroad, {"experiment.drive_worlds=[train, moon]"});
  EXPECT_NE(e.find("experiment.drive_worlds[1]: 'moon' is not a world of the run"), std::string::npos) << e;
  e = error_of(offroad, {"experiment.drive_seeds=[3]"});
  EXPECT_NE(e.find("experiment.drive_seeds[0]: seed 3 is not one of experiment.seeds"), std::string::npos) << e;
  e = error_of(offroad, {"experiment.seeds=[1, 2]", "experiment.drive_seeds=[1, 2, 1]"});
  EXPECT_NE(e.find("experiment.drive_seeds[2]: seed 1 appears twice"), std::string::npos) << e;
  e = error_of(offroad, {"model.events=[{name: turbulence_class, positive_weight: 5}]"});
  EXPECT_NE(e.find("model.events[0].positive_weight: 5 is set on 'turbulence_class', which is not a binary event"), std::string::npos) << e;
  EXPECT_NE(error_of(offroad, {"tune.world=moon"}).find("tune.world: 'moon' is not a world of the run"), std::string::npos);
  e = error_of(offroad, {"experiment.lock_network_type=no_attention"});
  EXPECT_NE(e.find("experiment.lock_network_type: 'no_attention' names a shared lock network's type, but "
                   "experiment.lock_networks is 'each'"), std::string::npos) << e;
}

// a --set is named as the source of what it set, a key it made up included;
// the worlds the stages read are checked at load (tcva config), not by the stage
TEST(Config, ASetIsNamedForTheKeysItMadeAndTheWorldsItNames) {
  const std::string base = kSource + "/tests/pipelines/data/tiny.yaml";
  EXPECT_EQ(error_of(base, {"nosuch.key=1"}), "--set nosuch.key=1: nosuch: unknown key");
  EXPECT_EQ(error_of(base, {"vehicle.nosuch=1"}), "--set vehicle.nosuch=1: vehicle.nosuch: unknown key");
  EXPECT_EQ(error_of(base, {"train.world=nope"}), "--set train.world=nope: train.world: 'nope' is not a world of the run");
  EXPECT_EQ(error_of(base, {"train.test_world=nope"}), "--set train.test_world=nope: train.test_world: 'nope' is not a world of the run");
  EXPECT_EQ(error_of(base, {"collect.worlds=[train, nope]"}),
            "--set collect.worlds=[train, nope]: collect.worlds[1]: 'nope' is not a world of the run");
  EXPECT_EQ(error_of(base, {"drive.world=nope"}), "--set drive.world=nope: drive.world: 'nope' is not a world of the run");
}

// the off-road test world: the train world's settings, another seed and its own colours and trees
TEST(Config, OffroadTestWorldIsAVisuallyDistinctTwin) {
  TcvaConfig c = load_config(kSource + "/configs/offroad_tiny.yaml").config;
  auto worlds = build_worlds(c);
  ASSERT_EQ(worlds.size(), 2u);
  const auto &train = worlds[0].world.data(), &test = worlds[1].world.data();
  EXPECT_EQ(train.classes.size(), 3u);
  for (std::size_t k = 0; k < train.classes.size(); ++k) {
    EXPECT_EQ(train.classes[k].roughness_amplitude, test.classes[k].roughness_amplitude);
    EXPECT_EQ(train.classes[k].friction, test.classes[k].friction);
  }
  EXPECT_NE(train.class_map, test.class_map);          // another layout
  EXPECT_NE(train.palette.canopy_shape, test.palette.canopy_shape);  // other trees
  EXPECT_NE(train.palette.rock, test.palette.rock);
  EXPECT_NE(train.palette.sky_zenith, test.palette.sky_zenith);
  // a palette on a generated world belongs in generate.palette
  EXPECT_NE(error_of(kSource + "/configs/offroad_tiny.yaml", {"worlds.0.palette={canopy_shape: 2}"}).find("generate.palette"),
            std::string::npos);
}

// config includes (schema/yaml_include.h): files in their own folder
struct IncludeFiles {
  fs::path dir;
  explicit IncludeFiles(const std::string& name) : dir(fs::temp_directory_path() / ("tcva_inc_" + name)) {
    fs::remove_all(dir);
    fs::create_directories(dir / "sub");
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
};

TEST(ConfigInclude, LaterFilesOverrideEarlierKeyByKeyAndListsWhole) {
  IncludeFiles f("order");
  f.write("base.yaml", "name: base\nvehicle: {mass: 12, drive: rwd}\ndrive: {episodes: 3, seeds: [1, 2, 3]}\n");
  f.write("sub/mid.yaml", "include: ../base.yaml\nvehicle: {mass: 14}\ndrive: {seconds: 9}\n");
  f.write("other.yaml", "vehicle: {mass: 16}\ndrive: {seeds: [7]}\n");
  const std::string top = f.write("top.yaml", "include: [sub/mid.yaml, other.yaml]\nname: top\n");
  const TcvaConfig c = load_config(top).config;
  EXPECT_EQ(c.name, "top");                    // the including file over all its includes
  EXPECT_EQ(c.vehicle.mass, 16);               // the later include over the earlier
  EXPECT_EQ(c.vehicle.drive, physics::DrivenAxles::rwd);           // key by key: the base's sibling key stays
  EXPECT_EQ(c.drive.seconds, 9);               // a nested include's key, relative to its own folder
  EXPECT_EQ(c.drive.episodes, 3);
  EXPECT_EQ(c.drive.seeds, (std::vector<std::uint64_t>{7}));  // a list is replaced whole
  // --set and an extra include (tcva drive --include) come after the files
  const std::string extra = f.write("extra.yaml", "vehicle: {mass: 18}\n");
  EXPECT_EQ(load_config(top, {}, {extra}).config.vehicle.mass, 18);
  EXPECT_EQ(load_config(top, {"vehicle.mass=20"}, {extra}).config.vehicle.mass, 20);
  // the merged result is what tcva config prints, and it loads again by itself
  const std::string dumped = f.write("dumped.yaml", dump(c));
  EXPECT_EQ(dump(load_config(dumped).config), dump(c));
}

TEST(ConfigInclude, ATypoInAnIncludedFileNamesThatFileAndLine) {
  IncludeFiles f("typo");
  f.write("base.yaml", "name: base\nvehicle:\n  mass: 12\n  track: 0.4\n  wheelbse: 0.5\n");
  const std::string top = f.write("top.yaml", "include: base.yaml\nvehicle: {mass: 14}\n");
  const std::string e = error_of(top);
  EXPECT_NE(e.find("base.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("vehicle.wheelbse"), std::string::npos) << e;
  EXPECT_NE(e.find("wheelbase"), std::string::npos) << e;  // the suggestion
  // a bad value checked after loading, too
  f.write("bad.yaml", "name: bad\nsim:\n  physics_rate: 100\n  control_rate: 6\n");
  const std::string e2 = error_of(f.write("top2.yaml", "include: [bad.yaml]\n"));
  EXPECT_NE(e2.find("bad.yaml:3:"), std::string::npos) << e2;
  EXPECT_NE(e2.find("sim.physics_rate"), std::string::npos) << e2;
}

TEST(ConfigInclude, CyclesAndMissingFilesAreErrorsNamingTheChain) {
  IncludeFiles f("cycle");
  f.write("a.yaml", "include: b.yaml\nname: a\n");
  f.write("b.yaml", "include: [c.yaml]\n");
  f.write("c.yaml", "include: [a.yaml]\n");
  const std::string e = error_of((f.dir / "a.yaml").string());
  EXPECT_NE(e.find("include cycle"), std::string::npos) << e;
  EXPECT_NE(e.find("a.yaml -> "), std::string::npos) << e;
  EXPECT_NE(e.find("b.yaml -> "), std::string::npos) << e;
  EXPECT_NE(e.find("c.yaml -> "), std::string::npos) << e;
  const std::string self = error_of(f.write("self.yaml", "include: self.yaml\n"));
  EXPECT_NE(self.find("include cycle"), std::string::npos) << self;

  f.write("mid.yaml", "name: m\ninclude:\n  - gone.yaml\n");
  const std::string m = error_of(f.write("top.yaml", "include: mid.yaml\n"));
  EXPECT_NE(m.find("mid.yaml:3:"), std::string::npos) << m;  // the line that names the missing file
  EXPECT_NE(m.find("'gone.yaml'"), std::string::npos) << m;
  EXPECT_NE(m.find("top.yaml -> "), std::string::npos) << m;  // and how we got there
  EXPECT_NE(error_of(f.write("num.yaml", "include: {a: 1}\n")).find("file name"), std::string::npos);
}

}  // namespace
}  // namespace tcva::pipelines
