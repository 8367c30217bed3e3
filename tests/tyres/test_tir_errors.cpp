// .tir parsing and validation errors: each names the file, the line and the key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "vsim/tyres/magic_formula.hpp"
#include "vsim/tyres/tir.hpp"
#include "vsim/tyres/tyre.hpp"

namespace {

using testing::HasSubstr;
using vsim::tyres::MagicFormulaTyre;
using vsim::tyres::parse_tir;

// A minimal valid MF 6.1 file; line numbers below refer to it.
const std::string kGood =
    "[MDI_HEADER]\n"                 // 1
    "FILE_VERSION = 3.0 $ header\n"  // 2
    "[UNITS]\n"                      // 3
    "LENGTH = 'meter'\n"             // 4
    "FORCE = 'newton'\n"             // 5
    "[MODEL]\n"                      // 6
    "FITTYP = 61\n"                  // 7
    "[DIMENSION]\n"                  // 8
    "UNLOADED_RADIUS = 0.3\n"        // 9
    "[VERTICAL]\n"                   // 10
    "FNOMIN = 4000\n"                // 11
    "[LONGITUDINAL_COEFFICIENTS]\n"  // 12
    "PCX1 = 1.6\n"                   // 13
    "PDX1 = 1.1\n"                   // 14
    "PKX1 = 20\n"                    // 15
    "[LATERAL_COEFFICIENTS]\n"       // 16
    "PCY1 = 1.3\n"                   // 17
    "PDY1 = 0.9\n"                   // 18
    "PKY1 = -15\n"                   // 19
    "PKY2 = 2\n"                     // 20
    "PKY4 = 2\n";                    // 21

std::string error_of(const std::string& text) {
  try {
    MagicFormulaTyre t(parse_tir(text, "t.tir"));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

TEST(TirErrors, GoodFileLoads) {
  EXPECT_EQ(error_of(kGood), "(no error)");
}

TEST(TirErrors, CommentsQuotesAndVendorSections) {
  const std::string text = "! a comment line\n$ another\n" +
                           replace(kGood, "PCX1 = 1.6\n", "  PCX1 = 1.6   ! trailing\n") +
                           "[GOODYEAR]\nANYTHING = 'x $ not a comment'\n[SHAPE]\n{radial width}\n"
                           " 1.0 0.0\n";
  EXPECT_EQ(error_of(text), "(no error)");
  const auto f = parse_tir(text, "t.tir");
  EXPECT_EQ(f.section("GOODYEAR")->find("anything")->text, "x $ not a comment");
}

TEST(TirErrors, MalformedLine) {
  EXPECT_THAT(error_of(replace(kGood, "PDX1 = 1.1", "PDX1 1.1")),
              HasSubstr("t.tir:14: malformed line 'PDX1 1.1' in [LONGITUDINAL_COEFFICIENTS]"));
  EXPECT_THAT(
      error_of(replace(kGood, "PDX1 = 1.1", "PDX1 =")),
      HasSubstr("t.tir:14: key 'PDX1' in [LONGITUDINAL_COEFFICIENTS]: the value is missing"));
  EXPECT_THAT(error_of(replace(kGood, "PDX1 = 1.1", "PDX1 = 1.1 2.2")),
              HasSubstr("t.tir:14: key 'PDX1' in [LONGITUDINAL_COEFFICIENTS]: expected one value"));
  EXPECT_THAT(error_of(replace(kGood, "LENGTH = 'meter'", "LENGTH = 'meter")),
              HasSubstr("t.tir:4: key 'LENGTH' in [UNITS]: unterminated quoted string"));
  EXPECT_THAT(error_of(replace(kGood, "[VERTICAL]", "[VERTICAL")),
              HasSubstr("t.tir:10: malformed section header"));
  EXPECT_THAT(error_of("FNOMIN = 3\n" + kGood),
              HasSubstr("t.tir:1: 'FNOMIN = 3' before the first"));
}

TEST(TirErrors, NotANumber) {
  EXPECT_THAT(error_of(replace(kGood, "PKX1 = 20", "PKX1 = 2O")),
              HasSubstr("t.tir:15: key 'PKX1' in [LONGITUDINAL_COEFFICIENTS]: expected a number, "
                        "found '2O'"));
  EXPECT_THAT(error_of(replace(kGood, "PKX1 = 20", "PKX1 = '20'")),
              HasSubstr("t.tir:15: key 'PKX1'"));
}

TEST(TirErrors, DuplicateKeyAndSection) {
  EXPECT_THAT(error_of(replace(kGood, "PDX1 = 1.1\n", "PDX1 = 1.1\npdx1 = 1.2\n")),
              HasSubstr("t.tir:15: key 'pdx1' in [LONGITUDINAL_COEFFICIENTS] given twice (first at "
                        "line 14)"));
  EXPECT_THAT(error_of(kGood + "[VERTICAL]\n"),
              HasSubstr("t.tir:22: section [VERTICAL] given twice (first at line 10)"));
}

TEST(TirErrors, UnknownKeyInKnownSection) {
  EXPECT_THAT(error_of(replace(kGood, "PDX1 = 1.1\n", "PDX1 = 1.1\nPDX9 = 0\n")),
              HasSubstr("t.tir:15: unknown key 'PDX9' in [LONGITUDINAL_COEFFICIENTS]: not a Magic "
                        "Formula 5.2/6.1 key"));
  EXPECT_THAT(error_of(replace(kGood, "PDX1 = 1.1\n", "PDX1 = 1.1\nPCY1 = 1\n")),
              HasSubstr("t.tir:15: unknown key 'PCY1' in [LONGITUDINAL_COEFFICIENTS]: this key "
                        "belongs in another section"));
  // Standard keys vsim does not use are accepted.
  EXPECT_EQ(error_of(replace(kGood, "PDX1 = 1.1\n", "PDX1 = 1.1\nPPX1 = 0.1\n") +
                     "[OVERTURNING_COEFFICIENTS]\nQSX1 = 0.01\n"),
            "(no error)");
}

TEST(TirErrors, MissingRequiredKey) {
  EXPECT_THAT(error_of(replace(kGood, "PKX1 = 20\n", "")),
              HasSubstr("t.tir: missing key 'PKX1' in [LONGITUDINAL_COEFFICIENTS]"));
  EXPECT_THAT(error_of(replace(kGood, "FNOMIN = 4000\n", "")),
              HasSubstr("t.tir: missing key 'FNOMIN' in [VERTICAL]"));
  EXPECT_THAT(
      error_of(replace(kGood, "PKY4 = 2\n", "")),
      HasSubstr("t.tir: missing key 'PKY4' in [LATERAL_COEFFICIENTS] (required by MF 6.1)"));
  EXPECT_THAT(error_of(replace(kGood, "FITTYP = 61\n", "")),
              HasSubstr("t.tir: missing key 'FITTYP' in [MODEL]"));
  EXPECT_THAT(error_of(replace(kGood, "PDX1 = 1.1\n", "PDX1 = 1.1\nRBX1 = 10\nRCX1 = 1\n")),
              HasSubstr("t.tir: missing key 'RBX2' in [LONGITUDINAL_COEFFICIENTS] (combined-slip"));
}

TEST(TirErrors, NonSiUnitsAreRejected) {
  EXPECT_THAT(error_of(replace(kGood, "LENGTH = 'meter'", "LENGTH = 'mm'")),
              HasSubstr("t.tir:4: key 'LENGTH' in [UNITS]: unit 'mm' is not supported; vsim reads "
                        "SI .tir files only (expected 'meter')"));
  EXPECT_THAT(error_of(replace(kGood, "FORCE = 'newton'", "FORCE = 'kN'")),
              HasSubstr("t.tir:5: key 'FORCE' in [UNITS]: unit 'kN'"));
  EXPECT_THAT(error_of(replace(kGood, "FORCE = 'newton'", "ANGLE = 'deg'")),
              HasSubstr("t.tir:5: key 'ANGLE' in [UNITS]: unit 'deg'"));
}

TEST(TirErrors, UnsupportedVersion) {
  EXPECT_THAT(error_of(replace(kGood, "FITTYP = 61", "FITTYP = 62")),
              HasSubstr("t.tir:7: key 'FITTYP' in [MODEL]: Magic Formula version 62 is not "
                        "supported; expected 52 (MF 5.2) or 61 (MF 6.1)"));
  EXPECT_THAT(error_of(replace(kGood, "FILE_VERSION = 3.0", "FILE_VERSION = 1.0")),
              HasSubstr("t.tir:2: key 'FILE_VERSION' in [MDI_HEADER]"));
}

TEST(TirErrors, NonPhysicalValues) {
  EXPECT_THAT(error_of(replace(kGood, "FNOMIN = 4000", "FNOMIN = -4000")),
              HasSubstr("t.tir:11: key 'FNOMIN' in [VERTICAL]: expected a positive value"));
  EXPECT_THAT(error_of(replace(kGood, "UNLOADED_RADIUS = 0.3", "UNLOADED_RADIUS = 0")),
              HasSubstr("t.tir:9: key 'UNLOADED_RADIUS' in [DIMENSION]: expected a positive"));
  EXPECT_THAT(
      error_of(replace(kGood, "PKY2 = 2", "PKY2 = 0")),
      HasSubstr(
          "t.tir:20: key 'PKY2' in [LATERAL_COEFFICIENTS]: expected a non-zero value, found 0"));
  EXPECT_THAT(error_of(replace(kGood, "FNOMIN = 4000", "FNOMIN = -4000")),
              HasSubstr("found -4000"));
}

TEST(TirErrors, MissingFile) {
  try {
    vsim::tyres::make_tyre("/nonexistent/x.tir");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/x.tir"));
  }
  EXPECT_THROW(vsim::tyres::read_tir("/nonexistent/x.tir"), std::runtime_error);
}

}  // namespace
