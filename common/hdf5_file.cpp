#include "common/hdf5_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <type_traits>

#include "common/errors.hpp"
#include "common/fingerprint.hpp"

namespace gr::h5 {

static_assert(std::is_same_v<hid_t, std::int64_t>, "Location stores an hid_t as int64");
static_assert(std::is_same_v<hsize_t, Size>, "Size is HDF5's hsize_t");

namespace {

// HDF5 prints its own error stack by default; we report through exceptions.
// No HDF5 clean-up at exit: after a failed close (a full disk) HDF5 1.10
// keeps a half-destroyed file in its id table, and its atexit handler
// (H5_term_library) then crashes on it, turning exit code 4 into SIGSEGV.
// Every file is closed by its File before exit (RAII, on error paths too),
// so the handler has nothing to flush. H5dont_atexit must precede every other
// HDF5 call, hence here, in the static initialiser of the one HDF5 layer.
struct SilenceHdf5 {
  SilenceHdf5() {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
};
const SilenceHdf5 silence_hdf5;

// Owns the short-lived ids of this file (spaces, types, attributes, property
// lists), each with its matching close call.
class Temp {
 public:
  using Closer = herr_t (*)(hid_t);
  Temp(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Temp(const Temp&) = delete;
  Temp& operator=(const Temp&) = delete;
  Temp(Temp&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = -1; }
  ~Temp() {
    if (id_ >= 0) closer_(id_);
  }
  hid_t id() const { return id_; }

 private:
  hid_t id_;
  Closer closer_;
};

hid_t raw(Location loc) { return static_cast<hid_t>(loc.raw()); }

// The system's reason behind the HDF5 error now on the default error stack:
// the file drivers record the failed call's errno in their message ("...,
// errno = 28, error message = 'No space left on device'"). Falls back to
// errno as left by the failed call (saved by the caller), else empty.
std::string system_reason(int saved_errno) {
  std::string reason;
  const auto visit = [](unsigned, const H5E_error2_t* e, void* data) -> herr_t {
    auto* out = static_cast<std::string*>(data);
    if (!out->empty() || !e->desc) return 0;
    const std::string desc = e->desc;
    const std::string key = "error message = '";
    const auto at = desc.find(key);
    if (at != std::string::npos) {
      const auto end = desc.find('\'', at + key.size());
      *out = desc.substr(at + key.size(), end == std::string::npos ? std::string::npos : end - at - key.size());
      return 0;
    }
    const auto en = desc.find("errno = ");
    if (en != std::string::npos) {
      const int n = std::atoi(desc.c_str() + en + 8);
      if (n > 0) *out = std::strerror(n);
    }
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, visit, &reason);
  if (reason.empty() && saved_errno != 0) reason = std::strerror(saved_errno);
  return reason;
}

std::string with_reason(const std::string& message, int saved_errno) {
  const std::string reason = system_reason(saved_errno);
  return reason.empty() ? message : message + ": " + reason;
}

[[noreturn]] void fail(Location loc, const std::string& what) {
  // Only the error stack: errno may be stale when no system call failed.
  throw IoError(with_reason(file_name(loc) + ": HDF5: " + what, 0));
}

hid_t check(hid_t id, Location loc, const std::string& what) {
  if (id < 0) fail(loc, what);
  return id;
}

void check_status(herr_t status, Location loc, const std::string& what) {
  if (status < 0) fail(loc, what);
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

template <class T>
H5T_class_t type_class() {
  if constexpr (std::is_floating_point_v<T>) return H5T_FLOAT;
  else return H5T_INTEGER;
}

std::string parent_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos || slash == 0 ? std::string() : path.substr(0, slash);
}

// Variable-length UTF-8: what h5py and most readers expect of text.
Temp utf8_type(Location loc) {
  Temp t(check(H5Tcopy(H5T_C_S1), loc, "copy string type"), H5Tclose);
  check_status(H5Tset_size(t.id(), H5T_VARIABLE), loc, "string type size");
  check_status(H5Tset_cset(t.id(), H5T_CSET_UTF8), loc, "string type charset");
  return t;
}

Temp scalar_space(Location loc) { return Temp(check(H5Screate(H5S_SCALAR), loc, "scalar space"), H5Sclose); }

Temp simple_space(Location loc, const Dims& dims, const Dims* maxdims = nullptr) {
  return Temp(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims ? maxdims->data() : nullptr),
                    loc, "data space"),
              H5Sclose);
}

Dims extent(hid_t space, Location loc, const std::string& what) {
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) fail(loc, "rank of " + what);
  Dims dims(static_cast<std::size_t>(rank));
  if (rank > 0 && H5Sget_simple_extent_dims(space, dims.data(), nullptr) < 0) fail(loc, "extent of " + what);
  return dims;
}

std::string shape_text(const Dims& d) {
  std::string s = "(";
  for (std::size_t i = 0; i < d.size(); ++i) s += (i ? ", " : "") + std::to_string(d[i]);
  return s + ")";
}

void delete_attribute_if_present(Location obj, const std::string& name) {
  if (has_attribute(obj, name)) check_status(H5Adelete(raw(obj), name.c_str()), obj, "delete attribute " + name);
}

Temp create_attribute(Location obj, const std::string& name, hid_t type, hid_t space) {
  delete_attribute_if_present(obj, name);
  return Temp(check(H5Acreate2(raw(obj), name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), obj,
                    "create attribute " + name),
              H5Aclose);
}

Temp open_attribute(Location obj, const std::string& name) {
  if (!has_attribute(obj, name)) fail(obj, "missing attribute " + name);
  return Temp(check(H5Aopen(raw(obj), name.c_str(), H5P_DEFAULT), obj, "open attribute " + name), H5Aclose);
}

H5T_class_t attribute_class(const Temp& a, Location obj, const std::string& name) {
  Temp type(check(H5Aget_type(a.id()), obj, "type of attribute " + name), H5Tclose);
  return H5Tget_class(type.id());
}

// Reads n strings (fixed or variable length) from an attribute or dataset.
template <class ReadFn>
std::vector<std::string> read_strings(hid_t file_type, std::size_t n, Location loc, const std::string& what,
                                      ReadFn read) {
  if (H5Tget_class(file_type) != H5T_STRING) fail(loc, what + " is not a string");
  std::vector<std::string> out(n);
  // The memory type copies the file's (HDF5 does not convert between the
  // ASCII and UTF-8 character sets).
  if (H5Tis_variable_str(file_type) > 0) {
    Temp mem(check(H5Tcopy(file_type), loc, "copy string type"), H5Tclose);
    std::vector<char*> ptrs(n, nullptr);
    check_status(read(mem.id(), ptrs.data()), loc, "read " + what);
    for (std::size_t i = 0; i < n; ++i) {
      if (ptrs[i]) out[i] = ptrs[i];
      H5free_memory(ptrs[i]);
    }
    return out;
  }
  const std::size_t width = H5Tget_size(file_type);
  Temp mem(check(H5Tcopy(file_type), loc, "copy string type"), H5Tclose);
  std::vector<char> buf(width * n + 1, '\0');
  check_status(read(mem.id(), buf.data()), loc, "read " + what);
  for (std::size_t i = 0; i < n; ++i) {
    std::string s(&buf[i * width], width);
    const auto z = s.find('\0');
    if (z != std::string::npos) s.resize(z);
    out[i] = s;
  }
  return out;
}

// A copy with -0 turned into +0 (x + 0.0 does exactly that and leaves every
// other value unchanged), made only when there is one.
template <class T>
const std::vector<T>& without_negative_zero(const std::vector<T>& data, std::vector<T>& scratch) {
  if constexpr (std::is_floating_point_v<T>) {
    const auto is_negative_zero = [](T x) { return x == T(0) && std::signbit(x); };
    if (std::any_of(data.begin(), data.end(), is_negative_zero)) {
      scratch = data;
      for (T& x : scratch) x = x + T(0);
      return scratch;
    }
  }
  return data;
}


// --- Per-dataset checksums -------------------------------------------------

// The dataset's absolute name in its file (for messages).
std::string object_name(hid_t id, const std::string& fallback) {
  const ssize_t n = H5Iget_name(id, nullptr, 0);
  if (n <= 0) return fallback;
  std::string s(static_cast<std::size_t>(n) + 1, '\0');
  H5Iget_name(id, s.data(), s.size());
  s.resize(static_cast<std::size_t>(n));
  return !s.empty() && s[0] == '/' ? s.substr(1) : s;
}

[[noreturn]] void damaged(Location loc, hid_t dataset, const std::string& path, const std::string& what) {
  throw IoError(file_name(loc) + ": damaged file: " + object_name(dataset, path) + ": " + what);
}

// Fixed-length ASCII, stored in the attribute itself: a variable-length
// string lives in the file's global heap, whose damaged bytes HDF5 1.10
// trusts (a flipped length there crashes H5Aread), and this attribute is read
// on every dataset.
void store_checksum(hid_t dataset, const Fingerprint& h) {
  write_fixed_ascii_attribute(Location(dataset), kChecksumAttribute, h.hex());
}

// The stored checksum as a running hash state; false when there is none.
bool stored_checksum(hid_t dataset, Location loc, const std::string& path, std::uint64_t* state) {
  if (!has_attribute(Location(dataset), kChecksumAttribute)) return false;
  const std::string hex = read_string_attribute(Location(dataset), kChecksumAttribute);
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = hex.size() == 16 ? std::strtoull(hex.c_str(), &end, 16) : 0;
  if (hex.size() != 16 || errno != 0 || end != hex.c_str() + 16)
    damaged(loc, dataset, path, kChecksumAttribute + std::string(" is not 16 hex digits"));
  *state = v;
  return true;
}

bool is_virtual(hid_t dataset) {
  const hid_t plist = H5Dget_create_plist(dataset);
  if (plist < 0) return false;
  const bool v = H5Pget_layout(plist) == H5D_VIRTUAL;
  H5Pclose(plist);
  return v;
}

// The hash of a whole dataset's stored values, read back in native byte
// order by blocks of rows (so a large dump frame series needs no large buffer).
Fingerprint hash_stored(hid_t dataset, Location loc, const std::string& path) {
  Temp ftype(check(H5Dget_type(dataset), loc, "type of " + path), H5Tclose);
  Temp space(check(H5Dget_space(dataset), loc, "space of " + path), H5Sclose);
  const Dims dims = extent(space.id(), loc, path);
  Fingerprint h;
  if (H5Tget_class(ftype.id()) == H5T_STRING) {
    Size n = 1;
    for (auto x : dims) n *= x;
    if (n > (Size{1} << 20)) damaged(loc, dataset, path, "implausible extent " + shape_text(dims));
    for (const auto& str : read_strings(ftype.id(), static_cast<std::size_t>(n), loc, path, [&](hid_t mem, void* buf) {
           return H5Dread(dataset, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
         }))
      h.add_bytes(str.data(), str.size());
    return h;
  }
  Temp mtype(check(H5Tget_native_type(ftype.id(), H5T_DIR_ASCEND), loc, "native type of " + path), H5Tclose);
  const std::size_t width = H5Tget_size(mtype.id());
  if (dims.empty()) {
    std::vector<unsigned char> one(width);
    check_status(H5Dread(dataset, mtype.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, one.data()), loc, "read " + path);
    h.add_bytes(one.data(), one.size());
    return h;
  }
  Size row = width;
  for (std::size_t i = 1; i < dims.size(); ++i) {
    if (dims[i] != 0 && row > (Size{1} << 40) / dims[i]) damaged(loc, dataset, path, "implausible extent " + shape_text(dims));
    row *= dims[i];
  }
  if (row == 0 || dims[0] == 0) return h;
  const Size block = std::max<Size>(1, (Size{1} << 22) / row);
  std::vector<unsigned char> buf;
  for (Size first = 0; first < dims[0]; first += block) {
    Dims start(dims.size(), 0), count = dims;
    start[0] = first;
    count[0] = std::min(block, dims[0] - first);
    Temp fspace(check(H5Dget_space(dataset), loc, "space of " + path), H5Sclose);
    check_status(H5Sselect_hyperslab(fspace.id(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), loc,
                 "select " + path);
    Temp mspace = simple_space(loc, count);
    buf.resize(static_cast<std::size_t>(count[0] * row));
    check_status(H5Dread(dataset, mtype.id(), mspace.id(), fspace.id(), H5P_DEFAULT, buf.data()), loc, "read " + path);
    h.add_bytes(buf.data(), buf.size());
  }
  return h;
}

// Checks a dataset just read (`bytes` of it in memory when `in_memory` is
// true, i.e. it was read in its own native type; otherwise it is read again).
void verify(hid_t dataset, Location loc, const std::string& path, const void* data, std::size_t bytes,
            bool in_memory) {
  std::uint64_t state = 0;
  if (!stored_checksum(dataset, loc, path, &state)) {
    if (is_checksummed(loc) && !is_virtual(dataset))
      damaged(loc, dataset, path, std::string("no ") + kChecksumAttribute +
                                      " attribute (the file's root says every dataset has one)");
    return;
  }
  Fingerprint h;
  if (in_memory) h.add_bytes(data, bytes);
  else h = hash_stored(dataset, loc, path);
  if (h.value() != state)
    damaged(loc, dataset, path, "checksum mismatch (stored " + Fingerprint(state).hex() + ", data " + h.hex() +
                                    "): the values were altered since they were written");
}

// True when the dataset's stored type is exactly T's native type.
template <class T>
bool stored_as(hid_t dataset) {
  const hid_t t = H5Dget_type(dataset);
  if (t < 0) return false;
  const bool same = H5Tequal(t, native_type<T>()) > 0;
  H5Tclose(t);
  return same;
}

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    raw_ = o.raw_;
    o.raw_ = -1;
  }
  return *this;
}

void Handle::reset() {
  if (raw_ >= 0) H5Oclose(static_cast<hid_t>(raw_));
  raw_ = -1;
}

File::File(const std::string& path, Mode mode, Size userblock) : path_(path) {
  hid_t id = -1;
  errno = 0;
  switch (mode) {
    case Mode::Truncate: {
      hid_t fcpl = H5P_DEFAULT;
      if (userblock > 0) {
        fcpl = H5Pcreate(H5P_FILE_CREATE);
        if (fcpl < 0 || H5Pset_userblock(fcpl, userblock) < 0) {
          if (fcpl >= 0) H5Pclose(fcpl);
          throw IoError(path + ": cannot reserve a " + std::to_string(userblock) + "-byte user block");
        }
      }
      id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
      if (fcpl != H5P_DEFAULT) H5Pclose(fcpl);
      break;
    }
    case Mode::ReadWrite: id = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT); break;
    case Mode::ReadOnly: id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT); break;
  }
  if (id < 0) {
    const int saved = errno;
    const std::string reason = system_reason(saved);
    throw IoError(path + ": cannot " + (mode == Mode::Truncate ? "create" : "open") + " HDF5 file" +
                  (reason.empty() ? (mode == Mode::Truncate ? "" : " (missing, unreadable or not HDF5)")
                                  : ": " + reason));
  }
  raw_ = id;
}

