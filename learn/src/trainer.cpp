#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "tcva/base/error.h"
#include "tcva/base/files.h"
#include "tcva/base/json_integer.h"
#include "tcva/base/interrupt.h"
#include "tcva/dataset/dataset.h"
#include "tcva/learn/adam_step.h"
#include "tcva/learn/checkpoint.h"
#include "tcva/learn/event_metrics.h"
#include "tcva/learn/lock_benefit.h"
#include "tcva/learn/loss.h"
#include "tcva/learn/model.h"
#include "tcva/learn/samples.h"
#include "tcva/learn/terrain_change.h"
#include "tcva/learn/train.h"
#include "tcva/schema/yaml_archive.h"

namespace fs = std::filesystem;

namespace tcva::learn {

namespace {

void set_threads(int threads) {
  torch::set_num_threads(threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
}

std::vector<std::int64_t> shuffled(std::vector<std::int64_t> v, std::uint64_t seed) {
  Rng rng(seed);
  for (std::size_t k = v.size(); k > 1; --k) std::swap(v[k - 1], v[rng.below(k)]);
  return v;
}

}  // namespace

std::string resolved_precision(const std::string& setting) {
  if (setting == "fp32" || setting == "bf16") return setting;
  if (setting != "auto") throw Error(fmt::format("train.precision '{}' is none of auto, fp32, bf16", setting));
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512bf16") ? "bf16" : "fp32";
}

Split split(std::size_t n, const TrainConfig& c) {
  std::vector<std::int64_t> all(n);
  for (std::size_t k = 0; k < n; ++k) all[k] = static_cast<std::int64_t>(k);
  all = shuffled(all, derive_seed(c.seed, 0x5e11));
  Split s;
  const auto nv = static_cast<std::size_t>(std::lround(c.validation_fraction * n));
  s.validation.assign(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(nv));
  s.train.assign(all.begin() + static_cast<std::ptrdiff_t>(nv), all.end());
  s.train.resize(std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(c.fraction * s.train.size()))));
  return s;
}

