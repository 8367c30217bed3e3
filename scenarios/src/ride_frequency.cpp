#include "vsim/scenarios/ride_frequency.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "vsim/lti/response.hpp"

namespace vsim::scenarios {
namespace {

// 8-point Gauss-Legendre nodes and weights on [-1, 1] (Abramowitz and Stegun, Table 25.4).
constexpr double kNodes[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                              0.9602898564975363};
constexpr double kWeights[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                0.1012285362903763};

struct Channels {
  std::vector<int> col;
  std::vector<double> delay;
};

Channels channels(const lti::StateSpace& L, const std::vector<RoadWheel>& wheels, double speed) {
  if (!(speed > 0)) throw std::invalid_argument("the speed must be positive");
  Channels c;
  const double xf = front_x(wheels);
  for (const auto& w : wheels) {
    const auto it = std::find(L.inputs.begin(), L.inputs.end(), w.input);
    if (it == L.inputs.end())
      throw std::invalid_argument("the linear model has no input '" + w.input + "'");
    c.col.push_back(static_cast<int>(it - L.inputs.begin()));
    c.delay.push_back((xf - w.x) / speed);
  }
  return c;
}

void psd_at(const lti::StateSpace& L, const Channels& ch, const std::vector<RoadWheel>& wheels,
            const Iso8608& road, double speed, double f, std::vector<double>& psd) {
  const double w = 2 * std::numbers::pi * f;
  const Eigen::MatrixXcd H = lti::frequency_response(L, w);
  Iso8608 unbounded = road;  // the band is the integration's range
  unbounded.n_min = 0.0;
  unbounded.n_max = std::numeric_limits<double>::infinity();
  const double gz = iso8608_psd(unbounded, f / speed) / speed;
  psd.resize(static_cast<std::size_t>(L.num_outputs()));
  for (int o = 0; o < L.num_outputs(); ++o) {
    std::complex<double> left = 0, right = 0;
    for (std::size_t i = 0; i < wheels.size(); ++i) {
      const std::complex<double> h = H(o, ch.col[i]) * std::polar(1.0, -w * ch.delay[i]);
      (wheels[i].right ? right : left) += h;
    }
    psd[static_cast<std::size_t>(o)] = gz * (std::norm(left) + std::norm(right));
  }
}

}  // namespace

std::vector<double> ride_psd(const lti::StateSpace& L, const std::vector<RoadWheel>& wheels,
                             const Iso8608& road, double speed, double f) {
  std::vector<double> psd;
  psd_at(L, channels(L, wheels, speed), wheels, road, speed, f, psd);
  return psd;
}

std::vector<RideFigure> ride_figures(const lti::StateSpace& L,
                                     const std::vector<std::string>& units,
                                     const std::vector<RoadWheel>& wheels, const Iso8608& road,
                                     double speed, RideSpectrum* spectrum) {
  const int ny = L.num_outputs();
  const Channels ch = channels(L, wheels, speed);
  const std::vector<double>& delay = ch.delay;
  const double max_delay = *std::max_element(delay.begin(), delay.end());

  // The band in Hz; an open band is closed at 1e-6 / 1e6 times the pole frequencies.
  double f_lo = speed * road.n_min, f_hi = speed * road.n_max;
  const bool open_top = !std::isfinite(f_hi);
  if (f_lo <= 0 || open_top) {
    double pmin = std::numeric_limits<double>::infinity(), pmax = 0;
    for (const auto& p : lti::poles(L)) {
      const double a = std::abs(p) / (2 * std::numbers::pi);
      if (a > 1e-9) pmin = std::min(pmin, a), pmax = std::max(pmax, a);
    }
    if (!std::isfinite(pmin)) pmin = pmax = 1.0;
    if (f_lo <= 0) f_lo = 1e-6 * pmin;
    if (open_top) f_hi = 1e6 * pmax;
  }
  // Panels: 40 per decade, and at most 1/8 of the delay ripple's period 1/max_delay up to
  // 1 kHz (above it the road's input is negligible for any vehicle).
  std::vector<double> edges = {f_lo};
  while (edges.back() < f_hi) {
    double next = edges.back() * std::pow(10.0, 1.0 / 40);
    if (max_delay > 0 && edges.back() < 1e3)
      next = std::min(next, edges.back() + 1.0 / (8 * max_delay));
    edges.push_back(std::min(next, f_hi));
  }

  std::vector<RideFigure> out(static_cast<std::size_t>(ny));
  for (int o = 0; o < ny; ++o) {
    out[static_cast<std::size_t>(o)].name =
        L.outputs.empty() ? "y" + std::to_string(o) : L.outputs[static_cast<std::size_t>(o)];
    out[static_cast<std::size_t>(o)].unit =
        o < static_cast<int>(units.size()) ? units[static_cast<std::size_t>(o)] : "";
    out[static_cast<std::size_t>(o)].weighted = weighting_for_unit(
        out[static_cast<std::size_t>(o)].unit, out[static_cast<std::size_t>(o)].weighting);
  }
  std::vector<double> var(static_cast<std::size_t>(ny), 0.0),
      var_w(static_cast<std::size_t>(ny), 0.0);
  std::vector<double> psd(static_cast<std::size_t>(ny));
  auto output_psd = [&](double f) { psd_at(L, ch, wheels, road, speed, f, psd); };
  for (std::size_t p = 0; p + 1 < edges.size(); ++p) {
    const double a = edges[p], b = edges[p + 1], mid = 0.5 * (a + b), half = 0.5 * (b - a);
    for (int k = 0; k < 8; ++k) {
      const double x = (k < 4 ? -1 : 1) * kNodes[k % 4], wgt = kWeights[k % 4] * half;
      const double f = mid + half * x;
      output_psd(f);
      for (int o = 0; o < ny; ++o) {
        var[static_cast<std::size_t>(o)] += wgt * psd[static_cast<std::size_t>(o)];
        if (out[static_cast<std::size_t>(o)].weighted)
          var_w[static_cast<std::size_t>(o)] +=
              wgt * psd[static_cast<std::size_t>(o)] *
              std::norm(weighting_response(out[static_cast<std::size_t>(o)].weighting, f));
      }
    }
  }
  if (open_top) {  // the tail above f_hi, where G_y ~ c / f^2: integral f_hi G_y(f_hi)
    output_psd(f_hi);
    for (int o = 0; o < ny; ++o)
      var[static_cast<std::size_t>(o)] += f_hi * psd[static_cast<std::size_t>(o)];
  }
  for (int o = 0; o < ny; ++o) {
    RideFigure& fig = out[static_cast<std::size_t>(o)];
    fig.rms = std::sqrt(var[static_cast<std::size_t>(o)]);
    fig.rms_wk = std::sqrt(var_w[static_cast<std::size_t>(o)]);
    if (!std::isfinite(fig.rms) || !std::isfinite(fig.rms_wk)) {
      char b[160];
      std::snprintf(b, sizeof b,
                    "the ride figures of '%s' are not finite (rms %g, rms_wk %g) at %g m/s, "
                    "where the road's band reaches %g Hz",
                    fig.name.c_str(), fig.rms, fig.rms_wk, speed, road.n_max * speed);
      throw std::invalid_argument(b);
    }
  }
  if (spectrum) {
    spectrum->frequency.clear();
    spectrum->psd.assign(static_cast<std::size_t>(ny), {});
    const double top = std::min(f_hi, open_top ? 1e3 : f_hi);
    const int n = 400;
    for (int k = 0; k < n; ++k) {
      const double f = f_lo * std::pow(top / f_lo, static_cast<double>(k) / (n - 1));
      output_psd(f);
      spectrum->frequency.push_back(f);
      for (int o = 0; o < ny; ++o)
        spectrum->psd[static_cast<std::size_t>(o)].push_back(psd[static_cast<std::size_t>(o)]);
    }
  }
  return out;
}

}  // namespace vsim::scenarios
