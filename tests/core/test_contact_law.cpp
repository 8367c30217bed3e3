// core::ContactLaw (contact_law.hpp): the one vertical contact law of PointSpring and the
// tyres, against its closed form, its slopes against central differences and its energy
// against the integral of the spring force.
#include <gtest/gtest.h>

#include <cmath>

#include "vsim/core/contact_law.hpp"

using vsim::core::ContactLaw;

namespace {

const ContactLaw kLinear{2.0e5, 3.0e3, 4.0e3, false};
const ContactLaw kLiftOff{2.0e5, 3.0e3, 4.0e3, true};

}  // namespace

TEST(ContactLaw, WithoutLiftOffIsTheLinearSpringDamperAndMayPull) {
  for (double d : {-0.05, -0.02, 0.0, 0.01})
    for (double rate : {-2.0, 0.0, 1.5})
      EXPECT_DOUBLE_EQ(kLinear.force(d, rate), 4.0e3 + 2.0e5 * d + 3.0e3 * rate);
  EXPECT_LT(kLinear.force(-0.05, 0.0), 0.0);
}

TEST(ContactLaw, WithLiftOffGivesNoForceOffTheRoadNotEvenFromTheDamper) {
  // Fs = 4e3 + 2e5 d <= 0 for d <= -0.02: off the road, whatever the rate.
  EXPECT_EQ(kLiftOff.force(-0.02, 0.0), 0.0);
  EXPECT_EQ(kLiftOff.force(-0.03, 10.0), 0.0);  // the damper alone would push 3e4 - 2e3 > 0
  // On the road the total force is clamped at zero: never a pull.
  EXPECT_EQ(kLiftOff.force(-0.01, -1.0), 0.0);  // 2e3 - 3e3 < 0
  EXPECT_DOUBLE_EQ(kLiftOff.force(-0.01, 0.5), 2.0e3 + 1.5e3);
  EXPECT_DOUBLE_EQ(kLiftOff.force(0.01, 0.0), kLinear.force(0.01, 0.0));
}

TEST(ContactLaw, SlopesAreTheCentralDifferencesOfTheForce) {
  const double h = 1e-7;
  for (const ContactLaw& law : {kLinear, kLiftOff})
    for (double d : {-0.03, -0.015, -0.005, 0.0, 0.02})
      for (double rate : {-0.9, 0.0, 0.7}) {  // no kink of the clamp at these (d, rate)
        const auto [k, c] = law.slopes(d, rate);
        const double dk = (law.force(d + h, rate) - law.force(d - h, rate)) / (2 * h);
        const double dc = (law.force(d, rate + h) - law.force(d, rate - h)) / (2 * h);
        EXPECT_NEAR(k, dk, 1e-6 * law.stiffness) << d << " " << rate;
        EXPECT_NEAR(c, dc, 1e-6 * law.damping) << d << " " << rate;
      }
}

TEST(ContactLaw, EnergyIsTheIntegralOfTheSpringForce) {
  // U(b) - U(a) = integral of Fs(d) dd (rate 0), by Simpson's rule (exact for the quadratic),
  // across the lift-off point too.
  for (const ContactLaw& law : {kLinear, kLiftOff, ContactLaw{0.0, 0.0, 500.0, false}}) {
    auto integral = [&](double a, double b) {
      const int n = 2000;  // even; the lift-off kink (d = -0.02) ends a panel for [-0.04, 0.04]
      const double h = (b - a) / n;
      double sum = law.force(a, 0.0) + law.force(b, 0.0);
      for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * law.force(a + i * h, 0.0);
      return sum * h / 3.0;
    };
    for (auto [a, b] : {std::pair{-0.04, 0.04}, std::pair{-0.01, 0.02}, std::pair{-0.05, -0.03}})
      EXPECT_NEAR(law.potential_energy(b) - law.potential_energy(a), integral(a, b),
                  1e-9 * (1.0 + std::fabs(integral(a, b))))
          << a << " " << b;
  }
  EXPECT_EQ(kLiftOff.potential_energy(-0.03), 0.0);
  EXPECT_DOUBLE_EQ(kLinear.potential_energy(-0.03), 0.5 * 2.0e3 * 2.0e3 / 2.0e5);
}
