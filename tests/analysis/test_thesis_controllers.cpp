// The whole chain against the thesis's printed controllers: U2 from the linearised model, the
// optimal McFarlane-Glover controller for W1 U2 P22 (factor 1), K1 = W1 K_inf reduced by
// balanced truncation to 3rd order per channel. Ex. 5.1(b) (controllers.md §4.3, printed to 4
// significant digits) and Ex. 6.1 Kc (§5.2, the C-code coefficients of App. E.2).
#include <gtest/gtest.h>

#include "design_models.hpp"
#include "vsim/lti/algebra.hpp"
#include "vsim/lti/realise.hpp"
#include "vsim/lti/response.hpp"
#include "vsim/analysis/design.hpp"

namespace vsim::analysis {
namespace {

using namespace vsim::lti;

void expect_poly(const std::vector<double>& got, const std::vector<double>& printed, double rel,
                 const char* what) {
  ASSERT_EQ(got.size(), printed.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i)
    EXPECT_NEAR(got[i], printed[i], rel * std::abs(printed[i])) << what << " coefficient " << i;
}

StateSpace k1_for(const StateSpace& T31, const StateSpace& P22, const std::vector<int>& pivot,
                 int order) {
  const Structure s = controller_structure(T31, pivot, -1);
  const StateSpace Pt = minimal_realisation(series(P22, s.U2), 1e-10);
  const StateSpace W1 = repeat_diagonal(realise(TransferFunction{{10, 800}, {1, 8}}), Pt.num_inputs());
  const StateSpace Gs = minimal_realisation(series(W1, Pt), 1e-10);
  const LoopShaping r = ncf_loop_shaping(Gs, 1.0);
  EXPECT_NEAR(r.achieved_margin, 1.0 / r.gamma_min, 1e-3 / r.gamma_min);
  return balanced_truncation(series(r.controller, W1), order).system;
}

TEST(ThesisControllers, QuarterCarEx51bK1) {
  const auto L = test::linear_vehicle("quarter_car", "", {"zr", "u"}, {"zs_ddot", "D"});
  const StateSpace K1 =
      k1_for(channels(L, {"zs_ddot", "D"}, {"zr"}), channels(L, {"zs_ddot", "D"}, {"u"}), {0}, 3);
  const Polynomials p = to_polynomials(K1);
  // K1 = -23.87 (s + 25.37)(s + 72.55 +- 75.70j) / [(s + 8.10)(s + 92.22 +- 108.18j)].
  expect_poly(p.num, {-23.87, -4069.12, -3.50297e5, -6.65776e6}, 2e-3, "num");
  expect_poly(p.den, {1, 192.54, 21701.4, 163680}, 2e-3, "den");
}

TEST(ThesisControllers, HalfCarEx61Kc) {
  const std::vector<std::string> y = {"zs_ddot", "zpsi_ddot", "D1", "D2"};
  const auto L = test::linear_vehicle("half_car", "", {"zr1", "zr2", "u1", "u2"}, y);
  const StateSpace K1 =
      k1_for(channels(L, y, {"zr1", "zr2"}), channels(L, y, {"u1", "u2"}), {0, 1}, 6);
  ASSERT_EQ(K1.num_outputs(), 2);
  // K1 = diag(Kc, Kc): the off-diagonal entries vanish, each diagonal entry is Kc (6.11) with
  // the App. E.2 coefficients b = [-24.8061, -4.2929e3, -3.6509e5, -7.3904e6],
  // a = [1, 210.9647, 2.5073e4, 1.8891e5].
  for (int i = 0; i < 2; ++i) {
    const Polynomials p = to_polynomials(minimal_realisation(subsystem(K1, {i}, {i}), 1e-9));
    expect_poly(p.num, {-24.8061, -4.2929e3, -3.6509e5, -7.3904e6}, 2e-4, "num");
    expect_poly(p.den, {1, 210.9647, 2.5073e4, 1.8891e5}, 2e-4, "den");
    for (double w : {0.1, 10.0, 100.0})
      EXPECT_LT(std::abs(frequency_response(K1, w)(i, 1 - i)),
                1e-6 * std::abs(frequency_response(K1, w)(i, i)));
  }
}

}  // namespace
}  // namespace vsim::analysis

namespace vsim::analysis {
namespace {

using namespace vsim::lti;

TEST(ThesisControllers, TrailingArmEq91) {
  // Ch. 9 (controllers.md §10.1): the numerical U2 of the trailing arm after reduction to 2nd
  // order, printed with den = s^2 + 7.7537 s + 15.0193 and rows
  // [0.0788 s + 0.3026, -0.0385 s - 0.1437, -1, 0], [0.0766 s + 0.3068, 0.0356 s + 0.1401, 0, -1]
  // in the G.1 conventions (zs'' downward). vsim's zs'' is upward, and its M~ = I normalisation
  // differs by W = -I, so the thesis's row is -(vsim row) with the zs'' column negated.
  const std::vector<std::string> y = {"zs_ddot", "phi3_ddot", "D1", "D2"};
  const auto L = test::linear_vehicle("trailing_arm", "", {"zr1", "zr2"}, y);
  const Structure s = controller_structure(channels(L, y, {"zr1", "zr2"}), {0, 1}, 2);
  ASSERT_EQ(s.U2.num_states(), 2);
  const double rows[2][2][2] = {{{0.0788, 0.3026}, {-0.0385, -0.1437}},
                                {{0.0766, 0.3068}, {0.0356, 0.1401}}};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      Polynomials p = to_polynomials(minimal_realisation(subsystem(s.U2, {i}, {j}), 1e-9));
      const double sign = j == 0 ? 1.0 : -1.0;  // -(row) and zs'' negated
      ASSERT_EQ(p.den.size(), 3u);
      expect_poly(p.den, {1, 7.7537, 15.0193}, 2e-3, "den");
      ASSERT_GE(p.num.size(), 2u);
      const std::size_t n = p.num.size();
      EXPECT_NEAR(sign * p.num[n - 2], rows[i][j][0], 2e-3 * std::abs(rows[i][j][0])) << i << j;
      EXPECT_NEAR(sign * p.num[n - 1], rows[i][j][1], 2e-3 * std::abs(rows[i][j][1])) << i << j;
    }
    // The strut-deflection columns: -1 on the own strut in the thesis, +1 here (W = -I).
    EXPECT_NEAR(s.U2.D(i, 2 + i), 1.0, 1e-9);
    EXPECT_NEAR(s.U2.D(i, 3 - i), 0.0, 1e-6);
  }
}

}  // namespace
}  // namespace vsim::analysis