namespace {

// the samples of a subset, for a checkpoint's own training config
std::vector<std::int64_t> subset_indices(const SampleSet& s, const nlohmann::json& state, const std::string& where, Subset subset) {
  std::vector<std::int64_t> idx;
  if (subset == Subset::all) {
    for (std::size_t k = 0; k < s.size(); ++k) idx.push_back(static_cast<std::int64_t>(k));
    return idx;
  }
  TrainConfig tc = schema::load_node<TrainConfig>(YAML::Load(state.at("train_config").get<std::string>()), where);
  Split sp = split(s.size(), tc);
  idx = subset == Subset::train ? sp.train : sp.validation;
  std::sort(idx.begin(), idx.end());
  return idx;
}

const char* subset_name(Subset s) { return s == Subset::all ? "all" : s == Subset::train ? "train" : "validation"; }

// metrics of a model over samples, without gradients
struct Metrics {
  double loss = 0, attention = 0;
  std::vector<double> event_loss;                // per event: its loss term
  std::vector<double> metric;                    // per event: accuracy (discrete) or MSE (continuous)
  std::vector<std::vector<double>> per_step;     // per event, per horizon step: accuracy or MSE
  std::vector<std::vector<std::int64_t>> confusion;  // per discrete event, K x K (true row, predicted column)
  std::vector<std::vector<std::int32_t>> predicted;  // per discrete event, [n, H] predicted classes in idx order (keep_predictions)
  std::vector<std::vector<float>> positive_probability;  // per binary event, [n, H] P(class 1) in idx order (keep_predictions)
  std::vector<double> ground_mass;                 // per horizon step: mean mask mass on ground-only cells over real steps (attention models)
};

Metrics measure(TcvaModel& model, const SampleSet& s, const std::vector<std::int64_t>& idx, int batch,
                bool keep_predictions = false) {
  torch::NoGradGuard no_grad;
  model->eval();
  const auto& ev = model->events();
  const int H = s.horizon;
  Metrics m;
  m.metric.assign(ev.size(), 0.0);
  m.event_loss.assign(ev.size(), 0.0);
  m.per_step.assign(ev.size(), std::vector<double>(H, 0.0));
  m.confusion.resize(ev.size());
  for (std::size_t k = 0; k < ev.size(); ++k)
    if (ev[k].discrete) m.confusion[k].assign(static_cast<std::size_t>(ev[k].classes * ev[k].classes), 0);
  std::vector<double> count_step(H, 0.0);
  double count = 0, loss_sum = 0, att_sum = 0;
  if (keep_predictions) {
    m.predicted.assign(ev.size(), {});
    m.positive_probability.assign(ev.size(), {});
  }
  std::vector<double> mass(H, 0.0);
  // the cells whose receptive field lies wholly below the horizon
  const torch::Tensor ground_cells = (model->camera().sky_fraction == 0).to(torch::kFloat32);
  for (std::size_t b0 = 0; b0 < idx.size(); b0 += batch) {
    interrupt::check("an evaluation");
    std::vector<std::int64_t> part(idx.begin() + b0, idx.begin() + std::min(idx.size(), b0 + batch));
    Batch b = make_batch(s, part);
    Prediction p = model->forward(b.images, b.actions, b.history);
    Loss l = compute_loss(p, b, model->config(), ev);
    loss_sum += l.total.item<double>() * part.size();
    att_sum += l.attention.item<double>() * part.size();
    for (std::size_t k = 0; k < ev.size(); ++k) m.event_loss[k] += l.events[k].item<double>() * part.size();
    torch::Tensor mask = b.mask;
    count += mask.sum().item<double>();
    torch::Tensor per_step_count = mask.sum(0);
    for (int t = 0; t < H; ++t) count_step[t] += per_step_count[t].item<double>();
    if (p.masks.defined()) {
      // how much of each step's mask lies on cells that see only ground
      const torch::Tensor sm = ((p.masks * ground_cells).sum(-1) * mask).sum(0);
      for (int t = 0; t < H; ++t) mass[t] += sm[t].item<double>();
    }
    for (std::size_t k = 0; k < ev.size(); ++k) {
      torch::Tensor score;
      if (ev[k].discrete) {
        torch::Tensor pred = p.events[k].argmax(-1);
        score = (pred == b.labels[k]).to(torch::kFloat32) * mask;
        auto lt = b.labels[k].masked_select(mask > 0), pt = pred.masked_select(mask > 0);
        auto la = lt.accessor<std::int64_t, 1>(), pa = pt.accessor<std::int64_t, 1>();
        for (std::int64_t r = 0; r < lt.size(0); ++r) ++m.confusion[k][la[r] * ev[k].classes + pa[r]];
        if (keep_predictions) {
          const torch::Tensor flat = pred.to(torch::kInt32).contiguous().flatten();
          m.predicted[k].insert(m.predicted[k].end(), flat.data_ptr<std::int32_t>(), flat.data_ptr<std::int32_t>() + flat.numel());
          if (ev[k].classes == 2) {
            const torch::Tensor pos = torch::softmax(p.events[k], -1).select(-1, 1).contiguous().flatten();
            m.positive_probability[k].insert(m.positive_probability[k].end(), pos.data_ptr<float>(), pos.data_ptr<float>() + pos.numel());
          }
        }
      } else {
        score = (p.events[k] - b.labels[k]).pow(2).sum(-1) * mask;
      }
      m.metric[k] += score.sum().item<double>();
      torch::Tensor st = score.sum(0);
      for (int t = 0; t < H; ++t) m.per_step[k][t] += st[t].item<double>();
    }
  }
  for (std::size_t k = 0; k < ev.size(); ++k) {
    m.metric[k] /= std::max(1.0, count);
    for (int t = 0; t < H; ++t) m.per_step[k][t] /= std::max(1.0, count_step[t]);
  }
  if (model_type(model->config().type).attends())
    for (int t = 0; t < H; ++t) m.ground_mass.push_back(mass[t] / std::max(1.0, count_step[t]));
  m.loss = loss_sum / std::max<std::size_t>(1, idx.size());
  for (auto& v : m.event_loss) v /= std::max<std::size_t>(1, idx.size());
  m.attention = att_sum / std::max<std::size_t>(1, idx.size());
  model->train();
  return m;
}

// each sample's first step: the network's deficit with the lock open minus
// locked over its whole horizon (the recorded steering and throttle kept), the
// recorded deficit and whether the step was driven locked
std::vector<LockStep> lock_steps(TcvaModel& model, const SampleSet& s, const std::vector<std::int64_t>& idx, int event, int batch) {
  torch::NoGradGuard no_grad;
  model->eval();
  const int H = s.horizon;
  std::vector<LockStep> out;
  for (std::size_t b0 = 0; b0 < idx.size(); b0 += batch) {
    interrupt::check("an evaluation");
    std::vector<std::int64_t> part(idx.begin() + b0, idx.begin() + std::min(idx.size(), b0 + batch));
    Batch b = make_batch(s, part);
    auto first_step = [&](double lock) {
      torch::Tensor a = b.actions.clone();
      a.select(-1, 2).fill_(lock);
      return model->forward(b.images, a, b.history).events[event].select(-1, 0).select(-1, 0);
    };
    const torch::Tensor benefit = (first_step(0) - first_step(1)).to(torch::kFloat32).contiguous();
    const float* p = benefit.data_ptr<float>();
    for (std::size_t r = 0; r < part.size(); ++r) {
      const auto i = static_cast<std::size_t>(part[r]) * H;
      out.push_back({p[r], s.labels[event][i], s.actions[i * 3 + 2] > 0.5f});
    }
  }
  model->train();
  return out;
}

// class frequencies of the training split: the majority baseline
nlohmann::json priors(const SampleSet& s, const std::vector<std::int64_t>& idx) {
  nlohmann::json j;
  for (std::size_t k = 0; k < s.events.size(); ++k) {
    if (!s.events[k].discrete) continue;
    std::vector<double> f(static_cast<std::size_t>(s.events[k].classes), 0.0);
    double n = 0;
    for (auto i : idx)
      for (int t = 0; t < s.horizon; ++t)
        if (s.mask[i * s.horizon + t] > 0) {
          f[static_cast<std::size_t>(s.labels[k][i * s.horizon + t])] += 1;
          n += 1;
        }
    for (auto& v : f) v /= std::max(1.0, n);
    j[s.events[k].name] = f;
  }
  return j;
}

// a fresh network for training, its encoder in the resolved train.precision ("fp32" or "bf16")
TcvaModel make_model(const ModelConfig& mc, const SampleSet& s, std::uint64_t seed, const std::string& precision) {
  torch::manual_seed(seed);
  TcvaModel model(mc, s.events, CameraGeometry::from(s.camera_K, s.camera_T_robot_camera, s.height, s.width, mc));
  model->set_bf16_encoder(precision == "bf16");
  return model;
}

// checkpoints/epoch_NNNN/ of an epoch
fs::path epoch_dir(const fs::path& ckpts, int epoch) { return ckpts / fmt::format("epoch_{:04d}", epoch); }

// best/ replaced by a copy of a checkpoint: copied aside, then renamed into place
void replace_best(const fs::path& out, const fs::path& checkpoint) {
  const fs::path best_tmp = out / "best.tmp";
  fs::remove_all(best_tmp);
  fs::copy(checkpoint, best_tmp, fs::copy_options::recursive);
  fs::remove_all(out / "best");
  fs::rename(best_tmp, out / "best");
}

// a non-finite loss or gradient: stop before the step, naming where and which
// term, so that the epoch's checkpoint is never written from a broken model
[[noreturn]] void diverged(const std::string& what, const Loss& l, const std::vector<EventInfo>& events, int epoch, std::size_t step,
                           const fs::path& out) {
  std::string terms;
  for (std::size_t k = 0; k < events.size() && k < l.events.size(); ++k)
    terms += fmt::format("{}{} {}", terms.empty() ? "" : ", ", events[k].name, l.events[k].item<double>());
  if (l.attention.defined()) terms += fmt::format(", attention {}", l.attention.item<double>());
  const std::string kept = epoch > 1 ? fmt::format("the last good checkpoint is {}", epoch_dir(out / "checkpoints", epoch - 1).string())
                                      : std::string("no checkpoint was written");
  throw TrainingDiverged(fmt::format("train {}: {} at epoch {}, step {} (loss terms: {}); stopped before the step, {}", out.string(), what,
                                     epoch, step, terms, kept));
}

std::string metrics_header(const std::vector<EventInfo>& ev, bool test) {
  std::string h = "epoch,train_loss,validation_loss,validation_attention_loss";
  for (const auto& e : ev) h += ",validation_" + e.name + "_loss";
  for (const auto& e : ev) h += ",validation_" + e.name + (e.discrete ? "_accuracy" : "_mse");
  if (test) {
    h += ",test_loss";
    for (const auto& e : ev) h += ",test_" + e.name + (e.discrete ? "_accuracy" : "_mse");
  }
  return h + ",seconds\n";
}

// what a run carries from epoch to epoch, and into a checkpoint's state.json
struct Progress {
  TrainResult r;
  int bad_epochs = 0;
  std::string metrics;  // metrics.csv so far
};

// resumes after the last complete checkpoint in ckpts (0: none). A run
// shortened below its checkpoints: its first epochs are the same, so the model
// is the checkpoint at train.epochs, with best/ and metrics as they were then
int resume(const TrainConfig& tc, const fs::path& out, const fs::path& ckpts, const std::string& hash, TcvaModel& model,
           torch::optim::Adam& opt, Progress& p) {
  int last = 0;
  for (const auto& e : fs::directory_iterator(ckpts)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("epoch_", 0) == 0 && fs::exists(e.path() / "state.json") && name.find(".tmp") == std::string::npos)
      last = std::max(last, std::stoi(name.substr(6)));
  }
  const bool shortened = last > tc.epochs;
  if (shortened) {
    last = tc.epochs;
    if (!fs::exists(epoch_dir(ckpts, last) / "state.json"))
      throw Error(fmt::format("{}: train.epochs {} is below the checkpoints' epochs, and checkpoint epoch_{:04d} is missing",
                              ckpts.string(), tc.epochs, last));
  }
  if (last == 0) return 0;
  const fs::path dir = epoch_dir(ckpts, last);
  nlohmann::json st;
  try {
    st = nlohmann::json::parse(files::read((dir / "state.json").string()));
    st.at("config_hash").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw CheckpointError((dir / "state.json").string(), std::string("malformed (") + e.what() +
                                                             "): the checkpoint is damaged; remove its folder to resume from the epoch before");
  }
  if (st.at("config_hash").get<std::string>() != hash)
    throw Error(dir.string() + " was trained with another config or data; train into a new folder");
  verify_checksums(dir.string(), kCheckpointFiles);
  load_weights(model, (dir / "model.pt").string());
  load_weights(opt, (dir / "optimizer.pt").string());
  TrainResult& r = p.r;
  r.epochs_done = last;
  r.best_epoch = json_integer<int>(st.at("best_epoch"));
  r.best_validation_loss = st.at("best_validation_loss").get<double>();
  r.best_validation_metrics = st.at("best_validation_metrics").get<std::vector<double>>();
  p.bad_epochs = json_integer<int>(st.at("bad_epochs"));
  p.metrics = st.at("metrics").get<std::string>();
  r.resumed = true;
  spdlog::info("train: resuming after epoch {}", last);
  if (shortened)
    spdlog::info("train: train.epochs {} is below the checkpoints': the model is epoch {}'s, best is epoch {}", tc.epochs, last,
                 r.best_epoch);
  // metrics.csv and best/ as the checkpoint has them: a kill after the
  // checkpoint's rename and before they were written (or in the middle of
  // replacing best/) leaves them an epoch behind, or best/ gone
  if (!fs::exists(out / "metrics.csv") || files::read((out / "metrics.csv").string()) != p.metrics)
    files::write_atomic((out / "metrics.csv").string(), p.metrics);
  const fs::path best_src = epoch_dir(ckpts, r.best_epoch);
  const fs::path best_state = out / "best" / "state.json";
  const bool best_current = fs::exists(best_state) &&
                            nlohmann::json::parse(files::read(best_state.string())).value("epoch", -1) == r.best_epoch;
  if (!best_current && r.best_epoch > 0 && fs::exists(best_src)) replace_best(out, best_src);
  return last;
}

