// the world-folder loader: world.yaml, heightmap.png and classes.png of a
// valid seed world, one of them replaced by the input (its first byte picks
// which: 0 world.yaml, 1 heightmap.png, 2 classes.png)
#include <cstdint>

#include "fuzz_util.h"
#include "tcva/worldgen/world_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* files[] = {"world.yaml", "heightmap.png", "classes.png"};
  static const std::string seeds[] = {tcva::fuzz::seed_file("world/world.yaml"), tcva::fuzz::seed_file("world/heightmap.png"),
                                      tcva::fuzz::seed_file("world/classes.png")};
  const auto dir = tcva::fuzz::scratch() / "world";
  std::filesystem::create_directories(dir);
  const int which = data[0] % 3;
  for (int k = 0; k < 3; ++k)
    tcva::fuzz::write(dir / files[k], k == which ? std::string(reinterpret_cast<const char*>(data + 1), size - 1) : seeds[k]);
  tcva::fuzz::expect_clear_error_or_result([&] { tcva::worldgen::load_world(dir.string()); });
  return 0;
}