File::~File() {
  if (raw_ >= 0) H5Fclose(static_cast<hid_t>(raw_));
}

void File::flush() {
  errno = 0;
  if (H5Fflush(static_cast<hid_t>(raw_), H5F_SCOPE_GLOBAL) < 0) {
    const int saved = errno;
    throw IoError(with_reason(path_ + ": flush failed", saved));
  }
}

void File::close() {
  if (raw_ < 0) return;
  const hid_t id = static_cast<hid_t>(raw_);
  raw_ = -1;
  // Flush first: with objects still open, H5Fclose defers the real close, and
  // a write error (a full disk) would otherwise surface nowhere.
  errno = 0;
  const herr_t flushed = H5Fflush(id, H5F_SCOPE_GLOBAL);
  int saved = errno;
  std::string reason = flushed < 0 ? system_reason(saved) : std::string();
  errno = 0;
  const herr_t closed = H5Fclose(id);
  if (closed < 0 && reason.empty()) {
    saved = errno;
    reason = system_reason(saved);
  }
  if (flushed < 0 || closed < 0)
    throw IoError(path_ + ": could not be written completely" + (reason.empty() ? " (disk full?)" : ": " + reason));
}

std::string file_name(Location loc) {
  const ssize_t n = H5Fget_name(raw(loc), nullptr, 0);
  if (n <= 0) return "(HDF5 file)";
  std::string s(static_cast<std::size_t>(n) + 1, '\0');
  H5Fget_name(raw(loc), s.data(), s.size());
  s.resize(static_cast<std::size_t>(n));
  return s;
}

