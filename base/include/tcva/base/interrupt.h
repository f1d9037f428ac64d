#pragma once
// Ctrl-C and SIGTERM during long work. The first signal asks the work to stop
// at its next safe point (between control steps, training batches, shards,
// stages): interrupt::check() then throws Interrupted, what is complete stays
// (finished shards, epoch checkpoints, stage stamps), and the command says how
// to resume and exits 128 + the signal (130 for SIGINT, 143 for SIGTERM). A
// second signal ends the process at once. Either way nothing half-written is
// ever taken for complete: every result is written aside and renamed into
// place (files::write_atomic, the shard writer, the checkpoint folders).
#include <string>

#include "tcva/base/error.h"

namespace tcva {

class Interrupted : public Error {
 public:
  Interrupted(int signal, const std::string& where);
  int signal() const noexcept { return signal_; }

 private:
  int signal_;
};

namespace interrupt {

// SIGINT and SIGTERM: the first sets the request, the second calls _exit(128 + signal)
void install_handlers();
// in a forked worker: every signal only sets the request (its parent passes a
// Ctrl-C on, so a worker may see one signal twice; if the parent stops at once
// the worker dies with it)
void install_worker_handlers();

// 0, or the signal that asked the work to stop
int requested() noexcept;

// throws Interrupted naming `where` when a stop was requested
void check(const char* where);

// a stop request as a signal would make it (tests; a parent passing its signal on)
void request(int signal) noexcept;
// forgets a request (tests)
void clear() noexcept;

// "SIGINT", "SIGTERM", or "signal N"
std::string signal_name(int signal);

}  // namespace interrupt
}  // namespace tcva
