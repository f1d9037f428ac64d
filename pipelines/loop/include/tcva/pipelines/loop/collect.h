#pragma once
// `tcva collect`: random exploration into HDF5 shards, one dataset folder per
// world (OUT/<world>/shard_NNNNN.h5 + shard_NNNNN.json + manifest.json).
//
// Each shard is a pure function of (config, world, shard index): its episodes'
// start poses and actions come from an Rng seeded by exactly those. So shards
// can be made by any number of worker processes, or by separate machines with
// --shard I/N, and merge by being put in one folder. A shard is written under a
// temporary name and renamed when complete; finished shards are never redone,
// so killing collect at any moment and running it again completes the dataset.
#include <string>
#include <vector>

#include "tcva/pipelines/config.h"
#include "tcva/pipelines/loop/worlds.h"

namespace tcva::pipelines {

struct CollectOptions {
  std::string out_dir;
  int workers = 0;                       // processes; 0 = one per core
  int shard_index = 0, shard_count = 1;  // this job's part of all shards: --shard I/N
  int first_shard = 0, last_shard = -1;  // only shards first..last of each world (-1: to the last)
  bool manifests = true;                 // write each world's manifest.json at the end (collect_manifests)
  bool progress = true;                  // a progress bar on a terminal, plain lines otherwise
  // a complete shard whose size differs from its sidecar's is made again;
  // with verify, one whose SHA-256 differs too (reads every shard)
  bool verify = false;
};

struct CollectResult {
  long long samples_written = 0, shards_written = 0, shards_skipped = 0;
  long long shards_repaired = 0;  // complete shards found damaged and made again
  double seconds = 0;
};

// digest of everything a world's shards depend on
std::string collect_config_hash(const TcvaConfig& config, const std::string& world);

CollectResult collect(const TcvaConfig& config, const std::vector<NamedWorld>& worlds, const CollectOptions& options);

// throws, naming the shard, when a world's dataset folder holds a shard of
// another config: `tcva run` checks before it writes anything, so that a
// refused run leaves its folder as it was
void refuse_shards_of_another_config(const TcvaConfig& config, const std::string& world, const std::string& dir);

// whether a complete shard among shards first..last of a world's dataset
// folder (its sidecar written) is damaged: missing, or of another size than its
// sidecar says. A `tcva run` collect job with one is not done, so a rerun
// makes the shard again
bool damaged_shards(const std::string& dir, int first, int last);

// the shards a world's dataset has: ceil(collect.samples / collect.shard_samples)
int shard_count(const CollectConfig& config);

// each selected world's manifest.json: every complete shard in its folder,
// whoever made it. With `complete`, throws when a shard is missing
void collect_manifests(const TcvaConfig& config, const std::vector<NamedWorld>& worlds, const std::string& out_dir,
                       bool complete = false);

// "I/N" -> (I, N); throws schema::ConfigError on anything else
std::pair<int, int> parse_shard_spec(const std::string& spec);

}  // namespace tcva::pipelines
