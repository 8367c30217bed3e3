#include "vsim/lti/difference.hpp"

#include <algorithm>
#include <cmath>

namespace vsim::lti {

void difference_jacobians(const SystemFunction& f, int nx, int nu, int ny, const double* x,
                          const double* u, Eigen::MatrixXd& A, Eigen::MatrixXd& B,
                          Eigen::MatrixXd& C, Eigen::MatrixXd& D) {
  A.resize(nx, nx);
  B.resize(nx, nu);
  C.resize(ny, nx);
  D.resize(ny, nu);
  Eigen::VectorXd xv = Eigen::Map<const Eigen::VectorXd>(x, nx);
  Eigen::VectorXd uv = Eigen::Map<const Eigen::VectorXd>(u, nu);
  Eigen::VectorXd fp(nx), fm(nx), gp(ny), gm(ny);
  auto column = [&](Eigen::VectorXd& z, int j, Eigen::MatrixXd& F, Eigen::MatrixXd& G) {
    const double z0 = z[j], h = 1e-6 * std::max(1.0, std::fabs(z0));
    z[j] = z0 + h;
    f(xv.data(), uv.data(), fp.data(), gp.data());
    z[j] = z0 - h;
    f(xv.data(), uv.data(), fm.data(), gm.data());
    z[j] = z0;
    F.col(j) = (fp - fm) / (2 * h);
    G.col(j) = (gp - gm) / (2 * h);
  };
  for (int j = 0; j < nx; ++j) column(xv, j, A, C);
  for (int j = 0; j < nu; ++j) column(uv, j, B, D);
}

}  // namespace vsim::lti
