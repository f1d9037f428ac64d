#include "tcva/dataset/dataset.h"

#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <type_traits>
#include <nlohmann/json.hpp>

#include "h5_util.h"
#include "shard_layout.h"
#include "tcva/base/files.h"
#include "tcva/base/json_integer.h"

namespace fs = std::filesystem;

namespace tcva::dataset {

namespace h5 {
bool has_attr(hid_t obj, const char* name) { return H5Aexists(obj, name) > 0; }
bool read_attr(hid_t obj, const char* name, std::int64_t& v) {
  if (!has_attr(obj, name)) return false;
  Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  return H5Aread(a.id, H5T_NATIVE_INT64, &v) >= 0;
}
bool read_attr(hid_t obj, const char* name, double& v) {
  if (!has_attr(obj, name)) return false;
  Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  return H5Aread(a.id, H5T_NATIVE_DOUBLE, &v) >= 0;
}
bool read_attr(hid_t obj, const char* name, std::vector<double>& v) {
  if (!has_attr(obj, name)) return false;
  Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  Handle space(H5Aget_space(a.id), H5Sclose);
  v.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.id)));
  return v.empty() || H5Aread(a.id, H5T_NATIVE_DOUBLE, v.data()) >= 0;
}
bool read_attr(hid_t obj, const char* name, std::string& v) {
  std::vector<std::string> all;
  if (!read_attr(obj, name, all) || all.size() != 1) return false;
  v = all[0];
  return true;
}
bool read_attr(hid_t obj, const char* name, std::vector<std::string>& v) {
  if (!has_attr(obj, name)) return false;
  Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  Handle space(H5Aget_space(a.id), H5Sclose);
  auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.id));
  Handle t = vlen_string_type();
  std::vector<char*> p(n, nullptr);
  if (n && H5Aread(a.id, t.id, p.data()) < 0) return false;
  v.clear();
  for (char* s : p) v.emplace_back(s ? s : "");
  if (n) H5Dvlen_reclaim(t.id, space.id, H5P_DEFAULT, p.data());
  return true;
}
}  // namespace h5

namespace {

nlohmann::json to_json(const ShardRecord& r) {
  return {{"file", r.file}, {"episodes", r.episodes}, {"samples", r.samples}, {"bytes", r.bytes}, {"sha256", r.sha256}};
}
ShardRecord from_json(const nlohmann::json& j) {
  ShardRecord r;
  r.file = j.at("file").get<std::string>();
  r.episodes = json_integer<std::int64_t>(j.at("episodes"));
  r.samples = json_integer<std::int64_t>(j.at("samples"));
  r.bytes = json_integer<std::int64_t>(j.at("bytes"));
  r.sha256 = j.at("sha256").get<std::string>();
  return r;
}

// the attributes every shard must carry
// every root attribute a shard must have, in file order
std::vector<std::string> required_attributes() {
  std::vector<std::string> names{"format_version"};
  ShardAttributes a;
  visit_attributes(a, [&](const char* name, const auto&, std::initializer_list<std::size_t>) { names.emplace_back(name); });
  names.insert(names.end(), {"episodes", "samples"});
  return names;
}

// opens and checks one shard; throws DatasetError naming it
ShardInfo inspect_shard(const fs::path& dir, const ShardRecord& rec, bool verify) {
  ShardInfo info;
  info.path = (dir / rec.file).string();
  info.record = rec;
  const std::string& where = info.path;
  // the same collect again re-makes a missing or damaged shard (tcva collect; in a run folder, its collect job)
  const std::string repair = "; run the same `tcva collect` or `tcva run` again: it makes a damaged shard again";
  if (!fs::exists(info.path)) throw DatasetError(where, "missing (listed in manifest.json)" + repair);
  auto size = static_cast<std::int64_t>(fs::file_size(info.path));
  if (size != rec.bytes)
    throw DatasetError(where, "is " + std::to_string(size) + " bytes, manifest.json says " + std::to_string(rec.bytes) +
                                  " (truncated or replaced)" + repair);
  if (verify && sha256_file(info.path) != rec.sha256) throw DatasetError(where, "SHA-256 does not match manifest.json" + repair);
  hid_t fid = H5Fopen(info.path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (fid < 0) throw DatasetError(where, "not a readable HDF5 file");
  h5::Handle file(fid, H5Fclose);
  for (const std::string& a : required_attributes())
    if (!h5::has_attr(file.id, a.c_str())) throw DatasetError(where, "missing attribute '" + a + "'");
  ShardAttributes& at = info.attributes;
  std::int64_t i64 = 0;
  h5::read_attr(file.id, "format_version", i64);
  if (i64 != kFormatVersion)
    throw DatasetError(where, "format_version " + std::to_string(i64) + ", this tcva reads " + std::to_string(kFormatVersion));
  visit_attributes(at, [&](const char* name, auto& field, std::initializer_list<std::size_t>) {
    using T = std::decay_t<decltype(field)>;
    if constexpr (std::is_same_v<T, std::uint64_t> || std::is_same_v<T, int>) {
      std::int64_t v = 0;
      h5::read_attr(file.id, name, v);
      field = static_cast<T>(v);
    } else {
      h5::read_attr(file.id, name, field);
    }
  });
  if (at.camera_K.size() != 9 || at.camera_T_robot_camera.size() != 16)
    throw DatasetError(where, "camera_K must be 3x3 and camera_T_robot_camera 4x4");
  for (std::int64_t e = 0; e < rec.episodes; ++e) {
    char name[32];
    std::snprintf(name, sizeof name, "episode_%05lld", static_cast<long long>(e));
    if (H5Lexists(file.id, name, H5P_DEFAULT) <= 0) throw DatasetError(where, std::string("missing group ") + name);
    info.episode_names.push_back(name);
  }
  return info;
}

template <class T>
void read_array(hid_t g, const std::string& where, const char* name, std::vector<T>& out, std::size_t expect) {
  std::vector<hsize_t> dims;
  if (!h5::read(g, name, out, dims)) throw DatasetError(where, std::string("missing dataset '") + name + "'");
  if (out.size() != expect)
    throw DatasetError(where, std::string("dataset '") + name + "' has " + std::to_string(out.size()) + " values, expected " +
                                  std::to_string(expect));
}

template <class T>
void check_finite(const std::vector<T>& v, const std::string& where, const char* name) {
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(static_cast<double>(v[k])))
      throw DatasetError(where, std::string("non-finite value in '") + name + "' at index " + std::to_string(k));
}

}  // namespace

