#include "minimal_state.hpp"

namespace vsim::core::detail {

void expand(MultibodyDae& dae, const MinimalCoordinates& mc, const Eigen::VectorXd& z,
            const Eigen::VectorXd& u, Eigen::VectorXd& y, Eigen::VectorXd& yp) {
  const Model& m = dae.model();
  const int nv = m.nv(), nx = m.nx();
  const auto niq = mc.independent_q.size(), niv = mc.independent_v.size();
  const auto np = static_cast<Eigen::Index>(niq + niv) + nx;
  const Eigen::Index nc = z.size() - np;  // controller states, after the plant's
  const Eigen::Index n0 = mc.y0.size();
  // In place (y and yp keep their size from one call to the next: no allocation).
  y.resize(n0 + nc);
  y.head(n0) = mc.y0;
  for (std::size_t k = 0; k < niq; ++k) y[mc.independent_q[k]] = z[static_cast<Eigen::Index>(k)];
  for (std::size_t k = 0; k < niv; ++k)
    y[nv + mc.independent_v[k]] = z[static_cast<Eigen::Index>(niq + k)];
  y.segment(2 * nv, nx) = z.segment(static_cast<Eigen::Index>(niq + niv), nx);
  if (nc > 0) y.tail(nc) = z.tail(nc);
  yp.resize(y.size());
  dae.complete(y.data(), u, yp.data(), mc.partition);
}

Eigen::VectorXd minimal_state(const Model& m, const MinimalCoordinates& mc,
                              const Eigen::VectorXd& y) {
  const int nv = m.nv(), nx = m.nx();
  const auto niq = mc.independent_q.size(), niv = mc.independent_v.size();
  Eigen::VectorXd z(static_cast<Eigen::Index>(niq + niv) + nx);
  for (std::size_t k = 0; k < niq; ++k) z[static_cast<Eigen::Index>(k)] = y[mc.independent_q[k]];
  for (std::size_t k = 0; k < niv; ++k)
    z[static_cast<Eigen::Index>(niq + k)] = y[nv + mc.independent_v[k]];
  z.tail(nx) = y.segment(2 * nv, nx);
  return z;
}

void minimal_rates(const Model& m, const MinimalCoordinates& mc, const Eigen::VectorXd& y,
                   const Eigen::VectorXd& yp, Eigen::Ref<Eigen::VectorXd> f) {
  const int nv = m.nv(), nx = m.nx();
  const auto niq = mc.independent_q.size(), niv = mc.independent_v.size();
  for (std::size_t k = 0; k < niq; ++k)
    f[static_cast<Eigen::Index>(k)] = y[nv + mc.independent_q[k]];
  for (std::size_t k = 0; k < niv; ++k)
    f[static_cast<Eigen::Index>(niq + k)] = yp[nv + mc.independent_v[k]];
  f.tail(nx) = yp.segment(2 * nv, nx);
}

Eigen::VectorXd minimal_rates(const Model& m, const MinimalCoordinates& mc,
                              const Eigen::VectorXd& y, const Eigen::VectorXd& yp) {
  Eigen::VectorXd f(
      static_cast<Eigen::Index>(mc.independent_q.size() + mc.independent_v.size()) + m.nx());
  minimal_rates(m, mc, y, yp, f);
  return f;
}

}  // namespace vsim::core::detail
