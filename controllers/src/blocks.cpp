#include "vsim/controllers/blocks.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace vsim::controllers {
namespace {

Polynomial strip_leading_zeros(Polynomial p) {
  std::size_t k = 0;
  while (k + 1 < p.size() && p[k] == 0.0) ++k;
  p.erase(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(k));
  return p;
}

Polynomial poly_from_roots(const std::vector<std::complex<double>>& roots) {
  std::vector<std::complex<double>> c{1.0};
  for (const auto& r : roots) {
    std::vector<std::complex<double>> n(c.size() + 1, 0.0);
    for (std::size_t i = 0; i < c.size(); ++i) {
      n[i] += c[i];
      n[i + 1] -= r * c[i];
    }
    c = std::move(n);
  }
  Polynomial p;
  for (const auto& z : c) p.push_back(z.real());
  return p;
}

void check_conjugates(const std::vector<std::complex<double>>& roots, const char* what) {
  std::vector<bool> used(roots.size(), false);
  for (std::size_t i = 0; i < roots.size(); ++i) {
    const auto& r = roots[i];
    const double scale = std::max(1.0, std::abs(r));
    if (std::fabs(r.imag()) <= 1e-12 * scale || used[i]) continue;
    bool found = false;
    for (std::size_t j = 0; j < roots.size() && !found; ++j)
      if (j != i && !used[j] && std::abs(roots[j] - std::conj(r)) <= 1e-9 * scale) {
        used[j] = used[i] = true;
        found = true;
      }
    if (!found)
      throw ControllerError(std::string("the complex ") + what + " " + std::to_string(r.real()) +
                            (r.imag() >= 0 ? "+" : "") + std::to_string(r.imag()) +
                            "j has no conjugate partner (a real system needs both)");
  }
}

Eigen::MatrixXd blkdiag(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(a.rows() + b.rows(), a.cols() + b.cols());
  m.topLeftCorner(a.rows(), a.cols()) = a;
  m.bottomRightCorner(b.rows(), b.cols()) = b;
  return m;
}

Eigen::MatrixXd vstack(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  Eigen::MatrixXd m(a.rows() + b.rows(), std::max(a.cols(), b.cols()));
  m << a, b;
  return m;
}

Eigen::MatrixXd hstack(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  Eigen::MatrixXd m(std::max(a.rows(), b.rows()), a.cols() + b.cols());
  m << a, b;
  return m;
}

const char* kind_name(Composition k) {
  switch (k) {
    case Composition::Series:
      return "series";
    case Composition::Parallel:
      return "parallel";
    case Composition::Diag:
      return "diag";
    case Composition::Stack:
      return "stack";
  }
  return "?";
}

}  // namespace

TransferFunction zpk_to_tf(const std::vector<std::complex<double>>& zeros,
                           const std::vector<std::complex<double>>& poles, double gain) {
  check_conjugates(zeros, "zero");
  check_conjugates(poles, "pole");
  TransferFunction tf{poly_from_roots(zeros), poly_from_roots(poles)};
  for (double& c : tf.num) c *= gain;
  return tf;
}

