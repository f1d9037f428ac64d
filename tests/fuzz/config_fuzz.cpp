// the YAML config loader: a config file (which may include base.yaml beside
// it, a valid seed config), and --set overrides from its lines that start
// with "--set " (they are taken out of the YAML)
#include <cstdint>
#include <sstream>

#include "fuzz_util.h"
#include "tcva/pipelines/config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string base = tcva::fuzz::seed_file("config_base.yaml");
  const auto dir = tcva::fuzz::scratch();
  tcva::fuzz::write(dir / "base.yaml", base);
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::string yaml, line;
  std::vector<std::string> overrides;
  while (std::getline(in, line)) {
    if (line.rfind("--set ", 0) == 0)
      overrides.push_back(line.substr(6));
    else
      yaml += line + "\n";
  }
  tcva::fuzz::write(dir / "config.yaml", yaml);
  tcva::fuzz::expect_clear_error_or_result([&] { tcva::pipelines::load_config((dir / "config.yaml").string(), overrides); });
  return 0;
}
