#include "common/file_seal.hpp"

#include <cstring>
#include <fstream>
#include <vector>

#include "common/errors.hpp"
#include "common/fingerprint.hpp"

namespace gr {
namespace {

constexpr unsigned char kHdf5Signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};

struct FileDigest {
  unsigned long long bytes = 0;
  std::string hash;
};

FileDigest digest_after_seal(std::istream& in) {
  in.clear();
  in.seekg(static_cast<std::streamoff>(kSealBytes));
  Fingerprint h;
  FileDigest d;
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    h.add_bytes(buf.data(), got);
    d.bytes += got;
  }
  d.hash = h.hex();
  return d;
}

std::string seal_text(const std::string& magic, const FileDigest& d) {
  return magic + "fnv1a " + d.hash + "\nbytes " + std::to_string(d.bytes) + "\n";
}

}  // namespace

void seal_file(const std::string& path, const std::string& magic) {
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  if (!f) throw IoError(path + ": cannot open to seal");
  const FileDigest d = digest_after_seal(f);
  std::string block = seal_text(magic, d);
  block.resize(kSealBytes, '\0');
  f.clear();
  f.seekp(0);
  f.write(block.data(), static_cast<std::streamsize>(block.size()));
  f.flush();
  if (!f) throw IoError(path + ": could not write the file's seal (disk full?)");
}

void verify_seal(const std::string& path, const std::string& kind, const std::string& magic) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return;  // missing or unreadable: opening it as HDF5 says so, with the system's reason
  std::string head(kSealBytes, '\0');
  f.read(head.data(), static_cast<std::streamsize>(head.size()));
  const auto got = static_cast<std::size_t>(f.gcount());
  if (got >= sizeof kHdf5Signature && std::memcmp(head.data(), kHdf5Signature, sizeof kHdf5Signature) == 0)
    return;  // unsealed: an older file, or one written by another program
  if (got < kSealBytes || head.compare(0, magic.size(), magic) != 0)
    throw IoError(path + ": damaged " + kind + ": neither sealed nor an HDF5 file (overwritten or truncated)");
  const FileDigest d = digest_after_seal(f);
  const std::string want = seal_text(magic, d);
  if (head.compare(0, want.size(), want) != 0 || head.find_first_not_of('\0', want.size()) != std::string::npos)
    throw IoError(path + ": damaged " + kind + ": the file's checksum or length does not match its seal (" +
                  std::to_string(d.bytes + kSealBytes) + " bytes, fnv1a " + d.hash +
                  "): altered or truncated since it was written");
}

}  // namespace gr
