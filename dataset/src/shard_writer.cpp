#include <hdf5.h>
#include <openssl/evp.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <type_traits>

#include "h5_util.h"
#include "shard_layout.h"
#include "tcva/base/error.h"
#include "tcva/dataset/shard.h"

namespace tcva::dataset {

std::string sha256_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error("cannot read " + path);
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

// a failed write of this shard: its path, what failed, the system's last reason
// (a full disk says "No space left on device")
Error ShardWriter::write_error(const std::string& what) const {
  const int err = errno;
  return Error("cannot write shard " + final_ + " (as " + temp_ + "): " + what + (err ? std::string(": ") + std::strerror(err) : ""));
}

ShardWriter::ShardWriter(const std::string& final_path, const ShardAttributes& a, int compression_level)
    : final_(final_path), compression_(compression_level), attributes_(a) {
  temp_ = final_ + ".tmp-" + std::to_string(::getpid());
  // failures become one Error naming the shard (below), not HDF5's stack on stderr
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::filesystem::create_directories(std::filesystem::path(final_).parent_path());
  h5::Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  H5Pset_obj_track_times(fcpl.id, false);  // no timestamps: same inputs, same bytes
  file_ = H5Fcreate(temp_.c_str(), H5F_ACC_TRUNC, fcpl.id, H5P_DEFAULT);
  if (file_ < 0) throw write_error("cannot create it");
  hid_t root = static_cast<hid_t>(file_);
  try {
    h5::attr(root, "format_version", static_cast<std::int64_t>(kFormatVersion));
    visit_attributes(a, [&](const char* name, const auto& field, std::initializer_list<std::size_t> shape) {
      using T = std::decay_t<decltype(field)>;
      if constexpr (std::is_same_v<T, std::uint64_t> || std::is_same_v<T, int>) {
        h5::attr(root, name, static_cast<std::int64_t>(field));
      } else if constexpr (std::is_same_v<T, std::vector<double>>) {
        h5::attr(root, name, field, shape.size() ? std::vector<hsize_t>(shape.begin(), shape.end()) : std::vector<hsize_t>{field.size()});
      } else {
        h5::attr(root, name, field);
      }
    });
  } catch (const std::runtime_error& err) {
    // no destructor runs for a constructor that throws
    const Error e = write_error(std::string(err.what()) + " of its attributes");
    H5Fclose(root);
    std::remove(temp_.c_str());
    throw e;
  }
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
  if (T == 0) throw Error("an episode needs at least one step");
  // every array checked before anything is written
  auto check = [&](const char* name, std::size_t size, hsize_t per_step) {
    if (size != T * per_step)
      throw Error("episode array '" + std::string(name) + "' has " + std::to_string(size) + " values for " +
                                  std::to_string(T) + " steps, expected " + std::to_string(T * per_step));
  };
  check("image", e.image.size(), H * W * 3);
  auto check_array = [&](const char* name, const auto& data, int per_step) { check(name, data.size(), static_cast<hsize_t>(per_step)); };
  visit_arrays(e, check_array);
  visit_optional_arrays(e, [&](const char* name, const auto& data, int per_step) {
    if (!data.empty()) check_array(name, data, per_step);
  });
  char name[32];
  std::snprintf(name, sizeof name, "episode_%05lld", static_cast<long long>(episodes_));
  try {
    h5::Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
    H5Pset_obj_track_times(gcpl.id, false);
    h5::Handle g(H5Gcreate2(static_cast<hid_t>(file_), name, H5P_DEFAULT, gcpl.id, H5P_DEFAULT), H5Gclose);
    h5::write(g.id, "image", e.image, {T, H, W, 3}, compression_, {1, H, W, 3});
    auto write_array = [&](const char* name, const auto& data, int per_step) {
      std::vector<hsize_t> dims{T};
      if (per_step > 1) dims.push_back(static_cast<hsize_t>(per_step));
      h5::write(g.id, name, data, dims);
    };
    visit_arrays(e, write_array);
    visit_optional_arrays(e, [&](const char* name, const auto& data, int per_step) {
      if (!data.empty()) write_array(name, data, per_step);
    });
    h5::attr(g.id, "index", e.index);
    h5::attr(g.id, "start_pose", std::vector<double>{e.start_x, e.start_y, e.start_yaw}, {3});
    h5::attr(g.id, "end_reason", e.end_reason);
  } catch (const std::runtime_error& err) {
    throw write_error(std::string(err.what()) + " of " + name);
  }
  ++episodes_;
  samples_ += static_cast<std::int64_t>(T);
}

ShardRecord ShardWriter::finish() {
  h5::attr(static_cast<hid_t>(file_), "episodes", episodes_);
  h5::attr(static_cast<hid_t>(file_), "samples", samples_);
  // closed once whatever it returns (closing a failed file again crashes HDF5 1.10)
  const herr_t closed = H5Fclose(static_cast<hid_t>(file_));
  file_ = -1;
  if (closed < 0) {
    const Error e = write_error("cannot flush it to disk");
    std::remove(temp_.c_str());
    throw e;
  }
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
