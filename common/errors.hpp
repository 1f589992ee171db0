#pragma once
// Typed errors shared by every library. Physics code throws; only the thin
// programs catch, print and turn them into the exit codes below.
#include <stdexcept>
#include <string>

namespace gr {

// Text from an input shown in a message: control characters (and DEL) are
// written as \xNN, so a stray byte can neither hide nor garble the message.
inline std::string printable(const std::string& s) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(s.size());
  for (unsigned char c : s) {
    if (c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

// Distinct process exit codes, documented in README.md.
enum ExitCode : int {
  kExitOk = 0,
  kExitInternal = 1,   // a bug or an unexpected library failure
  kExitBadInput = 2,   // the case file, an option or an input file is wrong
  kExitUnstable = 3,   // the simulation went unstable (NaN, excessive overlap)
  kExitIo = 4,         // a file could not be read or written
  kExitNoSteadyState = 5,  // the continuum problem has no steady solution
  kExitNotConverged = 6,   // an iterative solver did not converge
};

// A continuum problem without a steady state (e.g. a slope above the law's
// largest friction), or a solver that did not converge.
class NoSteadyState : public std::runtime_error {
 public:
  explicit NoSteadyState(const std::string& message) : std::runtime_error(message) {}
};
class NotConverged : public std::runtime_error {
 public:
  explicit NotConverged(const std::string& message) : std::runtime_error(message) {}
};

// Bad input: message is already "FILE:LINE: key: what is wrong".
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  // Formats the conventional location prefix; line <= 0 omits the line.
  InputError(const std::string& file, int line, const std::string& key,
             const std::string& what)
      : std::runtime_error(format(file, line, key, what)) {}

 private:
  static std::string format(const std::string& file, int line, const std::string& key,
                            const std::string& what) {
    std::string s;
    s.reserve(file.size() + key.size() + what.size() + 16);
    s.append(file);
    if (line > 0) s.append(":").append(std::to_string(line));
    s.append(": ");
    if (!key.empty()) s.append(key).append(": ");
    s.append(what);
    return s;
  }
};

// The integration blew up; the message names the step, dt/tau_c and the overlap.
class InstabilityError : public std::runtime_error {
 public:
  explicit InstabilityError(const std::string& message) : std::runtime_error(message) {}
};

// A file could not be opened, read or written.
class IoError : public std::runtime_error {
 public:
  explicit IoError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace gr
