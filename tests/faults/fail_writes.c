// LD_PRELOAD shim for the fault suite: a disk that fills up. After
// TCVA_FAULT_WRITE_BUDGET bytes written to regular files, every further write
// to a regular file fails with ENOSPC (what a full disk gives), so that the
// suite can check the error names the path and nothing complete is lost.
// Pipes, terminals and /dev files (logs, progress) are never failed.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>

static long long budget = -2;  // -2: not read yet, -1: no limit

static int exhausted(int fd, size_t n) {
  if (budget == -2) {
    const char* s = getenv("TCVA_FAULT_WRITE_BUDGET");
    budget = s ? atoll(s) : -1;
  }
  if (budget < 0) return 0;
  struct stat st;
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return 0;
  if ((long long)n > budget) {
    budget = 0;
    return 1;
  }
  budget -= (long long)n;
  return 0;
}

typedef ssize_t (*write_fn)(int, const void*, size_t);
typedef ssize_t (*pwrite_fn)(int, const void*, size_t, off_t);
typedef ssize_t (*writev_fn)(int, const struct iovec*, int);

ssize_t write(int fd, const void* buf, size_t n) {
  static write_fn real;
  if (!real) real = (write_fn)dlsym(RTLD_NEXT, "write");
  if (exhausted(fd, n)) { errno = ENOSPC; return -1; }
  return real(fd, buf, n);
}

ssize_t pwrite(int fd, const void* buf, size_t n, off_t off) {
  static pwrite_fn real;
  if (!real) real = (pwrite_fn)dlsym(RTLD_NEXT, "pwrite");
  if (exhausted(fd, n)) { errno = ENOSPC; return -1; }
  return real(fd, buf, n, off);
}

ssize_t pwrite64(int fd, const void* buf, size_t n, off_t off) {
  static pwrite_fn real;
  if (!real) real = (pwrite_fn)dlsym(RTLD_NEXT, "pwrite64");
  if (exhausted(fd, n)) { errno = ENOSPC; return -1; }
  return real(fd, buf, n, off);
}

ssize_t writev(int fd, const struct iovec* iov, int count) {
  static writev_fn real;
  if (!real) real = (writev_fn)dlsym(RTLD_NEXT, "writev");
  size_t n = 0;
  for (int k = 0; k < count; ++k) n += iov[k].iov_len;
  if (exhausted(fd, n)) { errno = ENOSPC; return -1; }
  return real(fd, iov, count);
}