// the per-epoch test pass: every test sample, or a fixed seeded subsample (the same every epoch)
std::vector<std::int64_t> test_subsample(const std::optional<SampleSet>& test, const TrainConfig& tc) {
  std::vector<std::int64_t> idx;
  if (!test) return idx;
  for (std::size_t k = 0; k < test->size(); ++k) idx.push_back(static_cast<std::int64_t>(k));
  if (tc.test_samples > 0 && static_cast<std::size_t>(tc.test_samples) < idx.size()) {
    idx = shuffled(idx, derive_seed(tc.seed, 0x7e5b));
    idx.resize(static_cast<std::size_t>(tc.test_samples));
    std::sort(idx.begin(), idx.end());
  }
  return idx;
}

// one optimiser step on a batch, the same in training and in `tcva bench
// train`; its loss before the step. A non-finite loss or gradient leaves the
// weights as they were and says which in not_finite.
Loss train_step(TcvaModel& model, torch::optim::Adam& opt, const Batch& b, const ModelConfig& mc, std::string& not_finite) {
  Loss l = compute_loss(model->forward(b.images, b.actions, b.history), b, mc, model->events());
  const double total = l.total.item<double>();
  if (!std::isfinite(total)) {
    not_finite = fmt::format("the loss is {}", total);
    return l;
  }
  opt.zero_grad();
  l.total.backward();
  const std::string bad = first_non_finite_gradient(*model);
  if (!bad.empty()) {
    not_finite = "the gradient of " + bad + " is not finite";
    return l;
  }
  adam_step(opt);
  return l;
}

