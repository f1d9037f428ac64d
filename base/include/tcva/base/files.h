#pragma once
// small file utilities every stage shares
#include <string>

namespace tcva::files {

// writes by way of PATH.tmp-<pid>, fsync and a rename, so that a crash or a
// full disk never leaves half a file under the final name (an old file there
// stays whole); creates missing parent folders. Throws tcva::Error naming the
// path and the system's reason (e.g. "No space left on device")
void write_atomic(const std::string& path, const std::string& content);

// the whole file; throws tcva::Error (exit 2, bad input) naming the path when
// it is missing, a folder or cannot be read
std::string read(const std::string& path);

// the whole file, or "" when there is no file at `path` (other failures throw)
std::string read_if_exists(const std::string& path);

// stable 64-bit FNV-1a digest as 16 hex digits (stage stamps, config hashes)
std::string digest(const std::string& text);

}  // namespace tcva::files