void mark_checksummed(Location file) {
  write_attribute(file, kChecksumsRootAttribute,
                  std::string("every dataset carries checksum_fnv1a: the FNV-1a 64 hash (16 hex digits) of its "
                              "values as stored, native byte order (a string dataset: its UTF-8 bytes)"));
}

bool is_checksummed(Location loc) {
  const hid_t file = H5Iget_file_id(raw(loc));
  if (file < 0) return false;
  const htri_t r = H5Aexists_by_name(file, "/", kChecksumsRootAttribute, H5P_DEFAULT);
  H5Fclose(file);
  return r > 0;
}

void verify_checksum(Location loc, const std::string& path) {
  Handle d = open_dataset(loc, path);
  verify(raw(d.id()), loc, path, nullptr, 0, false);
}

long long check_format(Location file, const std::string& kind, long long newest) {
  if (!has_attribute(file, "format")) return 1;
  long long v = 0;
  try {
    v = read_integer_attribute(file, "format");
  } catch (const IoError&) {
    throw IoError(file_name(file) + ": damaged file: the root attribute format is not an integer");
  }
  if (v < 1 || v > newest)
    throw IoError(file_name(file) + ": " + kind + " format " + std::to_string(v) +
                  " is not one this build reads (1 to " + std::to_string(newest) +
                  "): written by a newer version, or damaged");
  return v;
}

