#include "linear_models.hpp"

#include <algorithm>
#include <complex>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>
#include <utility>

namespace vsim::reference {
namespace {

double get(const Params& p, const std::string& key) {
  auto it = p.find(key);
  if (it == p.end()) throw std::out_of_range("vsim::reference: missing parameter '" + key + "'");
  return it->second;
}

int find_name(const std::vector<std::string>& names, const std::string& name, const char* what) {
  auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    throw std::out_of_range(std::string("vsim::reference: no ") + what + " named '" + name + "'");
  }
  return static_cast<int>(it - names.begin());
}

// One suspension corner: corner_i = a . q_body (the body point in D_i), unsprung mass m, spring k
// (in series with the actuator), damper c, tyre kt. `suffix` names zu, D, Fr, zr, u, e.
struct Corner {
  std::vector<double> a;
  double m, k, c, kt;
  std::string suffix;
};

// Body coordinates with their mass/inertia and the name of the external generalised force on each.
struct Layout {
  std::vector<std::string> body, body_force;
  std::vector<double> inertia;
  std::vector<Corner> corners;
  double wn, delta;
};

// Assembles x' = A x + B w for a rigid body on actuated corners. With the strut row
// G_i = dD_i/dq (a_i on the body coordinates, -1 on zu_i) and
//   up_i = c_i G_i.q' + k_i (G_i.q - e_i)        (the up / up_i equation, za_i = corner_i - e_i)
//   M q'' = Q_ext - sum_i G_i^T up_i + sum_i kt_i (zr_i - zu_i) 1_i   (body and wheel equations)
//   e_i'' = wn^2 (u_i - e_i) - 2 delta wn e_i'                         (actuator (5.1)-(5.2))
// The body rows reproduce the spec equations term by term: M2 ms zs'' = Fs - up; M4 with
// G_1 = [1, l1], G_2 = [1, -l2]: -up1 - up2 and -l1 up1 + l2 up2; M5 with G_1..4 = [1, -lf, tf],
// [1, -lf, -tf], [1, lr, tr], [1, lr, -tr]: -sum up_i, +lf (up1 + up2) - lr (up3 + up4) and
// -tf up1 + tf up2 - tr up3 + tr up4. Wheel rows: m_i zu_i'' = up_i + Fr_i.
// State order: q_body, zu, q_body', zu', e, e'. Input order: body forces, zr_i, u_i.
LinearModel assemble(const Layout& L, const std::vector<std::string>& outputs) {
  const int nb = static_cast<int>(L.body.size());
  const int nc = static_cast<int>(L.corners.size());
  const int nq = nb + nc;
  const int n = 2 * nq + 2 * nc;
  const int ni = nb + 2 * nc;
  auto iq = [&](int j) { return j; };
  auto iv = [&](int j) { return nq + j; };
  auto ie = [&](int i) { return 2 * nq + i; };
  auto ied = [&](int i) { return 2 * nq + nc + i; };
  auto izr = [&](int i) { return nb + i; };
  auto iu = [&](int i) { return nb + nc + i; };

  LinearModel m;
  for (const auto& s : L.body) m.states.push_back(s);
  for (const auto& c : L.corners) m.states.push_back("zu" + c.suffix);
  for (int j = 0; j < nq; ++j) m.states.push_back(m.states[j] + "_dot");
  for (const auto& c : L.corners) m.states.push_back("e" + c.suffix);
  for (const auto& c : L.corners) m.states.push_back("e" + c.suffix + "_dot");
  m.inputs = L.body_force;
  for (const auto& c : L.corners) m.inputs.push_back("zr" + c.suffix);
  for (const auto& c : L.corners) m.inputs.push_back("u" + c.suffix);

  std::vector<double> mass = L.inertia;
  for (const auto& c : L.corners) mass.push_back(c.m);

  // Strut rows G_i (nc x nq), stiffness K, damping Cd, actuator coupling Ke = k_i G_i^T.
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(nc, nq);
  for (int i = 0; i < nc; ++i) {
    for (int j = 0; j < nb; ++j) G(i, j) = L.corners[i].a.at(j);
    G(i, nb + i) = -1.0;
  }
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nq, nq), Cd = Eigen::MatrixXd::Zero(nq, nq);
  Eigen::MatrixXd Ke = Eigen::MatrixXd::Zero(nq, nc);
  for (int i = 0; i < nc; ++i) {
    const Corner& c = L.corners[i];
    K += c.k * G.row(i).transpose() * G.row(i);
    Cd += c.c * G.row(i).transpose() * G.row(i);
    Ke.col(i) = c.k * G.row(i).transpose();
    K(nb + i, nb + i) += c.kt;  // tyre: -kt_i zu_i
  }

