#include "common/hdf5_file.hpp"

#include <type_traits>

#include "common/errors.hpp"

namespace gr::h5 {
namespace {

// HDF5 prints its own error stack by default; we report through exceptions.
struct SilenceHdf5 {
  SilenceHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const SilenceHdf5 silence_hdf5;

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) throw IoError("HDF5: " + what);
  return id;
}

template <class T>
hid_t native_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  else if constexpr (std::is_same_v<T, float>) return H5T_NATIVE_FLOAT;
  else if constexpr (std::is_same_v<T, std::int32_t>) return H5T_NATIVE_INT32;
  else if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
  else if constexpr (std::is_same_v<T, std::uint32_t>) return H5T_NATIVE_UINT32;
  else if constexpr (std::is_same_v<T, std::uint64_t>) return H5T_NATIVE_UINT64;
  else if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
  else static_assert(sizeof(T) == 0, "unsupported HDF5 element type");
}

std::string parent_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos || slash == 0 ? std::string() : path.substr(0, slash);
}

Handle string_type(std::size_t n) {
  Handle t(check(H5Tcopy(H5T_C_S1), "copy string type"), H5Tclose);
  H5Tset_size(t.id(), n == 0 ? 1 : n);
  H5Tset_strpad(t.id(), H5T_STR_NULLTERM);
  H5Tset_cset(t.id(), H5T_CSET_UTF8);
  return t;
}

void delete_attribute_if_present(hid_t obj, const std::string& name) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
}

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    closer_ = o.closer_;
    o.id_ = -1;
  }
  return *this;
}

void Handle::reset() {
  if (id_ >= 0 && closer_) closer_(id_);
  id_ = -1;
}

File::File(const std::string& path, Mode mode) : path_(path) {
  hid_t id = -1;
  switch (mode) {
    case Mode::Truncate: id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT); break;
    case Mode::ReadWrite: id = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT); break;
    case Mode::ReadOnly: id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT); break;
  }
  if (id < 0) throw IoError(path + ": cannot " + (mode == Mode::Truncate ? "create" : "open") + " HDF5 file");
  handle_ = Handle(id, H5Fclose);
}

void File::flush() {
  if (H5Fflush(id(), H5F_SCOPE_GLOBAL) < 0) throw IoError(path_ + ": flush failed");
}

bool exists(hid_t loc, const std::string& path) {
  // Walk the path, since H5Lexists fails on a missing intermediate group.
  std::string partial;
  std::size_t start = (!path.empty() && path[0] == '/') ? 1 : 0;
  if (start) partial = "/";
  while (start <= path.size()) {
    const auto slash = path.find('/', start);
    const std::string part = path.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    if (!part.empty()) {
      partial += (partial.empty() || partial == "/" ? "" : "/") + part;
      if (H5Lexists(loc, partial.c_str(), H5P_DEFAULT) <= 0) return false;
    }
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return true;
}

Handle ensure_group(hid_t loc, const std::string& path) {
  std::string partial;
  std::size_t start = 0;
  while (true) {
    const auto slash = path.find('/', start);
    const std::string part = path.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    if (!part.empty()) {
      partial += (partial.empty() ? "" : "/") + part;
      if (H5Lexists(loc, partial.c_str(), H5P_DEFAULT) <= 0) {
        Handle g(check(H5Gcreate2(loc, partial.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                       "create group " + partial), H5Gclose);
      }
    }
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return Handle(check(H5Gopen2(loc, partial.empty() ? "/" : partial.c_str(), H5P_DEFAULT),
                      "open group " + path), H5Gclose);
}

Handle open_dataset(hid_t loc, const std::string& path) {
  return Handle(check(H5Dopen2(loc, path.c_str(), H5P_DEFAULT), "open dataset " + path), H5Dclose);
}

void write_attribute(hid_t obj, const std::string& name, const std::string& value) {
  delete_attribute_if_present(obj, name);
  Handle type = string_type(value.size() + 1);
  Handle space(check(H5Screate(H5S_SCALAR), "scalar space"), H5Sclose);
  Handle a(check(H5Acreate2(obj, name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT),
                 "create attribute " + name), H5Aclose);
  check(H5Awrite(a.id(), type.id(), value.c_str()), "write attribute " + name);
}

void write_attribute(hid_t obj, const std::string& name, double value) {
  write_attribute(obj, name, std::vector<double>{value});
}

void write_attribute(hid_t obj, const std::string& name, long long value) {
  delete_attribute_if_present(obj, name);
  Handle space(check(H5Screate(H5S_SCALAR), "scalar space"), H5Sclose);
  Handle a(check(H5Acreate2(obj, name.c_str(), H5T_NATIVE_INT64, space.id(), H5P_DEFAULT, H5P_DEFAULT),
                 "create attribute " + name), H5Aclose);
  const std::int64_t v = value;
  check(H5Awrite(a.id(), H5T_NATIVE_INT64, &v), "write attribute " + name);
}

void write_attribute(hid_t obj, const std::string& name, const std::vector<double>& value) {
  delete_attribute_if_present(obj, name);
  Handle space;
  if (value.size() == 1) {
    space = Handle(check(H5Screate(H5S_SCALAR), "scalar space"), H5Sclose);
  } else {
    const hsize_t n = value.size();
    space = Handle(check(H5Screate_simple(1, &n, nullptr), "simple space"), H5Sclose);
  }
  Handle a(check(H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT, H5P_DEFAULT),
                 "create attribute " + name), H5Aclose);
  check(H5Awrite(a.id(), H5T_NATIVE_DOUBLE, value.data()), "write attribute " + name);
}

void write_attribute(hid_t obj, const std::string& name, const std::vector<std::string>& value) {
  delete_attribute_if_present(obj, name);
  std::size_t width = 1;
  for (const auto& s : value) width = std::max(width, s.size() + 1);
  std::vector<char> buf(width * value.size(), '\0');
  for (std::size_t i = 0; i < value.size(); ++i) value[i].copy(&buf[i * width], value[i].size());
  Handle type = string_type(width);
  const hsize_t n = value.size();
  Handle space(check(H5Screate_simple(1, &n, nullptr), "simple space"), H5Sclose);
  Handle a(check(H5Acreate2(obj, name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT),
                 "create attribute " + name), H5Aclose);
  check(H5Awrite(a.id(), type.id(), buf.data()), "write attribute " + name);
}

std::string read_string_attribute(hid_t obj, const std::string& name) {
  Handle a(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "open attribute " + name), H5Aclose);
  Handle type(check(H5Aget_type(a.id()), "attribute type"), H5Tclose);
  if (H5Tis_variable_str(type.id()) > 0) throw IoError("HDF5: variable-length attribute " + name);
  const std::size_t n = H5Tget_size(type.id());
  std::string s(n, '\0');
  Handle mem = string_type(n);
  check(H5Aread(a.id(), mem.id(), s.data()), "read attribute " + name);
  s.resize(s.find('\0') == std::string::npos ? n : s.find('\0'));
  return s;
}

double read_double_attribute(hid_t obj, const std::string& name) {
  Handle a(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "open attribute " + name), H5Aclose);
  double v = 0;
  check(H5Aread(a.id(), H5T_NATIVE_DOUBLE, &v), "read attribute " + name);
  return v;
}

