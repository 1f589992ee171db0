#pragma once
// A 64-bit FNV-1a hash of raw bytes: the run fingerprint. Not cryptographic;
// its job is to make two runs' final states comparable at a glance.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace gr {

class Fingerprint {
 public:
  Fingerprint() = default;
  // Continues a hash from its value (FNV-1a is a running state): the checksum
  // of an appended dataset grows with it without rereading the old rows.
  explicit Fingerprint(std::uint64_t state) : h_(state) {}
  void add_bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h_ ^= p[i];
      h_ *= 0x100000001B3ULL;
    }
  }
  template <class T>
  void add(const std::vector<T>& v) { add_bytes(v.data(), v.size() * sizeof(T)); }
  template <class T>
  void add_value(const T& v) { add_bytes(&v, sizeof(T)); }
  std::uint64_t value() const { return h_; }
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
  }

 private:
  std::uint64_t h_ = 0xCBF29CE484222325ULL;
};

}  // namespace gr
