#pragma once
// A small RAII layer over the HDF5 C API: handles close themselves, status
// codes become gr::IoError, and the few shapes the project writes (attributes,
// whole arrays, extendible row-wise time series) are one call each.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace gr::h5 {

// Owns one hid_t and closes it with the matching H5*close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept;
  ~Handle() { reset(); }
  void reset();
  hid_t id() const { return id_; }
  explicit operator bool() const { return id_ >= 0; }

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

enum class Mode { Truncate, ReadWrite, ReadOnly };

class File {
 public:
  File(const std::string& path, Mode mode);
  hid_t id() const { return handle_.id(); }
  const std::string& path() const { return path_; }
  void flush();
  void close() { handle_.reset(); }

 private:
  std::string path_;
  Handle handle_;
};

bool exists(hid_t loc, const std::string& path);
// Creates every missing group along a '/'-separated path and opens the last.
Handle ensure_group(hid_t loc, const std::string& path);
Handle open_dataset(hid_t loc, const std::string& path);

void write_attribute(hid_t obj, const std::string& name, const std::string& value);
void write_attribute(hid_t obj, const std::string& name, double value);
void write_attribute(hid_t obj, const std::string& name, long long value);
void write_attribute(hid_t obj, const std::string& name, const std::vector<double>& value);
void write_attribute(hid_t obj, const std::string& name, const std::vector<std::string>& value);
std::string read_string_attribute(hid_t obj, const std::string& name);
double read_double_attribute(hid_t obj, const std::string& name);
long long read_integer_attribute(hid_t obj, const std::string& name);

// Whole arrays with the given shape (row-major); the path's groups are created.
template <class T>
void write_array(hid_t loc, const std::string& path, const std::vector<T>& data,
                 const std::vector<hsize_t>& dims);
template <class T>
std::vector<T> read_array(hid_t loc, const std::string& path, std::vector<hsize_t>* dims = nullptr);

// Extendible datasets whose first dimension grows: shape (rows, row_dims...).
template <class T>
void create_extendible(hid_t loc, const std::string& path, const std::vector<hsize_t>& row_dims,
                       hsize_t chunk_rows);
template <class T>
void append_rows(hid_t loc, const std::string& path, const std::vector<T>& data);
// Reads `count` rows starting at `first` of an array whose first dimension
// indexes rows (for example one frame of a particle dump).
template <class T>
std::vector<T> read_rows(hid_t loc, const std::string& path, hsize_t first, hsize_t count);

// Shrinks (or grows) the first dimension: used to drop rows written after the
// checkpoint that a restart continues from.
void set_rows(hid_t loc, const std::string& path, hsize_t rows);
hsize_t rows(hid_t loc, const std::string& path);

// A scalar string dataset (for long texts such as the case file).
void write_string(hid_t loc, const std::string& path, const std::string& value);
std::string read_string(hid_t loc, const std::string& path);

}  // namespace gr::h5
