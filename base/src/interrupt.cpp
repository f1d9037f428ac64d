#include "tcva/base/interrupt.h"

#include <unistd.h>

#include <csignal>
#include <cstring>

namespace tcva {

namespace {

volatile std::sig_atomic_t g_requested = 0;

void on_signal(int sig) {
  // only async-signal-safe calls here: write(2) and _exit(2)
  if (g_requested != 0) {
    const char msg[] = "\ntcva: second signal, stopping at once\n";
    [[maybe_unused]] ssize_t n = ::write(STDERR_FILENO, msg, sizeof msg - 1);
    ::_exit(128 + sig);
  }
  g_requested = sig;
  const char msg[] = "\ntcva: stopping at the next safe point (signal again to stop at once)\n";
  [[maybe_unused]] ssize_t n = ::write(STDERR_FILENO, msg, sizeof msg - 1);
}

void on_signal_in_worker(int sig) { g_requested = sig; }

void handle(void (*handler)(int)) {
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace

Interrupted::Interrupted(int signal, const std::string& where)
    : Error("interrupted by " + interrupt::signal_name(signal) + " during " + where, 128 + signal), signal_(signal) {}

namespace interrupt {

void install_handlers() { handle(on_signal); }
void install_worker_handlers() { handle(on_signal_in_worker); }

int requested() noexcept { return g_requested; }

void check(const char* where) {
  if (const int sig = g_requested) throw Interrupted(sig, where);
}

void request(int signal) noexcept { g_requested = signal; }
void clear() noexcept { g_requested = 0; }

std::string signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

}  // namespace interrupt
}  // namespace tcva
