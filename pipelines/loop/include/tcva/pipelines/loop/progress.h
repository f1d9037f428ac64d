#pragma once
// progress output for long stages: a bar with rate and ETA on a terminal, a
// plain line every ~10 s otherwise (logs, CI)
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace tcva::pipelines {

class Progress {
 public:
  Progress(long long total, bool enabled, std::string what = "collect", std::string unit = "samples")
      : total_(total), enabled_(enabled), tty_(isatty(fileno(stderr))), what_(std::move(what)), unit_(std::move(unit)) {}
  // absolute progress, for callers that count themselves
  void update(long long done, long long total) {
    total_ = total;
    add(done - done_);
  }
  void add(long long n) {
    done_ += n;
    auto now = std::chrono::steady_clock::now();
    double elapsed = std::chrono::duration<double>(now - start_).count();
    if (!enabled_ || (!tty_ && std::chrono::duration<double>(now - last_).count() < 10 && done_ < total_)) return;
    last_ = now;
    double rate = elapsed > 0 ? done_ / elapsed : 0;
    double eta = rate > 0 ? (total_ - done_) / rate : 0;
    int width = 30, filled = total_ ? static_cast<int>(width * done_ / total_) : width;
    std::string bar = std::string(filled, '#') + std::string(width - filled, '.');
    std::string line = fmt::format("{} [{}] {}/{} {}  {:.0f} {}/s  ETA {:.0f} s", what_, bar, done_, total_, unit_, rate, unit_, eta);
    if (tty_) fmt::print(stderr, "\r{}\x1b[K", line);
    else fmt::print(stderr, "{}\n", line);
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_ && tty_) fmt::print(stderr, "\n");
  }

 private:
  long long total_, done_ = 0;
  bool enabled_, tty_;
  std::string what_, unit_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_ = start_;
};

}  // namespace tcva::pipelines
