#include "vsim/scenarios/road.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

#include "vsim/scenarios/scenario.hpp"

namespace vsim::scenarios {

double iso8608_gd0(char c) {
  if (c < 'A' || c > 'H')
    throw std::invalid_argument(std::string("ISO 8608 class '") + c + "': expected A to H");
  return 16e-6 * std::pow(4.0, c - 'A');
}

double iso8608_psd(const Iso8608& r, double n) {
  if (!(n >= r.n_min && n <= r.n_max) || n <= 0) return 0.0;
  return r.gd0 * std::pow(n / kIso8608N0, -r.waviness);
}

double iso8608_rms(const Iso8608& r) {
  // int_{n1}^{n2} Gd0 (n/n0)^-w dn
  const double w = r.waviness, n0 = kIso8608N0;
  double integral;
  if (std::fabs(w - 1.0) < 1e-12)
    integral = r.gd0 * n0 * std::log(r.n_max / r.n_min);
  else
    integral =
        r.gd0 * std::pow(n0, w) * (std::pow(r.n_max, 1 - w) - std::pow(r.n_min, 1 - w)) / (1 - w);
  return std::sqrt(integral);
}

namespace {
// Cubic Hermite basis on [0, 1] with values y0, y1 and slopes m0, m1 (per unit of t).
double hermite(double t, double y0, double y1, double m0, double m1) {
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * y0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * y1 +
         (t3 - t2) * m1;
}
double hermite_d(double t, double y0, double y1, double m0, double m1) {
  const double t2 = t * t;
  return (6 * t2 - 6 * t) * y0 + (3 * t2 - 4 * t + 1) * m0 + (-6 * t2 + 6 * t) * y1 +
         (3 * t2 - 2 * t) * m1;
}
}  // namespace

double PeriodicGrid::height(double s) const {
  if (z_.empty()) return 0.0;
  const auto n = static_cast<long>(z_.size());
  const double x = s / ds_;
  const double f = std::floor(x);
  const double t = x - f;
  long i = static_cast<long>(f) % n;
  if (i < 0) i += n;
  auto at = [&](long k) { return z_[static_cast<std::size_t>(((k % n) + n) % n)]; };
  const double y0 = at(i), y1 = at(i + 1);
  const double m0 = 0.5 * (y1 - at(i - 1)), m1 = 0.5 * (at(i + 2) - y0);
  return hermite(t, y0, y1, m0, m1);
}

double PeriodicGrid::slope(double s) const {
  if (z_.empty()) return 0.0;
  const auto n = static_cast<long>(z_.size());
  const double x = s / ds_;
  const double f = std::floor(x);
  const double t = x - f;
  long i = static_cast<long>(f) % n;
  if (i < 0) i += n;
  auto at = [&](long k) { return z_[static_cast<std::size_t>(((k % n) + n) % n)]; };
  const double y0 = at(i), y1 = at(i + 1);
  const double m0 = 0.5 * (y1 - at(i - 1)), m1 = 0.5 * (at(i + 2) - y0);
  return hermite_d(t, y0, y1, m0, m1) / ds_;
}

std::pair<PeriodicGrid, PeriodicGrid> generate_iso8608(const Iso8608& r) {
  if (!(r.length > 0) || !(r.n_min > 0) || !(r.n_max > r.n_min))
    throw std::invalid_argument("ISO 8608 road: expected length > 0 and 0 < n_min < n_max");
  const double L = r.length;
  // Sinusoid k sits at n_k = k / L and carries the variance of its bin
  // [n_k - 1/(2L), n_k + 1/(2L)] clipped to the band, so the profile's variance is the band's.
  const long k_min = std::max(1L, static_cast<long>(std::floor(r.n_min * L + 0.5)));
  const long k_max = static_cast<long>(std::floor(r.n_max * L + 0.5));
  if (k_max < k_min)
    throw std::invalid_argument("ISO 8608 road: length " + std::to_string(L) +
                                " m holds no wavelength of the band; make it longer than 1/n_min");
  auto bin_variance = [&](long k) {
    Iso8608 b = r;
    b.n_min = std::max(r.n_min, (static_cast<double>(k) - 0.5) / L);
    b.n_max = std::min(r.n_max, (static_cast<double>(k) + 0.5) / L);
    if (!(b.n_max > b.n_min)) return 0.0;
    const double rms = iso8608_rms(b);
    return rms * rms;
  };
  // Grid: a power of two, at least 10 points per shortest wavelength and above Nyquist.
  std::size_t m = 1;
  while (static_cast<double>(m) < 10.0 * r.n_max * L || static_cast<long>(m) <= 2 * k_max + 2)
    m *= 2;
  if (m > (std::size_t{1} << 26))
    throw std::invalid_argument("ISO 8608 road: length x n_max too large (over 2^26 points)");
  std::mt19937_64 rng(r.seed);
  // A phase in [0, 2 pi) from the top 53 bits: the same doubles on every machine.
  auto phase = [&rng]() {
    return 2.0 * std::numbers::pi * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  Eigen::FFT<double> fft;
  auto track = [&]() {
    std::vector<std::complex<double>> spec(m, 0.0), out;
    for (long k = k_min; k <= k_max; ++k) {
      const double amp = std::sqrt(2.0 * bin_variance(k));
      // inv() divides by m: z_j = Re sum_k amp e^{i phi} e^{2 pi i k j / m}.
      spec[static_cast<std::size_t>(k)] = std::polar(amp * static_cast<double>(m), phase());
    }
    fft.inv(out, spec);
    std::vector<double> z(m);
    for (std::size_t j = 0; j < m; ++j) z[j] = out[j].real();
    return PeriodicGrid(L / static_cast<double>(m), std::move(z));
  };
  PeriodicGrid left = track();
  PeriodicGrid right = track();
  return {std::move(left), std::move(right)};
}

double RoadEvent::height_at(double s) const {
  const double x = s - at;
  const double pi = std::numbers::pi;
  switch (kind) {
    case Kind::Bump:
    case Kind::Pothole: {
      if (x <= 0 || x >= length) return 0.0;
      const double shape =
          cosine ? 0.5 * (1 - std::cos(2 * pi * x / length)) : std::sin(pi * x / length);
      return (kind == Kind::Bump ? height : -height) * shape;
    }
    case Kind::Step:  // a half-cosine rise over `length`
      if (x <= 0) return 0.0;
      if (x >= length) return height;
      return height * 0.5 * (1 - std::cos(pi * x / length));
    case Kind::Ramp:
      if (x <= 0) return 0.0;
      if (x >= length) return height;
      return height * x / length;
    case Kind::Sine:
      if (x <= 0 || (length > 0 && x >= length)) return 0.0;
      return height * std::sin(2 * pi * x / wavelength);
  }
  return 0.0;
}

double RoadEvent::slope_at(double s) const {
  const double x = s - at;
  const double pi = std::numbers::pi;
  switch (kind) {
    case Kind::Bump:
    case Kind::Pothole: {
      if (x <= 0 || x >= length) return 0.0;
      const double d = cosine ? pi / length * std::sin(2 * pi * x / length)
                              : pi / length * std::cos(pi * x / length);
      return (kind == Kind::Bump ? height : -height) * d;
    }
    case Kind::Step:
      if (x <= 0 || x >= length) return 0.0;
      return height * 0.5 * pi / length * std::sin(pi * x / length);
    case Kind::Ramp:
      return x <= 0 || x >= length ? 0.0 : height / length;
    case Kind::Sine:
      if (x <= 0 || (length > 0 && x >= length)) return 0.0;
      return height * 2 * pi / wavelength * std::cos(2 * pi * x / wavelength);
  }
  return 0.0;
}

double RoadTable::height(double x, bool right_track) const {
  const auto& z = right_track ? right : left;
  if (s.empty()) return 0.0;
  if (x <= s.front()) return z.front();
  if (x >= s.back()) return z.back();
  const auto i = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), x) - s.begin()) - 1;
  const double t = (x - s[i]) / (s[i + 1] - s[i]);
  return z[i] + t * (z[i + 1] - z[i]);
}