std::int64_t Manifest::episodes() const {
  std::int64_t n = 0;
  for (const auto& s : shards) n += s.episodes;
  return n;
}
std::int64_t Manifest::samples() const {
  std::int64_t n = 0;
  for (const auto& s : shards) n += s.samples;
  return n;
}

void write_sidecar(const std::string& dir, const ShardRecord& r, const std::string& config_hash) {
  nlohmann::json j = to_json(r);
  j["config_hash"] = config_hash;
  fs::path p = fs::path(dir) / (fs::path(r.file).stem().string() + ".json");
  files::write_atomic(p.string(), j.dump(2) + "\n");
}

bool read_sidecar(const std::string& path, ShardRecord& r, std::string& config_hash) {
  std::ifstream f(path);
  if (!f) return false;
  try {
    nlohmann::json j = nlohmann::json::parse(f);
    r = from_json(j);
    config_hash = j.at("config_hash").get<std::string>();
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

Manifest scan_manifest(const std::string& dir) {
  Manifest m;
  std::vector<fs::path> sidecars;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("shard_", 0) == 0 && e.path().extension() == ".json") sidecars.push_back(e.path());
  }
  std::sort(sidecars.begin(), sidecars.end());
  for (const auto& p : sidecars) {
    ShardRecord r;
    std::string hash;
    if (!read_sidecar(p.string(), r, hash) || !fs::exists(fs::path(dir) / r.file)) continue;
    if (m.config_hash.empty()) m.config_hash = hash;
    if (hash != m.config_hash) throw DatasetError(p.string(), "belongs to another config (config_hash " + hash + " vs " + m.config_hash + ")");
    m.shards.push_back(r);
  }
  return m;
}

void write_manifest(const std::string& dir, const Manifest& m) {
  nlohmann::json j;
  j["format_version"] = m.format_version;
  j["config_hash"] = m.config_hash;
  j["expected_shards"] = m.expected_shards;
  j["episodes"] = m.episodes();
  j["samples"] = m.samples();
  j["shards"] = nlohmann::json::array();
  for (const auto& s : m.shards) j["shards"].push_back(to_json(s));
  files::write_atomic((fs::path(dir) / "manifest.json").string(), j.dump(2) + "\n");
}

Manifest read_manifest(const std::string& dir) {
  fs::path p = fs::path(dir) / "manifest.json";
  std::ifstream f(p);
  if (!f) {
    // collect's output folder holds one dataset per world: name them rather than ask for a collect
    std::vector<std::string> worlds;
    if (fs::is_directory(dir))
      for (const auto& e : fs::directory_iterator(dir))
        if (fs::exists(e.path() / "manifest.json")) worlds.push_back(e.path().filename().string());
    std::sort(worlds.begin(), worlds.end());
    if (!worlds.empty()) {
      std::string list;
      for (const auto& w : worlds) list += (list.empty() ? "" : ", ") + w;
      throw DatasetError(dir, "a folder of world datasets (" + list + "), not one dataset: give one of them, e.g. " +
                                  (fs::path(dir) / worlds.front()).string());
    }
    throw DatasetError(p.string(), "missing: not a complete dataset (run `tcva collect` again to complete it)");
  }
  try {
    nlohmann::json j = nlohmann::json::parse(f);
    Manifest m;
    m.format_version = json_integer<int>(j.at("format_version"));
    m.config_hash = j.at("config_hash").get<std::string>();
    m.expected_shards = json_integer<std::int64_t>(j.at("expected_shards"));
    for (const auto& s : j.at("shards")) m.shards.push_back(from_json(s));
    return m;
  } catch (const std::exception& e) {
    throw DatasetError(p.string(), std::string("unreadable: ") + e.what());
  }
}