// one pass over the training split in the epoch's seeded order; the mean loss
// per sample. A non-finite loss or gradient stops training naming the step.
double train_epoch(TcvaModel& model, torch::optim::Adam& opt, const SampleSet& s, const std::vector<std::int64_t>& train_idx,
                   const ModelConfig& mc, const TrainConfig& tc, const TrainOptions& o, int epoch, const fs::path& out,
                   long long& progress_done, long long progress_total) {
  std::vector<std::int64_t> order = shuffled(train_idx, derive_seed(tc.seed, static_cast<std::uint64_t>(epoch)));
  // batches are assembled in this thread: a copy of ~0.1 ms per batch against
  // a ~25 ms step; a prefetch thread measured slower (950 vs 1,211 samples/s
  // on 60,000 samples), as it preempts one of torch's OpenMP threads
  double loss_sum = 0;
  std::size_t seen = 0;
  for (std::size_t b0 = 0; b0 < order.size(); b0 += tc.batch) {
    // a safe point: the epoch's partial work is dropped, its last checkpoint stays and a rerun resumes after it
    if (interrupt::requested())
      interrupt::check(fmt::format("epoch {} of training ({})", epoch,
                                   epoch == 1 ? "no checkpoint yet" : fmt::format("the checkpoint of epoch {} is kept", epoch - 1)).c_str());
    std::vector<std::int64_t> part(order.begin() + b0, order.begin() + std::min(order.size(), b0 + tc.batch));
    Batch b = make_batch(s, part);
    std::string not_finite;
    const Loss l = train_step(model, opt, b, mc, not_finite);
    if (!not_finite.empty()) diverged(not_finite, l, model->events(), epoch, b0 / static_cast<std::size_t>(tc.batch) + 1, out);
    loss_sum += l.total.item<double>() * b.mask.size(0);
    seen += static_cast<std::size_t>(b.mask.size(0));
    progress_done += b.mask.size(0);
    if (o.on_batch) o.on_batch(progress_done, progress_total);
  }
  return loss_sum / std::max<std::size_t>(1, seen);
}

