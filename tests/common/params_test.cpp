// Parameter declaration and validation (common/params.cpp): typed values,
// defaults, fractions, and errors that locate the problem as FILE:LINE: key.
#include "common/params.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "common/ini_file.hpp"

namespace gr {
namespace {

std::vector<ParamSpec> specs() {
  std::vector<ParamSpec> v;
  auto add = [&](std::string section, std::string key, ParamType type, std::optional<std::string> def) {
    ParamSpec s;
    s.section = std::move(section);
    s.key = std::move(key);
    s.type = type;
    s.default_value = std::move(def);
    s.doc = "doc of " + s.key;
    v.push_back(s);
    return &v.back();
  };
  add("system", "dimension", ParamType::Integer, std::nullopt);  // required
  v.back().min = 2;
  v.back().max = 3;
  add("contact", "mu_p", ParamType::Real, "0.4");
  v.back().min = 0;
  add("contact", "restitution", ParamType::Real, "0.24");
  v.back().min = 0;
  v.back().max = 1;
  v.back().min_exclusive = true;
  add("contact", "kt_over_kn", ParamType::Real, "0.2857142857142857");
  add("contact", "damping", ParamType::Choice, "characteristic");
  v.back().choices = {"characteristic", "pair_mass"};
  add("output", "verbose", ParamType::Boolean, "false");
  add("output", "label", ParamType::Text, "");
  return v;
}

// Loads `text` (as case.ini) and applies `overrides`; returns the InputError
// message or "" on success. `check` sees the loaded set.
std::string load_error(const std::string& text, const std::vector<std::string>& overrides = {},
                       const std::function<void(const ParamSet&)>& check = nullptr) {
  try {
    ParamSet p(specs());
    p.load(parse_ini_text(text, "case.ini"));
    for (const auto& o : overrides) p.apply_override(o);
    p.require_all();
    if (check) check(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(ParamSet, TypedValuesAndDefaults) {
  const std::string err = load_error(
      "[system]\ndimension = 3\n[contact]\nmu_p = 0.1\ndamping = pair_mass\n[output]\nverbose = yes\nlabel = a b\n",
      {}, [](const ParamSet& p) {
        EXPECT_EQ(p.integer("system.dimension"), 3);
        EXPECT_EQ(p.real("contact.mu_p"), 0.1);
        EXPECT_EQ(p.real("contact.restitution"), 0.24);  // default
        EXPECT_FALSE(p.has("contact.restitution"));
        EXPECT_TRUE(p.has("contact.mu_p"));
        EXPECT_EQ(p.text("contact.damping"), "pair_mass");
        EXPECT_TRUE(p.boolean("output.verbose"));
        EXPECT_EQ(p.text("output.label"), "a b");
        EXPECT_EQ(p.origin("contact.mu_p").line, 4);
        EXPECT_EQ(p.origin("contact.mu_p").source, "case.ini");
      });
  EXPECT_EQ(err, "");
}

TEST(ParamSet, FractionsParse) {
  // "2/3" as in the paper's tables; an integral real such as 1e1 is an integer.
  EXPECT_EQ(load_error("[system]\ndimension = 6/2\n[contact]\nkt_over_kn = 2/7\nmu_p = 1e-1\n", {},
                       [](const ParamSet& p) {
                         EXPECT_EQ(p.real("contact.kt_over_kn"), 2.0 / 7.0);
                         EXPECT_EQ(p.integer("system.dimension"), 3);
                         EXPECT_EQ(p.real("contact.mu_p"), 0.1);
                       }),
            "");
  EXPECT_EQ(load_error("[system]\ndimension = 3\n[contact]\nmu_p = 2/3\n", {},
                       [](const ParamSet& p) { EXPECT_EQ(p.real("contact.mu_p"), 2.0 / 3.0); }),
            "");
  // A zero denominator or a half-fraction is not a number.
  EXPECT_TRUE(contains(load_error("[system]\ndimension = 3\n[contact]\nmu_p = 1/0\n"),
                       "case.ini:4: contact.mu_p: '1/0' is not a number"));
  EXPECT_TRUE(contains(load_error("[system]\ndimension = 3\n[contact]\nmu_p = 2/\n"), "case.ini:4: contact.mu_p:"));
}

TEST(ParamSet, UnknownKeyHasDidYouMeanHint) {
  const std::string msg = load_error("[system]\ndimension = 3\n[contact]\nmu_P = 0.4\n");
  EXPECT_TRUE(contains(msg, "case.ini:4: contact.mu_P: unknown key")) << msg;
  EXPECT_TRUE(contains(msg, "did you mean contact.mu_p?")) << msg;
  // The right key in the wrong section: the hint names the right section.
  const std::string wrong_section = load_error("[system]\ndimension = 3\n[output]\nrestitution = 0.5\n");
  EXPECT_TRUE(contains(wrong_section, "case.ini:4: output.restitution: unknown key")) << wrong_section;
  EXPECT_TRUE(contains(wrong_section, "did you mean contact.restitution?")) << wrong_section;
  // Nothing close: no hint.
  const std::string far = load_error("[system]\ndimension = 3\n[contact]\nzzzzzzzzzzzz = 1\n");
  EXPECT_TRUE(contains(far, "case.ini:4: contact.zzzzzzzzzzzz: unknown key")) << far;
  EXPECT_FALSE(contains(far, "did you mean")) << far;
}

TEST(ParamSet, TypeErrorsNameFileLineKey) {
  EXPECT_TRUE(contains(load_error("[system]\ndimension = three\n"),
                       "case.ini:2: system.dimension: 'three' is not an integer"));
  EXPECT_TRUE(contains(load_error("[system]\ndimension = 2.5\n"), "case.ini:2: system.dimension:"));
  EXPECT_TRUE(contains(load_error("[system]\ndimension = 3\n[contact]\nmu_p = 0.4x\n"),
                       "case.ini:4: contact.mu_p: '0.4x' is not a number"));
  EXPECT_TRUE(contains(load_error("[system]\ndimension = 3\n[contact]\nmu_p = nan\n"), "case.ini:4: contact.mu_p:"));
  EXPECT_TRUE(contains(load_error("[system]\ndimension = 3\n[contact]\nmu_p =\n"), "case.ini:4: contact.mu_p:"));
  const std::string choice = load_error("[system]\ndimension = 3\n[contact]\ndamping = lammps\n");
  EXPECT_TRUE(contains(choice, "case.ini:4: contact.damping: 'lammps' is not one of {characteristic, pair_mass}"))
      << choice;
  EXPECT_TRUE(contains(load_error("[system]\ndimension = 3\n[output]\nverbose = maybe\n"),
                       "case.ini:4: output.verbose:"));
}

TEST(ParamSet, OutOfRangeNamesTheRange) {
  const std::string msg = load_error("[system]\ndimension = 4\n");
  EXPECT_TRUE(contains(msg, "case.ini:2: system.dimension: 4 is out of range: expected integer in [2, 3]")) << msg;
  const std::string neg = load_error("[system]\ndimension = 3\n[contact]\nmu_p = -0.1\n");
  EXPECT_TRUE(contains(neg, "case.ini:4: contact.mu_p: -0.1 is out of range: expected real in [0, inf]")) << neg;
  // Exclusive bound: 0 is excluded, 1 included.
  const std::string open = load_error("[system]\ndimension = 3\n[contact]\nrestitution = 0\n");
  EXPECT_TRUE(contains(open, "case.ini:4: contact.restitution: 0 is out of range: expected real in (0, 1]")) << open;
  EXPECT_EQ(load_error("[system]\ndimension = 3\n[contact]\nrestitution = 1\n"), "");
}

TEST(ParamSet, MissingRequiredKey) {
  const std::string msg = load_error("[contact]\nmu_p = 0.4\n");
  // The section is absent: the file's last line (where it would go) is named.
  EXPECT_TRUE(contains(msg, "case.ini:2: system.dimension: required key is missing")) << msg;
  EXPECT_TRUE(contains(msg, "doc of dimension")) << msg;  // says what the key is
  EXPECT_TRUE(contains(msg, "in a section [system] or --set system.dimension=...")) << msg;
  // The section is there: its header's line.
  const std::string in = load_error("[contact]\nmu_p = 0.4\n\n[system]\n# nothing\n");
  EXPECT_TRUE(contains(in, "case.ini:4: system.dimension: required key is missing")) << in;
  EXPECT_TRUE(contains(in, "under [system]")) << in;
}

TEST(ParamSet, OverridesApplyAndReportSet) {
  EXPECT_EQ(load_error("[system]\ndimension = 3\n", {"contact.mu_p=0.1", "system.dimension=2"},
                       [](const ParamSet& p) {
                         EXPECT_EQ(p.real("contact.mu_p"), 0.1);
                         EXPECT_EQ(p.integer("system.dimension"), 2);
                         EXPECT_EQ(p.origin("contact.mu_p").source, "--set");
                       }),
            "");
  // An override satisfies a required key.
  EXPECT_EQ(load_error("[contact]\nmu_p = 0.4\n", {"system.dimension=3"}), "");
  EXPECT_TRUE(contains(load_error("[system]\ndimension = 3\n", {"contact.mu=0.1"}), "--set: contact.mu: unknown key"));
  EXPECT_TRUE(contains(load_error("[system]\ndimension = 3\n", {"contact.mu_p"}), "--set: contact.mu_p: expected"));
  EXPECT_TRUE(contains(load_error("[system]\ndimension = 3\n", {"contact.mu_p=-1"}),
                       "--set: contact.mu_p: -1 is out of range"));
  EXPECT_TRUE(contains(load_error("[system]\ndimension = 3\n", {"contact.damping=none"}),
                       "--set: contact.damping: 'none' is not one of"));
}

TEST(ParamSet, FailLocatesCrossKeyErrorsAtTheKey) {
  const std::string msg = load_error("[system]\ndimension = 3\n[contact]\n\nmu_p = 0.4\n", {},
                                     [](const ParamSet& p) { p.fail("contact.mu_p", "conflicts with X"); });
  EXPECT_EQ(msg, "case.ini:5: contact.mu_p: conflicts with X");
  // A key left at its default is located at its section (here absent: the
  // last line), and the message says the default is what is wrong.
  const std::string def = load_error("[system]\ndimension = 3\n", {},
                                     [](const ParamSet& p) { p.fail("contact.restitution", "bad"); });
  EXPECT_EQ(def, "case.ini:2: contact.restitution: bad (not set in the file: its default 0.24 applies; set it under "
                 "[contact] or with --set contact.restitution=...)");
}

TEST(ParamSet, DocumentedTemplateReparsesToTheDefaults) {
  // The self-documenting case file is itself a valid case (required keys are
  // commented out), listing every key with its range and doc.
  ParamSet p(specs());
  const std::string tmpl = p.documented_template();
  EXPECT_TRUE(contains(tmpl, "# dimension = ")) << tmpl;  // required: commented out
  EXPECT_TRUE(contains(tmpl, "REQUIRED"));
  EXPECT_TRUE(contains(tmpl, "real in (0, 1]"));
  EXPECT_TRUE(contains(tmpl, "doc of restitution"));
  ParamSet q(specs());
  q.load(parse_ini_text(tmpl, "template.ini"));
  EXPECT_EQ(q.real("contact.restitution"), 0.24);
  EXPECT_EQ(q.text("contact.damping"), "characteristic");
  EXPECT_THROW(q.require_all(), InputError);
  // The effective values list every key with a value.
  q.apply_override("system.dimension=2");
  const std::string eff = q.effective_text();
  EXPECT_TRUE(contains(eff, "system.dimension = 2\n")) << eff;
  EXPECT_TRUE(contains(eff, "contact.mu_p = 0.4\n")) << eff;
}

}  // namespace
}  // namespace gr
