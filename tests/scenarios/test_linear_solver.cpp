// The structured (block-elimination) linear solver against an independent dense solve of the
// same Newton matrix: Eigen's full-pivoting LU of J, on random states of every kind of shipped
// model, with and without a controller in the loop. The difference Newton matrix does not have
// the block structure, and the solver must notice and fall back to its dense LU.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <Eigen/LU>

#include "../../core/src/eigen_linear_solver.hpp"
#include "vsim/controllers/controller.hpp"
#include "vsim/controllers/controller_file.hpp"
#include "vsim/core/dae.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim {
namespace {

struct Case {
  const char* model;
  const char* controller;
};

struct Outcome {
  double error = 0.0;     ///< |x - x_dense| / |x_dense|
  double residual = 0.0;  ///< |J x - b| / (|J| |x|)
  long block_setups = 0, dense_setups = 0;
  bool loops = false;  ///< the model has position constraints
};

Outcome solve_once(const Case& c, core::NewtonMatrix kind, unsigned seed) {
  auto vehicle =
      vehicles::load_vehicle(std::string(VSIM_SOURCE_DIR) + "/vehicles/models/" + c.model);
  const core::Model& m = *vehicle.model;
  std::unique_ptr<controllers::LoopController> loop;
  if (*c.controller) {
    auto spec = controllers::load_controller(
        std::string(VSIM_SOURCE_DIR) + "/controllers/thesis/" + c.controller,
        [&](const std::string& name) {
          const auto* p = vehicle.find_parameter(name);
          return p ? std::optional<double>(p->value) : std::nullopt;
        },
        controllers::nominal_linearisation(m));
    loop = std::make_unique<controllers::LoopController>(m, spec);
  }
  core::MultibodyDae dae(m);
  dae.set_feedback(loop.get());
  dae.set_newton_matrix(kind);
  const int n = dae.size();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Eigen::VectorXd y(n), yp(n),
      u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size()));
  for (int i = 0; i < n; ++i) y[i] = 0.02 * uni(rng);
  for (int i = m.lambda_offset(); i < m.ny(); ++i) y[i] = 100.0 * uni(rng);
  for (int i = 0; i < n; ++i) yp[i] = uni(rng);
  const double cj = 2.0e3 * (1.0 + 0.5 * uni(rng));  // IDA's cj = alpha / h, h about 1 ms

  SUNContext ctx = nullptr;
  EXPECT_EQ(SUNContext_Create(nullptr, &ctx), 0);
  SUNMatrix A = SUNDenseMatrix(n, n, ctx);
  N_Vector xv = N_VNew_Serial(n, ctx), bv = N_VNew_Serial(n, ctx);
  dae.jacobian(y.data(), yp.data(), u, cj, SM_DATA_D(A));
  const Eigen::MatrixXd J = Eigen::Map<const Eigen::MatrixXd>(SM_DATA_D(A), n, n);

  core::detail::BlockLayout layout;
  layout.nv = m.nv();
  layout.nx = m.nx();
  layout.ng = m.num_position_constraints();
  layout.na = m.num_speed_constraints();
  layout.nc = n - m.ny();
  SUNLinearSolver S = core::detail::make_eigen_block_solver(layout, ctx);
  EXPECT_EQ(SUNLinSolInitialize(S), 0);
  EXPECT_EQ(SUNLinSolSetup(S, A), 0);
  Eigen::Map<Eigen::VectorXd> b(N_VGetArrayPointer(bv), n), x(N_VGetArrayPointer(xv), n);
  for (int i = 0; i < n; ++i) b[i] = uni(rng);
  const Eigen::VectorXd b0 = b;
  EXPECT_EQ(SUNLinSolSolve(S, A, xv, bv, 0.0), 0);

  Outcome o;
  o.loops = m.num_position_constraints() > 0;
  const Eigen::VectorXd xd = Eigen::FullPivLU<Eigen::MatrixXd>(J).solve(b0);
  o.error = (x - xd).norm() / xd.norm();
  o.residual = (J * x - b0).norm() / (J.norm() * x.norm());
  std::tie(o.block_setups, o.dense_setups) = core::detail::block_solver_setups(S);
  SUNLinSolFree(S);
  N_VDestroy(xv);
  N_VDestroy(bv);
  SUNMatDestroy(A);
  SUNContext_Free(&ctx);
  return o;
}

class StructuredLinearSolver : public ::testing::TestWithParam<Case> {};

TEST_P(StructuredLinearSolver, SolvesTheAnalyticNewtonMatrixByBlocks) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Outcome o = solve_once(GetParam(), core::NewtonMatrix::Analytic, seed);
    EXPECT_EQ(o.block_setups, 1) << "the analytic Newton matrix has the block structure";
    EXPECT_EQ(o.dense_setups, 0);
    // Both solves are backward stable; their difference is the condition number times eps.
    EXPECT_LT(o.residual, 1e-13) << "seed " << seed;
    EXPECT_LT(o.error, 1e-8) << "seed " << seed;
  }
}

TEST_P(StructuredLinearSolver, FallsBackToDenseWhereTheDifferenceMatrixLosesTheStructure) {
  // With loops the difference matrix holds d(G^T mu)/dq and d(G v)/dq, which the elimination
  // assumes zero: the solver must see that. Without loops its coordinate rows are still exactly
  // [cj I, -I] and either path is right.
  const Outcome o = solve_once(GetParam(), core::NewtonMatrix::Difference, 1);
  EXPECT_EQ(o.block_setups + o.dense_setups, 1);
  if (o.loops) {
    EXPECT_EQ(o.dense_setups, 1);
  }
  EXPECT_LT(o.residual, 1e-13);
  EXPECT_LT(o.error, 1e-8);
}

INSTANTIATE_TEST_SUITE_P(
    ShippedModels, StructuredLinearSolver,
    ::testing::Values(Case{"quarter_car.urdf", ""}, Case{"half_car.urdf", ""},
                      Case{"full_car.urdf", ""}, Case{"full_car.urdf", "full_car.yaml"},
                      Case{"full_car_nonlinear.urdf", ""}, Case{"trailing_arm.urdf", ""},
                      Case{"trailing_arm_mf.urdf", ""}, Case{"trailing_arm_rigid.urdf", ""},
                      Case{"double_wishbone_half.urdf", ""}, Case{"double_wishbone_full.urdf", ""},
                      Case{"double_wishbone_full.urdf", "double_wishbone_full.yaml"}),
    [](const ::testing::TestParamInfo<Case>& p) {
      std::string s = std::string(p.param.model) + "_" + p.param.controller;
      for (char& ch : s)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return s;
    });

}  // namespace
}  // namespace vsim
