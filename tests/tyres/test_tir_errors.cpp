// .tir parsing and validation errors: each names the file, the line and the key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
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
                        "Formula 5.2/6.1/6.2 key"));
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
              HasSubstr("t.tir:12: missing key 'PKX1' in [LONGITUDINAL_COEFFICIENTS]"));
  EXPECT_THAT(error_of(replace(kGood, "FNOMIN = 4000\n", "")),
              HasSubstr("t.tir:10: missing key 'FNOMIN' in [VERTICAL]"));
  EXPECT_THAT(
      error_of(replace(kGood, "PKY4 = 2\n", "")),
      HasSubstr("t.tir:16: missing key 'PKY4' in [LATERAL_COEFFICIENTS] (required by MF 6.1)"));
  EXPECT_THAT(error_of(replace(kGood, "FITTYP = 61\n", "")),
              HasSubstr("t.tir:6: missing key 'FITTYP' in [MODEL]"));
  EXPECT_THAT(
      error_of(replace(kGood, "PDX1 = 1.1\n", "PDX1 = 1.1\nRBX1 = 10\nRCX1 = 1\n")),
      HasSubstr("t.tir:12: missing key 'RBX2' in [LONGITUDINAL_COEFFICIENTS] (combined-slip"));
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
  EXPECT_THAT(error_of(replace(kGood, "FITTYP = 61", "FITTYP = 3")),
              HasSubstr("t.tir:7: key 'FITTYP' in [MODEL]: Magic Formula version 3 is not "
                        "supported; expected 5, 6, 21 or 52 (MF 5.2 / PAC2002), 61 (MF 6.1) or 62 "
                        "(MF 6.2)"));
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

// All of a file's problems in one run, one "file:line: ..." line each, in file order.
TEST(TirErrors, AllProblemsAtOnce) {
  std::string text = replace(kGood, "LENGTH = 'meter'", "LENGTH = 'mm'");
  text = replace(text, "PDX1 = 1.1\n", "PDX1 = 1.1\nPDX9 = 0\nPKX2 x\n");
  text = replace(text, "PKY2 = 2\n", "PKY2 = two\n");
  text = replace(text, "FNOMIN = 4000\n", "");
  const std::string e = error_of(text);
  EXPECT_THAT(e, HasSubstr("t.tir:4: key 'LENGTH' in [UNITS]: unit 'mm'"));
  EXPECT_THAT(e, HasSubstr("t.tir:14: unknown key 'PDX9'"));
  EXPECT_THAT(e, HasSubstr("t.tir:15: malformed line 'PKX2 x'"));
  EXPECT_THAT(e, HasSubstr("t.tir:21: key 'PKY2' in [LATERAL_COEFFICIENTS]: expected a number"));
  EXPECT_THAT(e, HasSubstr("t.tir:10: missing key 'FNOMIN' in [VERTICAL]"));
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 4) << e;  // five lines
}

// FITTYP codes of real files: 5, 6, 21, 52 are MF 5.2 / PAC2002; 61 and 62 MF 6.1 and 6.2.
TEST(TirErrors, FittypCodes) {
  const std::string mf52 = replace(kGood, "PKY4 = 2\n", "PHY3 = 0.01\n");
  for (const char* code : {"5", "6", "21", "52"}) {
    const MagicFormulaTyre t(
        parse_tir(replace(mf52, "FITTYP = 61", std::string("FITTYP = ") + code), "t.tir"));
    EXPECT_EQ(t.type(), "mf52") << code;
  }
  EXPECT_EQ(
      MagicFormulaTyre(parse_tir(replace(kGood, "FITTYP = 61", "FITTYP = 62"), "t.tir")).type(),
      "mf62");
  // No FITTYP: a file with MF 5.2 / PAC2002 keys is read as MF 5.2, with a warning.
  const MagicFormulaTyre pac(parse_tir(replace(mf52, "FITTYP = 61\n", ""), "t.tir"));
  EXPECT_EQ(pac.type(), "mf52");
  ASSERT_FALSE(pac.warnings().empty());
  EXPECT_THAT(pac.warnings()[0], HasSubstr("no FITTYP"));
}

// Keys MF-Tyre, MF-Swift and PAC2002 files carry for models vsim does not have are accepted and
// listed once in one warning; table sections too; the deflection-load curve gives the vertical
// stiffness.
TEST(TirErrors, UnmodelledKeysAndTablesAreAcceptedWithOneWarning) {
  std::string text =
      replace(kGood, "FITTYP = 61\n", "FITTYP = 61\nCONTACT_MODEL = 'DEFAULT'\nMFSAFE1 = -7128\n");
  text = replace(text, "[UNITS]\n", "[UNITS]\nPRESSURE = 'pascal'\n");
  text = replace(text, "FNOMIN = 4000\n", "FNOMIN = 4000\nQ_FZ3 = 0\nDYNAMIC_STIFFNESS = 0\n");
  text +=
      "[DEFLECTION_LOAD_CURVE]\n{pen fz}\n0 0\n0.01 2000\n0.02 4500\n0.03 7500\n"
      "[BOTTOMING_CURVE]\n{pen fz}\n0.0 0.0\n0.1 0.0\n0.3 500000\n"
      "[TURNSLIP_COEFFICIENTS]\nPDXP1 = 0.4\n";
  const MagicFormulaTyre t(parse_tir(text, "t.tir"));
  ASSERT_EQ(t.warnings().size(), 1u);
  const std::string w = t.warnings()[0];
  for (const char* k :
       {"CONTACT_MODEL", "MFSAFE1", "Q_FZ3", "DYNAMIC_STIFFNESS", "[BOTTOMING_CURVE]", "PDXP1"})
    EXPECT_THAT(w, HasSubstr(k));
  EXPECT_THAT(w, HasSubstr("t.tir: warning: accepted, not modelled by vsim:"));
  // The slope of the curve between the rows around FNOMIN: (4500 - 2000) / 0.01.
  EXPECT_NEAR(t.vertical_stiffness(), 250000.0, 1e-6);
  // A malformed table row is an error at its line.
  EXPECT_THAT(error_of(kGood + "[DEFLECTION_LOAD_CURVE]\n{pen fz}\n0 0\n0.01 x\n"),
              HasSubstr("t.tir:25: malformed row '0.01 x' in the table [DEFLECTION_LOAD_CURVE]"));
}

TEST(TirErrors, OptionsAreChecked) {
  const auto err = [](vsim::tyres::TyreOptions o) {
    try {
      MagicFormulaTyre t(parse_tir(kGood, "t.tir"), o);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  vsim::tyres::TyreOptions o;
  o.turn_slip = true;
  EXPECT_THAT(err(o), HasSubstr("t.tir: turn slip is not modelled by vsim"));
  o = {};
  o.limits = "maybe";
  EXPECT_THAT(err(o), HasSubstr("option limits: expected 'clip', 'warn' or 'off'"));
  o = {};
  o.equations = "pac";
  EXPECT_THAT(err(o), HasSubstr("option equations: expected 'mf-tyre' or 'book'"));
  o = {};
  o.pressure = 200000;  // kGood has no NOMPRES
  EXPECT_THAT(err(o), HasSubstr("option pressure: the file has no NOMPRES"));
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
