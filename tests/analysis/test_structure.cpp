// U2 computed numerically (analysis.md §5.2) against the thesis's closed forms: Table 5.1 row 1
// (quarter car) and eq. 6.7 (half car), both derived by hand in the thesis from the linear
// equations (App. C, D), and the transformed plants U2 P22 of Table 5.1 and eq. 6.8.
#include <gtest/gtest.h>

#include <complex>

#include "design_models.hpp"
#include "vsim/lti/algebra.hpp"
#include "vsim/lti/realise.hpp"
#include "vsim/lti/response.hpp"
#include "vsim/analysis/design.hpp"
#include "vsim/analysis/passivity.hpp"

namespace vsim::analysis {
namespace {

using namespace vsim::lti;

using cd = std::complex<double>;

TEST(Structure, QuarterCarTable51Row1) {
  const double ms = 250, ks = 12e3, cs = 4e3, wn = 100, delta = 0.7071;
  const auto L = test::linear_vehicle("quarter_car", "", {"zr", "u"}, {"zs_ddot", "D"});
  const StateSpace T31 = channels(L, {"zs_ddot", "D"}, {"zr"});
  const Structure s = controller_structure(T31, {0}, -1);
  ASSERT_EQ(s.U2.num_outputs(), 1);
  ASSERT_EQ(s.U2.num_inputs(), 2);
  EXPECT_TRUE(s.coprime_identity);
  EXPECT_EQ(s.U2.num_states(), 1);
  EXPECT_EQ(s.zeros_at_origin, 2);
  const StateSpace P22 = channels(L, {"zs_ddot", "D"}, {"u"});
  for (double w : log_grid(1e-2, 1e4, 60)) {
    const cd jw(0, w);
    const Eigen::MatrixXcd U = frequency_response(s.U2, w);
    EXPECT_NEAR(std::abs(U(0, 0) - ms / (cs * jw + ks)), 0.0, 1e-7 * std::abs(ms / (cs * jw + ks)))
        << w;
    EXPECT_NEAR(std::abs(U(0, 1) - 1.0), 0.0, 1e-9) << w;
    // U2 P22 = ks gamma / (cs s + ks) (Table 5.1).
    const cd gamma = wn * wn / (jw * jw + 2 * delta * wn * jw + wn * wn);
    const cd expected = ks * gamma / (cs * jw + ks);
    const cd got = (U * frequency_response(P22, w))(0, 0);
    EXPECT_NEAR(std::abs(got - expected), 0.0, 1e-6 * std::abs(expected)) << w;
    // U2 annihilates the road transmission.
    const Eigen::MatrixXcd R = U * frequency_response(T31, w);
    EXPECT_LT(R.norm(), 1e-7 * U.norm() * frequency_response(T31, w).norm()) << w;
  }
}

TEST(Structure, HalfCarEq67) {
  const double ms = 1600, Ipsi = 1000, k1 = 40e3, k2 = 40e3, c1 = 10e3, c2 = 10e3, l1 = 1.15,
               l2 = 1.35;
  const std::vector<std::string> y = {"zs_ddot", "zpsi_ddot", "D1", "D2"};
  const auto L = test::linear_vehicle("half_car", "", {"zr1", "zr2", "u1", "u2"}, y);
  const StateSpace T31 = channels(L, y, {"zr1", "zr2"});
  const Structure s = controller_structure(T31, {0, 1}, -1);
  ASSERT_EQ(s.U2.num_outputs(), 2);
  ASSERT_EQ(s.U2.num_inputs(), 4);
  EXPECT_EQ(s.U2.num_states(), 2);
  const StateSpace P22 = channels(L, y, {"u1", "u2"});
  const double wn = 100, delta = 0.7071;
  for (double w : log_grid(1e-2, 1e4, 60)) {
    const cd jw(0, w);
    const cd d1 = (c1 * jw + k1) * (l1 + l2), d2 = (c2 * jw + k2) * (l1 + l2);
    Eigen::MatrixXcd expected(2, 4);
    expected << ms * l2 / d1, Ipsi / d1, 1, 0, ms * l1 / d2, -Ipsi / d2, 0, 1;
    const Eigen::MatrixXcd U = frequency_response(s.U2, w);
    EXPECT_LT((U - expected).norm(), 1e-7 * expected.norm()) << w;
    // (6.8): U2 P22 = gamma diag(k1/(c1 s + k1), k2/(c2 s + k2)).
    const cd gamma = wn * wn / (jw * jw + 2 * delta * wn * jw + wn * wn);
    Eigen::MatrixXcd plant = Eigen::MatrixXcd::Zero(2, 2);
    plant(0, 0) = gamma * k1 / (c1 * jw + k1);
    plant(1, 1) = gamma * k2 / (c2 * jw + k2);
    EXPECT_LT((U * frequency_response(P22, w) - plant).norm(), 1e-6 * plant.norm()) << w;
  }
}

TEST(Structure, QuarterCarThreeMeasurementsEq512) {
  // y = [zs'', D, zu''] with M = zu'' (zs'' has the higher relative degree from zr, so
  // N M^-1 is proper only this way): U2 = [I, -L] is (5.12) itself.
  const double ms = 250, ks = 12e3, cs = 4e3;
  const auto L = test::linear_vehicle("quarter_car", "", {"zr"}, {"zs_ddot", "D", "zu_ddot"});
  const StateSpace T31 = channels(L, {"zs_ddot", "D", "zu_ddot"}, {"zr"});
  const Structure s = controller_structure(T31, {2}, -1);
  ASSERT_EQ(s.U2.num_outputs(), 2);
  for (double w : log_grid(1e-1, 1e3, 30)) {
    const cd jw(0, w);
    const cd P = ms * jw * jw + cs * jw + ks;
    Eigen::MatrixXcd thesis(2, 3);
    thesis << 1.0, 0.0, -(cs * jw + ks) / P, 0.0, 1.0, ms / P;
    const Eigen::MatrixXcd U = frequency_response(s.U2, w);
    EXPECT_LT((U - thesis).norm(), 1e-7 * thesis.norm()) << w;
  }
}

}  // namespace
}  // namespace vsim::analysis
