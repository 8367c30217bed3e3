// preload="auto": the preloads that make the nominal geometry a static equilibrium.
#include <gtest/gtest.h>

#include "vsim/core/linearise.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim {
namespace {

// A quarter car under gravity whose strut and tyre preloads are chosen automatically. Statics
// by hand: the strut carries the sprung weight ms g, the tyre the whole weight (ms + mu) g
// (the thesis's full car does the same with sf_i and tyf_i, spec models.md M6).
const char* kGravityQuarterCar = R"(<robot name="qc_gravity">
  <link name="world"/>
  <link name="sprung"><inertial><mass value="250"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="unsprung"><inertial><mass value="35"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="zs" type="prismatic"><parent link="world"/><child link="sprung"/><origin xyz="0 0 0.6"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="zu" type="prismatic"><parent link="world"/><child link="unsprung"/><origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <vsim:gravity xyz="0 0 -9.81"/>
  <vsim:point name="top" link="sprung" xyz="0 0 0"/>
  <vsim:point name="bottom" link="unsprung" xyz="0 0 0"/>
  <vsim:point name="contact" link="unsprung" xyz="0 0 -0.3"/>
  <vsim:strut name="strut" point1="bottom" point2="top" stiffness="12e3" damping="4e3" preload="auto"/>
  <vsim:spring name="tyre" point="contact" stiffness="150e3" preload="auto"/>
</robot>)";

TEST(PreloadToNominal, QuarterCarUnderGravityCarriesItsWeight) {
  const auto v = vehicles::load_vehicle_from_string(kGravityQuarterCar, "qc.urdf");
  ASSERT_EQ(v.auto_preloads.size(), 2u);
  EXPECT_NEAR(v.auto_preloads[0], 250 * 9.81, 1e-9);
  EXPECT_NEAR(v.auto_preloads[1], 285 * 9.81, 1e-9);
  // And the nominal configuration is then at rest.
  const auto& m = *v.model;
  const auto op = core::nominal_point(m, Eigen::VectorXd::Zero(0));
  EXPECT_LT(core::rate_norm(m, op), 1e-10);
}

TEST(PreloadToNominal, ImpossibleChoiceIsAnError) {
  // Only the strut gets an automatic preload: nothing can hold the unsprung mass's weight.
  std::string xml = kGravityQuarterCar;
  xml.replace(xml.find("stiffness=\"150e3\" preload=\"auto\""), 32, "stiffness=\"150e3\"");
  try {
    vehicles::load_vehicle_from_string(xml, "qc.urdf");
    FAIL() << "expected an error";
  } catch (const vehicles::LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("qc.urdf:11: preload to nominal"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace vsim