bool exists(Location loc, const std::string& path) {
  // Walk the path, since H5Lexists fails on a missing intermediate group.
  std::string partial;
  std::size_t start = (!path.empty() && path[0] == '/') ? 1 : 0;
  if (start) partial = "/";
  while (start <= path.size()) {
    const auto slash = path.find('/', start);
    const std::string part = path.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    if (!part.empty()) {
      partial += (partial.empty() || partial == "/" ? "" : "/") + part;
      if (H5Lexists(raw(loc), partial.c_str(), H5P_DEFAULT) <= 0) return false;
    }
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return true;
}

bool has_attribute(Location obj, const std::string& name) {
  const htri_t r = H5Aexists(raw(obj), name.c_str());
  if (r < 0) fail(obj, "cannot query attribute " + name);
  return r > 0;
}

Handle ensure_group(Location loc, const std::string& path) {
  std::string partial;
  std::size_t start = 0;
  while (true) {
    const auto slash = path.find('/', start);
    const std::string part = path.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    if (!part.empty()) {
      partial += (partial.empty() ? "" : "/") + part;
      if (H5Lexists(raw(loc), partial.c_str(), H5P_DEFAULT) <= 0) {
        Temp g(check(H5Gcreate2(raw(loc), partial.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), loc,
                     "create group " + partial),
               H5Gclose);
      }
    }
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return Handle(check(H5Gopen2(raw(loc), partial.empty() ? "/" : partial.c_str(), H5P_DEFAULT), loc,
                      "open group " + path));
}

Handle open_group(Location loc, const std::string& path) {
  if (!exists(loc, path)) fail(loc, "no group " + path);
  return Handle(check(H5Gopen2(raw(loc), path.c_str(), H5P_DEFAULT), loc, path + " is not a group"));
}

Handle open_dataset(Location loc, const std::string& path) {
  if (!exists(loc, path)) fail(loc, "no dataset " + path);
  return Handle(check(H5Dopen2(raw(loc), path.c_str(), H5P_DEFAULT), loc, path + " is not a dataset"));
}

void remove(Location loc, const std::string& path) {
  if (exists(loc, path)) check_status(H5Ldelete(raw(loc), path.c_str(), H5P_DEFAULT), loc, "delete " + path);
}

void write_attribute(Location obj, const std::string& name, const std::string& value) {
  Temp type = utf8_type(obj);
  Temp space = scalar_space(obj);
  Temp a = create_attribute(obj, name, type.id(), space.id());
  const char* p = value.c_str();
  check_status(H5Awrite(a.id(), type.id(), &p), obj, "write attribute " + name);
}

void write_attribute(Location obj, const std::string& name, const char* value) {
  write_attribute(obj, name, std::string(value));
}

void write_attribute(Location obj, const std::string& name, double value) {
  write_attribute(obj, name, std::vector<double>{value});
}

void write_attribute(Location obj, const std::string& name, int value) {
  write_attribute(obj, name, static_cast<long long>(value));
}

void write_attribute(Location obj, const std::string& name, long long value) {
  Temp space = scalar_space(obj);
  Temp a = create_attribute(obj, name, H5T_NATIVE_INT64, space.id());
  const std::int64_t v = value;
  check_status(H5Awrite(a.id(), H5T_NATIVE_INT64, &v), obj, "write attribute " + name);
}

void write_attribute(Location obj, const std::string& name, const std::vector<double>& in) {
  std::vector<double> scratch;
  const std::vector<double>& value = without_negative_zero(in, scratch);
  Temp space = value.size() == 1 ? scalar_space(obj) : simple_space(obj, {value.size()});
  Temp a = create_attribute(obj, name, H5T_NATIVE_DOUBLE, space.id());
  check_status(H5Awrite(a.id(), H5T_NATIVE_DOUBLE, value.data()), obj, "write attribute " + name);
}

void write_attribute(Location obj, const std::string& name, const std::vector<std::int32_t>& value) {
  Temp space = simple_space(obj, {value.size()});
  Temp a = create_attribute(obj, name, H5T_NATIVE_INT32, space.id());
  check_status(H5Awrite(a.id(), H5T_NATIVE_INT32, value.data()), obj, "write attribute " + name);
}

void write_attribute(Location obj, const std::string& name, const std::vector<std::string>& value) {
  Temp type = utf8_type(obj);
  Temp space = simple_space(obj, {value.size()});
  Temp a = create_attribute(obj, name, type.id(), space.id());
  std::vector<const char*> ptrs;
  for (const auto& s : value) ptrs.push_back(s.c_str());
  check_status(H5Awrite(a.id(), type.id(), ptrs.data()), obj, "write attribute " + name);
}

void write_int32_attribute(Location obj, const std::string& name, std::int32_t value) {
  Temp space = scalar_space(obj);
  Temp a = create_attribute(obj, name, H5T_STD_I32LE, space.id());
  check_status(H5Awrite(a.id(), H5T_NATIVE_INT32, &value), obj, "write attribute " + name);
}

namespace {

// Fixed-length ASCII strings, all as wide as the longest plus its NUL.
void write_fixed_ascii(Location obj, const std::string& name, const std::vector<std::string>& value, bool scalar) {
  std::size_t width = 1;
  for (const auto& v : value) {
    for (unsigned char c : v)
      if (c == 0 || c > 0x7f) fail(obj, "attribute " + name + ": fixed-length text must be ASCII: " + v);
    width = std::max(width, v.size() + 1);
  }
  Temp type(check(H5Tcopy(H5T_C_S1), obj, "copy string type"), H5Tclose);
  check_status(H5Tset_size(type.id(), width), obj, "string type size");
  check_status(H5Tset_strpad(type.id(), H5T_STR_NULLTERM), obj, "string type padding");
  check_status(H5Tset_cset(type.id(), H5T_CSET_ASCII), obj, "string type charset");
  Temp space = scalar ? scalar_space(obj) : simple_space(obj, {value.size()});
  Temp a = create_attribute(obj, name, type.id(), space.id());
  std::vector<char> buf(width * std::max<std::size_t>(value.size(), 1), '\0');
  for (std::size_t i = 0; i < value.size(); ++i) std::copy(value[i].begin(), value[i].end(), buf.begin() + i * width);
  check_status(H5Awrite(a.id(), type.id(), buf.data()), obj, "write attribute " + name);
}

}  // namespace

void write_fixed_ascii_attribute(Location obj, const std::string& name, const std::string& value) {
  write_fixed_ascii(obj, name, {value}, true);
}

void write_fixed_ascii_attribute(Location obj, const std::string& name, const std::vector<std::string>& value) {
  write_fixed_ascii(obj, name, value, false);
}

std::vector<std::string> read_string_list_attribute(Location obj, const std::string& name) {
  Temp a = open_attribute(obj, name);
  Temp type(check(H5Aget_type(a.id()), obj, "type of attribute " + name), H5Tclose);
  Temp space(check(H5Aget_space(a.id()), obj, "space of attribute " + name), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.id());
  if (n < 0) fail(obj, "size of attribute " + name);
  return read_strings(type.id(), static_cast<std::size_t>(n), obj, "attribute " + name,
                      [&](hid_t mem, void* buf) { return H5Aread(a.id(), mem, buf); });
}

std::string read_string_attribute(Location obj, const std::string& name) {
  const auto v = read_string_list_attribute(obj, name);
  if (v.size() != 1) fail(obj, "attribute " + name + " is not a single string");
  return v[0];
}

double read_double_attribute(Location obj, const std::string& name) {
  Temp a = open_attribute(obj, name);
  const H5T_class_t c = attribute_class(a, obj, name);
  if (c != H5T_FLOAT && c != H5T_INTEGER) fail(obj, "attribute " + name + " is not a number");
  Temp space(check(H5Aget_space(a.id()), obj, "space of attribute " + name), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.id()) != 1) fail(obj, "attribute " + name + " is not a single number");
  double v = 0;
  check_status(H5Aread(a.id(), H5T_NATIVE_DOUBLE, &v), obj, "read attribute " + name);
  return v;
}

long long read_integer_attribute(Location obj, const std::string& name) {
  Temp a = open_attribute(obj, name);
  if (attribute_class(a, obj, name) != H5T_INTEGER) fail(obj, "attribute " + name + " is not an integer");
  Temp space(check(H5Aget_space(a.id()), obj, "space of attribute " + name), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.id()) != 1) fail(obj, "attribute " + name + " is not a single integer");
  std::int64_t v = 0;
  check_status(H5Aread(a.id(), H5T_NATIVE_INT64, &v), obj, "read attribute " + name);
  return v;
}