StateSpace realise(const TransferFunction& tf) {
  Polynomial num = strip_leading_zeros(tf.num), den = strip_leading_zeros(tf.den);
  if (num.empty()) num = {0.0};
  if (den.empty() || den[0] == 0.0)
    throw ControllerError("transfer function with a zero denominator");
  for (double c : num)
    if (!std::isfinite(c)) throw ControllerError("transfer function numerator is not finite");
  for (double c : den)
    if (!std::isfinite(c)) throw ControllerError("transfer function denominator is not finite");
  const int n = static_cast<int>(den.size()) - 1;
  if (static_cast<int>(num.size()) - 1 > n)
    throw ControllerError("transfer function is improper (numerator degree " +
                          std::to_string(num.size() - 1) + " > denominator degree " +
                          std::to_string(n) + "); only proper systems can be realised");
  const double a0 = den[0];
  // den = s^n + a1 s^(n-1) + ... + an, num = b0 s^n + ... + bn (padded), both divided by a0.
  std::vector<double> a(static_cast<std::size_t>(n) + 1), b(static_cast<std::size_t>(n) + 1, 0.0);
  for (int i = 0; i <= n; ++i)
    a[static_cast<std::size_t>(i)] = den[static_cast<std::size_t>(i)] / a0;
  const std::size_t pad = static_cast<std::size_t>(n) + 1 - num.size();
  for (std::size_t i = 0; i < num.size(); ++i) b[pad + i] = num[i] / a0;
  StateSpace ss;
  ss.A = Eigen::MatrixXd::Zero(n, n);
  ss.B = Eigen::MatrixXd::Zero(n, 1);
  ss.C = Eigen::MatrixXd::Zero(1, n);
  ss.D = Eigen::MatrixXd::Constant(1, 1, b[0]);
  // Controllable canonical form (e.g. Kailath, Linear Systems, 1980, sec. 2.1): the first state
  // is the highest derivative of the partial state.
  for (int i = 0; i < n; ++i) {
    ss.A(0, i) = -a[static_cast<std::size_t>(i) + 1];
    if (i + 1 < n) ss.A(i + 1, i) = 1.0;
    ss.C(0, i) = b[static_cast<std::size_t>(i) + 1] - a[static_cast<std::size_t>(i) + 1] * b[0];
  }
  if (n > 0) ss.B(0, 0) = 1.0;
  // Scaling (a diagonal similarity x = T z, T = diag(w^(n-1), ..., w, 1) with w = |an|^(1/n),
  // the geometric mean of the root magnitudes): the companion form's entries a_i grow like w^i,
  // its scaled entries stay near w. Same transfer function, far better conditioned (the
  // closed-loop A of the thesis controllers would otherwise have condition numbers ~1e15).
  const double an = std::fabs(a[static_cast<std::size_t>(n)]);
  const double w = n > 0 && an > 0 ? std::pow(an, 1.0 / n) : 1.0;
  if (n > 1 && std::isfinite(w) && w > 0) {
    Eigen::VectorXd t(n);
    for (int i = 0; i < n; ++i) t[i] = std::pow(w, n - 1 - i);
    ss.A = t.cwiseInverse().asDiagonal() * ss.A * t.asDiagonal();
    ss.B = t.cwiseInverse().asDiagonal() * ss.B;
    ss.C = ss.C * t.asDiagonal();
  }
  // Then B and C of equal size (x = k z): the gain sits half in each.
  const double bn = ss.B.norm(), cn = ss.C.norm();
  if (n > 0 && bn > 0 && cn > 0) {
    const double k = std::sqrt(cn / bn);
    ss.B *= k;
    ss.C /= k;
  }
  return ss;
}

StateSpace realise(const std::vector<std::vector<TransferFunction>>& entries) {
  const int rows = static_cast<int>(entries.size());
  if (rows == 0) throw ControllerError("empty transfer-function matrix");
  const int cols = static_cast<int>(entries[0].size());
  StateSpace ss;
  ss.A.resize(0, 0);
  ss.B.resize(0, cols);
  ss.C.resize(rows, 0);
  ss.D = Eigen::MatrixXd::Zero(rows, cols);
  for (int i = 0; i < rows; ++i) {
    if (static_cast<int>(entries[static_cast<std::size_t>(i)].size()) != cols)
      throw ControllerError("transfer-function matrix row " + std::to_string(i + 1) + " has " +
                            std::to_string(entries[static_cast<std::size_t>(i)].size()) +
                            " entries, row 1 has " + std::to_string(cols));
    for (int j = 0; j < cols; ++j) {
      const StateSpace e =
          realise(entries[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]);
      const Eigen::Index n0 = ss.A.rows(), n = e.A.rows();
      ss.A = blkdiag(ss.A, e.A);
      Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n0 + n, cols);
      B.topRows(n0) = ss.B;
      B.block(n0, j, n, 1) = e.B;
      ss.B = B;
      Eigen::MatrixXd C = Eigen::MatrixXd::Zero(rows, n0 + n);
      C.leftCols(n0) = ss.C;
      C.block(i, n0, 1, n) = e.C;
      ss.C = C;
      ss.D(i, j) = e.D(0, 0);
    }
  }
  return ss;
}

StateSpace ss_series(const StateSpace& a, const StateSpace& b) {
  // x = [xa; xb]: xa' = Aa xa + Ba y, xb' = Ab xb + Bb (Ca xa + Da y), u = Cb xb + Db (Ca xa + Da
  // y)
  StateSpace s;
  const Eigen::Index na = a.A.rows(), nb = b.A.rows();
  s.A = Eigen::MatrixXd::Zero(na + nb, na + nb);
  s.A.topLeftCorner(na, na) = a.A;
  s.A.bottomLeftCorner(nb, na) = b.B * a.C;
  s.A.bottomRightCorner(nb, nb) = b.A;
  s.B = vstack(a.B, b.B * a.D);
  s.C = hstack(b.D * a.C, b.C);
  s.D = b.D * a.D;
  return s;
}

StateSpace ss_parallel(const StateSpace& a, const StateSpace& b) {
  StateSpace s;
  s.A = blkdiag(a.A, b.A);
  s.B = vstack(a.B, b.B);
  s.C = hstack(a.C, b.C);
  s.D = a.D + b.D;
  return s;
}

StateSpace ss_diag(const StateSpace& a, const StateSpace& b) {
  StateSpace s;
  s.A = blkdiag(a.A, b.A);
  s.B = blkdiag(a.B, b.B);
  s.C = blkdiag(a.C, b.C);
  s.D = blkdiag(a.D, b.D);
  return s;
}

