// the allocator settings `tcva` uses (pipelines/app/main.cpp), for test
// binaries that run LibTorch: reuse large blocks instead of faulting in fresh pages
#include <malloc.h>

namespace {
const bool tuned = [] {
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  return true;
}();
}  // namespace
