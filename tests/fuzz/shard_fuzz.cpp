// the dataset reader that training uses (Dataset::open, then every episode
// read, images and all), on a folder of one shard whose files come from a
// valid seed dataset, one of them replaced by the input: its first byte picks
// which (0 manifest.json, 1 the shard's sidecar, 2 the shard itself, checked
// against the manifest's size and SHA-256 as every open does).
// With TCVA_FUZZ_UNCHECKED=1 a replaced shard is opened without the checksum
// (the manifest then records the input's size): the bytes reach the HDF5
// library's parser, which is not tcva's code and crashes on some (docs/reliability.md)
#include <cstdint>

#include "fuzz_util.h"
#include "tcva/dataset/dataset.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* files[] = {"manifest.json", "shard_00000.json", "shard_00000.h5"};
  static const std::string seeds[] = {tcva::fuzz::seed_file("dataset/manifest.json"), tcva::fuzz::seed_file("dataset/shard_00000.json"),
                                      tcva::fuzz::seed_file("dataset/shard_00000.h5")};
  static const bool unchecked = std::getenv("TCVA_FUZZ_UNCHECKED") != nullptr;
  const auto dir = tcva::fuzz::scratch() / "dataset";
  std::filesystem::create_directories(dir);
  const int which = data[0] % 3;
  const std::string input(reinterpret_cast<const char*>(data + 1), size - 1);
  for (int k = 0; k < 3; ++k) tcva::fuzz::write(dir / files[k], k == which ? input : seeds[k]);
  if (unchecked && which == 2) {
    // the manifest's byte count follows the input, so that only the HDF5 parser judges it
    std::string m = seeds[0];
    const std::string key = "\"bytes\": " + std::to_string(seeds[2].size());
    if (const auto at = m.find(key); at != std::string::npos) m.replace(at, key.size(), "\"bytes\": " + std::to_string(input.size()));
    tcva::fuzz::write(dir / "manifest.json", m);
  }
  tcva::fuzz::expect_clear_error_or_result([&] {
    tcva::dataset::ReadOptions o;
    o.verify_checksums = !(unchecked && which == 2);
    const auto ds = tcva::dataset::Dataset::open(dir.string(), o);
    for (std::size_t s = 0; s < ds.shards().size(); ++s)
      for (std::size_t e = 0; e < ds.shards()[s].episode_names.size(); ++e) ds.read_episode(s, e, true);
  });
  return 0;
}
