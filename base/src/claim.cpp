#include "tcva/base/claim.h"

#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "tcva/base/error.h"
#include "tcva/base/files.h"
#include "tcva/base/interrupt.h"

namespace tcva {

namespace {

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string new_token() {
  static std::atomic<unsigned> counter{0};
  return fmt::format("{}-{}-{:.6f}-{}", host_name(), ::getpid(), now_seconds(), counter++);
}

// link(2) of a complete private file onto `path`: true when this process made
// the link. On NFS a lost reply can make a link that worked look failed; the
// link count of the private file tells (the classic lockfile check)
bool link_onto(const std::string& tmp, const std::string& path) {
  if (::link(tmp.c_str(), path.c_str()) == 0) return true;
  const int err = errno;
  struct stat st {};
  if (::stat(tmp.c_str(), &st) == 0 && st.st_nlink == 2) return true;
  if (err != EEXIST) throw Error(fmt::format("cannot create claim {}: {}", path, std::strerror(err)));
  return false;
}

// a claim of this host whose process is gone (killed, crashed): stale at
// once, without waiting out the heartbeat (a pid reused since is taken for
// alive, and the claim then goes stale the usual way)
bool dead_here(const ClaimInfo& c) {
  return c.host == host_name() && c.pid > 0 && ::kill(static_cast<pid_t>(c.pid), 0) != 0 && errno == ESRCH;
}

}  // namespace

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string ClaimInfo::text() const {
  return fmt::format("host: {}\npid: {}\ntoken: {}\nheartbeat: {:.3f}\n", host, pid, token, heartbeat);
}

std::optional<ClaimInfo> ClaimInfo::parse(const std::string& text) {
  ClaimInfo c;
  std::istringstream in(text);
  std::string line;
  int fields = 0;
  while (std::getline(in, line)) {
    const auto colon = line.find(": ");
    if (colon == std::string::npos) continue;
    const std::string key = line.substr(0, colon), value = line.substr(colon + 2);
    try {
      if (key == "host") c.host = value, ++fields;
      if (key == "pid") c.pid = std::stol(value), ++fields;
      if (key == "token") c.token = value, ++fields;
      if (key == "heartbeat") c.heartbeat = std::stod(value), ++fields;
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  if (fields != 4) return std::nullopt;
  return c;
}

std::optional<ClaimInfo> Claim::read(const std::string& path) {
  std::string text;
  try {
    text = files::read_if_exists(path);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (text.empty()) return std::nullopt;
  return ClaimInfo::parse(text);
}

bool Claim::stale(const ClaimInfo& info, std::chrono::duration<double> stale_after) {
  return now_seconds() - info.heartbeat > stale_after.count();
}

std::unique_ptr<Claim> Claim::try_take(const std::string& path, std::chrono::duration<double> stale_after,
                                       std::optional<ClaimInfo>* holder, bool* took_over) {
  if (took_over) *took_over = false;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  ClaimInfo mine{host_name(), static_cast<long>(::getpid()), new_token(), now_seconds()};
  const std::string tmp = path + ".tmp-" + mine.token;
  const std::string aside = path + ".stale-" + mine.token;
  bool removed_stale = false;
  // a few rounds: a claim can vanish (released) or change (taken over) between looks
  for (int round = 0; round < 20; ++round) {
    mine.heartbeat = now_seconds();
    files::write_atomic(tmp, mine.text());
    if (link_onto(tmp, path)) {
      ::unlink(tmp.c_str());
      if (took_over) *took_over = removed_stale;
      return std::unique_ptr<Claim>(new Claim(path, mine, stale_after));
    }
    const std::optional<ClaimInfo> seen = read(path);
    if (!seen) {
      // released, or being replaced: look again; a file that never parses
      // (a crash of some other writer) is stale once it is older than stale_after
      std::error_code ec;
      const auto age = std::filesystem::file_time_type::clock::now() - std::filesystem::last_write_time(path, ec);
      if (!ec && age > stale_after && ::rename(path.c_str(), aside.c_str()) == 0) {
        ::unlink(aside.c_str());
        removed_stale = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    if (!stale(*seen, stale_after) && !dead_here(*seen)) {
      ::unlink(tmp.c_str());
      if (holder) *holder = seen;
      return nullptr;
    }
    // stale: move it aside; of several takers only one rename finds it
    if (::rename(path.c_str(), aside.c_str()) != 0) continue;
    const std::optional<ClaimInfo> moved = read(aside);
    if (moved && moved->token != seen->token && !stale(*moved, stale_after) && !dead_here(*moved)) {
      // a live claim was made between the look and the rename: put it back
      if (::link(aside.c_str(), path.c_str()) != 0 && holder) *holder = moved;
      ::unlink(aside.c_str());
      continue;
    }
    ::unlink(aside.c_str());
    removed_stale = true;
  }
  ::unlink(tmp.c_str());
  if (holder) *holder = read(path);
  return nullptr;
}

Claim::Claim(std::string path, ClaimInfo info, std::chrono::duration<double> stale_after)
    : path_(std::move(path)), info_(std::move(info)), interval_(stale_after / 4) {
  heartbeat_ = std::thread([this] { beat(); });
}

void Claim::beat() {
  const auto step = std::chrono::milliseconds(50);
  auto next = std::chrono::steady_clock::now() + interval_;
  while (!stop_.load()) {
    std::this_thread::sleep_for(step);
    if (std::chrono::steady_clock::now() < next) continue;
    next = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(interval_);
    std::optional<ClaimInfo> now = read(path_);
    if (!now) {
      // a read can fail for a moment (NFS): gone only if it is gone twice
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      now = read(path_);
    }
    if (!now || now->token != info_.token) {
      // taken over while this holder stalled: stop the work, publish nothing
      interrupt::request(SIGTERM);
      held_ = false;
      const std::string who = now ? "taken over by " + now->host + " pid " + std::to_string(now->pid) : "gone: another process took it over";
      std::fprintf(stderr, "tcva: the claim %s is no longer this process's (%s); stopping\n", path_.c_str(), who.c_str());
      return;
    }
    ClaimInfo fresh = info_;
    fresh.heartbeat = now_seconds();
    try {
      files::write_atomic(path_, fresh.text());  // rename over the old one: readers see one or the other
    } catch (const std::exception& e) {
      std::fprintf(stderr, "tcva: heartbeat of %s failed: %s\n", path_.c_str(), e.what());
    }
  }
}

bool Claim::verify() {
  const std::optional<ClaimInfo> now = read(path_);
  if (!now || now->token != info_.token) held_ = false;
  return held_;
}

Claim::~Claim() {
  stop_ = true;
  if (heartbeat_.joinable()) heartbeat_.join();
  const std::optional<ClaimInfo> now = read(path_);
  if (held_ && now && now->token == info_.token) ::unlink(path_.c_str());
}

}  // namespace tcva