StateSpace ss_stack(const StateSpace& a, const StateSpace& b) {
  StateSpace s;
  s.A = blkdiag(a.A, b.A);
  s.B = vstack(a.B, b.B);
  s.C = blkdiag(a.C, b.C);
  s.D = vstack(a.D, b.D);
  return s;
}

Eigen::MatrixXcd evaluate_tf(const StateSpace& ss, std::complex<double> s) {
  const Eigen::Index n = ss.A.rows();
  Eigen::MatrixXcd D = ss.D.cast<std::complex<double>>();
  if (n == 0) return D;
  const Eigen::MatrixXcd M =
      s * Eigen::MatrixXcd::Identity(n, n) - ss.A.cast<std::complex<double>>();
  return ss.C.cast<std::complex<double>>() *
             M.partialPivLu().solve(ss.B.cast<std::complex<double>>()) +
         D;
}

LtiController::LtiController(StateSpace ss, std::vector<std::string> names)
    : ss_(std::move(ss)), names_(std::move(names)) {
  const Eigen::Index n = ss_.A.rows();
  if (ss_.A.cols() != n || ss_.B.rows() != n || ss_.C.cols() != n || ss_.C.rows() != ss_.D.rows() ||
      ss_.B.cols() != ss_.D.cols())
    throw ControllerError("state-space sizes do not agree: A " + std::to_string(ss_.A.rows()) +
                          "x" + std::to_string(ss_.A.cols()) + ", B " +
                          std::to_string(ss_.B.rows()) + "x" + std::to_string(ss_.B.cols()) +
                          ", C " + std::to_string(ss_.C.rows()) + "x" +
                          std::to_string(ss_.C.cols()) + ", D " + std::to_string(ss_.D.rows()) +
                          "x" + std::to_string(ss_.D.cols()));
  if (!ss_.A.allFinite() || !ss_.B.allFinite() || !ss_.C.allFinite() || !ss_.D.allFinite())
    throw ControllerError("state-space matrices have non-finite entries");
  if (ss_.D.size() == 0 && ss_.D.rows() == 0)
    throw ControllerError("a controller needs at least one output");
  if (!names_.empty() && static_cast<Eigen::Index>(names_.size()) != n)
    throw ControllerError("state names do not match the number of states");
}

std::vector<std::string> LtiController::state_names() const {
  return names_.empty() ? Controller::state_names() : names_;
}

void LtiController::derivatives(double, const double* x, const double* y, double* xdot) const {
  const Eigen::Index n = ss_.A.rows();
  if (n == 0) return;
  Eigen::Map<Eigen::VectorXd>(xdot, n).noalias() =
      ss_.A * Eigen::Map<const Eigen::VectorXd>(x, n) +
      ss_.B * Eigen::Map<const Eigen::VectorXd>(y, ss_.B.cols());
}

void LtiController::outputs(double, const double* x, const double* y, double* u) const {
  const Eigen::Index n = ss_.A.rows();
  Eigen::Map<Eigen::VectorXd> uv(u, ss_.D.rows());
  uv.noalias() = ss_.D * Eigen::Map<const Eigen::VectorXd>(y, ss_.D.cols());
  if (n > 0) uv.noalias() += ss_.C * Eigen::Map<const Eigen::VectorXd>(x, n);
}

CompositeController::CompositeController(Composition kind,
                                         std::vector<std::shared_ptr<Controller>> parts,
                                         std::vector<std::string> names)
    : kind_(kind), parts_(std::move(parts)), names_(std::move(names)) {
  if (parts_.empty()) throw ControllerError(std::string(kind_name(kind)) + ": no parts");
  if (names_.size() != parts_.size()) {
    names_.clear();
    for (std::size_t k = 0; k < parts_.size(); ++k) names_.push_back("b" + std::to_string(k + 1));
  }
  auto sizes = [](const Controller& c) {
    return std::to_string(c.num_inputs()) + " inputs, " + std::to_string(c.num_outputs()) +
           " outputs";
  };
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const Controller& p = *parts_[k];
    nx_ += p.num_states();
    if (k == 0) {
      ny_ = p.num_inputs();
      nu_ = p.num_outputs();
      continue;
    }
    const Controller& prev = *parts_[k - 1];
    const std::string where = std::string(kind_name(kind)) + " part " + std::to_string(k + 1) +
                              " ('" + names_[k] + "', " + sizes(p) + ")";
    switch (kind) {
      case Composition::Series:
        if (p.num_inputs() != prev.num_outputs())
          throw ControllerError(where + " follows a part with " +
                                std::to_string(prev.num_outputs()) +
                                " outputs; its inputs must match");
        nu_ = p.num_outputs();
        break;
      case Composition::Parallel:
        if (p.num_inputs() != ny_ || p.num_outputs() != nu_)
          throw ControllerError(where + ": parallel parts need the same sizes as part 1 (" +
                                sizes(*parts_[0]) + ")");
        break;
      case Composition::Diag:
        ny_ += p.num_inputs();
        nu_ += p.num_outputs();
        break;
      case Composition::Stack:
        if (p.num_inputs() != ny_)
          throw ControllerError(where + ": stacked parts need the inputs of part 1 (" +
                                std::to_string(ny_) + ")");
        nu_ += p.num_outputs();
        break;
    }
  }
}

