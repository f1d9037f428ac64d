#include <hdf5.h>
#include <openssl/evp.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "h5_util.h"
#include "tcva/dataset/shard.h"

namespace tcva::dataset {

std::string sha256_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr);
  std::vector<char> buf(1 << 20);
  while (f) {
    f.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    EVP_DigestUpdate(ctx, buf.data(), static_cast<std::size_t>(f.gcount()));
  }
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  EVP_DigestFinal_ex(ctx, md, &n);
  EVP_MD_CTX_free(ctx);
  std::string hex;
  char b[3];
  for (unsigned int k = 0; k < n; ++k) {
    std::snprintf(b, sizeof b, "%02x", md[k]);
    hex += b;
  }
  return hex;
}

ShardWriter::ShardWriter(const std::string& final_path, const ShardAttributes& a, int compression_level)
    : final_(final_path), compression_(compression_level), attributes_(a) {
  temp_ = final_ + ".tmp-" + std::to_string(::getpid());
  std::filesystem::create_directories(std::filesystem::path(final_).parent_path());
  h5::Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  H5Pset_obj_track_times(fcpl.id, false);  // no timestamps: same inputs, same bytes
  file_ = H5Fcreate(temp_.c_str(), H5F_ACC_TRUNC, fcpl.id, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error("cannot create HDF5 file " + temp_);
  hid_t root = static_cast<hid_t>(file_);
  h5::attr(root, "format_version", static_cast<std::int64_t>(kFormatVersion));
  h5::attr(root, "world_id", a.world_id);
  h5::attr(root, "world_seed", static_cast<std::int64_t>(a.world_seed));
  h5::attr(root, "shard_index", a.shard_index);
  h5::attr(root, "shard_count", a.shard_count);
  h5::attr(root, "control_rate", a.control_rate);
  h5::attr(root, "physics_rate", a.physics_rate);
  h5::attr(root, "camera_K", a.camera_K, {3, 3});
  h5::attr(root, "camera_T_robot_camera", a.camera_T_robot_camera, {4, 4});
  h5::attr(root, "image_height", static_cast<std::int64_t>(a.image_height));
  h5::attr(root, "image_width", static_cast<std::int64_t>(a.image_width));
  h5::attr(root, "class_names", a.class_names);
  h5::attr(root, "action_names", a.action_names);
  h5::attr(root, "action_low", a.action_low, {a.action_low.size()});
  h5::attr(root, "action_high", a.action_high, {a.action_high.size()});
  h5::attr(root, "turbulence_bins", a.turbulence_bins, {a.turbulence_bins.size()});
  h5::attr(root, "config_hash", a.config_hash);
  h5::attr(root, "tcva_version", a.tcva_version);
  h5::attr(root, "git_commit", a.git_commit);
}

ShardWriter::~ShardWriter() {
  if (file_ >= 0) {
    H5Fclose(static_cast<hid_t>(file_));
    std::remove(temp_.c_str());
  }
}

void ShardWriter::add(const Episode& e) {
  const hsize_t T = static_cast<hsize_t>(e.steps());
  const hsize_t H = static_cast<hsize_t>(e.height), W = static_cast<hsize_t>(e.width);
  if (T == 0) throw std::invalid_argument("an episode needs at least one step");
  if (e.image.size() != T * H * W * 3 || e.action.size() != T * kActionDims || e.pose.size() != T * kPoseDims)
    throw std::invalid_argument("episode arrays do not agree in length");
  char name[32];
  std::snprintf(name, sizeof name, "episode_%05lld", static_cast<long long>(episodes_));
  h5::Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  H5Pset_obj_track_times(gcpl.id, false);
  h5::Handle g(H5Gcreate2(static_cast<hid_t>(file_), name, H5P_DEFAULT, gcpl.id, H5P_DEFAULT), H5Gclose);
  h5::write(g.id, "image", e.image, {T, H, W, 3}, compression_, {1, H, W, 3});
  h5::write(g.id, "action", e.action, {T, kActionDims});
  h5::write(g.id, "pose", e.pose, {T, kPoseDims});
  h5::write(g.id, "pose_after", e.pose_after, {T, kPoseDims});
  h5::write(g.id, "speed", e.speed, {T});
  h5::write(g.id, "terrain", e.terrain, {T});
  h5::write(g.id, "terrain_now", e.terrain_now, {T});
  h5::write(g.id, "scenery_class", e.scenery_class, {T});
  h5::write(g.id, "turbulence", e.turbulence, {T});
  h5::write(g.id, "turbulence_class", e.turbulence_class, {T});
  h5::write(g.id, "collision", e.collision, {T});
  h5::write(g.id, "stuck", e.stuck, {T});
  h5::write(g.id, "slip", e.slip, {T});
  h5::write(g.id, "slip_fraction", e.slip_fraction, {T});
  h5::write(g.id, "out_of_bounds", e.out_of_bounds, {T});
  h5::write(g.id, "flipped", e.flipped, {T});
  h5::write(g.id, "done", e.done, {T});
  h5::attr(g.id, "index", e.index);
  h5::attr(g.id, "start_pose", std::vector<double>{e.start_x, e.start_y, e.start_yaw}, {3});
  h5::attr(g.id, "end_reason", e.end_reason);
  ++episodes_;
  samples_ += static_cast<std::int64_t>(T);
}

ShardRecord ShardWriter::finish() {
  h5::attr(static_cast<hid_t>(file_), "episodes", episodes_);
  h5::attr(static_cast<hid_t>(file_), "samples", samples_);
  if (H5Fclose(static_cast<hid_t>(file_)) < 0) throw std::runtime_error("cannot close " + temp_);
  file_ = -1;
  // make the bytes durable before the name says the shard is complete
  {
    FILE* f = std::fopen(temp_.c_str(), "rb");
    if (f) {
      ::fsync(fileno(f));
      std::fclose(f);
    }
  }
  std::filesystem::rename(temp_, final_);
  ShardRecord r;
  r.file = std::filesystem::path(final_).filename().string();
  r.episodes = episodes_;
  r.samples = samples_;
  r.bytes = static_cast<std::int64_t>(std::filesystem::file_size(final_));
  r.sha256 = sha256_file(final_);
  return r;
}

}  // namespace tcva::dataset