Dataset Dataset::open(const std::string& dir, const ReadOptions& options) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by us, not printed by HDF5
  Dataset d;
  d.dir_ = dir;
  if (!fs::is_directory(dir)) throw DatasetError(dir, "not a dataset folder (no such directory)");
  Manifest m = read_manifest(dir);
  if (m.format_version != kFormatVersion)
    throw DatasetError(dir + "/manifest.json", "format_version " + std::to_string(m.format_version) + " is not " +
                                                   std::to_string(kFormatVersion));
  if (static_cast<std::int64_t>(m.shards.size()) < m.expected_shards) {
    std::string what = "incomplete: " + std::to_string(m.shards.size()) + " of " + std::to_string(m.expected_shards) +
                       " shards (run `tcva collect` again to complete it)";
    if (!options.skip_bad) throw DatasetError(dir + "/manifest.json", what);
    d.warnings_.push_back(dir + "/manifest.json: " + what);
  }
  for (const auto& rec : m.shards) {
    try {
      ShardInfo info = inspect_shard(dir, rec, options.verify_checksums);
      if (info.attributes.config_hash != m.config_hash)
        throw DatasetError(info.path, "config_hash " + info.attributes.config_hash + " differs from manifest.json's " + m.config_hash);
      if (!d.shards_.empty()) {
        const auto& first = d.shards_.front().attributes;
        if (info.attributes.class_names != first.class_names || info.attributes.camera_K != first.camera_K)
          throw DatasetError(info.path, "class names or camera differ from " + d.shards_.front().path);
      }
      // every label of every episode: present, the right length, finite, in range
      d.shards_.push_back(info);
      for (std::size_t e = 0; e < info.episode_names.size(); ++e) d.read_episode(d.shards_.size() - 1, e, false);
    } catch (const DatasetError& e) {
      if (!d.shards_.empty() && d.shards_.back().record.file == rec.file) d.shards_.pop_back();
      if (!options.skip_bad) throw;
      d.warnings_.push_back(std::string(e.what()) + " (left out)");
    }
  }
  return d;
}

std::int64_t Dataset::episodes() const {
  std::int64_t n = 0;
  for (const auto& s : shards_) n += s.record.episodes;
  return n;
}
std::int64_t Dataset::samples() const {
  std::int64_t n = 0;
  for (const auto& s : shards_) n += s.record.samples;
  return n;
}

Episode Dataset::read_episode(std::size_t shard, std::size_t episode, bool with_images) const {
  const ShardInfo& info = shards_.at(shard);
  const std::string where = info.path + ":" + info.episode_names.at(episode);
  h5::Handle file(H5Fopen(info.path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  h5::Handle g(H5Gopen2(file.id, info.episode_names[episode].c_str(), H5P_DEFAULT), H5Gclose);
  Episode e;
  e.height = info.attributes.image_height;
  e.width = info.attributes.image_width;
  std::vector<hsize_t> dims;
  if (!h5::read(g.id, "speed", e.speed, dims)) throw DatasetError(where, "missing dataset 'speed'");
  const std::size_t T = e.speed.size();
  if (T == 0) throw DatasetError(where, "empty episode");
  if (with_images) read_array(g.id, where, "image", e.image, T * e.height * e.width * 3);
  visit_arrays(e, [&](const char* name, auto& data, int per_step) {
    if (std::strcmp(name, "speed") != 0) read_array(g.id, where, name, data, T * static_cast<std::size_t>(per_step));  // speed gave T
  });
  visit_optional_arrays(e, [&](const char* name, auto& data, int per_step) {
    if (H5Lexists(g.id, name, H5P_DEFAULT) > 0) read_array(g.id, where, name, data, T * static_cast<std::size_t>(per_step));
  });
  auto finite = [&](const char* name, const auto& data, int) {
    if constexpr (std::is_same_v<typename std::decay_t<decltype(data)>::value_type, float>) check_finite(data, where, name);
  };
  visit_arrays(e, finite);
  visit_optional_arrays(e, finite);
  const auto K = static_cast<std::int32_t>(info.attributes.class_names.size());
  for (std::size_t k = 0; k < T; ++k) {
    if (e.terrain[k] < 0 || e.terrain[k] >= K || e.terrain_now[k] < 0 || e.terrain_now[k] >= K || e.scenery_class[k] < -1 ||
        e.scenery_class[k] >= K)
      throw DatasetError(where, "terrain label out of range at step " + std::to_string(k));
    if (e.turbulence_class[k] < 0 || e.turbulence_class[k] > static_cast<std::int32_t>(info.attributes.turbulence_bins.size()))
      throw DatasetError(where, "turbulence_class out of range at step " + std::to_string(k));
  }
  std::vector<double> start;
  h5::read_attr(g.id, "index", e.index);
  if (h5::read_attr(g.id, "start_pose", start) && start.size() == 3) {
    e.start_x = start[0];
    e.start_y = start[1];
    e.start_yaw = start[2];
  }
  h5::read_attr(g.id, "end_reason", e.end_reason);
  return e;
}

}  // namespace tcva::dataset
