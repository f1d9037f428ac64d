// checkpoint loading up to the point where LibTorch would read the weights:
// state.json read into the model's description, and checksums.json checked
// against model.pt (learn/checkpoint_files.h, torch-free), on a checkpoint
// folder whose files come from a seed checkpoint, one of them replaced by the
// input: its first byte picks which (0 state.json, 1 checksums.json, 2 model.pt).
// Whatever passes both is what LibTorch then reads: a model.pt of the
// checkpoint's own size and SHA-256
#include <cstdint>

#include "fuzz_util.h"
#include "tcva/learn/checkpoint_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* files[] = {"state.json", "checksums.json", "model.pt"};
  static const std::string seeds[] = {tcva::fuzz::seed_file("checkpoint/state.json"), tcva::fuzz::seed_file("checkpoint/checksums.json"),
                                      tcva::fuzz::seed_file("checkpoint/model.pt")};
  const auto dir = tcva::fuzz::scratch() / "checkpoint";
  std::filesystem::create_directories(dir);
  const int which = data[0] % 3;
  const std::string input(reinterpret_cast<const char*>(data + 1), size - 1);
  for (int k = 0; k < 3; ++k) tcva::fuzz::write(dir / files[k], k == which ? input : seeds[k]);
  tcva::fuzz::expect_clear_error_or_result([&] {
    tcva::learn::read_checkpoint_state(dir.string());
    // a model.pt that passes the check is the seed's, byte for byte
    if (tcva::learn::verify_checksums(dir.string(), {"model.pt"}) && which == 2 && input != seeds[2]) std::abort();
  });
  return 0;
}