// an epoch's checkpoint: model, optimizer and state.json (what resuming and
// inference need), written aside, then renamed into place
void write_checkpoint(const fs::path& dir, TcvaModel& model, torch::optim::Adam& opt, const Progress& p, const std::string& hash,
                      const ModelConfig& mc, const TrainConfig& tc, const SampleSet& s, const nlohmann::json& prior, int epoch) {
  const fs::path tmp = dir.string() + ".tmp";
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  // serialised in memory and written by write_atomic: torch's own file writer
  // aborts the process (an exception from a destructor) when the disk is full
  std::ostringstream model_bytes, opt_bytes;
  torch::save(model, model_bytes);
  save_optimizer(opt, opt_bytes);
  files::write_atomic((tmp / "model.pt").string(), model_bytes.str());
  files::write_atomic((tmp / "optimizer.pt").string(), opt_bytes.str());
  nlohmann::json st;
  st["epoch"] = epoch;
  st["best_epoch"] = p.r.best_epoch;
  st["best_validation_loss"] = p.r.best_validation_loss;
  st["best_validation_metrics"] = p.r.best_validation_metrics;
  st["bad_epochs"] = p.bad_epochs;
  st["config_hash"] = hash;
  st["model_config"] = schema::to_yaml_string(mc);
  st["train_config"] = schema::to_yaml_string(tc);
  st["precision"] = model->bf16_encoder() ? "bf16" : "fp32";
  st["camera_K"] = s.camera_K;
  st["camera_T_robot_camera"] = s.camera_T_robot_camera;
  st["image"] = {s.height, s.width};
  st["class_names"] = s.class_names;
  st["events"] = events_json(s.events);
  st["priors"] = prior;
  st["metrics"] = p.metrics;
  files::write_atomic((tmp / "state.json").string(), st.dump(2) + "\n");
  write_checksums(tmp.string(), kCheckpointFiles);
  fs::remove_all(dir);
  fs::rename(tmp, dir);
}

}  // namespace