bool CompositeController::direct_feedthrough() const {
  if (kind_ == Composition::Series)
    return std::all_of(parts_.begin(), parts_.end(),
                       [](const auto& p) { return p->direct_feedthrough(); });
  return std::any_of(parts_.begin(), parts_.end(),
                     [](const auto& p) { return p->direct_feedthrough(); });
}

std::vector<std::string> CompositeController::state_names() const {
  std::vector<std::string> n;
  for (std::size_t k = 0; k < parts_.size(); ++k)
    for (const auto& s : parts_[k]->state_names()) n.push_back(names_[k] + "." + s);
  return n;
}

void CompositeController::propagate(double t, const double* x, const double* y,
                                    std::vector<Eigen::VectorXd>& ins,
                                    std::vector<Eigen::VectorXd>& outs) const {
  ins.resize(parts_.size());
  outs.resize(parts_.size());
  int yo = 0, xo = 0;
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const Controller& p = *parts_[k];
    if (kind_ == Composition::Series && k > 0)
      ins[k] = outs[k - 1];
    else if (kind_ == Composition::Diag) {
      ins[k] = Eigen::Map<const Eigen::VectorXd>(y + yo, p.num_inputs());
      yo += p.num_inputs();
    } else
      ins[k] = Eigen::Map<const Eigen::VectorXd>(y, p.num_inputs());
    outs[k].resize(p.num_outputs());
    p.outputs(t, x + xo, ins[k].data(), outs[k].data());
    xo += p.num_states();
  }
}

void CompositeController::derivatives(double t, const double* x, const double* y,
                                      double* xdot) const {
  std::vector<Eigen::VectorXd> ins, outs;
  propagate(t, x, y, ins, outs);
  int xo = 0;
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    parts_[k]->derivatives(t, x + xo, ins[k].data(), xdot + xo);
    xo += parts_[k]->num_states();
  }
}

void CompositeController::outputs(double t, const double* x, const double* y, double* u) const {
  std::vector<Eigen::VectorXd> ins, outs;
  propagate(t, x, y, ins, outs);
  Eigen::Map<Eigen::VectorXd> uv(u, nu_);
  switch (kind_) {
    case Composition::Series:
      uv = outs.back();
      break;
    case Composition::Parallel:
      uv.setZero();
      for (const auto& o : outs) uv += o;
      break;
    case Composition::Diag:
    case Composition::Stack: {
      Eigen::Index o = 0;
      for (const auto& v : outs) {
        uv.segment(o, v.size()) = v;
        o += v.size();
      }
      break;
    }
  }
}

double CompositeController::sample_period() const {
  double period = 0.0;
  for (const auto& p : parts_) {
    const double s = p->sample_period();
    if (s <= 0) continue;
    if (period > 0 && std::fabs(s - period) > 1e-12 * period)
      throw ControllerError("sampled parts of one controller must share one rate");
    period = s;
  }
  return period;
}

void CompositeController::sample(double t, const double* x, const double* y) {
  std::vector<Eigen::VectorXd> ins, outs;
  propagate(t, x, y, ins, outs);
  int xo = 0;
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    parts_[k]->sample(t, x + xo, ins[k].data());
    xo += parts_[k]->num_states();
  }
}

std::shared_ptr<Controller> compose(Composition kind,
                                    const std::vector<std::shared_ptr<Controller>>& parts,
                                    const std::vector<std::string>& part_names) {
  // Sizes are checked by the generic composite first (one set of messages).
  auto generic = std::make_shared<CompositeController>(kind, parts, part_names);
  if (!std::all_of(parts.begin(), parts.end(), [](const auto& p) { return p->linear(); }))
    return generic;
  StateSpace s = *parts[0]->linear();
  for (std::size_t k = 1; k < parts.size(); ++k) {
    const StateSpace& b = *parts[k]->linear();
    switch (kind) {
      case Composition::Series:
        s = ss_series(s, b);
        break;
      case Composition::Parallel:
        s = ss_parallel(s, b);
        break;
      case Composition::Diag:
        s = ss_diag(s, b);
        break;
      case Composition::Stack:
        s = ss_stack(s, b);
        break;
    }
  }
  return std::make_shared<LtiController>(std::move(s), generic->state_names());
}

}  // namespace vsim::controllers
