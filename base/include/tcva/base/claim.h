#pragma once
// a claim on a unit of work in a folder that several processes share, on one
// host or on many over NFS. The claim is a small file created atomically by
// link(2) of a private temporary (atomic on NFS, unlike O_EXCL on old clients
// and unlike flock across hosts); it names the host, the pid, a token and a
// heartbeat time that a thread of the holder rewrites every `stale_after / 4`.
// A claim whose heartbeat is older than `stale_after` (its holder was killed,
// or its host died) is taken over: renamed aside (only one taker's rename
// succeeds), checked to be the stale one, and replaced; a claim of this host
// whose process no longer exists is stale at once. The holder checks on
// every heartbeat that the claim is still its own; one that lost it (a
// takeover of a holder that stalled) asks its work to stop (interrupt) and
// must not publish. Heartbeat times are wall-clock seconds: hosts sharing a
// folder need clocks within a small part of `stale_after` (NTP).
#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <thread>

namespace tcva {

// what a claim file says
struct ClaimInfo {
  std::string host;
  long pid = 0;
  std::string token;     // unique per claim: host, pid, time, counter
  double heartbeat = 0;  // unix seconds of the last heartbeat
  std::string text() const;
  static std::optional<ClaimInfo> parse(const std::string& text);
};

class Claim {
 public:
  // the claim at `path`, or nothing when another live holder has it (then
  // `holder`, if given, says who). A stale claim is taken over (`took_over`)
  static std::unique_ptr<Claim> try_take(const std::string& path, std::chrono::duration<double> stale_after,
                                         std::optional<ClaimInfo>* holder = nullptr, bool* took_over = nullptr);
  // the claim at `path` as it is now, if any, and whether it is stale
  static std::optional<ClaimInfo> read(const std::string& path);
  static bool stale(const ClaimInfo& info, std::chrono::duration<double> stale_after);

  Claim(const Claim&) = delete;
  Claim& operator=(const Claim&) = delete;
  // stops the heartbeat and removes the claim file if it is still this claim's
  ~Claim();

  // false once the heartbeat found the claim taken over
  bool held() const { return held_.load(); }
  // reads the claim file now: is it still this claim? (before publishing a result)
  bool verify();
  const ClaimInfo& info() const { return info_; }
  const std::string& path() const { return path_; }

 private:
  Claim(std::string path, ClaimInfo info, std::chrono::duration<double> stale_after);
  void beat();
  std::string path_;
  ClaimInfo info_;
  std::chrono::duration<double> interval_;
  std::atomic<bool> held_{true}, stop_{false};
  std::thread heartbeat_;
};

// this host's name (gethostname)
std::string host_name();

}  // namespace tcva
