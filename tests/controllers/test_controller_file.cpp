// Controller files: what the reader accepts, and the errors it gives (file, line, key, sizes).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "vsim/controllers/blocks.hpp"
#include "vsim/controllers/controller_file.hpp"
#include "vsim/core/linearise.hpp"
#include "vsim/vehicles/vehicle.hpp"

using namespace vsim;
using ::testing::HasSubstr;

namespace {

std::string error_of(const std::string& text, const controllers::ParameterLookup& lookup = {}) {
  try {
    controllers::load_controller_from_string(text, "c.yaml", ".", lookup);
  } catch (const controllers::ControllerError& e) {
    return e.what();
  }
  return "no error";
}

const char* kHead = "vsim_controller: 1\nname: t\ninputs: [a, b]\noutputs: [u]\n";

}  // namespace

TEST(ControllerFile, ReadsParametersExpressionsAndModelParameters) {
  const auto spec = controllers::load_controller_from_string(
      std::string(kHead) +
          "parameters:\n  g: 2\n  h: \"${g*ks}\"\ncontroller: {gain: [[\"${h}\", \"${-g}\"]]}\n",
      "c.yaml", ".",
      [](const std::string& n) { return n == "ks" ? std::optional<double>(10.0) : std::nullopt; });
  const auto* ss = spec.controller->linear();
  ASSERT_NE(ss, nullptr);
  EXPECT_DOUBLE_EQ(ss->D(0, 0), 20.0);
  EXPECT_DOUBLE_EQ(ss->D(0, 1), -2.0);
  EXPECT_EQ(spec.inputs, (std::vector<std::string>{"a", "b"}));
}

TEST(ControllerFile, UnknownKeyNamesLineAndChoices) {
  const std::string e = error_of(std::string(kHead) + "controler: {gain: [[1, 2]]}\n");
  EXPECT_THAT(e, HasSubstr("c.yaml:5:"));
  EXPECT_THAT(e, HasSubstr("'controler'"));
  EXPECT_THAT(e, HasSubstr("expected one of"));
}

TEST(ControllerFile, MissingRequiredKey) {
  EXPECT_THAT(error_of("vsim_controller: 1\nname: t\ninputs: [a]\ncontroller: {gain: 1}\n"),
              HasSubstr("missing required key 'outputs'"));
}

TEST(ControllerFile, WrongVersion) {
  EXPECT_THAT(
      error_of("vsim_controller: 2\nname: t\ninputs: [a]\noutputs: [u]\ncontroller: {gain: 1}\n"),
      HasSubstr("c.yaml:1: key 'vsim_controller': format version 2 is not supported"));
}

TEST(ControllerFile, SizeMismatchWithSignals) {
  const std::string e = error_of(std::string(kHead) + "controller: {gain: [[1, 2, 3]]}\n");
  EXPECT_THAT(e, HasSubstr("c.yaml:5:"));
  EXPECT_THAT(e, HasSubstr("3 inputs and 1 outputs; the file lists 2 inputs and 1 outputs"));
}

TEST(ControllerFile, SeriesSizeMismatchNamesBlocks) {
  const std::string e = error_of(std::string(kHead) +
                                 "blocks:\n  A: {gain: [[1, 2]]}\n  B: {gain: [[1, 2]]}\n"
                                 "controller: {series: [A, B]}\n");
  EXPECT_THAT(e, HasSubstr("'B'"));
  EXPECT_THAT(e, HasSubstr("1 outputs"));
}

TEST(ControllerFile, ImproperTransferFunctionNamesEntry) {
  const std::string e = error_of(std::string(kHead) +
                                 "controller:\n  tf:\n    - [{num: [1, 0, 0], den: [1, 1]}, 1]\n");
  EXPECT_THAT(e, HasSubstr("c.yaml:7:"));
  EXPECT_THAT(e, HasSubstr("row 1 entry 1"));
  EXPECT_THAT(e, HasSubstr("improper"));
}

TEST(ControllerFile, RaggedTfRows) {
  const std::string e =
      error_of(std::string(kHead) + "controller:\n  tf:\n    - [1, 2]\n    - [1]\n");
  EXPECT_THAT(e, HasSubstr("row 2"));
  EXPECT_THAT(e, HasSubstr("row 1 has 2"));
}

TEST(ControllerFile, StateSpaceSizes) {
  const std::string e = error_of(std::string(kHead) +
                                 "controller: {ss: {A: [[1, 0], [0, 1]], B: [[1, 0]], "
                                 "C: [[1, 0]], D: [[0, 0]]}}\n");
  EXPECT_THAT(e, HasSubstr("B"));
  EXPECT_THAT(e, HasSubstr("must have 2 rows (as A), is 1x2"));
}

TEST(ControllerFile, UnknownBlockAndCycle) {
  EXPECT_THAT(error_of(std::string(kHead) + "blocks:\n  A: {gain: [[1, 2]]}\ncontroller: K\n"),
              HasSubstr("no block named 'K'; blocks: A"));
  EXPECT_THAT(error_of(std::string(kHead) + "blocks:\n  A: {series: [B]}\n  B: {series: [A]}\n"
                                            "controller: A\n"),
              HasSubstr("cycle"));
}

