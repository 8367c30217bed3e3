// lti/polynomial.hpp: roots against a polynomial built from known roots.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>

#include "vsim/lti/polynomial.hpp"

using vsim::lti::Polynomial;

TEST(PolynomialRoots, AreTheRootsThePolynomialWasBuiltFrom) {
  // (s + 1)(s + 2)(s^2 + 2 s + 5) = s^4 + 5 s^3 + 13 s^2 + 19 s + 10, with a leading zero.
  const Polynomial p = {0.0, 1.0, 5.0, 13.0, 19.0, 10.0};
  const Eigen::VectorXcd r = vsim::lti::poly_roots(p);
  ASSERT_EQ(r.size(), 4);
  const std::complex<double> expected[] = {{-1, 0}, {-2, 0}, {-1, 2}, {-1, -2}};
  for (const auto& z : expected) {
    double nearest = 1e300;
    for (const auto& x : r) nearest = std::min(nearest, std::abs(x - z));
    EXPECT_LT(nearest, 1e-12) << z;
  }
  EXPECT_EQ(vsim::lti::poly_roots({0.0, 3.0}).size(), 0);  // a constant has none
}
