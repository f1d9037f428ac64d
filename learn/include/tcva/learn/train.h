#pragma once
// training and offline evaluation. Torch-free header: the `tcva` command and
// pipelines include it without paying for LibTorch's headers.
#include <nlohmann/json.hpp>
#include <array>
#include <functional>
#include <cstdint>
#include <vector>
#include <stdexcept>
#include <string>

#include "tcva/base/error.h"
#include "tcva/learn/config.h"
#include "tcva/schema/spec.h"

namespace tcva::learn {

// a non-finite loss or gradient stopped training (the message names the epoch, step and loss terms)
// (exit code 3: the input was fine, the optimisation was not)
struct TrainingDiverged : Error {
  explicit TrainingDiverged(const std::string& what) : Error(what, kExitDiverged) {}
};

struct TrainConfig {
  std::string world = "train";       // dataset of this world trains (80/20 train/validation)
  std::string test_world;            // dataset of this world tests generalisation (optional)
  int batch = 32;
  int epochs = 10;
  double learning_rate = 1e-3;
  double weight_decay = 1e-4;        // L2, attention models
  double weight_decay_no_attention = 5e-4;
  double validation_fraction = 0.2;
  double fraction = 1.0;             // share of the training samples used (data-efficiency curves)
  int patience = 0;                  // stop after this many epochs without a better validation loss (0: never)
  int threads = 0;                   // torch threads, 0 = all cores
  // the per-epoch test pass (the test curves of metrics.csv; the evaluation stage always reads the whole test set)
  int test_every = 1;                // every this many epochs and at train.epochs (0: never)
  int test_samples = 0;              // a fixed seeded subsample of this many test samples (0: all)
  // the encoder's convolutions: fp32, bf16 (bfloat16 products, fp32 master weights), or auto
  // (bf16 where the CPU multiplies bfloat16 natively, AVX512_BF16; fp32 elsewhere, where oneDNN
  // emulates bf16 at a twentieth of fp32's speed)
  std::string precision = "auto";
  std::uint64_t seed = 1;
  template <class V>
  void visit(V& v) {
    v("world", world, "world whose dataset trains the model");
    v("test_world", test_world, "world whose dataset tests it (empty: none)");
    v("batch", batch, "batch size", schema::Spec().range(1, 100000));
    v("epochs", epochs, "epochs", schema::Spec().range(1, 100000));
    v("learning_rate", learning_rate, "Adam learning rate", schema::Spec().above(0).max(10));
    v("weight_decay", weight_decay, "L2 regularisation, attention models", schema::Spec().min(0).max(1));
    v("weight_decay_no_attention", weight_decay_no_attention, "L2 regularisation, no-attention model", schema::Spec().min(0).max(1));
    v("validation_fraction", validation_fraction, "share of samples held out for validation", schema::Spec().range(0, 0.9));
    v("fraction", fraction, "share of the training samples used", schema::Spec().above(0).max(1));
    v("patience", patience, "early stopping: epochs without improvement, 0 = off", schema::Spec().range(0, 100000));
    v("threads", threads, "torch threads, 0 = all cores", schema::Spec().range(0, 256));
    v("test_every", test_every,
      "the per-epoch test pass (metrics.csv's test columns) runs every this many epochs and at train.epochs; 0 = never. "
      "The evaluation stage always reads the whole test set",
      schema::Spec().range(0, 100000));
    v("test_samples", test_samples, "the per-epoch test pass reads a fixed seeded subsample of this many test samples; 0 = all",
      schema::Spec().range(0, 100000000));
    v("precision", precision,
      "the encoder's convolutions during training: fp32, bf16 (bfloat16 on channels-last pixels, fp32 master weights "
      "and everything after the encoder in fp32), or auto (bf16 where the CPU has AVX512_BF16, else fp32). "
      "Evaluation, overlays and planning always run in fp32 (docs/speed.md)",
      schema::Spec().one_of({"auto", "fp32", "bf16"}));
    v("seed", seed, "seed of initialisation, split and shuffling");
  }
};

// what train.precision means on this CPU: "fp32" or "bf16"
std::string resolved_precision(const std::string& setting);

struct TrainOptions {
  std::string train_dir, test_dir;  // dataset folders
  std::string out_dir;              // checkpoints/, metrics.csv, best/
  bool progress = true;             // a log line per epoch
  // called after every batch with the samples trained so far and in all epochs of this call
  std::function<void(long long done, long long total)> on_batch;
};

struct TrainResult {
  int epochs_done = 0, best_epoch = 0;
  double best_validation_loss = 0;
  std::vector<double> best_validation_metrics;  // per event at the best epoch: accuracy or MSE
  bool resumed = false;
};

// trains; a checkpoint is written after every epoch, and a run whose out_dir
// holds checkpoints resumes after the last one (same weights as if never stopped);
// with fewer epochs than its checkpoints it returns the model of epoch
// config.epochs, best/ and metrics.csv restored to what they were then
TrainResult train(const ModelConfig& model, const TrainConfig& config, const TrainOptions& options);

// the training and validation samples of n: a seeded shuffle (train.seed), the
// first train.validation_fraction for validation, train.fraction of the rest
// for training (python/tcva_dataset.py's split() is the same rule)
struct Split {
  std::vector<std::int64_t> train, validation;
};
Split split(std::size_t n, const TrainConfig& config);

// the paper's metric and more for a checkpoint on a dataset: per-event accuracy
// averaged over the horizon and the dataset, per-step accuracy, confusion
// matrices, MSE of continuous events, and the majority-class and
// constant-class baselines; writes evaluation.json and evaluation.csv to out_dir
// which samples of a dataset: all, or the training or validation split the
// checkpoint was trained with (the same sample count and seed give the same split)
enum class Subset { all, train, validation };
nlohmann::json evaluate(const std::string& checkpoint_dir, const std::string& data_dir, const std::string& out_dir,
                        Subset subset = Subset::all);

// what the fig. 5 overlays show for one sample: its image, the true future
// trajectory in pixels, and the predicted masks summed over the horizon
struct AttentionMap {
  int height = 0, width = 0, grid_h = 0, grid_w = 0;
  double cell_px = 8, origin_px = 0.5;           // cell (i, j) is centred at pixel (origin + j cell, origin + i cell)
  std::vector<std::uint8_t> image;               // [H, W, 3]
  std::vector<std::array<double, 2>> truth_uv;   // real future positions, projected (may leave the image)
  std::vector<std::array<double, 2>> predicted_uv;  // trajectory attention's points, projected
  std::vector<float> mask_sum;                   // [grid_h * grid_w]
};
// `count` samples spread evenly over a subset of a dataset; for no_attention
// the maps hold the image and the true trajectory only (mask_sum empty)
std::vector<AttentionMap> attention_maps(const std::string& checkpoint_dir, const std::string& data_dir, int count,
                                         Subset subset = Subset::all);

// `tcva bench train`: training samples per second through the real batching code
nlohmann::json bench_train(const ModelConfig& model, const std::string& data_dir, int batch, int threads, int steps,
                           const std::string& precision = "auto");

}  // namespace tcva::learn
