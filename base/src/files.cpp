#include "tcva/base/files.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "tcva/base/error.h"

namespace fs = std::filesystem;

namespace tcva::files {

void write_atomic(const std::string& path, const std::string& content) {
  fs::path p(path);
  std::error_code ec;
  if (p.has_parent_path()) {
    fs::create_directories(p.parent_path(), ec);
    if (ec) throw Error("cannot write " + path + ": cannot create its folder: " + ec.message());
  }
  // the host too: processes of several hosts may write one file of a shared run folder (NFS)
  char host[64] = {};
  ::gethostname(host, sizeof host - 1);
  fs::path tmp = p;
  tmp += ".tmp-" + std::to_string(::getpid()) + "-" + host;
  // the data aside, on disk, then renamed over the old file: a full disk or a
  // crash leaves the old file whole and no file under the final name half written
  auto fail = [&](const char* step, int err) {
    ::unlink(tmp.c_str());
    throw Error("cannot write " + path + ": " + step + ": " + std::strerror(err));
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error("cannot write " + path + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      fail("write", err);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int err = errno;
    ::close(fd);
    fail("fsync", err);
  }
  if (::close(fd) != 0) fail("close", errno);
  if (::rename(tmp.c_str(), p.c_str()) != 0) fail("rename", errno);
}

std::string read(const std::string& path) {
  std::error_code ec;
  // a missing or unreadable input is the user's to fix, not a bug
  if (fs::is_directory(path, ec)) throw Error("cannot read " + path + ": it is a folder");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error("cannot read " + path + (fs::exists(path, ec) ? ": permission denied or unreadable" : ": no such file"));
  std::string s(std::istreambuf_iterator<char>(f), {});
  if (f.bad()) throw Error("cannot read " + path + ": read error");
  return s;
}

std::string read_if_exists(const std::string& path) {
  std::error_code ec;
  return fs::exists(path, ec) ? read(path) : std::string();
}

std::string digest(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char ch : text) h = (h ^ ch) * 1099511628211ULL;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace tcva::files
