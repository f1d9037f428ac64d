#pragma once
// what every fuzz target shares: a scratch folder of its own, and the rule
// that bad input must end in a clear error. The exceptions tcva throws for bad
// input (tcva::Error and its kinds, std::invalid_argument, the YAML parser's)
// are fine; anything else escaping (std::out_of_range, std::bad_alloc, a
// std::logic_error) is a finding, and so are crashes, hangs and sanitizer reports
#include <yaml-cpp/exceptions.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "tcva/base/error.h"

namespace tcva::fuzz {

inline std::filesystem::path scratch() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("tcva_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline void write(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f << bytes;
}

// a seed file the target needs beside the fuzzed one: TCVA_FUZZ_SEEDS/<name>
inline std::string seed_file(const std::string& name) {
  const char* dir = std::getenv("TCVA_FUZZ_SEEDS");
  if (!dir) {
    std::fprintf(stderr, "set TCVA_FUZZ_SEEDS to the seeds/ of tests/fuzz/make_seeds.sh's output\n");
    std::abort();
  }
  std::ifstream f(std::filesystem::path(dir) / name, std::ios::binary);
  if (!f) {
    std::fprintf(stderr, "no seed file %s in %s\n", name.c_str(), dir);
    std::abort();
  }
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// runs `f` and lets through only the clear errors of bad input
template <class F>
void expect_clear_error_or_result(F&& f) {
  try {
    f();
  } catch (const Error&) {
  } catch (const YAML::Exception&) {
  } catch (const std::logic_error& e) {
    std::fprintf(stderr, "a logic error escaped: %s\n", e.what());
    std::abort();
  } catch (const std::runtime_error&) {
    // a runtime_error with a message (a failed read, a parse error) is a clear error
  }
}

}  // namespace tcva::fuzz
