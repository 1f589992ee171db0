#pragma once
// The one HDF5 layer of the project: every file the programs read or write
// goes through here (docs/file-formats.md). HDF5 itself stays behind this
// header (linked PRIVATE to gr_common): callers see locations, owning handles
// and typed calls, never an hid_t. Every status is checked; a failure becomes
// gr::IoError naming the file and the object, including errors at flush and
// close (a full disk shows up there).
//
// Strings are written as variable-length UTF-8 (h5py returns str, not bytes);
// the readers accept fixed-length strings too, so older files still open.
//
// Integrity (docs/file-formats.md, "Integrity"): every dataset this layer
// writes carries `checksum_fnv1a`, the FNV-1a 64 hash of its values as stored
// (native byte order; a string dataset: its UTF-8 bytes), kept up to date by
// append_rows and set_rows. read_array and read_string verify it whenever it
// is present, so a damaged byte is an IoError naming the file and the dataset
// wherever the file is read. A file whose root carries the attribute
// `checksums` (mark_checksummed) promises one on every dataset: there a
// missing checksum is damage too. Files written before this had neither and
// are still read (the committed golden and results files among them).
#include <cstdint>
#include <string>
#include <vector>

namespace gr::h5 {

// Extents of a dataset (HDF5's hsize_t).
using Size = unsigned long long;
using Dims = std::vector<Size>;

// A non-owning reference to an open file, group or dataset: the place that
// paths are relative to and attributes are attached to. Valid while the File
// or Handle it came from is open.
class Location {
 public:
  Location() = default;
  explicit Location(std::int64_t raw) : raw_(raw) {}
  std::int64_t raw() const { return raw_; }

 private:
  std::int64_t raw_ = -1;
};

// Owns one open group or dataset and closes it.
class Handle {
 public:
  Handle() = default;
  explicit Handle(std::int64_t raw) : raw_(raw) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : raw_(o.raw_) { o.raw_ = -1; }
  Handle& operator=(Handle&& o) noexcept;
  ~Handle() { reset(); }
  void reset();
  Location id() const { return Location(raw_); }
  explicit operator bool() const { return raw_ >= 0; }

 private:
  std::int64_t raw_ = -1;
};

enum class Mode { Truncate, ReadWrite, ReadOnly };

class File {
 public:
  // userblock (Truncate only; 0 or a power of two >= 512): bytes reserved at
  // the start of the file that HDF5 leaves alone (checkpoints keep a
  // whole-file checksum there).
  File(const std::string& path, Mode mode, Size userblock = 0);
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  ~File();
  // The root group, as a location for paths and attributes.
  Location id() const { return Location(raw_); }
  const std::string& path() const { return path_; }
  void flush();
  // Flushes and closes, and reports a failure of either (the destructor
  // closes silently, so writers call close() before renaming into place).
  void close();

