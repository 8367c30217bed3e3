#include "minimal_state.hpp"

namespace vsim::core::detail {

void place_minimal(const Model& m, const MinimalCoordinates& mc, const Eigen::VectorXd& z,
                   Eigen::VectorXd& y) {
  const int nv = m.nv(), nx = m.nx();
  const auto niq = mc.independent_q.size(), niv = mc.independent_v.size();
  y = mc.y0;
  for (std::size_t k = 0; k < niq; ++k) y[mc.independent_q[k]] = z[static_cast<Eigen::Index>(k)];
  for (std::size_t k = 0; k < niv; ++k)
    y[nv + mc.independent_v[k]] = z[static_cast<Eigen::Index>(niq + k)];
  y.segment(2 * nv, nx) = z.segment(static_cast<Eigen::Index>(niq + niv), nx);
}

void expand(MultibodyDae& dae, const MinimalCoordinates& mc, const Eigen::VectorXd& z,
            const Eigen::VectorXd& u, Eigen::VectorXd& y, Eigen::VectorXd& yp) {
  const Model& m = dae.model();
  const auto np =
      static_cast<Eigen::Index>(mc.independent_q.size() + mc.independent_v.size()) + m.nx();
  const Eigen::Index nc = z.size() - np;  // controller states, after the plant's
  Eigen::VectorXd plant;
  place_minimal(m, mc, z, plant);
  y.resize(plant.size() + nc);
  y.head(plant.size()) = plant;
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

Eigen::VectorXd minimal_rates(const Model& m, const MinimalCoordinates& mc,
                              const Eigen::VectorXd& y, const Eigen::VectorXd& yp) {
  const int nv = m.nv(), nx = m.nx();
  const auto niq = mc.independent_q.size(), niv = mc.independent_v.size();
  Eigen::VectorXd f(static_cast<Eigen::Index>(niq + niv) + nx);
  for (std::size_t k = 0; k < niq; ++k)
    f[static_cast<Eigen::Index>(k)] = y[nv + mc.independent_q[k]];
  for (std::size_t k = 0; k < niv; ++k)
    f[static_cast<Eigen::Index>(niq + k)] = yp[nv + mc.independent_v[k]];
  f.tail(nx) = yp.segment(2 * nv, nx);
  return f;
}

}  // namespace vsim::core::detail
