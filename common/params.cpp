#include "common/params.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "common/errors.hpp"

namespace gr {
namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

bool parse_real(const std::string& s, double& out) {
  if (s.empty()) return false;
  // Allow simple fractions such as "2/3", as in the paper's tables.
  const auto slash = s.find('/');
  if (slash != std::string::npos) {
    if (s.find('/', slash + 1) != std::string::npos) return false;
    double a = 0, b = 0;
    if (!parse_real(s.substr(0, slash), a) || !parse_real(s.substr(slash + 1), b) || b == 0)
      return false;
    out = a / b;
    return true;
  }
  char* end = nullptr;
  errno = 0;
  // Decimal only: strtod would also take hexadecimal ("0x10"), inf and nan.
  if (s.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  out = std::strtod(s.c_str(), &end);
  return errno == 0 && end == s.c_str() + s.size() && std::isfinite(out);
}

bool parse_integer(const std::string& s, long long& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(s.c_str(), &end, 10);
  if (errno == 0 && end == s.c_str() + s.size()) return true;
  // Accept integral reals such as "1e5".
  double d = 0;
  if (parse_real(s, d) && d == std::floor(d) && std::fabs(d) < 9e15) {
    out = static_cast<long long>(d);
    return true;
  }
  return false;
}

bool parse_bool(const std::string& s, bool& out) {
  if (s == "true" || s == "yes" || s == "on" || s == "1") { out = true; return true; }
  if (s == "false" || s == "no" || s == "off" || s == "0") { out = false; return true; }
  return false;
}

std::string range_text(const ParamSpec& s) {
  if (s.type == ParamType::Choice) {
    std::string r = "one of {";
    for (std::size_t i = 0; i < s.choices.size(); ++i) r += (i ? ", " : "") + s.choices[i];
    return r + "}";
  }
  if (s.type == ParamType::Boolean) return "true or false";
  if (s.type == ParamType::Text) return "text";
  std::ostringstream o;
  o << (s.min_exclusive ? "(" : "[");
  if (std::isinf(s.min)) o << "-inf"; else o << s.min;
  o << ", ";
  if (std::isinf(s.max)) o << "inf"; else o << s.max;
  o << (s.max_exclusive ? ")" : "]");
  return (s.type == ParamType::Integer ? "integer in " : "real in ") + o.str();
}

}  // namespace

ParamSet::ParamSet(std::vector<ParamSpec> specs) : specs_(std::move(specs)) {
  for (std::size_t i = 0; i < specs_.size(); ++i) index_[specs_[i].full_name()] = i;
}

const ParamSpec& ParamSet::spec(const std::string& full_name) const {
  const auto it = index_.find(full_name);
  if (it == index_.end()) throw std::logic_error("undeclared parameter " + full_name);
  return specs_[it->second];
}

void ParamSet::set(const ParamSpec& s, const std::string& value, const ParamOrigin& o) {
  const std::string name = s.full_name();
  auto bad = [&](const std::string& what) -> void {
    throw InputError(o.source, o.line, name, what);
  };
  switch (s.type) {
    case ParamType::Real: {
      double v = 0;
      if (!parse_real(value, v)) bad("'" + printable(value) + "' is not a number");
      const bool lo_bad = s.min_exclusive ? !(v > s.min) : !(v >= s.min);
      const bool hi_bad = s.max_exclusive ? !(v < s.max) : !(v <= s.max);
      if (lo_bad || hi_bad) bad(value + " is out of range: expected " + range_text(s));
      break;
    }
    case ParamType::Integer: {
      long long v = 0;
      if (!parse_integer(value, v)) bad("'" + printable(value) + "' is not an integer");
      const double d = static_cast<double>(v);
      const bool lo_bad = s.min_exclusive ? !(d > s.min) : !(d >= s.min);
      const bool hi_bad = s.max_exclusive ? !(d < s.max) : !(d <= s.max);
      if (lo_bad || hi_bad) bad(value + " is out of range: expected " + range_text(s));
      break;
    }
    case ParamType::Boolean: {
      bool b = false;
      if (!parse_bool(value, b)) bad("'" + printable(value) + "' is not true/false");
      break;
    }
    case ParamType::Choice:
      if (std::find(s.choices.begin(), s.choices.end(), value) == s.choices.end())
        bad("'" + printable(value) + "' is not " + range_text(s));
      break;
    case ParamType::Text:
      break;
  }
  values_[name] = Value{value, o};
}

std::string ParamSet::unknown_key_message(const std::string& name) const {
  std::string hint;
  std::size_t best = 4;
  for (const auto& s : specs_) {
    const std::size_t dist = edit_distance(name, s.full_name());
    if (dist < best) { best = dist; hint = s.full_name(); }
  }
  if (hint.empty()) {
    const auto dot = name.find('.');
    const std::string key = dot == std::string::npos ? name : name.substr(dot + 1);
    for (const auto& s : specs_)
      if (s.key == key) { hint = s.full_name(); break; }
  }
  return "unknown key" + (hint.empty() ? std::string() : " (did you mean " + hint + "?)");
}

void ParamSet::load(const IniDocument& doc) {
  source_ = doc.source;
  section_lines_ = doc.section_lines;
  line_count_ = doc.line_count;
  for (const auto& e : doc.entries) {
    const std::string name = e.section + "." + e.key;
    const auto it = index_.find(name);
    if (it == index_.end()) throw InputError(doc.source, e.line, printable(name), unknown_key_message(name));
    set(specs_[it->second], e.value, ParamOrigin{doc.source, e.line});
  }
}

void ParamSet::apply_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) {
    throw InputError("--set", 0, printable(assignment), "expected section.key=value");
  }
  auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  const std::string name = trim(assignment.substr(0, eq));
  const auto it = index_.find(name);
  if (it == index_.end()) throw InputError("--set", 0, printable(name), unknown_key_message(name));
  set(specs_[it->second], trim(assignment.substr(eq + 1)), ParamOrigin{"--set", 0});
}

