#include "vsim/core/signal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vsim/core/model.hpp"

namespace vsim::core {

PiecewiseLinear::PiecewiseLinear(std::vector<std::pair<double, double>> rows)
    : rows_(std::move(rows)) {
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    if (!std::isfinite(rows_[i].first) || !std::isfinite(rows_[i].second))
      throw Error("table row " + std::to_string(i + 1) + " is not finite");
    if (i > 0 && rows_[i].first < rows_[i - 1].first)
      throw Error("table times must not decrease (row " + std::to_string(i + 1) + ")");
    if (i > 1 && rows_[i].first == rows_[i - 2].first)
      throw Error("table time " + std::to_string(rows_[i].first) +
                  " appears more than twice (row " + std::to_string(i + 1) + ")");
  }
}

double PiecewiseLinear::value(double t) const {
  if (rows_.empty()) return 0.0;
  if (t < rows_.front().first) return rows_.front().second;
  // Last row with time <= t: right-continuous at steps.
  auto it = std::upper_bound(rows_.begin(), rows_.end(), t,
                             [](double x, const auto& r) { return x < r.first; });
  const auto& lo = *(it - 1);
  if (it == rows_.end()) return lo.second;
  const auto& hi = *it;
  return lo.second + (hi.second - lo.second) * (t - lo.first) / (hi.first - lo.first);
}

double PiecewiseLinear::left_value(double t) const {
  if (rows_.empty()) return 0.0;
  if (t <= rows_.front().first) return rows_.front().second;
  // First row with time >= t: the segment ending at t approaches from the left.
  auto it = std::lower_bound(rows_.begin(), rows_.end(), t,
                             [](const auto& r, double x) { return r.first < x; });
  if (it == rows_.end()) return rows_.back().second;
  const auto& hi = *it;
  const auto& lo = *(it - 1);
  return lo.second + (hi.second - lo.second) * (t - lo.first) / (hi.first - lo.first);
}

std::vector<double> PiecewiseLinear::breakpoints() const {
  std::vector<double> b;
  for (const auto& r : rows_) b.push_back(r.first);
  b.erase(std::unique(b.begin(), b.end()), b.end());
  return b;
}

std::vector<double> InputSchedule::breakpoints(double t0, double t1) const {
  std::vector<double> b;
  for (const auto& s : signals_)
    for (double t : s.breakpoints())
      if (t > t0 && t < t1) b.push_back(t);
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  return b;
}

void InputSchedule::begin_segment(double t_lo, double t_hi) {
  const auto n = static_cast<Eigen::Index>(signals_.size());
  u0_.resize(n);
  du_.resize(n);
  t_lo_ = t_lo;
  const bool finite = std::isfinite(t_hi) && t_hi > t_lo;
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& s = signals_[i];
    u0_[i] = s.value(t_lo);
    du_[i] = finite ? (s.left_value(t_hi) - u0_[i]) / (t_hi - t_lo) : 0.0;
  }
}

}  // namespace vsim::core