double RoadTable::slope(double x, bool right_track) const {
  const auto& z = right_track ? right : left;
  if (s.size() < 2 || x <= s.front() || x >= s.back()) return 0.0;
  const auto i = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), x) - s.begin()) - 1;
  return (z[i + 1] - z[i]) / (s[i + 1] - s[i]);
}

RoadTable read_road_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ScenarioError(file.string() + ": cannot open the road file");
  RoadTable t;
  std::string line;
  int lineno = 0, columns = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    bool numeric = true;
    while (std::getline(ss, cell, ',')) {
      char* end = nullptr;
      const double x = std::strtod(cell.c_str(), &end);
      while (end && (*end == ' ' || *end == '\t')) ++end;
      if (cell.empty() || *end != '\0' || !std::isfinite(x)) {
        numeric = false;
        break;
      }
      v.push_back(x);
    }
    if (!numeric) {
      if (t.s.empty() && columns == 0) {  // the header
        columns = -1;
        continue;
      }
      throw ScenarioError(file.string() + ":" + std::to_string(lineno) +
                          ": expected numbers: distance, height (or distance, left, right)");
    }
    if (v.size() != 2 && v.size() != 3)
      throw ScenarioError(file.string() + ":" + std::to_string(lineno) +
                          ": expected 2 columns (distance, height) or 3 (distance, left, right), "
                          "found " +
                          std::to_string(v.size()));
    const int c = static_cast<int>(v.size());
    if (columns > 0 && c != columns)
      throw ScenarioError(file.string() + ":" + std::to_string(lineno) + ": expected " +
                          std::to_string(columns) + " columns as in the first row, found " +
                          std::to_string(c));
    columns = c;
    if (!t.s.empty() && !(v[0] > t.s.back()))
      throw ScenarioError(file.string() + ":" + std::to_string(lineno) + ": distance " +
                          std::to_string(v[0]) +
                          " is not after the previous row's; distances "
                          "must increase");
    t.s.push_back(v[0]);
    t.left.push_back(v[1]);
    t.right.push_back(c == 3 ? v[2] : v[1]);
  }
  if (t.s.empty()) throw ScenarioError(file.string() + ": no rows (distance, height)");
  return t;
}

double RoadProfile::height(double s, bool right_track) const {
  double z = 0.0;
  for (const auto& g : iso_tracks) z += (right_track ? g.second : g.first).height(s);
  for (const auto& t : tables) z += t.height(s, right_track);
  for (const auto& e : events)
    if (e.tracks & (right_track ? 2 : 1)) z += e.height_at(s);
  return z;
}

double RoadProfile::slope(double s, bool right_track) const {
  double d = 0.0;
  for (const auto& g : iso_tracks) d += (right_track ? g.second : g.first).slope(s);
  for (const auto& t : tables) d += t.slope(s, right_track);
  for (const auto& e : events)
    if (e.tracks & (right_track ? 2 : 1)) d += e.slope_at(s);
  return d;
}

}  // namespace vsim::scenarios
