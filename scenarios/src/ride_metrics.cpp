#include "vsim/scenarios/ride_metrics.hpp"

#include <Eigen/LU>
#include <unsupported/Eigen/FFT>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace vsim::scenarios {
namespace {

// One second-order section (b2 s^2 + b1 s + b0) / (s^2 + a1 s + a0).
struct Section {
  double b2, b1, b0, a1, a0;
};

std::vector<Section> sections(Weighting w) {
  const double pi = std::numbers::pi, q12 = 1.0 / std::sqrt(2.0);
  const double w1 = 2 * pi * 0.4, w2 = 2 * pi * 100.0;
  std::vector<Section> s;
  s.push_back({1.0, 0.0, 0.0, w1 / q12, w1 * w1});      // Hh
  s.push_back({0.0, 0.0, w2 * w2, w2 / q12, w2 * w2});  // Hl
  const double f34 = w == Weighting::Wk ? 12.5 : 1.0;
  const double w3 = 2 * pi * f34, w4 = 2 * pi * f34, q4 = 0.63;
  // (1 + s/w3) / (1 + s/(q4 w4) + s^2/w4^2) = (w4^2/w3 s + w4^2) / (s^2 + w4/q4 s + w4^2)
  s.push_back({0.0, w4 * w4 / w3, w4 * w4, w4 / q4, w4 * w4});  // Ht
  if (w == Weighting::Wk) {
    const double w5 = 2 * pi * 2.37, q5 = 0.91, w6 = 2 * pi * 3.35, q6 = 0.91;
    // (w5/w6)^2 (1 + s/(q5 w5) + s^2/w5^2) / (1 + s/(q6 w6) + s^2/w6^2)
    //   = (s^2 + w5/q5 s + w5^2) / (s^2 + w6/q6 s + w6^2)
    s.push_back({1.0, w5 / q5, w5 * w5, w6 / q6, w6 * w6});  // Hs
  }
  return s;
}

}  // namespace

std::complex<double> weighting_response(Weighting w, double f_hz) {
  const std::complex<double> s(0.0, 2 * std::numbers::pi * f_hz);
  std::complex<double> h = 1.0;
  for (const auto& q : sections(w))
    h *= (q.b2 * s * s + q.b1 * s + q.b0) / (s * s + q.a1 * s + q.a0);
  return h;
}

bool weighting_for_unit(const std::string& unit, Weighting& w) {
  if (unit == "m/s^2" || unit == "m/s2" || unit == "m s^-2") {
    w = Weighting::Wk;
    return true;
  }
  if (unit == "rad/s^2" || unit == "rad/s2" || unit == "rad s^-2") {
    w = Weighting::We;
    return true;
  }
  return false;
}

WeightingFilter::WeightingFilter(Weighting w, double dt) {
  if (!(dt > 0)) throw std::invalid_argument("WeightingFilter: dt must be positive");
  // Cascade of sections in controllable canonical form: section k's input is section k-1's
  // output y_{k-1} = C_{k-1} x_{k-1} + D_{k-1} u_{k-1}.
  const auto secs = sections(w);
  const int n = 2 * static_cast<int>(secs.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd B = Eigen::VectorXd::Zero(n);
  Eigen::RowVectorXd C = Eigen::RowVectorXd::Zero(n);  // running output row
  double D = 1.0;
  for (std::size_t k = 0; k < secs.size(); ++k) {
    const Section& q = secs[k];
    const int i = 2 * static_cast<int>(k);
    A(i, i + 1) = 1.0;
    A(i + 1, i) = -q.a0;
    A(i + 1, i + 1) = -q.a1;
    // input of this section: C x + D u (the previous output)
    A.row(i + 1) += C;
    B[i + 1] = D;
    Eigen::RowVectorXd c_sec = Eigen::RowVectorXd::Zero(n);
    c_sec[i] = q.b0 - q.b2 * q.a0;
    c_sec[i + 1] = q.b1 - q.b2 * q.a1;
    C = c_sec + q.b2 * C;
    D = q.b2 * D;
  }
  // exp([[A dt, B dt, 0], [0, 0, 1], [0, 0, 0]]) = [[Phi, G1, G2], [0, 1, 1], [0, 0, 1]]:
  // x(t + dt) = Phi x + G1 u_k + G2 (u_{k+1} - u_k) for u linear on the interval.
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 2, n + 2);
  M.topLeftCorner(n, n) = A * dt;
  M.block(0, n, n, 1) = B * dt;
  M(n, n + 1) = 1.0;
  const Eigen::MatrixXd E = M.exp();
  phi_ = E.topLeftCorner(n, n);
  gamma1_ = E.block(0, n, n, 1);
  gamma2_ = E.block(0, n + 1, n, 1);
  c_ = C;
  d_ = D;
  x_rest_ = -A.partialPivLu().solve(B);
  x_ = Eigen::VectorXd::Zero(n);
}

