#pragma once
// A minimal INI reader that remembers where every key came from, so that
// every error can say FILE:LINE: key. (inih's callback does not expose line
// numbers in Debian's build, which is the whole point here.)
#include <map>
#include <string>
#include <vector>

namespace gr {

struct IniEntry {
  std::string section;  // lower-case section name, "" before the first header
  std::string key;      // as written (keys are case-sensitive)
  std::string value;    // trimmed, inline comments removed
  int line = 0;         // 1-based line in the file
};

struct IniDocument {
  std::string source;            // file name used in messages
  std::string text;              // the full text, stored in outputs verbatim
  std::vector<IniEntry> entries; // in file order
  // Where each section starts (its first header) and how many lines there
  // are: the place a message points to for a key the file does not set.
  std::map<std::string, int> section_lines;
  int line_count = 0;
};

// Syntax: "[section]" headers, "key = value" lines, '#' or ';' comments (whole
// line, or after whitespace). A key repeated in one section is an error.
// Syntax errors are "FILE:LINE: TEXT: what", TEXT the offending line (escaped).
// A UTF-8 byte order mark is skipped and CRLF line ends are accepted.
IniDocument parse_ini_text(const std::string& text, const std::string& source);
// Only regular files up to kMaxIniBytes (a directory, FIFO or device is an
// InputError before anything is opened).
constexpr long long kMaxIniBytes = 1 << 20;
IniDocument read_ini_file(const std::string& path);

}  // namespace gr
