#pragma once
// HDF5 shards: one file per shard, one group per episode. Plain numeric
// datasets and attributes (and variable-length strings), so h5py opens them
// without tcva. Files are byte-deterministic: no timestamps are stored.
#include <cstdint>
#include <string>
#include <vector>

#include "tcva/base/error.h"
#include "tcva/dataset/episode.h"

namespace tcva::dataset {

inline constexpr int kFormatVersion = 1;

// what a whole shard shares (root attributes)
struct ShardAttributes {
  std::string world_id;
  std::uint64_t world_seed = 0;
  std::int64_t shard_index = 0, shard_count = 0;
  double control_rate = 0, physics_rate = 0;
  std::vector<double> camera_K;               // 3x3 row-major
  std::vector<double> camera_T_robot_camera;  // 4x4 row-major
  int image_height = 0, image_width = 0;
  std::vector<std::string> class_names;
  std::vector<std::string> action_names{"steer", "throttle", "lock"};
  std::vector<double> action_low{-1, -1, 0}, action_high{1, 1, 1};
  std::vector<double> turbulence_bins;
  std::string config_hash, tcva_version, git_commit;
};

struct ShardRecord {
  std::string file;       // name inside the dataset folder
  std::int64_t episodes = 0, samples = 0, bytes = 0;
  std::string sha256;
};

// writes FINAL.tmp-<pid>; finish() closes it and renames it to FINAL. A writer
// destroyed before finish() removes its temporary file.
class ShardWriter {
 public:
  ShardWriter(const std::string& final_path, const ShardAttributes& attributes, int compression_level);
  ~ShardWriter();
  ShardWriter(const ShardWriter&) = delete;
  ShardWriter& operator=(const ShardWriter&) = delete;
  void add(const Episode& episode);
  ShardRecord finish();
  const std::string& temp_path() const { return temp_; }

 private:
  Error write_error(const std::string& what) const;
  std::string final_, temp_;
  long long file_ = -1;  // hid_t
  int compression_;
  std::int64_t episodes_ = 0, samples_ = 0;
  ShardAttributes attributes_;
};

// hex SHA-256 of a file's bytes
std::string sha256_file(const std::string& path);

}  // namespace tcva::dataset
