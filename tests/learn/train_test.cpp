#include "tcva/learn/train.h"

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "tcva/base/error.h"
#include "tcva/dataset/dataset.h"
#include "tcva/learn/checkpoint.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <sstream>
#include <fstream>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "tcva/dataset/dataset.h"
#include "tcva/learn/model.h"
#include "tcva/pipelines/config.h"
#include "tcva/pipelines/loop/collect.h"
#include "tcva/pipelines/loop/worlds.h"

namespace fs = std::filesystem;

namespace tcva::learn {
namespace {

// the tiny config's two worlds, collected once for every test here
class Train : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // one folder per process: ctest runs each test case as its own process, in parallel
    root_ = fs::temp_directory_path() / ("tcva_train_data_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    pipelines::TcvaConfig c = pipelines::load_config(std::string(TCVA_SOURCE_DIR) + "/tests/pipelines/data/tiny.yaml").config;
    pipelines::CollectOptions o;
    o.out_dir = (root_ / "data").string();
    o.workers = 2;
    o.progress = false;
    pipelines::collect(c, pipelines::build_worlds(c), o);
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  void SetUp() override {
    model_.horizon = 4;
    model_.hidden = 16;
    config_.batch = 8;
    config_.threads = 1;
    config_.epochs = 3;
  }
  TrainOptions options(const std::string& out, bool test = true) {
    TrainOptions o;
    o.train_dir = (root_ / "data" / "train").string();
    if (test) o.test_dir = (root_ / "data" / "test").string();
    o.out_dir = (root_ / out).string();
    o.progress = false;
    return o;
  }
  static std::string read(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  }
  // metrics.csv without its seconds column (the only one that differs between equal runs)
  static std::string without_seconds(const std::string& csv) {
    std::string out;
    std::stringstream ss(csv);
    for (std::string line; std::getline(ss, line);) out += line.substr(0, line.rfind(',')) + "\n";
    return out;
  }
  // the fixture's model with the weights of a checkpoint's model.pt
  TcvaModel load_net(const fs::path& model_pt) const {
    TcvaModel m(model_, std::vector<EventInfo>{EventInfo{"terrain", true, 2, 1}},
                CameraGeometry::from({48, 0, 48, 0, 48, 36, 0, 0, 1}, {0, 0, 1, 0.2, -1, 0, 0, 0, 0, -1, 0, 0.25, 0, 0, 0, 1}, 72, 96, 8, -0.19));
    torch::load(m, model_pt.string());
    return m;
  }
  static inline fs::path root_;
  ModelConfig model_;
  TrainConfig config_;
};

TEST_F(Train, ResumingAfterAStopGivesTheSameWeightsAsAnUninterruptedRun) {
  train(model_, config_, options("straight"));
  TrainConfig first = config_;
  first.epochs = 1;  // stopped after the first epoch ...
  EXPECT_FALSE(train(model_, first, options("resumed")).resumed);
  TrainResult r = train(model_, config_, options("resumed"));  // ... and run again
  EXPECT_TRUE(r.resumed);
  EXPECT_EQ(r.epochs_done, 3);
  for (const char* f : {"model.pt"}) {
    // compare tensors, not file bytes (the archive records paths)
    auto load = [&](const std::string& dir) { return load_net(root_ / dir / "checkpoints" / "epoch_0003" / f); };
    auto a = load("straight"), b = load("resumed");
    auto pa = a->named_parameters(), pb = b->named_parameters();
    ASSERT_EQ(pa.size(), pb.size());
    for (const auto& item : pa) EXPECT_TRUE(torch::equal(item.value(), pb[item.key()])) << item.key();
  }
  EXPECT_EQ(read(root_ / "straight" / "metrics.csv").substr(0, 200).find("epoch,train_loss"), 0u);
  // the metrics rows agree too (but for the seconds column)
  EXPECT_EQ(without_seconds(read(root_ / "straight" / "metrics.csv")), without_seconds(read(root_ / "resumed" / "metrics.csv")));
}

// the same config and seed write the same bytes, the optimiser's file included: torch::save filed
// each parameter's Adam state under the parameter's address, so a training whose tensors landed
// elsewhere in memory wrote another optimizer.pt (the tensors held here move the second run's)
TEST_F(Train, TheSameTrainingWritesTheSameCheckpointBytes) {
  train(model_, config_, options("bytes_a"));
  std::vector<torch::Tensor> held;
  for (int k = 1; k <= 64; ++k) held.push_back(torch::zeros({k * 97}));
  train(model_, config_, options("bytes_b"));
  for (const char* f : {"model.pt", "optimizer.pt"}) {
    const std::string a = read(root_ / "bytes_a" / "checkpoints" / "epoch_0003" / f);
    EXPECT_GT(a.size(), 1000u) << f;
    EXPECT_TRUE(a == read(root_ / "bytes_b" / "checkpoints" / "epoch_0003" / f)) << f << " differs between equal trainings";
  }
}

// an optimizer.pt in torch::save's format (checkpoints written before save_optimizer) loads to the
// same state as the file save_optimizer writes; a file of another model is refused, naming it
TEST(Checkpoint, TheOptimiserLoadsFromEitherFormatAndRefusesAnotherModelsState) {
  torch::manual_seed(3);
  torch::nn::Linear net(4, 3);
  torch::optim::Adam opt(net->parameters(), torch::optim::AdamOptions(1e-2));
  for (int k = 0; k < 2; ++k) {
    opt.zero_grad();
    net->forward(torch::randn({5, 4})).pow(2).sum().backward();
    opt.step();
  }
  const fs::path dir = fs::temp_directory_path() / "tcva_optimizer_formats";
  fs::create_directories(dir);
  torch::save(opt, (dir / "torch.pt").string());
  {
    std::ofstream out(dir / "tcva.pt", std::ios::binary);
    save_optimizer(opt, out);
  }
  for (const char* f : {"torch.pt", "tcva.pt"}) {
    torch::optim::Adam fresh(net->parameters(), torch::optim::AdamOptions(1e-2));
    load_weights(fresh, (dir / f).string());
    for (const auto& p : net->parameters()) {
      const std::string key = c10::guts::to_string(p.unsafeGetTensorImpl());
      const auto& want = static_cast<const torch::optim::AdamParamState&>(*opt.state().at(key));
      const auto& got = static_cast<const torch::optim::AdamParamState&>(*fresh.state().at(key));
      EXPECT_EQ(got.step(), want.step()) << f;
      EXPECT_TRUE(torch::equal(got.exp_avg(), want.exp_avg())) << f;
      EXPECT_TRUE(torch::equal(got.exp_avg_sq(), want.exp_avg_sq())) << f;
    }
  }
  torch::nn::Linear other(4, 2);
  torch::optim::Adam wrong(other->parameters(), torch::optim::AdamOptions(1e-2));
  try {
    load_weights(wrong, (dir / "tcva.pt").string());
    FAIL() << "another model's optimiser state loaded";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("tcva.pt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("3x4"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// train.precision bf16 (emulated by oneDNN where the CPU lacks AVX512_BF16: slower, the same rule):
// the same config and seed give the same weights, a resumed run the uninterrupted run's, and the
// weights are not fp32's (the bf16 path ran); an fp32 run's checkpoints are not resumed by it
TEST_F(Train, Bf16TrainingRepeatsItsWeightsAndResumesToThem) {
  // no-attention pools every cell: its encoder has a gradient from the first step (an untrained
  // trajectory attention reads no cell until its points reach the ground in view)
  model_.type = "no_attention";
  config_.precision = "bf16";
  train(model_, config_, options("bf16_a"));
  train(model_, config_, options("bf16_b"));
  TrainConfig first = config_;
  first.epochs = 1;
  train(model_, first, options("bf16_resumed"));
  EXPECT_TRUE(train(model_, config_, options("bf16_resumed")).resumed);
  TrainConfig fp32 = config_;
  fp32.precision = "fp32";
  train(model_, fp32, options("fp32"));
  auto load = [&](const std::string& dir) { return load_net(root_ / dir / "checkpoints" / "epoch_0003" / "model.pt"); };
  auto a = load("bf16_a"), b = load("bf16_b"), resumed = load("bf16_resumed"), f = load("fp32");
  auto pb = b->named_parameters(), pr = resumed->named_parameters(), pf = f->named_parameters();
  bool differs_from_fp32 = false;
  for (const auto& item : a->named_parameters()) {
    EXPECT_TRUE(torch::equal(item.value(), pb[item.key()])) << item.key();
    EXPECT_TRUE(torch::equal(item.value(), pr[item.key()])) << item.key();
    differs_from_fp32 = differs_from_fp32 || !torch::equal(item.value(), pf[item.key()]);
  }
  EXPECT_TRUE(differs_from_fp32) << "bf16 training gave fp32's weights: the bf16 path never ran";
  EXPECT_EQ(without_seconds(read(root_ / "bf16_a" / "metrics.csv")), without_seconds(read(root_ / "bf16_resumed" / "metrics.csv")));
  EXPECT_EQ(nlohmann::json::parse(read(root_ / "bf16_a" / "checkpoints" / "epoch_0003" / "state.json"))["precision"], "bf16");
  EXPECT_EQ(nlohmann::json::parse(read(root_ / "fp32" / "checkpoints" / "epoch_0003" / "state.json"))["precision"], "fp32");
  // fp32's checkpoints are another function's: bf16 does not resume them
  EXPECT_THROW(train(model_, config_, options("fp32")), tcva::Error);
}

TEST(TrainPrecision, AutoIsBf16ExactlyWhereTheCpuMultipliesBfloat16) {
  __builtin_cpu_init();
  EXPECT_EQ(resolved_precision("auto"), __builtin_cpu_supports("avx512bf16") ? "bf16" : "fp32");
  EXPECT_EQ(resolved_precision("fp32"), "fp32");
  EXPECT_EQ(resolved_precision("bf16"), "bf16");
  EXPECT_THROW(resolved_precision("fp16"), tcva::Error);
}

TEST_F(Train, MetricsCarryTestAccuracyPerEpochAndEvaluationReportsBaselines) {
  config_.epochs = 2;
  model_.type = "no_attention";
  train(model_, config_, options("metrics"));
  std::string csv = read(root_ / "metrics" / "metrics.csv");
  EXPECT_NE(csv.find("test_terrain_accuracy"), std::string::npos) << csv;
  EXPECT_NE(csv.find("validation_terrain_loss"), std::string::npos) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  nlohmann::json j = evaluate((root_ / "metrics" / "best").string(), (root_ / "data" / "test").string(), (root_ / "eval").string());
  const auto& t = j["events"]["terrain"];
  for (const char* k : {"accuracy", "baseline_majority", "baseline_constant_class"}) {
    ASSERT_TRUE(t.contains(k)) << k;
    EXPECT_GE(t[k].get<double>(), 0.0);
    EXPECT_LE(t[k].get<double>(), 1.0);
  }
  EXPECT_EQ(t["accuracy_per_step"].size(), 4u);
  EXPECT_EQ(t["confusion"].size(), 4u);  // 2 x 2
  // its rows and columns by name: the terrain classes
  EXPECT_EQ(t["confusion_classes"], (std::vector<std::string>{"smooth", "rough"}));
  EXPECT_TRUE(fs::exists(root_ / "eval" / "evaluation.csv"));
}

// train.test_every and train.test_samples thin the per-epoch test pass: its
// cells are empty between passes, a subsample scores differently from the
// whole set, and neither touches the weights
TEST_F(Train, ThePerEpochTestPassRunsEveryNEpochsOnAFixedSubsampleWithoutChangingTheWeights) {
  config_.epochs = 3;
  train(model_, config_, options("every_full"));
  TrainConfig thin = config_;
  thin.test_every = 2;
  thin.test_samples = 5;
  train(model_, thin, options("every_thin"));
  auto rows = [&](const std::string& dir) {
    std::vector<std::vector<std::string>> out;
    std::stringstream ss(read(root_ / dir / "metrics.csv"));
    std::string line;
    std::getline(ss, line);  // header
    while (std::getline(ss, line)) {
      std::vector<std::string> cells;
      std::stringstream ls(line);
      for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
      out.push_back(cells);
    }
    return out;
  };
  const auto full = rows("every_full"), thinned = rows("every_thin");
  ASSERT_EQ(full.size(), 3u);
  ASSERT_EQ(thinned.size(), 3u);
  // columns: epoch, train_loss, validation (2 + 2 per event), test_loss, test_terrain_accuracy, seconds
  const std::size_t test_loss = 6;
  for (std::size_t e = 0; e < 3; ++e) {
    ASSERT_EQ(thinned[e].size(), full[e].size()) << e;
    for (std::size_t k = 0; k < test_loss; ++k) EXPECT_EQ(thinned[e][k], full[e][k]) << "epoch " << e + 1 << " column " << k;
  }
  // epoch 1: no test pass; epoch 2 (every 2nd) and epoch 3 (the last): five samples' scores
  EXPECT_TRUE(thinned[0][test_loss].empty());
  EXPECT_TRUE(thinned[0][test_loss + 1].empty());
  for (std::size_t e : {1u, 2u}) {
    ASSERT_FALSE(thinned[e][test_loss].empty()) << e;
    EXPECT_NE(thinned[e][test_loss], full[e][test_loss]) << "a subsample of 5 scored the same as the whole test set";
  }
  auto a = load_net(root_ / "every_full" / "checkpoints" / "epoch_0003" / "model.pt");
  auto b = load_net(root_ / "every_thin" / "checkpoints" / "epoch_0003" / "model.pt");
  auto pb = b->named_parameters();
  for (const auto& item : a->named_parameters()) EXPECT_TRUE(torch::equal(item.value(), pb[item.key()])) << item.key();
}

// `tcva train` killed with SIGKILL mid-run, then run again, ends with the weights of an uninterrupted run
TEST_F(Train, KilledTrainingResumesToTheUninterruptedWeights) {
  const std::string args = std::string(" train ") + TCVA_SOURCE_DIR + "/tests/pipelines/data/tiny.yaml --data " +
                           (root_ / "data" / "train").string() + " --set train.epochs=6 --set model.hidden=16 --out ";
  auto start = [&](const std::string& out) {
    pid_t pid = fork();
    if (pid == 0) {
      std::string cmd = "exec " + std::string(TCVA_BINARY) + args + out + " > /dev/null 2>&1";
      execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    return pid;
  };
  auto ok = [](pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
  };
  ASSERT_TRUE(ok(start((root_ / "clean").string())));
  const fs::path killed = root_ / "killed";
  pid_t pid = start(killed.string());
  bool mid = false;
  for (int k = 0; k < 1000 && !mid; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    mid = fs::exists(killed / "checkpoints" / "epoch_0002" / "state.json");
  }
  ASSERT_TRUE(mid) << "training finished before it could be interrupted";
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(ok(start(killed.string())));
  auto load = [&](const fs::path& dir) { return load_net(dir / "checkpoints" / "epoch_0006" / "model.pt"); };
  auto a = load(root_ / "clean"), b = load(killed);
  auto pb = b->named_parameters();
  for (const auto& item : a->named_parameters()) EXPECT_TRUE(torch::equal(item.value(), pb[item.key()])) << item.key();
  EXPECT_TRUE(fs::exists(killed / "best" / "model.pt"));
}

// a run cut from 3 epochs to 2 is the 2-epoch run: its best/ and metrics as they were after epoch 2
TEST_F(Train, FewerEpochsThanTheCheckpointsGiveTheShorterRunsModel) {
  train(model_, config_, options("long", false));
  TrainConfig two = config_;
  two.epochs = 2;
  train(model_, two, options("short", false));
  // the long run's last epoch is its best on purpose here: make it so, whatever the losses were
  const fs::path long_best = root_ / "long" / "best";
  fs::remove_all(long_best);
  fs::copy(root_ / "long" / "checkpoints" / "epoch_0003", long_best, fs::copy_options::recursive);
  TrainResult r = train(model_, two, options("long", false));
  EXPECT_EQ(r.epochs_done, 2);
  auto best_epoch = [&](const char* run) {
    return nlohmann::json::parse(read(root_ / run / "best" / "state.json"))["epoch"].get<int>();
  };
  EXPECT_EQ(best_epoch("long"), best_epoch("short"));
  EXPECT_EQ(r.best_epoch, best_epoch("short"));
  EXPECT_EQ(without_seconds(read(root_ / "long" / "metrics.csv")), without_seconds(read(root_ / "short" / "metrics.csv")));
  EXPECT_EQ(std::count_if(fs::directory_iterator(root_ / "long" / "checkpoints"), fs::directory_iterator{}, [](const auto&) { return true; }), 3)
      << "the later checkpoints stay, for a run lengthened again";
  // a cut to an epoch whose checkpoint is gone is an error, not a silent retrain
  fs::remove_all(root_ / "long" / "checkpoints" / "epoch_0002");
  EXPECT_THROW(train(model_, two, options("long", false)), tcva::Error);
}

// a kill after an epoch's checkpoint is renamed into place, but before
// metrics.csv and best/ follow it (or in the middle of replacing best/): the
// rerun finds nothing left to train, and puts them where the checkpoint says
TEST_F(Train, AKillAfterTheCheckpointLeavesMetricsAndBestRepairedByTheRerun) {
  train(model_, config_, options("whole", false));
  const fs::path run = root_ / "whole";
  const std::string metrics = read(run / "metrics.csv");
  const std::string best = read(run / "best" / "model.pt");
  const int best_epoch = nlohmann::json::parse(read(run / "best" / "state.json"))["epoch"].get<int>();
  // the state after epoch 3's rename: metrics.csv still epoch 2's, best/ an older epoch's (or gone)
  std::ofstream(run / "metrics.csv") << nlohmann::json::parse(read(run / "checkpoints" / "epoch_0002" / "state.json"))["metrics"].get<std::string>();
  fs::remove_all(run / "best");
  fs::copy(run / "checkpoints" / (best_epoch == 1 ? "epoch_0002" : "epoch_0001"), run / "best", fs::copy_options::recursive);
  TrainResult r = train(model_, config_, options("whole", false));
  EXPECT_EQ(r.epochs_done, 3);
  EXPECT_EQ(read(run / "metrics.csv"), metrics);
  EXPECT_EQ(read(run / "best" / "model.pt"), best);
  // and best/ gone entirely comes back too
  fs::remove_all(run / "best");
  train(model_, config_, options("whole", false));
  EXPECT_EQ(read(run / "best" / "model.pt"), best);
}

// a NaN in the weights (here planted in the checkpoint training resumes from)
// stops the next step with the epoch, step and terms named; nothing more is written
TEST_F(Train, ANonFiniteLossStopsTrainingNamingTheEpochStepAndTerms) {
  config_.epochs = 1;
  train(model_, config_, options("nan", false));
  const fs::path ckpt = root_ / "nan" / "checkpoints" / "epoch_0001" / "model.pt";
  TcvaModel m = load_net(ckpt);
  {
    torch::NoGradGuard no_grad;
    for (auto& p : m->parameters()) p.fill_(std::numeric_limits<float>::quiet_NaN());
  }
  torch::save(m, ckpt.string());
  // as a training that diverged would have written it: its checksums match
  write_checksums(ckpt.parent_path().string(), kCheckpointFiles);
  const std::string metrics = read(root_ / "nan" / "metrics.csv");
  config_.epochs = 2;
  try {
    train(model_, config_, options("nan", false));
    FAIL() << "training went on with NaN weights";
  } catch (const TrainingDiverged& e) {
    const std::string msg = e.what();
    for (const char* part : {"the loss is nan", "epoch 2, step 1", "loss terms: terrain", "epoch_0001"})
      EXPECT_NE(msg.find(part), std::string::npos) << part << " missing from: " << msg;
    EXPECT_EQ(e.exit_code(), kExitDiverged);
  }
  EXPECT_FALSE(fs::exists(root_ / "nan" / "checkpoints" / "epoch_0002"));
  EXPECT_EQ(read(root_ / "nan" / "metrics.csv"), metrics);
}

TEST_F(Train, AChangedConfigDoesNotResumeAnotherRunsCheckpoints) {
  config_.epochs = 1;
  train(model_, config_, options("other", false));
  model_.hidden = 8;
  EXPECT_THROW(train(model_, config_, options("other", false)), tcva::Error);
}

// a trajectory checkpoint written before model.trajectory existed was trained
// as another function: it is refused, never loaded with today's defaults
TEST_F(Train, ATrajectoryCheckpointFromBeforeModelTrajectoryIsRefused) {
  config_.epochs = 1;
  train(model_, config_, options("legacy", false));
  const fs::path state = root_ / "legacy" / "best" / "state.json";
  EXPECT_NO_THROW(load_checkpoint((root_ / "legacy" / "best").string()));
  nlohmann::json st = nlohmann::json::parse(read(state));
  YAML::Node mc = YAML::Load(st["model_config"].get<std::string>());
  mc.remove("trajectory");
  st["model_config"] = YAML::Dump(mc);
  std::ofstream(state) << st.dump(2);
  try {
    load_checkpoint((root_ / "legacy" / "best").string());
    FAIL() << "a legacy trajectory checkpoint was loaded";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("retrain"), std::string::npos) << e.what();
    EXPECT_EQ(e.exit_code(), kExitBadInput);
  }
}

// a damaged checkpoint is named and refused (exit 2) before LibTorch reads a
// byte: truncated, overwritten, or (one from before checksums.json) unreadable
TEST_F(Train, ADamagedCheckpointIsNamedAndRefusedBeforeLibTorchReadsIt) {
  config_.epochs = 2;
  train(model_, config_, options("damaged", false));
  const fs::path best = root_ / "damaged" / "best", model_pt = best / "model.pt";
  ASSERT_TRUE(fs::exists(best / "checksums.json"));
  const std::string good = read(model_pt);
  auto refusal = [&](const fs::path& dir) -> std::string {
    try {
      load_checkpoint(dir.string());
    } catch (const CheckpointError& e) {
      EXPECT_EQ(e.exit_code(), kExitBadInput);
      return e.what();
    }
    return "loaded";
  };
  EXPECT_EQ(refusal(best), "loaded");
  // truncated
  std::ofstream(model_pt, std::ios::binary) << good.substr(0, good.size() / 2);
  std::string e = refusal(best);
  EXPECT_NE(e.find(model_pt.string() + ": is " + std::to_string(good.size() / 2) + " bytes, checksums.json says " +
                   std::to_string(good.size()) + " (truncated or replaced)"), std::string::npos) << e;
  EXPECT_NE(e.find("train again"), std::string::npos) << e;
  // the same size, other bytes
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x5a;
  std::ofstream(model_pt, std::ios::binary) << flipped;
  e = refusal(best);
  EXPECT_NE(e.find(model_pt.string() + ": SHA-256 does not match checksums.json"), std::string::npos) << e;
  // a checkpoint from before checksums.json: LibTorch's error, named, not a crash
  fs::remove(best / "checksums.json");
  std::ofstream(model_pt, std::ios::binary) << good.substr(0, good.size() / 2);
  e = refusal(best);
  EXPECT_NE(e.find(model_pt.string() + ": unreadable by LibTorch"), std::string::npos) << e;
  // met when a training resumes: the epoch checkpoint is named
  const fs::path last = root_ / "damaged" / "checkpoints" / "epoch_0002" / "model.pt";
  ASSERT_TRUE(fs::exists(last));
  std::ofstream(last, std::ios::binary) << "not a model";
  config_.epochs = 3;
  try {
    train(model_, config_, options("damaged", false));
    FAIL() << "resumed from a damaged checkpoint";
  } catch (const CheckpointError& err) {
    EXPECT_NE(std::string(err.what()).find(last.string() + ": is 11 bytes"), std::string::npos) << err.what();
  }
}

// a checkpoint from before model.cells_at_receptive_fields was trained with the
// grid half a cell off: it loads with that grid, a new one with the centred grid
TEST_F(Train, ACheckpointFromBeforeCentredCellsKeepsItsGrid) {
  config_.epochs = 1;
  train(model_, config_, options("grid", false));
  const fs::path state = root_ / "grid" / "best" / "state.json";
  EXPECT_TRUE(load_checkpoint((root_ / "grid" / "best").string()).model->camera().centred);
  nlohmann::json st = nlohmann::json::parse(read(state));
  YAML::Node mc = YAML::Load(st["model_config"].get<std::string>());
  ASSERT_TRUE(mc["cells_at_receptive_fields"].as<bool>());
  mc.remove("cells_at_receptive_fields");
  st["model_config"] = YAML::Dump(mc);
  std::ofstream(state) << st.dump(2);
  const Checkpoint old = load_checkpoint((root_ / "grid" / "best").string());
  EXPECT_FALSE(old.config.cells_at_receptive_fields);
  EXPECT_FALSE(old.model->camera().centred);
}

}  // namespace
}  // namespace tcva::learn
