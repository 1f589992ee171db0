#include "common/ini_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "common/errors.hpp"

namespace gr {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// Removes a comment that starts with '#' or ';' preceded by whitespace.
std::string strip_inline_comment(const std::string& s) {
  for (std::size_t i = 1; i < s.size(); ++i) {
    if ((s[i] == '#' || s[i] == ';') && (s[i - 1] == ' ' || s[i - 1] == '\t')) {
      return s.substr(0, i);
    }
  }
  return s;
}

}  // namespace

IniDocument parse_ini_text(const std::string& text, const std::string& source) {
  IniDocument doc;
  doc.source = source;
  doc.text = text;
  // A UTF-8 byte order mark (some Windows editors write one) is not part of the first line.
  const bool bom = text.compare(0, 3, "\xEF\xBB\xBF") == 0;
  std::istringstream in(bom ? text.substr(3) : text);
  std::string raw;
  std::string section;
  std::set<std::string> seen;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    const std::string s = trim(raw);
    if (s.empty() || s[0] == '#' || s[0] == ';') continue;
    if (s[0] == '[') {
      const auto close = s.find(']');
      if (close == std::string::npos || trim(strip_inline_comment(s.substr(close + 1))) != "") {
        throw InputError(source, line, printable(s), "malformed section header (expected [name] alone on the line)");
      }
      section = trim(s.substr(1, close - 1));
      for (auto& c : section) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (section.empty()) throw InputError(source, line, printable(s), "empty section name");
      doc.section_lines.emplace(section, line);
      continue;
    }
    const auto eq = s.find('=');
    if (eq == std::string::npos) {
      throw InputError(source, line, printable(s), "expected 'key = value' (no '=' on the line)");
    }
    IniEntry e;
    e.section = section;
    e.key = trim(s.substr(0, eq));
    e.value = trim(strip_inline_comment(s.substr(eq + 1)));
    e.line = line;
    if (e.key.empty()) throw InputError(source, line, printable(s), "missing key before '='");
    const std::string full = section + "." + e.key;
    if (!seen.insert(full).second) {
      throw InputError(source, line, printable(full), "key given twice");
    }
    doc.entries.push_back(std::move(e));
  }
  doc.line_count = line;
  return doc;
}

IniDocument read_ini_file(const std::string& path) {
  // Checked before opening: opening a FIFO would block, and a device such as
  // /dev/zero never ends.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(path, 0, "", std::string("cannot open case file (") + std::strerror(errno) + ")");
  if (S_ISDIR(st.st_mode)) throw InputError(path, 0, "", "cannot open case file: is a directory");
  if (!S_ISREG(st.st_mode))
    throw InputError(path, 0, "", "cannot open case file: not a regular file (a FIFO, device or socket)");
  if (st.st_size > kMaxIniBytes)
    throw InputError(path, 0, "", "case file of " + std::to_string(st.st_size) + " bytes is above the limit of " +
                                      std::to_string(kMaxIniBytes) + " bytes: not a case file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, 0, "", "cannot open case file");
  std::ostringstream ss;
  ss << f.rdbuf();
  return parse_ini_text(ss.str(), path);
}

}  // namespace gr