void ParamSet::require_all() const {
  for (const auto& s : specs_) {
    if (!s.default_value && !values_.count(s.full_name())) {
      const bool has_section = section_lines_.count(s.section) != 0;
      throw InputError(source_, fallback_line(s.section), s.full_name(),
                       "required key is missing (" + s.doc + "): add '" + s.key + " = ...' " +
                           (has_section ? "under [" + s.section + "]" : "in a section [" + s.section + "]") +
                           " or --set " + s.full_name() + "=...");
    }
  }
}

bool ParamSet::has(const std::string& full_name) const {
  spec(full_name);
  return values_.count(full_name) != 0;
}

std::optional<std::string> ParamSet::raw(const std::string& full_name) const {
  const auto& s = spec(full_name);
  const auto it = values_.find(full_name);
  if (it != values_.end()) return it->second.text;
  return s.default_value;
}

double ParamSet::real(const std::string& full_name) const {
  const auto v = raw(full_name);
  double d = 0;
  if (!v || !parse_real(*v, d)) fail(full_name, "required key is missing");
  return d;
}

long long ParamSet::integer(const std::string& full_name) const {
  const auto v = raw(full_name);
  long long i = 0;
  if (!v || !parse_integer(*v, i)) fail(full_name, "required key is missing");
  return i;
}

bool ParamSet::boolean(const std::string& full_name) const {
  const auto v = raw(full_name);
  bool b = false;
  if (!v || !parse_bool(*v, b)) fail(full_name, "required key is missing");
  return b;
}

std::string ParamSet::text(const std::string& full_name) const {
  const auto v = raw(full_name);
  if (!v) fail(full_name, "required key is missing");
  return *v;
}

int ParamSet::fallback_line(const std::string& section) const {
  const auto it = section_lines_.find(section);
  return it != section_lines_.end() ? it->second : line_count_;
}

ParamOrigin ParamSet::origin(const std::string& full_name) const {
  const auto it = values_.find(full_name);
  if (it != values_.end()) return it->second.origin;
  return ParamOrigin{source_, fallback_line(spec(full_name).section)};
}

void ParamSet::fail(const std::string& full_name, const std::string& what) const {
  const ParamOrigin o = origin(full_name);
  if (values_.count(full_name)) throw InputError(o.source, o.line, full_name, what);
  // The file does not set the key: say that its default is what is wrong.
  const auto& s = spec(full_name);
  throw InputError(o.source, o.line, full_name,
                   what + " (not set in the file: its default " + (s.default_value ? *s.default_value : "?") +
                       " applies; set it under [" + s.section + "] or with --set " + full_name + "=...)");
}

std::string ParamSet::documented_template() const {
  std::ostringstream o;
  std::string section = "\x01";
  for (const auto& s : specs_) {
    if (s.section != section) {
      section = s.section;
      o << "\n[" << section << "]\n";
    }
    o << "# " << s.doc << "\n#   " << range_text(s);
    if (!s.unit.empty()) o << "; unit: " << s.unit;
    o << (s.default_value ? "" : "; REQUIRED") << "\n";
    o << (s.default_value ? "" : "# ") << s.key << " = " << (s.default_value ? *s.default_value : "")
      << "\n";
  }
  return o.str();
}

std::string ParamSet::effective_text() const {
  std::ostringstream o;
  for (const auto& s : specs_) {
    const auto v = raw(s.full_name());
    if (v) o << s.full_name() << " = " << *v << "\n";
  }
  return o.str();
}

}  // namespace gr