  m.A = Eigen::MatrixXd::Zero(n, n);
  m.B = Eigen::MatrixXd::Zero(n, ni);
  for (int r = 0; r < nq; ++r) {
    m.A(iq(r), iv(r)) = 1.0;
    for (int s = 0; s < nq; ++s) {
      m.A(iv(r), iq(s)) = -K(r, s) / mass[r];
      m.A(iv(r), iv(s)) = -Cd(r, s) / mass[r];
    }
    for (int i = 0; i < nc; ++i) m.A(iv(r), ie(i)) = Ke(r, i) / mass[r];
  }
  for (int j = 0; j < nb; ++j) m.B(iv(j), j) = 1.0 / mass[j];
  const double wn2 = L.wn * L.wn;
  for (int i = 0; i < nc; ++i) {
    const Corner& c = L.corners[i];
    m.B(iv(nb + i), izr(i)) = c.kt / c.m;  // tyre: +kt_i zr_i
    m.A(ie(i), ied(i)) = 1.0;
    m.A(ied(i), ie(i)) = -wn2;
    m.A(ied(i), ied(i)) = -2.0 * L.delta * L.wn;
    m.B(ied(i), iu(i)) = wn2;
  }

  // Output rows by name: coordinates, D_i = G_i q, Fr_i = kt_i (zr_i - zu_i), accelerations
  // (the q'' rows of A, B, hence direct feedthrough from forces and road).
  m.outputs = outputs;
  const int no = static_cast<int>(outputs.size());
  m.C = Eigen::MatrixXd::Zero(no, n);
  m.D = Eigen::MatrixXd::Zero(no, ni);
  for (int o = 0; o < no; ++o) {
    const std::string& name = outputs[o];
    bool found = false;
    for (int j = 0; j < nq && !found; ++j) {
      if (name == m.states[j]) {
        m.C(o, iq(j)) = 1.0;
        found = true;
      } else if (name == m.states[j] + "_ddot") {
        m.C.row(o) = m.A.row(iv(j));
        m.D.row(o) = m.B.row(iv(j));
        found = true;
      }
    }
    for (int i = 0; i < nc && !found; ++i) {
      const Corner& c = L.corners[i];
      if (name == "D" + c.suffix) {
        m.C.row(o).head(nq) = G.row(i);
        found = true;
      } else if (name == "Fr" + c.suffix) {
        m.C(o, iq(nb + i)) = -c.kt;
        m.D(o, izr(i)) = c.kt;
        found = true;
      }
    }
    if (!found) throw std::logic_error("vsim::reference: unknown output '" + name + "'");
  }
  return m;
}

}  // namespace

int LinearModel::input_index(const std::string& name) const {
  return find_name(inputs, name, "input");
}

int LinearModel::output_index(const std::string& name) const {
  return find_name(outputs, name, "output");
}

// M2 (5.1)-(5.6): D = zs - zu.
LinearModel quarter_car(const Params& p) {
  Layout L;
  L.body = {"zs"};
  L.body_force = {"Fs"};
  L.inertia = {get(p, "ms")};
  L.corners = {{{1.0}, get(p, "mu"), get(p, "ks"), get(p, "cs"), get(p, "kt"), ""}};
  L.wn = get(p, "wn");
  L.delta = get(p, "delta");
  return assemble(L, {"zs", "zu", "D", "Fr", "zs_ddot", "zu_ddot"});
}

// M4, (6.1)-(6.6): D1 = zs + l1 zpsi - zu1, D2 = zs - l2 zpsi - zu2.
LinearModel half_car(const Params& p) {
  const double l1 = get(p, "l1"), l2 = get(p, "l2");
  Layout L;
  L.body = {"zs", "zpsi"};
  L.body_force = {"Fs", "Fpsi"};
  L.inertia = {get(p, "ms"), get(p, "Ipsi")};
  L.corners = {{{1.0, l1}, get(p, "m1"), get(p, "k1"), get(p, "c1"), get(p, "kt1"), "1"},
               {{1.0, -l2}, get(p, "m2"), get(p, "k2"), get(p, "c2"), get(p, "kt2"), "2"}};
  L.wn = get(p, "wn");
  L.delta = get(p, "delta");
  return assemble(L,
                  {"zs", "zpsi", "zu1", "zu2", "D1", "D2", "Fr1", "Fr2", "zs_ddot", "zpsi_ddot"});
}