TrainResult train(const ModelConfig& mc, const TrainConfig& tc, const TrainOptions& o) {
  set_threads(tc.threads);
  Rng pad_rng(derive_seed(tc.seed, 0xbad6));
  SampleSet s = build_samples(dataset::Dataset::open(o.train_dir), mc, pad_rng);
  std::optional<SampleSet> test;
  if (!o.test_dir.empty()) {
    Rng test_rng(derive_seed(tc.seed, 0x7e57));
    test = build_samples(dataset::Dataset::open(o.test_dir), mc, test_rng);
    check_compatible(*test, s.camera_K, s.camera_T_robot_camera, s.class_names);
  }
  Split sp = split(s.size(), tc);
  const std::string precision = resolved_precision(tc.precision);
  TcvaModel model = make_model(mc, s, tc.seed, precision);
  const double decay = model_type(mc.type).own_weight_decay ? tc.weight_decay_no_attention : tc.weight_decay;
  torch::optim::Adam opt(model->parameters(), torch::optim::AdamOptions(tc.learning_rate).weight_decay(decay));

  const fs::path out(o.out_dir), ckpts = out / "checkpoints";
  fs::create_directories(ckpts);
  // what the weights depend on: not how long training goes on for
  TrainConfig hashed = tc;
  hashed.epochs = 0;
  hashed.patience = 0;
  hashed.test_every = 0;
  hashed.test_samples = 0;
  hashed.precision = precision;  // auto's meaning on this CPU: a bf16 run does not resume an fp32 one
  const std::string config_text = schema::to_yaml_string(mc) + schema::to_yaml_string(hashed);
  const std::string hash = files::digest(config_text + o.train_dir + "|" + o.test_dir);
  Progress p;
  TrainResult& r = p.r;
  r.best_validation_loss = std::numeric_limits<double>::infinity();
  p.metrics = metrics_header(model->events(), test.has_value());
  const int last = resume(tc, out, ckpts, hash, model, opt, p);
  if (o.progress && precision == "bf16") spdlog::info("train: the encoder's convolutions in bf16 (train.precision {})", tc.precision);
  const nlohmann::json prior = priors(s, sp.train);
  const std::vector<std::int64_t> test_idx = test_subsample(test, tc);

  double epoch_seconds = 0;
  const long long progress_total = static_cast<long long>(sp.train.size()) * std::max(0, tc.epochs - r.epochs_done);
  long long progress_done = 0;
  for (int epoch = r.epochs_done + 1; epoch <= tc.epochs; ++epoch) {
    if (tc.patience > 0 && p.bad_epochs >= tc.patience) break;
    auto t0 = std::chrono::steady_clock::now();
    const double train_loss = train_epoch(model, opt, s, sp.train, mc, tc, o, epoch, out, progress_done, progress_total);
    Metrics val = measure(model, s, sp.validation.empty() ? sp.train : sp.validation, tc.batch);
    std::string row = fmt::format("{},{},{},{}", epoch, train_loss, val.loss, val.attention);
    for (double v : val.event_loss) row += fmt::format(",{}", v);
    for (double v : val.metric) row += fmt::format(",{}", v);
    if (test) {
      // test accuracy per epoch: validation alone cannot reveal a model that learned the scenery;
      // the epochs between test passes leave their cells empty
      if (tc.test_every > 0 && (epoch % tc.test_every == 0 || epoch == tc.epochs)) {
        Metrics te = measure(model, *test, test_idx, tc.batch);
        row += fmt::format(",{}", te.loss);
        for (double v : te.metric) row += fmt::format(",{}", v);
      } else {
        row += std::string(1 + model->events().size(), ',');
      }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    row += fmt::format(",{:.3f}\n", seconds);
    p.metrics += row;
    const bool better = val.loss < r.best_validation_loss;
    if (better) {
      r.best_validation_loss = val.loss;
      r.best_validation_metrics = val.metric;
      r.best_epoch = epoch;
      p.bad_epochs = 0;
    } else {
      ++p.bad_epochs;
    }
    r.epochs_done = epoch;
    const fs::path dir = epoch_dir(ckpts, epoch);
    write_checkpoint(dir, model, opt, p, hash, mc, tc, s, prior, epoch);
    files::write_atomic((out / "metrics.csv").string(), p.metrics);
    if (better) replace_best(out, dir);
    epoch_seconds += seconds;
    if (o.progress) {
      // each event's validation accuracy (MSE for a continuous one) beside the losses
      std::string scores;
      for (std::size_t k = 0; k < model->events().size(); ++k) {
        const EventInfo& ev = model->events()[k];
        scores += ev.discrete ? fmt::format(", {} {:.1f} %", ev.name, 100 * val.metric[k]) : fmt::format(", {} MSE {:.4g}", ev.name, val.metric[k]);
      }
      spdlog::info("train {} epoch {}/{}: train loss {:.4f}, validation loss {:.4f}{}{}, {:.1f} s, ETA {:.0f} s", mc.type, epoch,
                   tc.epochs, train_loss, val.loss, better ? " (best)" : "", scores, seconds,
                   epoch_seconds / (epoch - (r.resumed ? last : 0)) * (tc.epochs - epoch));
    }
  }
  return r;
}

namespace {

// the labels of event k over the horizon for the samples idx, padded steps -1
HorizonLabels horizon_labels(const SampleSet& s, std::size_t k, const std::vector<std::int64_t>& idx) {
  HorizonLabels h;
  h.horizon = s.horizon;
  for (const std::int64_t i : idx) {
    h.now.push_back(s.terrain_now[i]);
    for (int t = 0; t < s.horizon; ++t) {
      const std::size_t at = static_cast<std::size_t>(i * s.horizon + t);
      h.label.push_back(s.mask[at] > 0 ? static_cast<std::int32_t>(s.labels[k][at]) : -1);
      h.positions.push_back(s.positions[2 * at]);
      h.positions.push_back(s.positions[2 * at + 1]);
    }
  }
  return h;
}

nlohmann::json optional_json(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

// each rule's accuracy on the changed steps and by boundary distance (null where nothing was scored)
// a discrete event's classes by name, as its confusion matrix's rows (the
// label) and columns (the prediction): the terrain classes, no/yes, else "class k"
std::vector<std::string> class_labels(const EventInfo& e, const std::vector<std::string>& terrain_classes) {
  if (e.name == "terrain" && static_cast<int>(terrain_classes.size()) == e.classes) return terrain_classes;
  if (e.classes == 2) return {"no", "yes"};
  std::vector<std::string> v;
  for (int c = 0; c < e.classes; ++c) v.push_back(fmt::format("class {}", c));
  return v;
}

nlohmann::json terrain_change_json(const HorizonLabels& truth, const std::vector<std::pair<std::string, std::vector<std::int32_t>>>& rules) {
  nlohmann::json j;
  j["about"] = "changed steps: (sample, step) pairs whose label differs from the class under the vehicle at t; "
               "boundary distance: driven path length to the first such step's position [m], bins [lo, hi) "
               "(hi = -1: no upper bound; lo = hi = -1: samples without a change within the horizon); accuracy null "
               "where nothing was scored";
  bool first = true;
  for (const auto& [name, predicted] : rules) {
    const TerrainChangeScore sc = score_terrain_change(truth, predicted);
    if (first) {
      j["changed_steps"] = sc.changed.scored;
      for (const auto& b : sc.bins) j["bins"].push_back({{"lo", b.lo}, {"hi", b.hi}, {"steps", b.score.scored}});
      first = false;
    }
    j[name]["changed_accuracy"] = optional_json(sc.changed.accuracy());
    for (const auto& b : sc.bins) j[name]["by_boundary_distance"].push_back(optional_json(b.score.accuracy()));
  }
  return j;
}

}  // namespace

nlohmann::json evaluate(const std::string& checkpoint_dir, const std::string& data_dir, const std::string& out_dir,
                        Subset subset) {
  Checkpoint ck = load_checkpoint(checkpoint_dir);
  const ModelConfig& mc = ck.config;
  const nlohmann::json& st = ck.state;
  Rng rng(0xe7a1);
  SampleSet s = build_samples(dataset::Dataset::open(data_dir), mc, rng);
  check_compatible(s, ck.camera_K, ck.camera_T_robot_camera, ck.class_names);
  TcvaModel model = ck.model;
  const std::vector<std::int64_t> idx = subset_indices(s, st, checkpoint_dir + "/state.json", subset);
  Metrics m = measure(model, s, idx, 64, true);
  nlohmann::json j;
  j["checkpoint"] = checkpoint_dir;
  j["data"] = data_dir;
  j["subset"] = subset_name(subset);
  j["samples"] = idx.size();
  j["model"] = mc.type;
  j["loss"] = m.loss;
  for (std::size_t k = 0; k < s.events.size(); ++k) {
    const EventInfo& e = s.events[k];
    nlohmann::json ej;
    if (e.discrete) {
      ej["accuracy"] = m.metric[k];
      ej["accuracy_per_step"] = m.per_step[k];
      ej["confusion"] = m.confusion[k];
      ej["confusion_classes"] = class_labels(e, s.class_names);
      // baselines on the same real steps
      const auto& pr = st.at("priors").at(e.name);
      const auto majority = static_cast<float>(std::max_element(pr.begin(), pr.end()) - pr.begin());
      double hit_major = 0, hit_const = 0, hit_scenery = 0, n = 0;
      bool scenery = false;
      for (const std::int64_t i : idx)
        for (int t = 0; t < s.horizon; ++t) {
          if (s.mask[i * s.horizon + t] <= 0) continue;
          const float label = s.labels[k][i * s.horizon + t];
          hit_major += label == majority;
          hit_const += label == static_cast<float>(s.terrain_now[i]);
          // scenery-only rule: the class the scenery announces now, for the whole horizon (majority where none)
          scenery = scenery || s.scenery_now[i] >= 0;
          hit_scenery += label == (s.scenery_now[i] >= 0 ? static_cast<float>(s.scenery_now[i]) : majority);
          n += 1;
        }
      ej["baseline_majority"] = hit_major / std::max(1.0, n);
      if (e.name == "terrain") {
        ej["baseline_constant_class"] = hit_const / std::max(1.0, n);
        if (scenery) ej["baseline_scenery_only"] = hit_scenery / std::max(1.0, n);
        // where the terrain ahead changes: the model and each rule on the same steps
        const HorizonLabels truth = horizon_labels(s, k, idx);
        std::vector<std::pair<std::string, std::vector<std::int32_t>>> rules{{"model", m.predicted[k]}};
        std::vector<std::int32_t> major_rule, const_rule, scenery_rule;
        for (const std::int64_t i : idx)
          for (int t = 0; t < s.horizon; ++t) {
            major_rule.push_back(static_cast<std::int32_t>(majority));
            const_rule.push_back(s.terrain_now[i]);
            scenery_rule.push_back(s.scenery_now[i] >= 0 ? s.scenery_now[i] : static_cast<std::int32_t>(majority));
          }
        rules.emplace_back("baseline_majority", major_rule);
        rules.emplace_back("baseline_constant_class", const_rule);
        if (scenery) rules.emplace_back("baseline_scenery_only", scenery_rule);
        ej["terrain_change"] = terrain_change_json(truth, rules);
      }
      if (e.classes == 2) {
        // a rare event's precision, recall, AUROC and calibration, over the steps its loss counts
        // (for collision: the real steps and the padded steps after a crash)
        const std::vector<float>& mask = e.name == "collision" ? s.crash_mask : s.mask;
        BinaryScores all, by_kind[3];
        for (std::size_t n = 0; n < idx.size(); ++n)
          for (int t = 0; t < s.horizon; ++t) {
            const std::size_t at = static_cast<std::size_t>(idx[n]) * s.horizon + t;
            if (mask[at] <= 0) continue;
            const float prob = m.positive_probability[k][n * s.horizon + t];
            const bool positive = s.labels[k][at] > 0.5f;
            all.add(prob, positive);
            // collision against obstacles and against the world's border, each with every negative
            for (std::uint8_t kind : {1, 2})
              if (!positive || s.crash_kind[idx[n]] == kind) by_kind[kind].add(prob, positive);
          }
        ej["binary"] = to_json(binary_metrics(all));
        if (e.name == "collision") {
          ej["binary_obstacle"] = to_json(binary_metrics(by_kind[1]));
          ej["binary_border"] = to_json(binary_metrics(by_kind[2]));
        }
      }
    } else {
      ej["mse"] = m.metric[k];
      ej["mse_per_step"] = m.per_step[k];
      // a lock network: what it predicts locking is worth against what it was worth (lock_benefit.h)
      if (e.name == "traction_deficit") ej["lock_benefit"] = to_json(lock_benefit(lock_steps(model, s, idx, static_cast<int>(k), 64)));
    }
    j["events"][e.name] = ej;
  }
  if (model_type(mc.type).position_loss()) j["attention_loss"] = m.attention;
  if (!m.ground_mass.empty()) {
    // per horizon step, the masks' mean mass on cells that see only ground, and how many steps keep at least half there
    j["ground_mass_per_step"] = m.ground_mass;
    j["steps_reading_ground"] = std::count_if(m.ground_mass.begin(), m.ground_mass.end(), [](double v) { return v >= 0.5; });
  }
  fs::create_directories(out_dir);
  files::write_atomic((fs::path(out_dir) / "evaluation.json").string(), j.dump(2) + "\n");
  std::string csv = "event,metric,value\n";
  for (auto& [name, ej] : j["events"].items())
    for (const char* key : {"accuracy", "baseline_majority", "baseline_constant_class", "baseline_scenery_only", "mse"})
      if (ej.contains(key)) csv += fmt::format("{},{},{}\n", name, key, ej[key].get<double>());
  files::write_atomic((fs::path(out_dir) / "evaluation.csv").string(), csv);
  return j;
}

std::vector<AttentionMap> attention_maps(const std::string& checkpoint_dir, const std::string& data_dir, int count,
                                         Subset subset) {
  Checkpoint ck = load_checkpoint(checkpoint_dir);
  const ModelConfig& mc = ck.config;
  const nlohmann::json& st = ck.state;
  std::vector<AttentionMap> out;
  Rng rng(0xa77e);
  SampleSet s = build_samples(dataset::Dataset::open(data_dir), mc, rng);
  check_compatible(s, ck.camera_K, ck.camera_T_robot_camera, ck.class_names);
  TcvaModel model = ck.model;
  torch::NoGradGuard no_grad;
  const CameraGeometry& g = model->camera();
  const std::size_t frame = static_cast<std::size_t>(s.height) * s.width * 3;
  const std::vector<std::int64_t> pool_idx = subset_indices(s, st, checkpoint_dir + "/state.json", subset);
  for (int k = 0; k < count && !pool_idx.empty(); ++k) {
    const std::int64_t i = pool_idx[static_cast<std::size_t>(k) * pool_idx.size() / static_cast<std::size_t>(count)];
    Batch b = make_batch(s, {i});
    Prediction p = model->forward(b.images, b.actions, b.history);
    AttentionMap m;
    m.height = s.height;
    m.width = s.width;
    m.grid_h = g.grid_h;
    m.cell_px = g.stride;
    m.origin_px = cell_origin_px(g);
    m.grid_w = g.grid_w;
    m.image.assign(s.images.begin() + s.frame[i] * frame, s.images.begin() + (s.frame[i] + 1) * frame);
    torch::Tensor truth = project_to_pixels(b.positions[0], g);
    for (int t = 0; t < s.horizon; ++t)
      if (b.mask[0][t].item<float>() > 0) m.truth_uv.push_back({truth[t][0].item<double>(), truth[t][1].item<double>()});
    if (p.attention_xy.defined()) {
      torch::Tensor pred = project_to_pixels(p.attention_xy[0], g);
      for (int t = 0; t < s.horizon; ++t) m.predicted_uv.push_back({pred[t][0].item<double>(), pred[t][1].item<double>()});
    }
    if (p.masks.defined()) {
      torch::Tensor sum = p.masks[0].sum(0).contiguous();
      m.mask_sum.assign(sum.data_ptr<float>(), sum.data_ptr<float>() + sum.numel());
    }
    out.push_back(std::move(m));
  }
  return out;
}

nlohmann::json bench_train(const ModelConfig& mc, const std::string& data_dir, int batch, int threads, int steps,
                           const std::string& precision) {
  set_threads(threads);
  Rng rng(1);
  auto t_load = std::chrono::steady_clock::now();
  SampleSet s = build_samples(dataset::Dataset::open(data_dir), mc, rng);
  const double load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_load).count();
  const std::string resolved = resolved_precision(precision);
  TcvaModel model = make_model(mc, s, 1, resolved);
  torch::optim::Adam opt(model->parameters(), torch::optim::AdamOptions(1e-3).weight_decay(1e-4));
  std::vector<std::int64_t> all(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) all[k] = static_cast<std::int64_t>(k);
  std::vector<std::int64_t> order = shuffled(all, 7);
  std::size_t cursor = 0;
  auto batch_next = [&] {
    std::vector<std::int64_t> part;
    for (int k = 0; k < batch; ++k) part.push_back(order[(cursor++) % order.size()]);
    return make_batch(s, part);
  };
  auto step = [&](const Batch& b) {
    std::string not_finite;
    train_step(model, opt, b, mc, not_finite);
    if (!not_finite.empty()) throw Error("bench train: " + not_finite + " (data " + data_dir + ")");
  };
  for (int k = 0; k < 5; ++k) step(batch_next());  // warm-up
  std::vector<double> rates;
  for (int block = 0; block < 5; ++block) {
    auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) step(batch_next());
    rates.push_back(steps * batch / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(rates.begin(), rates.end());
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  nlohmann::json j;
  j["samples_per_s"] = rates[rates.size() / 2];
  j["per_block"] = rates;
  j["model"] = mc.type;
  j["horizon"] = mc.horizon;
  j["hidden"] = mc.hidden;
  j["batch"] = batch;
  j["threads"] = torch::get_num_threads();
  j["precision"] = resolved;
  j["dataset_samples"] = s.size();
  j["dataset_load_s"] = load_s;
  j["image_bytes"] = s.images.size();
  j["peak_rss_mb"] = ru.ru_maxrss / 1024.0;
  j["statistic"] = "median over 5 blocks";
  return j;
}

}  // namespace tcva::learn