template <class T>
void write_array(Location loc, const std::string& path, const std::vector<T>& data, const Dims& dims) {
  std::vector<T> scratch;
  write_array_bitwise(loc, path, without_negative_zero(data, scratch), dims);
}

namespace {
thread_local int deflate_scopes = 0;

// The dataset-creation properties of a whole array of n values: contiguous,
// or inside a DeflateScope chunks of whole rows (at most about 2^20 values,
// a few MB, as HDF5 advises) through shuffle and deflate. Shuffle first: it
// groups the bytes of equal significance, which is what lets zlib compress
// doubles (and, in 2D, the arrays that are all zero).
Temp creation_properties(Location loc, const std::string& path, const Dims& dims, Size n) {
  Temp plist(check(H5Pcreate(H5P_DATASET_CREATE), loc, "property list"), H5Pclose);
  constexpr Size kMinDeflated = 256;
  if (deflate_scopes > 0 && n >= kMinDeflated && !dims.empty()) {
    Dims chunk = dims;
    const Size row = n / dims[0];
    chunk[0] = std::max<Size>(1, std::min<Size>(dims[0], (Size{1} << 20) / std::max<Size>(row, 1)));
    check_status(H5Pset_chunk(plist.id(), static_cast<int>(chunk.size()), chunk.data()), loc, "chunk " + path);
    check_status(H5Pset_shuffle(plist.id()), loc, "shuffle filter " + path);
    check_status(H5Pset_deflate(plist.id(), 4), loc, "deflate filter " + path);
  }
  return plist;
}
}  // namespace

