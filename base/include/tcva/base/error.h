#pragma once
// Error: the base of the failures tcva expects and explains (a bad config, a
// broken dataset or checkpoint, a training run that diverged). Its message
// names the file, key or value at fault; the tcva command prints it and exits
// with exit_code(). Every bad input is one (tests/base/error_policy_test.sh
// keeps std::invalid_argument out of the libraries); a std::runtime_error is
// left for failures of the machine (fork, OpenGL, an HDF5 call). Anything that
// is not an Error and escapes a command is a bug (exit 1).
#include <stdexcept>
#include <string>

namespace tcva {

// the exit codes of the tcva command
enum ExitCode : int {
  kExitBug = 1,         // an unexpected failure (a std::exception that is not an Error)
  kExitBadInput = 2,    // bad config, data, checkpoint or command line
  kExitDiverged = 3,    // training stopped on a NaN or Inf loss or gradient
  kExitNotReady = 4,    // tcva run --job: an input of the unit is not there yet (it names the unit to run first)
  // 128 + signal (130 SIGINT, 143 SIGTERM): stopped by a signal at a safe point (interrupt.h)
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what, int exit_code = kExitBadInput) : std::runtime_error(what), exit_code_(exit_code) {}
  int exit_code() const noexcept { return exit_code_; }

 private:
  int exit_code_;
};

// an input of a unit of work is not there yet (exit 4): the message names it
// and the unit that makes it (`tcva run --job`)
class NotReady : public Error {
 public:
  explicit NotReady(const std::string& what) : Error(what, kExitNotReady) {}
};

}  // namespace tcva