long long read_integer_attribute(hid_t obj, const std::string& name) {
  Handle a(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "open attribute " + name), H5Aclose);
  std::int64_t v = 0;
  check(H5Aread(a.id(), H5T_NATIVE_INT64, &v), "read attribute " + name);
  return v;
}

template <class T>
void write_array(hid_t loc, const std::string& path, const std::vector<T>& data,
                 const std::vector<hsize_t>& dims) {
  const std::string parent = parent_of(path);
  if (!parent.empty()) ensure_group(loc, parent);
  if (H5Lexists(loc, path.c_str(), H5P_DEFAULT) > 0) H5Ldelete(loc, path.c_str(), H5P_DEFAULT);
  Handle space(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), "space " + path),
               H5Sclose);
  Handle d(check(H5Dcreate2(loc, path.c_str(), native_type<T>(), space.id(), H5P_DEFAULT, H5P_DEFAULT,
                            H5P_DEFAULT), "create dataset " + path), H5Dclose);
  if (!data.empty())
    check(H5Dwrite(d.id(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "write " + path);
}

template <class T>
std::vector<T> read_array(hid_t loc, const std::string& path, std::vector<hsize_t>* dims_out) {
  Handle d = open_dataset(loc, path);
  Handle space(check(H5Dget_space(d.id()), "space " + path), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.id());
  std::vector<hsize_t> dims(rank > 0 ? rank : 0);
  if (rank > 0) H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  hsize_t n = 1;
  for (auto x : dims) n *= x;
  std::vector<T> out(n);
  if (n > 0) check(H5Dread(d.id(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "read " + path);
  if (dims_out) *dims_out = dims;
  return out;
}

template <class T>
void create_extendible(hid_t loc, const std::string& path, const std::vector<hsize_t>& row_dims,
                       hsize_t chunk_rows) {
  const std::string parent = parent_of(path);
  if (!parent.empty()) ensure_group(loc, parent);
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{chunk_rows ? chunk_rows : 1};
  for (auto r : row_dims) {
    dims.push_back(r);
    maxdims.push_back(r);
    chunk.push_back(r);
  }
  Handle space(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data()),
                     "space " + path), H5Sclose);
  Handle plist(check(H5Pcreate(H5P_DATASET_CREATE), "plist"), H5Pclose);
  check(H5Pset_chunk(plist.id(), static_cast<int>(chunk.size()), chunk.data()), "chunk " + path);
  Handle d(check(H5Dcreate2(loc, path.c_str(), native_type<T>(), space.id(), H5P_DEFAULT, plist.id(),
                            H5P_DEFAULT), "create dataset " + path), H5Dclose);
}

template <class T>
void append_rows(hid_t loc, const std::string& path, const std::vector<T>& data) {
  Handle d = open_dataset(loc, path);
  Handle space(check(H5Dget_space(d.id()), "space " + path), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.id());
  std::vector<hsize_t> dims(rank);
  H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  hsize_t row = 1;
  for (int i = 1; i < rank; ++i) row *= dims[i];
  if (row == 0 || data.size() % row != 0) throw IoError("HDF5: row size mismatch appending to " + path);
  const hsize_t add = data.size() / row;
  std::vector<hsize_t> new_dims = dims;
  new_dims[0] += add;
  check(H5Dset_extent(d.id(), new_dims.data()), "extend " + path);
  Handle fspace(check(H5Dget_space(d.id()), "space " + path), H5Sclose);
  std::vector<hsize_t> start(rank, 0), count = dims;
  start[0] = dims[0];
  count[0] = add;
  check(H5Sselect_hyperslab(fspace.id(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
        "select " + path);
  Handle mspace(check(H5Screate_simple(rank, count.data(), nullptr), "mem space"), H5Sclose);
  check(H5Dwrite(d.id(), native_type<T>(), mspace.id(), fspace.id(), H5P_DEFAULT, data.data()),
        "append " + path);
}

template <class T>
std::vector<T> read_rows(hid_t loc, const std::string& path, hsize_t first, hsize_t count) {
  Handle d = open_dataset(loc, path);
  Handle fspace(check(H5Dget_space(d.id()), "space " + path), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(fspace.id());
  std::vector<hsize_t> dims(rank);
  H5Sget_simple_extent_dims(fspace.id(), dims.data(), nullptr);
  if (rank < 1 || first + count > dims[0]) throw IoError("HDF5: rows out of range in " + path);
  std::vector<hsize_t> start(rank, 0), cnt = dims;
  start[0] = first;
  cnt[0] = count;
  check(H5Sselect_hyperslab(fspace.id(), H5S_SELECT_SET, start.data(), nullptr, cnt.data(), nullptr), "select " + path);
  hsize_t n = 1;
  for (auto c : cnt) n *= c;
  std::vector<T> out(n);
  Handle mspace(check(H5Screate_simple(rank, cnt.data(), nullptr), "mem space"), H5Sclose);
  if (n > 0) check(H5Dread(d.id(), native_type<T>(), mspace.id(), fspace.id(), H5P_DEFAULT, out.data()), "read " + path);
  return out;
}

void set_rows(hid_t loc, const std::string& path, hsize_t n) {
  Handle d = open_dataset(loc, path);
  Handle space(check(H5Dget_space(d.id()), "space " + path), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.id());
  std::vector<hsize_t> dims(rank);
  H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  dims[0] = n;
  check(H5Dset_extent(d.id(), dims.data()), "resize " + path);
}

hsize_t rows(hid_t loc, const std::string& path) {
  Handle d = open_dataset(loc, path);
  Handle space(check(H5Dget_space(d.id()), "space " + path), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.id());
  std::vector<hsize_t> dims(rank > 0 ? rank : 1, 0);
  H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  return dims[0];
}

void write_string(hid_t loc, const std::string& path, const std::string& value) {
  const std::string parent = parent_of(path);
  if (!parent.empty()) ensure_group(loc, parent);
  if (H5Lexists(loc, path.c_str(), H5P_DEFAULT) > 0) H5Ldelete(loc, path.c_str(), H5P_DEFAULT);
  Handle type = string_type(value.size() + 1);
  Handle space(check(H5Screate(H5S_SCALAR), "scalar space"), H5Sclose);
  Handle d(check(H5Dcreate2(loc, path.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 "create " + path), H5Dclose);
  check(H5Dwrite(d.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, value.c_str()), "write " + path);
}

std::string read_string(hid_t loc, const std::string& path) {
  Handle d = open_dataset(loc, path);
  Handle type(check(H5Dget_type(d.id()), "type " + path), H5Tclose);
  const std::size_t n = H5Tget_size(type.id());
  std::string s(n, '\0');
  Handle mem = string_type(n);
  check(H5Dread(d.id(), mem.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data()), "read " + path);
  const auto z = s.find('\0');
  if (z != std::string::npos) s.resize(z);
  return s;
}

#define GR_H5_INSTANTIATE(T)                                                                         \
  template void write_array<T>(hid_t, const std::string&, const std::vector<T>&,                      \
                               const std::vector<hsize_t>&);                                           \
  template std::vector<T> read_array<T>(hid_t, const std::string&, std::vector<hsize_t>*);            \
  template void create_extendible<T>(hid_t, const std::string&, const std::vector<hsize_t>&, hsize_t); \
  template void append_rows<T>(hid_t, const std::string&, const std::vector<T>&);                     \
  template std::vector<T> read_rows<T>(hid_t, const std::string&, hsize_t, hsize_t);
GR_H5_INSTANTIATE(double)
GR_H5_INSTANTIATE(float)
GR_H5_INSTANTIATE(std::int32_t)
GR_H5_INSTANTIATE(std::int64_t)
GR_H5_INSTANTIATE(std::uint64_t)
GR_H5_INSTANTIATE(std::uint32_t)
GR_H5_INSTANTIATE(std::uint8_t)
#undef GR_H5_INSTANTIATE

}  // namespace gr::h5
