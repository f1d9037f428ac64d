// what tcva train makes of a dataset folder, for python/tcva_dataset.py's test:
// the sample count, the first window (image, actions, mask, labels) as hex of
// its bytes, and the train/validation split of a seed, as JSON on stdout.
//   window_dump DATASET_DIR HORIZON SEED
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <string>

#include "tcva/base/rng.h"
#include "tcva/dataset/dataset.h"
#include "tcva/learn/samples.h"
#include "tcva/learn/train.h"

namespace {

template <class T>
std::string hex(const T* p, std::size_t n) {
  std::string out;
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  char two[3];
  for (std::size_t k = 0; k < n * sizeof(T); ++k) {
    std::snprintf(two, sizeof two, "%02x", b[k]);
    out += two;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: window_dump DATASET_DIR HORIZON SEED\n";
    return 2;
  }
  using namespace tcva;
  learn::ModelConfig model;
  model.horizon = std::stoi(argv[2]);
  model.events = {{"terrain", 1.0}, {"collision", 1.0}, {"delta_position", 1.0}};
  const dataset::Dataset data = dataset::Dataset::open(argv[1], {});
  Rng pad_rng(1);
  const learn::SampleSet s = learn::build_samples(data, model, pad_rng);
  const int H = model.horizon;
  const std::size_t frame = static_cast<std::size_t>(s.height) * s.width * 3;
  nlohmann::json j;
  j["samples"] = s.size();
  j["image"] = hex(s.images.data() + s.frame[0] * frame, frame);
  j["actions"] = hex(s.actions.data(), static_cast<std::size_t>(H) * 3);
  j["mask"] = hex(s.mask.data(), static_cast<std::size_t>(H));
  for (std::size_t v = 0; v < s.events.size(); ++v)
    j["labels"][s.events[v].name] = hex(s.labels[v].data(), static_cast<std::size_t>(H) * s.events[v].dims);
  learn::TrainConfig tc;
  tc.seed = std::stoull(argv[3]);
  const learn::Split sp = learn::split(s.size(), tc);
  j["train"] = sp.train;
  j["validation"] = sp.validation;
  std::cout << j.dump() << "\n";
  return 0;
}
