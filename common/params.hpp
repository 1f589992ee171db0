#pragma once
// Parameter declaration and validation (deal.II style): every key is declared
// once with its type, default, unit, range and doc string. A case file is then
// parsed against the declarations, overrides are applied, and physics receives
// only typed, validated values. The declarations also print a self-documenting
// case file (`--print-params`).
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/ini_file.hpp"

namespace gr {

enum class ParamType { Integer, Real, Choice, Boolean, Text };

struct ParamSpec {
  std::string section;
  std::string key;
  ParamType type = ParamType::Real;
  std::optional<std::string> default_value;  // nullopt: the key is required
  std::string unit;                           // "" for dimensionless
  std::string doc;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::vector<std::string> choices;  // for ParamType::Choice
  std::string full_name() const { return section + "." + key; }
};

// Where a value came from, for error messages.
struct ParamOrigin {
  std::string source;  // a file name, or "--set"
  int line = 0;
};

class ParamSet {
 public:
  explicit ParamSet(std::vector<ParamSpec> specs);

  // Reads a document: unknown keys (with a "did you mean" hint), type errors and
  // range errors are reported as InputError with FILE:LINE: key.
  void load(const IniDocument& doc);
  // Applies "section.key=value" from the command line; errors name "--set".
  void apply_override(const std::string& assignment);
  // Throws InputError naming the first required key that has no value.
  void require_all() const;

  bool has(const std::string& full_name) const;  // explicitly given
  double real(const std::string& full_name) const;
  long long integer(const std::string& full_name) const;
  bool boolean(const std::string& full_name) const;
  std::string text(const std::string& full_name) const;  // Text or Choice
  // Where the value came from: its line, "--set", or for a key the file
  // does not set (its default) the line of its section's header, else the
  // file's last line (where it would be added).
  ParamOrigin origin(const std::string& full_name) const;
  // Convenience for cross-key checks in the caller: throws an InputError
  // located at the key's origin.
  [[noreturn]] void fail(const std::string& full_name, const std::string& what) const;

  const std::vector<ParamSpec>& specs() const { return specs_; }
  // A case file listing every key with its default, unit, range and doc.
  std::string documented_template() const;
  // The effective values (given or default), one "key = value" line each, in
  // declaration order: stored in outputs so that a run documents itself.
  std::string effective_text() const;

 private:
  struct Value {
    std::string text;
    ParamOrigin origin;
  };
  const ParamSpec& spec(const std::string& full_name) const;
  std::string unknown_key_message(const std::string& full_name) const;
  void set(const ParamSpec& s, const std::string& value, const ParamOrigin& origin);
  std::optional<std::string> raw(const std::string& full_name) const;

  std::vector<ParamSpec> specs_;
  std::map<std::string, std::size_t> index_;
  std::map<std::string, Value> values_;
  std::string source_ = "<case>";
  // Of the loaded document: where a key it does not set would go.
  std::map<std::string, int> section_lines_;
  int line_count_ = 0;
  int fallback_line(const std::string& section) const;
};

}  // namespace gr