void WeightingFilter::reset(double a0) {
  // At rest for a constant input: A x + B a0 = 0 (the output is then 0, the band-limiting
  // high pass has a double zero at s = 0).
  x_ = x_rest_ * a0;
  u_ = a0;
}

double WeightingFilter::step(double a) {
  x_ = phi_ * x_ + gamma1_ * u_ + gamma2_ * (a - u_);
  u_ = a;
  return c_.dot(x_) + d_ * a;
}

SignalMetrics::SignalMetrics(double from, double dt, const std::string& unit)
    : from_(from), dt_(dt) {
  weighted_ = weighting_for_unit(unit, weighting_);
  if (weighted_) filter_.emplace_back(weighting_, dt);
}

void SignalMetrics::add(double t, double v) {
  double aw = 0.0;
  if (weighted_) {
    if (!started_) {
      filter_[0].reset(v);
      started_ = true;
    } else {
      aw = filter_[0].step(v);
    }
  }
  if (t < from_ - 1e-9 * dt_) return;
  sum_sq_ += v * v;
  sum_w2_ += aw * aw;
  sum_w4_ += aw * aw * aw * aw;
  ++n_;
}

double SignalMetrics::rms() const {
  return n_ > 0 ? std::sqrt(sum_sq_ / static_cast<double>(n_)) : 0.0;
}
double SignalMetrics::rms_weighted() const {
  return n_ > 0 ? std::sqrt(sum_w2_ / static_cast<double>(n_)) : 0.0;
}
double SignalMetrics::vdv() const {
  return std::pow(sum_w4_ * dt_, 0.25);
}

Spectrum welch_psd(const std::vector<double>& x, double dt, int segment_samples) {
  if (!(dt > 0)) throw std::invalid_argument("welch_psd: the sample interval must be positive");
  const int n_total = static_cast<int>(x.size());
  const int n = std::min(segment_samples, n_total);
  if (n < 8)
    throw std::invalid_argument("welch_psd: " + std::to_string(n) +
                                " samples per segment; expected at least 8");
  std::vector<double> w(static_cast<std::size_t>(n));
  double wss = 0.0;
  for (int i = 0; i < n; ++i) {
    w[static_cast<std::size_t>(i)] = 0.5 * (1 - std::cos(2 * std::numbers::pi * i / n));
    wss += w[static_cast<std::size_t>(i)] * w[static_cast<std::size_t>(i)];
  }
  Spectrum s;
  s.segment_samples = n;
  const int bins = n / 2 + 1;
  s.psd.assign(static_cast<std::size_t>(bins), 0.0);
  for (int k = 0; k < bins; ++k) s.frequency.push_back(k / (n * dt));
  Eigen::FFT<double> fft;
  std::vector<double> seg(static_cast<std::size_t>(n));
  std::vector<std::complex<double>> spec;
  const int hop = std::max(1, n / 2);
  for (int start = 0; start + n <= n_total; start += hop, ++s.segments) {
    double mean = 0.0;
    for (int i = 0; i < n; ++i) mean += x[static_cast<std::size_t>(start + i)];
    mean /= n;
    for (int i = 0; i < n; ++i)
      seg[static_cast<std::size_t>(i)] =
          (x[static_cast<std::size_t>(start + i)] - mean) * w[static_cast<std::size_t>(i)];
    fft.fwd(spec, seg);
    for (int k = 0; k < bins; ++k) {
      const bool single = k == 0 || (n % 2 == 0 && k == n / 2);
      s.psd[static_cast<std::size_t>(k)] +=
          (single ? 1.0 : 2.0) * std::norm(spec[static_cast<std::size_t>(k)]) * dt / wss;
    }
  }
  for (double& p : s.psd) p /= s.segments;
  return s;
}

std::string psd_unit(const std::string& unit) {
  if (unit.empty() || unit == "1" || unit == "-") return "1/Hz";
  std::string out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t slash = unit.find('/', pos);
    const std::string f = unit.substr(pos, slash == std::string::npos ? slash : slash - pos);
    const std::size_t caret = f.find('^');
    const std::string base = f.substr(0, caret);
    const std::string power = caret == std::string::npos ? "1" : f.substr(caret + 1);
    const auto letters = [](const std::string& t) {
      return !t.empty() &&
             std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isalpha(c) != 0; });
    };
    const bool digits = !power.empty() && power.size() < 3 &&
                        std::all_of(power.begin(), power.end(),
                                    [](unsigned char c) { return std::isdigit(c) != 0; });
    if (!letters(base) || !digits) return "(" + unit + ")^2/Hz";
    out += (pos ? "/" : "") + base + "^" + std::to_string(2 * std::stoi(power));
    if (slash == std::string::npos) break;
    pos = slash + 1;
  }
  return out + "/Hz";
}

}  // namespace vsim::scenarios