TEST(ControllerFile, BadExpressionNamesTheText) {
  const std::string e = error_of(std::string(kHead) + "controller: {gain: [[\"${nope}\", 1]]}\n");
  EXPECT_THAT(e, HasSubstr("c.yaml:5:"));
  EXPECT_THAT(e, HasSubstr("${nope}"));
}

TEST(ControllerFile, UnpairedComplexZero) {
  const std::string e = error_of(
      "vsim_controller: 1\nname: t\ninputs: [a]\noutputs: [u]\n"
      "controller: {zpk: {zeros: [[-1, 2]], poles: [-1, -2], gain: 1}}\n");
  EXPECT_THAT(e, HasSubstr("c.yaml:5:"));
  EXPECT_THAT(e, HasSubstr("conjugate"));
}

TEST(ControllerFile, UnknownRegisteredControllerListsRegistry) {
  EXPECT_THAT(error_of("vsim_controller: 1\nname: t\ninputs: [a]\noutputs: [u]\n"
                       "controller: {registered: {name: nothing_here}}\n"),
              HasSubstr("no registered controller 'nothing_here'"));
}

TEST(ControllerRegistry, CreatesRegisteredControllers) {
  auto& r = controllers::ControllerRegistry::instance();
  r.add("test_gain", [](const controllers::ControllerParameters& p) {
    vsim::lti::StateSpace s;
    s.A.resize(0, 0);
    s.B.resize(0, 1);
    s.C.resize(1, 0);
    s.D = Eigen::MatrixXd::Constant(1, 1, p.at("k"));
    return std::make_unique<controllers::LtiController>(s);
  });
  EXPECT_THROW(r.add("test_gain", {}), controllers::ControllerError);
  const auto spec = controllers::load_controller_from_string(
      "vsim_controller: 1\nname: t\ninputs: [a]\noutputs: [u]\n"
      "controller: {registered: {name: test_gain, parameters: {k: 3.5}}}\n",
      "c.yaml", ".");
  EXPECT_DOUBLE_EQ(spec.controller->linear()->D(0, 0), 3.5);
}

TEST(LoopController, UnknownSignalsListTheModels) {
  const auto v =
      vehicles::load_vehicle(std::string(VSIM_SOURCE_DIR) + "/vehicles/models/quarter_car.urdf");
  auto spec = controllers::load_controller_from_string(
      "vsim_controller: 1\nname: t\ninputs: [zs_dd]\noutputs: [u]\ncontroller: {gain: 1}\n",
      "c.yaml", ".");
  try {
    controllers::LoopController l(*v.model, spec);
    FAIL();
  } catch (const controllers::ControllerError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("c.yaml:3: key 'inputs': model 'quarter_car' has no output 'zs_dd'"));
    EXPECT_THAT(e.what(), HasSubstr("zs_ddot"));
  }
}

TEST(LoopController, MeasuringTheCommandedInputIsAnAlgebraicLoop) {
  // The tyre force Fr = kt (zr - zu) reads the road input directly: commanding zr from Fr is
  // an algebraic loop.
  const auto v =
      vehicles::load_vehicle(std::string(VSIM_SOURCE_DIR) + "/vehicles/models/quarter_car.urdf");
  const std::string text =
      "vsim_controller: 1\nname: t\ninputs: [Fr]\noutputs: [zr]\ncontroller: {gain: 1}\n";
  auto spec = controllers::load_controller_from_string(text, "c.yaml", ".");
  controllers::LoopController l(*v.model, spec);
  core::MultibodyDae dae(*v.model);
  EXPECT_THROW(dae.set_feedback(&l), core::Error);
}

TEST(ThesisFiles, AllLoadOnTheirModels) {
  // Every shipped controller file reads, names an existing model, and binds to its signals.
  const std::filesystem::path dir = std::filesystem::path(VSIM_SOURCE_DIR) / "controllers/thesis";
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(dir)) {
    if (f.path().extension() != ".yaml") continue;
    const std::string model = controllers::controller_model(f.path());
    ASSERT_FALSE(model.empty()) << f.path();
    const auto v = vehicles::load_vehicle(std::string(VSIM_SOURCE_DIR) + "/vehicles/models/" +
                                          model + ".urdf");
    const auto spec = controllers::load_controller(
        f.path(),
        [&](const std::string& name) {
          const auto* p = v.find_parameter(name);
          return p ? std::optional<double>(p->value) : std::nullopt;
        },
        controllers::nominal_linearisation(*v.model));
    controllers::LoopController loop(*v.model, spec);
    core::MultibodyDae dae(*v.model);
    EXPECT_NO_THROW(dae.set_feedback(&loop)) << f.path();
    ++n;
  }
  EXPECT_EQ(n, 7);
}