 private:
  std::string path_;
  std::int64_t raw_ = -1;
};

// The name of the file a location belongs to (for error messages).
std::string file_name(Location loc);

// The per-dataset checksum attribute, and the root attribute that makes it
// required on every dataset of the file.
inline constexpr const char* kChecksumAttribute = "checksum_fnv1a";
inline constexpr const char* kChecksumsRootAttribute = "checksums";
// Writers call this on the root of every new file.
void mark_checksummed(Location file);
// True when the file of `loc` carries the root attribute above.
bool is_checksummed(Location loc);
// Verifies a dataset's checksum by streaming it (for datasets read in parts,
// e.g. a dump's frames): IoError "FILE: damaged file: DATASET: ..." on a
// mismatch, or when it is missing in a checksummed file.
void verify_checksum(Location loc, const std::string& path);

// The file's format version: the root attribute `format` (an integer), 1 when
// absent (files written before versions were recorded). A value outside
// [1, newest] is an IoError naming the file and `kind` (a newer program's
// file, or damage).
long long check_format(Location file, const std::string& kind, long long newest);

// True when every link along the '/'-separated path exists.
bool exists(Location loc, const std::string& path);
bool has_attribute(Location obj, const std::string& name);
// Creates every missing group along a '/'-separated path and opens the last.
Handle ensure_group(Location loc, const std::string& path);
// Opens an existing group or dataset; IoError "FILE: no group PATH" if absent.
Handle open_group(Location loc, const std::string& path);
Handle open_dataset(Location loc, const std::string& path);
// Removes a link (dataset or group) if present.
void remove(Location loc, const std::string& path);

void write_attribute(Location obj, const std::string& name, const std::string& value);
void write_attribute(Location obj, const std::string& name, const char* value);
void write_attribute(Location obj, const std::string& name, double value);
void write_attribute(Location obj, const std::string& name, long long value);
void write_attribute(Location obj, const std::string& name, int value);
void write_attribute(Location obj, const std::string& name, const std::vector<double>& value);
void write_attribute(Location obj, const std::string& name, const std::vector<std::int32_t>& value);
void write_attribute(Location obj, const std::string& name, const std::vector<std::string>& value);
// A scalar 32-bit integer attribute (formats that fix the width, e.g. H5MD's
// box@dimension; the int/long long overloads above write 64-bit integers).
void write_int32_attribute(Location obj, const std::string& name, std::int32_t value);
// Fixed-length, NUL-terminated ASCII strings (scalar, or a 1-D array padded to
// the longest): only for the few attributes a standard declares fixed-length
// (H5MD 1.1: h5md/author@name, h5md/creator@name and @version, box@boundary).
// Every other string is variable-length UTF-8. Non-ASCII text is an IoError.
void write_fixed_ascii_attribute(Location obj, const std::string& name, const std::string& value);
void write_fixed_ascii_attribute(Location obj, const std::string& name, const std::vector<std::string>& value);
// Typed reads: the attribute must exist and hold the asked-for class (string,
// float or integer; an integer may be read as a double); otherwise IoError.
std::string read_string_attribute(Location obj, const std::string& name);
double read_double_attribute(Location obj, const std::string& name);
long long read_integer_attribute(Location obj, const std::string& name);
std::vector<std::string> read_string_list_attribute(Location obj, const std::string& name);

// Whole arrays with the given shape (row-major); the path's groups are created.
// Output files never show a negative zero: floating-point -0 is written as 0
// (here, in append_rows and in double attributes).
template <class T>
void write_array(Location loc, const std::string& path, const std::vector<T>& data, const Dims& dims);
// The same, bit for bit (-0 kept): for checkpoints, whose restart must be the
// same computation and whose state is fingerprinted byte by byte.
template <class T>
void write_array_bitwise(Location loc, const std::string& path, const std::vector<T>& data, const Dims& dims);

// While one of these lives, the whole arrays this thread writes (write_array,
// write_array_bitwise; not the extendible datasets) are chunked, byte-shuffled
// and zlib-compressed: lossless, so reading them back gives the same bits
// (HDF5 undoes the filters on read, and the stored checksum is of the data,
// not of the file's bytes), and deterministic (the same data give the same
// file). For checkpoints, which a campaign commits when a run spans sessions;
// arrays under 256 values stay contiguous. Scopes nest.
class DeflateScope {
 public:
  DeflateScope();
  ~DeflateScope();
  DeflateScope(const DeflateScope&) = delete;
  DeflateScope& operator=(const DeflateScope&) = delete;
};
template <class T>
std::vector<T> read_array(Location loc, const std::string& path, Dims* dims = nullptr);
// The same, with the shape checked: IoError naming the file, the dataset, the
// shape found and the shape expected.
template <class T>
std::vector<T> read_array_shaped(Location loc, const std::string& path, const Dims& expected);
Dims shape(Location loc, const std::string& path);

// Extendible datasets whose first dimension grows: shape (rows, row_dims...).
template <class T>
void create_extendible(Location loc, const std::string& path, const Dims& row_dims, Size chunk_rows);
template <class T>
void append_rows(Location loc, const std::string& path, const std::vector<T>& data);
// Reads `count` rows starting at `first` of an array whose first dimension
// indexes rows (for example one frame of a particle dump).
template <class T>
std::vector<T> read_rows(Location loc, const std::string& path, Size first, Size count);

// Shrinks (or grows) the first dimension: used to drop rows written after the
// checkpoint that a restart continues from.
void set_rows(Location loc, const std::string& path, Size rows);
Size rows(Location loc, const std::string& path);

// A second name (HDF5 hard link) at link_path for the existing object at
// target_path; the link's groups are created. Replaces an existing link_path.
void hard_link(Location loc, const std::string& target_path, const std::string& link_path);

// An HDF5 virtual dataset at view_path showing row `row` of the float64
// dataset at source_path of the same file (its shape without the first
// dimension), without copying the data: a plain dataset for readers that
// cannot select rows (the XDMF sidecar of a dump). The source is named as
// file "." (this file), so the view survives renaming the file. The source
// must exist with more than `row` rows; the view's groups are created and an
// existing view_path is replaced. Needs HDF5 >= 1.10 to write and to read.
void create_row_view(Location loc, const std::string& view_path, const std::string& source_path, Size row);

// A scalar string dataset (for long texts such as the case file).
void write_string(Location loc, const std::string& path, const std::string& value);
std::string read_string(Location loc, const std::string& path);

}  // namespace gr::h5