DeflateScope::DeflateScope() { ++deflate_scopes; }
DeflateScope::~DeflateScope() { --deflate_scopes; }

template <class T>
void write_array_bitwise(Location loc, const std::string& path, const std::vector<T>& data, const Dims& dims) {
  Size n = 1;
  for (auto x : dims) n *= x;
  if (n != data.size()) fail(loc, "write " + path + ": " + std::to_string(data.size()) + " values for shape " +
                                      shape_text(dims));
  const std::string parent = parent_of(path);
  if (!parent.empty()) ensure_group(loc, parent);
  remove(loc, path);
  Temp space = simple_space(loc, dims);
  Temp plist = creation_properties(loc, path, dims, n);
  Temp d(check(H5Dcreate2(raw(loc), path.c_str(), native_type<T>(), space.id(), H5P_DEFAULT, plist.id(),
                          H5P_DEFAULT),
               loc, "create dataset " + path),
         H5Dclose);
  if (!data.empty())
    check_status(H5Dwrite(d.id(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), loc,
                 "write " + path);
  Fingerprint h;
  h.add(data);
  store_checksum(d.id(), h);
}

Dims shape(Location loc, const std::string& path) {
  Handle d = open_dataset(loc, path);
  Temp space(check(H5Dget_space(raw(d.id())), loc, "space of " + path), H5Sclose);
  return extent(space.id(), loc, path);
}

template <class T>
std::vector<T> read_array(Location loc, const std::string& path, Dims* dims_out) {
  Handle d = open_dataset(loc, path);
  Temp type(check(H5Dget_type(raw(d.id())), loc, "type of " + path), H5Tclose);
  if (H5Tget_class(type.id()) != type_class<T>())
    fail(loc, path + " holds " + (H5Tget_class(type.id()) == H5T_FLOAT ? "floating-point" : "non-numeric or integer") +
                  " data, not the " + (type_class<T>() == H5T_FLOAT ? "floating-point" : "integer") + " data expected");
  Temp space(check(H5Dget_space(raw(d.id())), loc, "space of " + path), H5Sclose);
  const Dims dims = extent(space.id(), loc, path);
  Size n = 1;
  for (auto x : dims) {
    // A damaged extent must be an IoError, not a failed allocation.
    if (x != 0 && n > (Size{1} << 40) / sizeof(T) / x) fail(loc, path + ": implausible extent " + shape_text(dims));
    n *= x;
  }
  std::vector<T> out(n);
  if (n > 0)
    check_status(H5Dread(raw(d.id()), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), loc,
                 "read " + path);
  verify(raw(d.id()), loc, path, out.data(), out.size() * sizeof(T), stored_as<T>(raw(d.id())));
  if (dims_out) *dims_out = dims;
  return out;
}

template <class T>
std::vector<T> read_array_shaped(Location loc, const std::string& path, const Dims& expected) {
  Dims dims;
  std::vector<T> out = read_array<T>(loc, path, &dims);
  if (dims != expected) fail(loc, path + " has shape " + shape_text(dims) + ", expected " + shape_text(expected));
  return out;
}

template <class T>
void create_extendible(Location loc, const std::string& path, const Dims& row_dims, Size chunk_rows) {
  const std::string parent = parent_of(path);
  if (!parent.empty()) ensure_group(loc, parent);
  Dims dims{0}, maxdims{H5S_UNLIMITED}, chunk{chunk_rows ? chunk_rows : 1};
  for (auto r : row_dims) {
    dims.push_back(r);
    maxdims.push_back(r);
    chunk.push_back(r);
  }
  Temp space = simple_space(loc, dims, &maxdims);
  Temp plist(check(H5Pcreate(H5P_DATASET_CREATE), loc, "property list"), H5Pclose);
  check_status(H5Pset_chunk(plist.id(), static_cast<int>(chunk.size()), chunk.data()), loc, "chunk " + path);
  Temp d(check(H5Dcreate2(raw(loc), path.c_str(), native_type<T>(), space.id(), H5P_DEFAULT, plist.id(),
                          H5P_DEFAULT),
               loc, "create dataset " + path),
         H5Dclose);
  store_checksum(d.id(), Fingerprint());  // of no rows; append_rows continues it
}

template <class T>
void append_rows(Location loc, const std::string& path, const std::vector<T>& in) {
  std::vector<T> scratch;
  const std::vector<T>& data = without_negative_zero(in, scratch);
  Handle d = open_dataset(loc, path);
  const hid_t did = raw(d.id());
  Temp space(check(H5Dget_space(did), loc, "space of " + path), H5Sclose);
  const Dims dims = extent(space.id(), loc, path);
  Size row = 1;
  for (std::size_t i = 1; i < dims.size(); ++i) row *= dims[i];
  if (dims.empty() || row == 0 || data.size() % row != 0) fail(loc, "row size mismatch appending to " + path);
  const Size add = data.size() / row;
  Dims new_dims = dims;
  new_dims[0] += add;
  check_status(H5Dset_extent(did, new_dims.data()), loc, "extend " + path);
  Temp fspace(check(H5Dget_space(did), loc, "space of " + path), H5Sclose);
  Dims start(dims.size(), 0), count = dims;
  start[0] = dims[0];
  count[0] = add;
  check_status(H5Sselect_hyperslab(fspace.id(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), loc,
               "select " + path);
  Temp mspace = simple_space(loc, count);
  check_status(H5Dwrite(did, native_type<T>(), mspace.id(), fspace.id(), H5P_DEFAULT, data.data()), loc,
               "append " + path);
  // The rows follow the stored ones byte for byte, so the hash continues
  // (datasets of older files without a checksum stay without).
  std::uint64_t state = 0;
  if (stored_checksum(did, loc, path, &state)) {
    Fingerprint h(state);
    h.add(data);
    store_checksum(did, h);
  } else if (is_checksummed(loc)) {
    // A checksummed file whose attribute went missing (a kill while it was
    // being replaced): hash the whole dataset again rather than go without.
    store_checksum(did, hash_stored(did, loc, path));
  }
}

template <class T>
std::vector<T> read_rows(Location loc, const std::string& path, Size first, Size count) {
  Handle d = open_dataset(loc, path);
  const hid_t did = raw(d.id());
  Temp fspace(check(H5Dget_space(did), loc, "space of " + path), H5Sclose);
  const Dims dims = extent(fspace.id(), loc, path);
  if (dims.empty() || first + count > dims[0]) fail(loc, "rows out of range in " + path);
  Dims start(dims.size(), 0), cnt = dims;
  start[0] = first;
  cnt[0] = count;
  check_status(H5Sselect_hyperslab(fspace.id(), H5S_SELECT_SET, start.data(), nullptr, cnt.data(), nullptr), loc,
               "select " + path);
  Size n = 1;
  for (auto c : cnt) n *= c;
  std::vector<T> out(n);
  Temp mspace = simple_space(loc, cnt);
  if (n > 0)
    check_status(H5Dread(did, native_type<T>(), mspace.id(), fspace.id(), H5P_DEFAULT, out.data()), loc,
                 "read " + path);
  return out;
}

void set_rows(Location loc, const std::string& path, Size n) {
  Handle d = open_dataset(loc, path);
  Temp space(check(H5Dget_space(raw(d.id())), loc, "space of " + path), H5Sclose);
  Dims dims = extent(space.id(), loc, path);
  if (dims.empty()) fail(loc, path + " is a scalar");
  dims[0] = n;
  check_status(H5Dset_extent(raw(d.id()), dims.data()), loc, "resize " + path);
  // The kept rows are hashed anew (the old checksum covered the dropped ones).
  std::uint64_t state = 0;
  if (stored_checksum(raw(d.id()), loc, path, &state) || is_checksummed(loc))
    store_checksum(raw(d.id()), hash_stored(raw(d.id()), loc, path));
}

Size rows(Location loc, const std::string& path) {
  const Dims dims = shape(loc, path);
  return dims.empty() ? 0 : dims[0];
}

void hard_link(Location loc, const std::string& target_path, const std::string& link_path) {
  if (!exists(loc, target_path)) fail(loc, "hard link " + link_path + ": no object " + target_path);
  const std::string parent = parent_of(link_path);
  if (!parent.empty()) ensure_group(loc, parent);
  remove(loc, link_path);
  check_status(H5Lcreate_hard(raw(loc), target_path.c_str(), raw(loc), link_path.c_str(), H5P_DEFAULT, H5P_DEFAULT),
               loc, "hard link " + link_path + " -> " + target_path);
}

void create_row_view(Location loc, const std::string& view_path, const std::string& source_path, Size row) {
  const std::string what = "virtual dataset " + view_path + " (row " + std::to_string(row) + " of " + source_path + ")";
  Handle src = open_dataset(loc, source_path);
  const hid_t sid = raw(src.id());
  Temp type(check(H5Dget_type(sid), loc, "type of " + source_path), H5Tclose);
  if (H5Tget_class(type.id()) != H5T_FLOAT || H5Tget_size(type.id()) != 8)
    fail(loc, what + ": the source is not float64");
  Temp sspace(check(H5Dget_space(sid), loc, "space of " + source_path), H5Sclose);
  const Dims dims = extent(sspace.id(), loc, source_path);
  if (dims.empty() || row >= dims[0])
    fail(loc, what + ": the source has shape " + shape_text(dims));
  // The source as the virtual dataset records it: its absolute name in this file.
  const ssize_t len = H5Iget_name(sid, nullptr, 0);
  if (len <= 0) fail(loc, what + ": name of the source");
  std::string absolute(static_cast<std::size_t>(len) + 1, '\0');
  if (H5Iget_name(sid, absolute.data(), absolute.size()) != len) fail(loc, what + ": name of the source");
  absolute.resize(static_cast<std::size_t>(len));

  Dims start(dims.size(), 0), count = dims;
  start[0] = row;
  count[0] = 1;
  // A simple space of the source's current extent, selecting the row.
  Temp select = simple_space(loc, dims);
  check_status(H5Sselect_hyperslab(select.id(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), loc,
               what + ": select the row");
  const Dims view_dims(dims.begin() + 1, dims.end());
  Temp vspace = view_dims.empty() ? scalar_space(loc) : simple_space(loc, view_dims);
  Temp dcpl(check(H5Pcreate(H5P_DATASET_CREATE), loc, "property list"), H5Pclose);
  check_status(H5Pset_virtual(dcpl.id(), vspace.id(), ".", absolute.c_str(), select.id()), loc, what + ": mapping");

  const std::string parent = parent_of(view_path);
  if (!parent.empty()) ensure_group(loc, parent);
  remove(loc, view_path);
  Temp d(check(H5Dcreate2(raw(loc), view_path.c_str(), H5T_IEEE_F64LE, vspace.id(), H5P_DEFAULT, dcpl.id(),
                          H5P_DEFAULT),
               loc, "create " + what),
         H5Dclose);
}

void write_string(Location loc, const std::string& path, const std::string& value) {
  const std::string parent = parent_of(path);
  if (!parent.empty()) ensure_group(loc, parent);
  remove(loc, path);
  Temp type = utf8_type(loc);
  Temp space = scalar_space(loc);
  Temp d(check(H5Dcreate2(raw(loc), path.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), loc,
               "create " + path),
         H5Dclose);
  const char* p = value.c_str();
  check_status(H5Dwrite(d.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &p), loc, "write " + path);
  Fingerprint h;
  h.add_bytes(value.data(), value.size());
  store_checksum(d.id(), h);
}

std::string read_string(Location loc, const std::string& path) {
  Handle d = open_dataset(loc, path);
  Temp type(check(H5Dget_type(raw(d.id())), loc, "type of " + path), H5Tclose);
  Temp space(check(H5Dget_space(raw(d.id())), loc, "space of " + path), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.id()) != 1) fail(loc, path + " is not a single string");
  std::string value = read_strings(type.id(), 1, loc, path, [&](hid_t mem, void* buf) {
    return H5Dread(raw(d.id()), mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
  })[0];
  verify(raw(d.id()), loc, path, value.data(), value.size(), true);
  return value;
}

#define GR_H5_INSTANTIATE(T)                                                                        \
  template void write_array<T>(Location, const std::string&, const std::vector<T>&, const Dims&);   \
  template void write_array_bitwise<T>(Location, const std::string&, const std::vector<T>&, const Dims&); \
  template std::vector<T> read_array<T>(Location, const std::string&, Dims*);                      \
  template std::vector<T> read_array_shaped<T>(Location, const std::string&, const Dims&);         \
  template void create_extendible<T>(Location, const std::string&, const Dims&, Size);             \
  template void append_rows<T>(Location, const std::string&, const std::vector<T>&);               \
  template std::vector<T> read_rows<T>(Location, const std::string&, Size, Size);
GR_H5_INSTANTIATE(double)
GR_H5_INSTANTIATE(float)
GR_H5_INSTANTIATE(std::int32_t)
GR_H5_INSTANTIATE(std::int64_t)
GR_H5_INSTANTIATE(std::uint64_t)
GR_H5_INSTANTIATE(std::uint32_t)
GR_H5_INSTANTIATE(std::uint8_t)
#undef GR_H5_INSTANTIATE

}  // namespace gr::h5
