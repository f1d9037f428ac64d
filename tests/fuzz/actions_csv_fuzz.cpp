// the actions CSV of `tcva sim` and `tcva drive --policy scripted`
#include <cstdint>

#include "fuzz_util.h"
#include "tcva/pipelines/loop/csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tcva::fuzz::scratch() / "actions.csv";
  tcva::fuzz::write(path, std::string(reinterpret_cast<const char*>(data), size));
  tcva::fuzz::expect_clear_error_or_result([&] { tcva::pipelines::read_actions_csv(path.string(), 6.0); });
  return 0;
}
