#pragma once
// a dataset folder: shard_NNNNN.h5 files, a sidecar shard_NNNNN.json per
// complete shard, and manifest.json listing every complete shard with its
// sample count and SHA-256. Opening validates everything; nothing is dropped
// silently: a bad shard is an error naming it, or with skip_bad a warning.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "tcva/base/error.h"
#include "tcva/dataset/episode.h"
#include "tcva/dataset/shard.h"

namespace tcva::dataset {

// a dataset (or a file read beside one) that is missing, incomplete or malformed: exit code 2
class DatasetError : public Error {
 public:
  DatasetError(const std::string& where, const std::string& what) : Error(where + ": " + what) {}
};

struct Manifest {
  int format_version = kFormatVersion;
  std::string config_hash;
  std::int64_t expected_shards = 0;  // how many shards the complete dataset has
  std::vector<ShardRecord> shards;   // the complete ones, sorted by file name
  std::int64_t episodes() const;
  std::int64_t samples() const;
};

// a shard's own record, next to it: written once the shard is complete
void write_sidecar(const std::string& dir, const ShardRecord& record, const std::string& config_hash);
// reads SIDECAR; false when absent or unreadable
bool read_sidecar(const std::string& path, ShardRecord& record, std::string& config_hash);
// the manifest of every complete shard in the folder (from the sidecars), sorted
Manifest scan_manifest(const std::string& dir);
void write_manifest(const std::string& dir, const Manifest& manifest);
Manifest read_manifest(const std::string& dir);

struct ReadOptions {
  bool skip_bad = false;         // leave bad shards out, with a warning, instead of failing
  bool verify_checksums = true;  // compare every shard's SHA-256 with the manifest
};

struct ShardInfo {
  std::string path;
  ShardRecord record;
  ShardAttributes attributes;
  std::vector<std::string> episode_names;
};

class Dataset {
 public:
  static Dataset open(const std::string& dir, const ReadOptions& options = {});

  const std::string& dir() const { return dir_; }
  const std::vector<ShardInfo>& shards() const { return shards_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  std::int64_t episodes() const;
  std::int64_t samples() const;
  // reads one episode; images may be left out for label-only passes
  Episode read_episode(std::size_t shard, std::size_t episode, bool with_images = true) const;

 private:
  std::string dir_;
  std::vector<ShardInfo> shards_;
  std::vector<std::string> warnings_;
};

}  // namespace tcva::dataset
