// Every exit-2 message of dem-run about the case says where
// the problem is: `FILE:LINE: key: what` for the case file (LINE the key's
// own line; for a key the file does not set, the line of its section, and the
// message says the default applies), `--set: key: what` for an override. The
// test walks many bad inputs (bad values of every key in the file and through
// --set, every line removed, keys the geometry does not use, syntax errors)
// and checks each message against the input it was given.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/subprocess.hpp"
#include "support/tiny_case.hpp"

namespace {

using gr::testing::run_process;
using gr::testing::ScratchDir;

// One located message: "dem-run: error: SOURCE[:LINE]: KEY: WHAT".
struct Located {
  bool ok = false;
  std::string source, key, what;
  int line = 0;
};

Located parse(const std::string& err) {
  static const std::regex re(R"(^dem-run: error: (case\.ini|--set)(?::([0-9]+))?: ([^ :]+): (.+)\n?$)");
  std::smatch m;
  Located l;
  if (!std::regex_match(err, m, re)) return l;
  l.ok = true;
  l.source = m[1];
  l.line = m[2].matched ? std::stoi(m[2]) : 0;
  l.key = m[3];
  l.what = m[4];
  return l;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// Where each key is in a case text (section.key -> line), and each section's header line.
struct Map {
  std::map<std::string, int> keys, sections;
  int lines = 0;
};

Map map_of(const std::string& text) {
  Map m;
  std::string section;
  int n = 0;
  for (const auto& raw : lines_of(text)) {
    ++n;
    const std::string l = trim(raw);
    if (l.empty() || l[0] == '#') continue;
    if (l[0] == '[') {
      section = l.substr(1, l.find(']') - 1);
      m.sections.emplace(section, n);
    } else if (l.find('=') != std::string::npos) {
      m.keys[section + "." + trim(l.substr(0, l.find('=')))] = n;
    }
  }
  m.lines = n;
  return m;
}

class MessageAudit : public ::testing::Test {
 protected:
  // Runs dem-run on `text` with `set` overrides; on exit 2 checks the message
  // against the input and returns true (false when the input was accepted).
  bool audit(const std::string& text, const std::vector<std::string>& set, const std::string& what) {
    {
      std::ofstream f(dir_ / "case.ini");
      f << text;
    }
    std::vector<std::string> argv = {GR_DEM_RUN, "case.ini", "-q", "--threads", "1", "--max-steps", "1", "-o", "out"};
    for (const auto& s : set) argv.insert(argv.end(), {"--set", s});
    const auto r = run_process(argv, dir_.path());
    for (const auto& e : std::filesystem::directory_iterator(dir_.path()))
      if (e.path().filename() != "case.ini") std::filesystem::remove_all(e.path());
    if (r.exit_code != 2) {
      EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 3) << what << ": exit " << r.exit_code << "\n" << r.err;
      return false;
    }
    ++audited_;
    const Located l = parse(r.err);
    EXPECT_TRUE(l.ok) << what << ": not FILE:LINE: key: what, nor --set: key: what:\n" << r.err;
    if (!l.ok) return true;
    const Map m = map_of(text);
    if (l.source == "--set") {
      bool named = false;
      for (const auto& s : set) named = named || s.rfind(l.key + "=", 0) == 0;
      EXPECT_TRUE(named) << what << ": --set message names a key that was not overridden:\n" << r.err;
      return true;
    }
    EXPECT_GT(l.line, 0) << what << ": no line:\n" << r.err;
    const auto at = m.keys.find(l.key);
    if (at != m.keys.end()) {
      EXPECT_EQ(l.line, at->second) << what << ": the line is not the key's:\n" << r.err;
    } else {
      // A key the file does not set: its section's header line (or the last
      // line when the section is absent), and the message says so.
      const std::string section = l.key.substr(0, l.key.find('.'));
      const auto s = m.sections.find(section);
      EXPECT_EQ(l.line, s != m.sections.end() ? s->second : m.lines) << what << ":\n" << r.err;
      const bool says = l.what.find("required key is missing") != std::string::npos ||
                        l.what.find("not set in the file: its default") != std::string::npos;
      EXPECT_TRUE(says) << what << ": a key the file does not set, and the message does not say so:\n" << r.err;
    }
    return true;
  }

  ScratchDir dir_{"audit"};
  int audited_ = 0;
};

const std::string kCase = gr::testing::kTinyShear2dCase;
const char* const kBadValues[] = {"abc", "nan", "-1", "0", "1e308", "-1e308", "1.5x", ""};

TEST_F(MessageAudit, BadValuesInTheFileNameTheirLine) {
  const auto lines = lines_of(kCase);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (lines[k].find('=') == std::string::npos) continue;
    for (const char* bad : kBadValues) {
      auto mutated = lines;
      mutated[k] = lines[k].substr(0, lines[k].find('=')) + "= " + bad;
      audit(join(mutated), {}, "line " + std::to_string(k + 1) + " = '" + bad + "'");
    }
  }
  EXPECT_GT(audited_, 40);
}