// M5, (7.1)-(7.9): D1..D4 = zs - lf zth + tf zph, zs - lf zth - tf zph, zs + lr zth + tr zph,
// zs + lr zth - tr zph (minus zu_i).
LinearModel full_car(const Params& p) {
  const double lf = get(p, "lf"), lr = get(p, "lr"), tf = get(p, "tf"), tr = get(p, "tr");
  const double mf = get(p, "mf"), kf = get(p, "kf"), cf = get(p, "cf"), ktf = get(p, "ktf");
  const double mr = get(p, "mr"), kr = get(p, "kr"), cr = get(p, "cr"), ktr = get(p, "ktr");
  Layout L;
  L.body = {"zs", "ztheta", "zphi"};
  L.body_force = {"Fs", "Ttheta", "Tphi"};
  L.inertia = {get(p, "ms"), get(p, "Itheta"), get(p, "Iphi")};
  L.corners = {{{1.0, -lf, tf}, mf, kf, cf, ktf, "1"},
               {{1.0, -lf, -tf}, mf, kf, cf, ktf, "2"},
               {{1.0, lr, tr}, mr, kr, cr, ktr, "3"},
               {{1.0, lr, -tr}, mr, kr, cr, ktr, "4"}};
  L.wn = get(p, "wn");
  L.delta = get(p, "delta");
  return assemble(L, {"zs", "ztheta", "zphi", "zu1", "zu2", "zu3", "zu4", "D1", "D2", "D3", "D4",
                      "Fr1", "Fr2", "Fr3", "Fr4", "zs_ddot", "ztheta_ddot", "zphi_ddot"});
}

Params quarter_car_defaults() {
  return {{"ms", 250.0}, {"mu", 35.0},  {"ks", 12e3},     {"cs", 4e3},
          {"kt", 150e3}, {"wn", 100.0}, {"delta", 0.7071}};
}

Params half_car_defaults() {
  return {{"ms", 1600.0}, {"Ipsi", 1000.0}, {"m1", 100.0}, {"m2", 100.0},    {"k1", 40e3},
          {"k2", 40e3},   {"c1", 10e3},     {"c2", 10e3},  {"kt1", 500e3},   {"kt2", 500e3},
          {"l1", 1.15},   {"l2", 1.35},     {"wn", 100.0}, {"delta", 0.7071}};
}

Params full_car_defaults() {
  return {{"ms", 1600.0}, {"Itheta", 1000.0}, {"Iphi", 450.0}, {"mf", 50.0}, {"mr", 50.0},
          {"kf", 20e3},   {"kr", 20e3},       {"cf", 5e3},     {"cr", 5e3},  {"ktf", 250e3},
          {"ktr", 250e3}, {"lf", 1.15},       {"lr", 1.35},    {"tf", 0.75}, {"tr", 0.75},
          {"wn", 100.0},  {"delta", 0.7071}};
}

Eigen::MatrixXd step_response(const LinearModel& m, const std::string& input, double amplitude,
                              double t0, const std::vector<double>& times) {
  const int j = m.input_index(input);
  const Eigen::Index n = m.A.rows();
  // exp([[A, b], [0, 0]] tau) = [[e^{A tau}, int_0^tau e^{A s} ds b], [0, 1]].
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + 1, n + 1);
  aug.topLeftCorner(n, n) = m.A;
  aug.topRightCorner(n, 1) = m.B.col(j);
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(times.size()),
                                            static_cast<Eigen::Index>(m.outputs.size()));
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double tau = times[k] - t0;
    if (tau < 0.0) continue;
    const Eigen::MatrixXd E = (aug * tau).exp();
    const Eigen::VectorXd x = amplitude * E.topRightCorner(n, 1);
    y.row(static_cast<Eigen::Index>(k)) = (m.C * x + amplitude * m.D.col(j)).transpose();
  }
  return y;
}

Eigen::MatrixXcd freq_response(const LinearModel& m, double omega) {
  using cd = std::complex<double>;
  const Eigen::Index n = m.A.rows();
  const Eigen::MatrixXcd sI_A = cd(0.0, omega) * Eigen::MatrixXcd::Identity(n, n) - m.A.cast<cd>();
  const Eigen::MatrixXcd X = sI_A.partialPivLu().solve(m.B.cast<cd>());
  return m.C.cast<cd>() * X + m.D.cast<cd>();
}

}  // namespace vsim::reference
