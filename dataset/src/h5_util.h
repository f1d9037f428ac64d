#pragma once
// thin RAII and typed helpers over the HDF5 C API (private to dataset/)
#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace tcva::dataset::h5 {

struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {
    if (id < 0) throw std::runtime_error("HDF5 call failed");
  }
  ~Handle() {
    if (id >= 0) close(id);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id(o.id), close(o.close) { o.id = -1; }
};

template <class T> hid_t type_of();
template <> inline hid_t type_of<std::uint8_t>() { return H5T_NATIVE_UINT8; }
template <> inline hid_t type_of<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> inline hid_t type_of<std::int64_t>() { return H5T_NATIVE_INT64; }
template <> inline hid_t type_of<float>() { return H5T_NATIVE_FLOAT; }
template <> inline hid_t type_of<double>() { return H5T_NATIVE_DOUBLE; }

// file types are little-endian standard types, whatever the machine
template <class T> hid_t file_type_of();
template <> inline hid_t file_type_of<std::uint8_t>() { return H5T_STD_U8LE; }
template <> inline hid_t file_type_of<std::int32_t>() { return H5T_STD_I32LE; }
template <> inline hid_t file_type_of<std::int64_t>() { return H5T_STD_I64LE; }
template <> inline hid_t file_type_of<float>() { return H5T_IEEE_F32LE; }
template <> inline hid_t file_type_of<double>() { return H5T_IEEE_F64LE; }

template <class T>
void write(hid_t group, const char* name, const std::vector<T>& data, const std::vector<hsize_t>& dims,
           int compression = 0, const std::vector<hsize_t>& chunk = {}) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_obj_track_times(dcpl.id, false);
  if (!chunk.empty()) {
    H5Pset_chunk(dcpl.id, static_cast<int>(chunk.size()), chunk.data());
    if (compression > 0) H5Pset_deflate(dcpl.id, static_cast<unsigned>(compression));
  }
  Handle ds(H5Dcreate2(group, name, file_type_of<T>(), space.id, H5P_DEFAULT, dcpl.id, H5P_DEFAULT), H5Dclose);
  if (H5Dwrite(ds.id, type_of<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    throw std::runtime_error(std::string("cannot write dataset ") + name);
}

inline void attr(hid_t obj, const char* name, std::int64_t v) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(obj, name, H5T_STD_I64LE, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  H5Awrite(a.id, H5T_NATIVE_INT64, &v);
}
inline void attr(hid_t obj, const char* name, double v) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(obj, name, H5T_IEEE_F64LE, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  H5Awrite(a.id, H5T_NATIVE_DOUBLE, &v);
}
inline void attr(hid_t obj, const char* name, const std::vector<double>& v, const std::vector<hsize_t>& dims) {
  std::vector<hsize_t> d = dims;
  if (d.size() == 1 && d[0] == 0) d[0] = 0;
  Handle space(H5Screate_simple(static_cast<int>(d.size()), d.data(), nullptr), H5Sclose);
  Handle a(H5Acreate2(obj, name, H5T_IEEE_F64LE, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!v.empty()) H5Awrite(a.id, H5T_NATIVE_DOUBLE, v.data());
}
inline Handle vlen_string_type() {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.id, H5T_VARIABLE);
  H5Tset_cset(t.id, H5T_CSET_UTF8);
  return t;
}
inline void attr(hid_t obj, const char* name, const std::string& v) {
  Handle t = vlen_string_type();
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(obj, name, t.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  const char* p = v.c_str();
  H5Awrite(a.id, t.id, &p);
}
inline void attr(hid_t obj, const char* name, const std::vector<std::string>& v) {
  Handle t = vlen_string_type();
  hsize_t n = v.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Handle a(H5Acreate2(obj, name, t.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  std::vector<const char*> p;
  for (const auto& s : v) p.push_back(s.c_str());
  if (!p.empty()) H5Awrite(a.id, t.id, p.data());
}

// ---- reading; each returns false when the attribute or dataset is missing ----
bool has_attr(hid_t obj, const char* name);
bool read_attr(hid_t obj, const char* name, std::int64_t& v);
bool read_attr(hid_t obj, const char* name, double& v);
bool read_attr(hid_t obj, const char* name, std::vector<double>& v);
bool read_attr(hid_t obj, const char* name, std::string& v);
bool read_attr(hid_t obj, const char* name, std::vector<std::string>& v);
// reads a whole dataset, converting to T; dims receives its shape
template <class T>
bool read(hid_t group, const char* name, std::vector<T>& out, std::vector<hsize_t>& dims) {
  if (H5Lexists(group, name, H5P_DEFAULT) <= 0) return false;
  Handle ds(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
  Handle space(H5Dget_space(ds.id), H5Sclose);
  int rank = H5Sget_simple_extent_ndims(space.id);
  dims.assign(static_cast<std::size_t>(rank), 0);
  H5Sget_simple_extent_dims(space.id, dims.data(), nullptr);
  hsize_t n = 1;
  for (auto d : dims) n *= d;
  out.resize(n);
  return H5Dread(ds.id, type_of<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) >= 0;
}

}  // namespace tcva::dataset::h5