TEST_F(MessageAudit, BadOverridesNameTheirKey) {
  // Every declared key, through --set (the list of --print-params).
  const auto r = run_process({GR_DEM_RUN, "--print-params"}, dir_.path());
  ASSERT_EQ(r.exit_code, 0);
  std::vector<std::string> keys;
  std::string section;
  for (const auto& raw : lines_of(r.out)) {
    const std::string l = trim(raw);
    if (!l.empty() && l[0] == '[') section = l.substr(1, l.find(']') - 1);
    std::string body = l.rfind("# ", 0) == 0 && l.find(" = ") != std::string::npos && l.find(' ', 2) == l.find(" = ")
                           ? l.substr(2)
                           : l;
    if (!body.empty() && body[0] != '#' && body[0] != '[' && body.find(" = ") != std::string::npos)
      keys.push_back(section + "." + body.substr(0, body.find(" = ")));
  }
  ASSERT_GT(keys.size(), 25u);
  for (const auto& key : keys)
    for (const char* bad : {"abc", "nan", "-1e308", "1e308"}) audit(kCase, {key + "=" + bad}, "--set " + key + "=" + bad);
  // Unknown keys and a missing '='.
  for (const std::string bad : {"system.n_particle=5", "nosuch.key=1", "n_particles=5"})
    audit(kCase, {bad}, "--set " + bad);
  EXPECT_GT(audited_, 60);
}

TEST_F(MessageAudit, MissingKeysPointAtTheirSection) {
  const auto lines = lines_of(kCase);
  int missing = 0;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (lines[k].find('=') == std::string::npos) continue;
    auto mutated = lines;
    mutated.erase(mutated.begin() + static_cast<long>(k));
    if (audit(join(mutated), {}, "line " + std::to_string(k + 1) + " removed")) ++missing;
  }
  EXPECT_GE(missing, 5);  // dimension, geometry, n_particles, Lx, mu_p, delta_n, n_out, ...
  // A whole section removed: the key's section is absent, the last line is named.
  std::string text = kCase;
  text.erase(text.find("[run]"));
  EXPECT_TRUE(audit(text, {}, "no [run]"));
}

TEST_F(MessageAudit, GeometryChecksNameTheKeyAndItsLine) {
  const std::vector<std::string> extra = {"theta_deg = 30", "tan_theta = 0.5", "shear_rate = 1", "G_over_G0 = 1"};
  for (const auto& e : extra) {
    std::string text = kCase;
    text.replace(text.find("V_wall_over_V0 = 0.1"), 20, "V_wall_over_V0 = 0.1\n" + e);
    EXPECT_TRUE(audit(text, {}, "[load] " + e));
  }
  for (const std::string e : {"packing_fraction = 0.6", "Ly = 10"}) {
    std::string text = kCase;
    text.replace(text.find("Lx = 12"), 7, "Lx = 12\n" + e);
    EXPECT_TRUE(audit(text, {}, "[system] " + e));
  }
  // Checks of keys the file leaves at their default (chute without theta_deg,
  // a 2D inclined chute, a box too small for its cells).
  std::string chute = kCase;
  chute.replace(chute.find("simple_shear"), 12, "chute");
  chute.replace(chute.find("V_wall_over_V0 = 0.1"), 20, "G_over_G0 = 1");
  EXPECT_TRUE(audit(chute, {}, "chute without theta_deg"));
  std::string inclined = kCase;
  inclined.replace(inclined.find("simple_shear"), 12, "inclined_chute");
  EXPECT_TRUE(audit(inclined, {}, "2D inclined chute"));
  std::string narrow = kCase;
  narrow.replace(narrow.find("Lx = 12"), 7, "Lx = 2");
  EXPECT_TRUE(audit(narrow, {}, "Lx = 2"));
  std::string crowded = kCase;
  crowded.replace(crowded.find("[prepare]"), 9, "[prepare]\ninsertion_packing = 0.9");
  audit(crowded, {}, "insertion_packing = 0.9");  // refused at insertion: still located
}

TEST_F(MessageAudit, SyntaxErrorsShowTheLineAndItsText) {
  const std::vector<std::pair<std::string, std::string>> junk = {
      {"n_particles 60", "n_particles 60: expected 'key = value'"},
      {"[system", "[system: malformed section header"},
      {"[]", "[]: empty section name"},
      {"= 5", "= 5: missing key before '='"},
      {"bad\x01line", "bad\\x01line: expected 'key = value'"},
  };
  for (const auto& [line, expected] : junk) {
    std::string text = kCase;
    text.replace(text.find("mu_p = 0.4"), 10, "mu_p = 0.4\n" + line);
    const int at = map_of(kCase).keys.at("contact.mu_p") + 1;
    std::ofstream(dir_ / "case.ini") << text;
    const auto r = run_process({GR_DEM_RUN, "case.ini", "-q"}, dir_.path());
    EXPECT_EQ(r.exit_code, 2) << line;
    EXPECT_EQ(r.err.rfind("dem-run: error: case.ini:" + std::to_string(at) + ": " + expected, 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\x01'), std::string::npos) << r.err;
  }
  // A key given twice names its second line.
  std::string twice = kCase;
  twice.replace(twice.find("mu_p = 0.4"), 10, "mu_p = 0.4\nmu_p = 0.5");
  std::ofstream(dir_ / "case.ini") << twice;
  const auto r = run_process({GR_DEM_RUN, "case.ini", "-q"}, dir_.path());
  const int at = map_of(kCase).keys.at("contact.mu_p") + 1;
  EXPECT_EQ(r.err.rfind("dem-run: error: case.ini:" + std::to_string(at) + ": contact.mu_p: key given twice", 0), 0u)
      << r.err;
}

}  // namespace
