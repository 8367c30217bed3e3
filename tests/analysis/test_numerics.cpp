// The SLICOT-backed numerics against independent facts: Riccati residuals and stabilising
// property, the closed-form first-order loop-shaping margin, the margin against a direct
// closed-loop computation, and the balanced-truncation error bound.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <random>

#include "vsim/lti/algebra.hpp"
#include "vsim/lti/realise.hpp"
#include "vsim/lti/response.hpp"
#include "vsim/analysis/design.hpp"
#include "vsim/analysis/passivity.hpp"

namespace vsim::analysis {
namespace {

using namespace vsim::lti;

using Eigen::MatrixXd;

StateSpace random_stable(int n, int m, int p, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> N(0.0, 1.0);
  auto rnd = [&](int r, int c) {
    MatrixXd M(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) M(i, j) = N(rng);
    return M;
  };
  MatrixXd A = rnd(n, n);
  const double shift = Eigen::EigenSolver<MatrixXd>(A).eigenvalues().real().maxCoeff();
  A -= (shift + 0.5) * MatrixXd::Identity(n, n);
  return {A, rnd(n, m), rnd(p, n), MatrixXd::Zero(p, m)};
}

TEST(Riccati, ResidualAndStabilisingSolution) {
  for (unsigned seed : {1u, 2u, 3u}) {
    StateSpace g = random_stable(6, 2, 3, seed);
    g.A += 1.2 * MatrixXd::Identity(6, 6);  // some unstable poles
    const MatrixXd G = g.B * g.B.transpose(), Q = g.C.transpose() * g.C;
    const MatrixXd X = solve_care(g.A, G, Q);
    EXPECT_LT(care_residual(g.A, G, Q, X), 1e-9 * (Q.norm() + X.norm() * X.norm() * G.norm()))
        << seed;
    EXPECT_LT((X - X.transpose()).norm(), 1e-12 * X.norm());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(X).eigenvalues().minCoeff(),
              -1e-10 * X.norm());
    const auto ev = Eigen::EigenSolver<MatrixXd>(g.A - G * X).eigenvalues();
    EXPECT_LT(ev.real().maxCoeff(), 0.0) << seed;
  }
}

TEST(Riccati, ScalarClosedForm) {
  // a x + x a - g x^2 + q = 0  =>  x = (a + sqrt(a^2 + g q)) / g.
  const double a = 2.0, g = 3.0, q = 5.0;
  const MatrixXd X = solve_care(MatrixXd::Constant(1, 1, a), MatrixXd::Constant(1, 1, g),
                                MatrixXd::Constant(1, 1, q));
  EXPECT_NEAR(X(0, 0), (a + std::sqrt(a * a + g * q)) / g, 1e-13);
}

TEST(Riccati, NoStabilisingSolutionIsAnError) {
  // An uncontrollable, unobservable mode on the imaginary axis.
  MatrixXd A(2, 2);
  A << 0, 1, -1, 0;
  EXPECT_THROW(solve_care(A, MatrixXd::Zero(2, 2), MatrixXd::Zero(2, 2)), std::runtime_error);
}

TEST(LoopShaping, FirstOrderClosedForm) {
  // G = 1/(s + a): X = Z = sqrt(a^2 + 1) - a (scalar Riccati -2 a x - x^2 + 1 = 0), so
  // gamma_min = sqrt(1 + X Z) (McFarlane & Glover 1992).
  for (double a : {0.5, 1.0, 3.0}) {
    const StateSpace G = realise(TransferFunction{{1.0}, {1.0, a}});
    const LoopShaping r = ncf_loop_shaping(G, 1.1);
    const double x = std::sqrt(a * a + 1) - a;
    EXPECT_NEAR(r.gamma_min, std::sqrt(1 + x * x), 1e-12) << a;
    EXPECT_NEAR(r.gamma, 1.1 * r.gamma_min, 1e-12);
  }
}

TEST(LoopShaping, MarginAgainstDirectClosedLoop) {
  // The central controller for gamma = factor * gamma_min gives
  // gamma_min <= ||[I; K](I - G K)^-1 [I, G]||_inf <= gamma; computed directly on a grid from
  // the closed loop, independently of the Riccati equations.
  const std::vector<double> grid = log_grid(1e-3, 1e4, 3000);
  for (unsigned seed : {4u, 5u}) {
    StateSpace G = random_stable(5, 2, 2, seed);
    const LoopShaping r = ncf_loop_shaping(G, 1.2);
    const double direct = ncf_closed_loop_norm(G, r.controller, grid);
    EXPECT_GE(direct, r.gamma_min * (1 - 1e-6)) << seed;
    EXPECT_LE(direct, r.gamma * (1 + 1e-6)) << seed;
    EXPECT_NEAR(r.achieved_margin, 1.0 / direct, 0.02 / direct);
    EXPECT_LT(r.residual_X, 1e-8 * (1 + r.X.norm() * r.X.norm()));
    EXPECT_LT(r.residual_Z, 1e-8 * (1 + r.Z.norm() * r.Z.norm()));
  }
  // The thesis's quarter-car shaped plant, W1 ks gamma/(cs s + ks) with W1 = 10 (s+80)/(s+8).
  const StateSpace plant = series(series(realise(TransferFunction{{10000.0}, {1.0, 141.42, 10000.0}}),
                                        realise(TransferFunction{{12e3}, {4e3, 12e3}})),
                                 realise(TransferFunction{{10.0, 800.0}, {1.0, 8.0}}));
  const LoopShaping r = ncf_loop_shaping(plant, 1.1);
  const double direct = ncf_closed_loop_norm(plant, r.controller, grid);
  EXPECT_GE(direct, r.gamma_min * (1 - 1e-6));
  EXPECT_LE(direct, r.gamma * (1 + 1e-6));
}

TEST(LoopShaping, GammaMinFromHankelNorm) {
  // gamma_min = (1 - ||[N~ M~]||_H^2)^-1/2 with the normalised left coprime factors of G
  // (Glover & McFarlane); the Hankel norm from the Gramians of [N~ M~] (Lyapunov equations
  // solved here with a Kronecker product), independent of SB10ID and of X Z.
  const StateSpace G = random_stable(4, 1, 1, 7);
  const LoopShaping r = ncf_loop_shaping(G, 1.1);
  // [N~ M~] = (A + H C, [B, H], C, [0, I]) with H = -Z C^T (D = 0).
  const MatrixXd H = -r.Z * G.C.transpose();
  const MatrixXd Af = G.A + H * G.C;
  MatrixXd Bf(4, 2);
  Bf << G.B, H;
  const int n = 4;
  // A P + P A^T + Q = 0 by vec(A P + P A^T) = (I (x) A + A (x) I) vec(P).
  auto lyap = [&](const MatrixXd& A, const MatrixXd& Q) {
    MatrixXd K = MatrixXd::Zero(n * n, n * n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        K.block(j * n, i * n, n, n) += A(j, i) * MatrixXd::Identity(n, n);  // A (x) I
      }
    for (int i = 0; i < n; ++i) K.block(i * n, i * n, n, n) += A;  // I (x) A
    const Eigen::VectorXd p =
        K.fullPivLu().solve(-Eigen::Map<const Eigen::VectorXd>(Q.data(), n * n));
    return MatrixXd(Eigen::Map<const MatrixXd>(p.data(), n, n));
  };
  const MatrixXd P = lyap(Af, Bf * Bf.transpose());
  const MatrixXd Qo = lyap(Af.transpose(), G.C.transpose() * G.C);
  EXPECT_LT((Af * P + P * Af.transpose() + Bf * Bf.transpose()).norm(), 1e-9 * P.norm());
  const double hankel2 = Eigen::EigenSolver<MatrixXd>(P * Qo).eigenvalues().real().maxCoeff();
  ASSERT_LT(hankel2, 1.0);
  EXPECT_NEAR(r.gamma_min, 1.0 / std::sqrt(1.0 - hankel2), 1e-8 * r.gamma_min);
}

TEST(BalancedTruncation, ErrorBound) {
  const std::vector<double> grid = log_grid(1e-3, 1e4, 2000);
  for (unsigned seed : {11u, 12u, 13u}) {
    const StateSpace g = random_stable(10, 2, 2, seed);
    for (int order : {2, 4, 6}) {
      const BalancedTruncation bt = balanced_truncation(g, order);
      ASSERT_EQ(bt.system.num_states(), order);
      ASSERT_EQ(bt.hankel_singular_values.size(), 10);
      double bound = 0;
      for (int i = order; i < 10; ++i) bound += 2 * bt.hankel_singular_values[i];
      EXPECT_NEAR(bt.error_bound, bound, 1e-14 * bound);
      const double err = peak_gain(parallel(g, scaled(bt.system, -1.0)), grid).value;
      EXPECT_LE(err, bound * (1 + 1e-9)) << seed << " " << order;
      EXPECT_GE(err, bt.hankel_singular_values[order] * (1 - 1e-3)) << seed << " " << order;
      EXPECT_TRUE(is_stable(bt.system));
    }
  }
}

TEST(MinimalRealisation, RemovesUncontrollableAndUnobservableModes) {
  // 1/(s+1) realised with an extra uncontrollable mode and an extra unobservable mode.
  StateSpace g{MatrixXd(3, 3), MatrixXd(3, 1), MatrixXd(1, 3), MatrixXd::Zero(1, 1)};
  g.A << -1, 0, 0, 0, -2, 0, 0, 0, -3;
  g.B << 1, 0, 1;
  g.C << 1, 1, 0;
  const StateSpace m = minimal_realisation(g);
  EXPECT_EQ(m.num_states(), 1);
  for (double w : {0.1, 1.0, 10.0})
    EXPECT_NEAR(std::abs(frequency_response(m, w)(0, 0) - 1.0 / std::complex<double>(1.0, w)), 0.0,
                1e-14);
}

}  // namespace
}  // namespace vsim::analysis
