// The INI reader (common/ini_file.cpp): sections, comments, line numbers and
// the errors that must name FILE:LINE.
#include "common/ini_file.hpp"

#include <gtest/gtest.h>

#include <string>

#include "common/errors.hpp"

namespace gr {
namespace {

// Returns the InputError message of parsing `text`, or "" if it parsed.
std::string parse_error(const std::string& text, const std::string& source = "case.ini") {
  try {
    parse_ini_text(text, source);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(IniFile, SectionsKeysValuesAndLines) {
  const std::string text =
      "top = 1\n"              // line 1: before any header, section ""
      "[System]\n"             // line 2: section names are lower-cased
      "  dimension = 3  \n"    // line 3: surrounding blanks trimmed
      "\n"                     // line 4
      "[contact]\n"            // line 5
      "mu_p=0.4\n"             // line 6: no blanks around '='
      "Kappa = 1e4\n";         // line 7: keys keep their case
  const IniDocument doc = parse_ini_text(text, "case.ini");
  EXPECT_EQ(doc.source, "case.ini");
  EXPECT_EQ(doc.text, text);  // stored verbatim for the outputs
  ASSERT_EQ(doc.entries.size(), 4u);
  EXPECT_EQ(doc.entries[0].section, "");
  EXPECT_EQ(doc.entries[0].key, "top");
  EXPECT_EQ(doc.entries[0].line, 1);
  EXPECT_EQ(doc.entries[1].section, "system");
  EXPECT_EQ(doc.entries[1].key, "dimension");
  EXPECT_EQ(doc.entries[1].value, "3");
  EXPECT_EQ(doc.entries[1].line, 3);
  EXPECT_EQ(doc.entries[2].section, "contact");
  EXPECT_EQ(doc.entries[2].value, "0.4");
  EXPECT_EQ(doc.entries[2].line, 6);
  EXPECT_EQ(doc.entries[3].key, "Kappa");
  EXPECT_EQ(doc.entries[3].line, 7);
}

TEST(IniFile, CommentsAreRemoved) {
  const IniDocument doc = parse_ini_text(
      "# whole-line comment\n"
      "; another one\n"
      "   # indented comment\n"
      "[run] # after a header\n"
      "delta_n = 200 # inline after blank\n"
      "n_out = 50\t; inline after tab\n"
      "label = a#b;c\n"  // '#' and ';' not preceded by blank are part of the value
      "crlf = 7\r\n",
      "c.ini");
  ASSERT_EQ(doc.entries.size(), 4u);
  EXPECT_EQ(doc.entries[0].section, "run");
  EXPECT_EQ(doc.entries[0].value, "200");
  EXPECT_EQ(doc.entries[0].line, 5);
  EXPECT_EQ(doc.entries[1].value, "50");
  EXPECT_EQ(doc.entries[2].value, "a#b;c");
  EXPECT_EQ(doc.entries[3].value, "7");
  EXPECT_EQ(doc.entries[3].line, 8);
}

TEST(IniFile, DuplicateKeyIsAnErrorWithItsLine) {
  const std::string msg = parse_error(
      "[contact]\n"
      "mu_p = 0.4\n"
      "[run]\n"
      "delta_n = 1\n"
      "[Contact]\n"   // same section, other spelling
      "mu_p = 0.1\n",  // line 6
      "dup.ini");
  EXPECT_NE(msg.find("dup.ini:6: contact.mu_p:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("twice"), std::string::npos) << msg;
}

TEST(IniFile, SameKeyInDifferentSectionsIsFine) {
  const IniDocument doc = parse_ini_text("[a]\nk = 1\n[b]\nk = 2\n", "x.ini");
  ASSERT_EQ(doc.entries.size(), 2u);
  EXPECT_EQ(doc.entries[0].section + doc.entries[0].value, "a1");
  EXPECT_EQ(doc.entries[1].section + doc.entries[1].value, "b2");
}

TEST(IniFile, SyntaxErrorsNameFileAndLine) {
  EXPECT_NE(parse_error("[a]\nthis line has no equals\n").find("case.ini:2: "), std::string::npos);
  EXPECT_NE(parse_error("\n\n[unclosed\n").find("case.ini:3: "), std::string::npos);
  EXPECT_NE(parse_error("[a] junk\n").find("case.ini:1: "), std::string::npos);
  EXPECT_NE(parse_error("[ ]\n").find("case.ini:1: "), std::string::npos);
  EXPECT_NE(parse_error("[a]\n = 3\n").find("case.ini:2: "), std::string::npos);
}

TEST(IniFile, MissingFileIsAnInputErrorNamingThePath) {
  try {
    read_ini_file("/nonexistent/dir/case.ini");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/case.ini"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gr
