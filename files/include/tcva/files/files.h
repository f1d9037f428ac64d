#pragma once
// small file utilities every stage shares
#include <string>

namespace tcva::files {

// writes by way of PATH.tmp-<pid> and a rename, so a crash never leaves half a
// file under the final name; creates missing parent folders
void write_atomic(const std::string& path, const std::string& content);

// the whole file; empty when it cannot be read
std::string read(const std::string& path);

// stable 64-bit FNV-1a digest as 16 hex digits (stage stamps, config hashes)
std::string digest(const std::string& text);

}  // namespace tcva::files
