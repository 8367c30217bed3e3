// Exogenous input signals as piecewise-linear functions of time. Every input kind of the
// scenario files (constant, step, ramp, table) is one of these. A repeated time is a step; the
// value at a step time is the value after the step (right-continuous); outside the table the
// end values are held (our resolution of models.md FLAG F3).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace vsim::core {

class PiecewiseLinear {
 public:
  PiecewiseLinear() = default;
  explicit PiecewiseLinear(double constant) : rows_{{0.0, constant}} {}
  /// Rows (time, value) with non-decreasing times; a time may appear at most twice.
  explicit PiecewiseLinear(std::vector<std::pair<double, double>> rows);

  double value(double t) const;
  /// Limit from the left at t.
  double left_value(double t) const;
  /// Times where the signal or its slope changes (row times).
  std::vector<double> breakpoints() const;
  const std::vector<std::pair<double, double>>& rows() const { return rows_; }

 private:
  std::vector<std::pair<double, double>> rows_;  ///< empty means zero
};

/// One signal per model input, and the segment bookkeeping the integrator needs: between two
/// consecutive breakpoints every input is linear in t, u(t) = u0 + du (t - t0).
class InputSchedule {
 public:
  explicit InputSchedule(std::size_t n_inputs = 0) : signals_(n_inputs) {}
  void set(std::size_t input, PiecewiseLinear s) { signals_.at(input) = std::move(s); }
  const PiecewiseLinear& signal(std::size_t input) const { return signals_.at(input); }
  std::size_t size() const { return signals_.size(); }

  /// Sorted, unique breakpoints of all signals in the open interval (t0, t1).
  std::vector<double> breakpoints(double t0, double t1) const;
  /// Makes [t_lo, t_hi] the active segment: right limits at t_lo, left limits at t_hi.
  void begin_segment(double t_lo, double t_hi);
  /// Input values at t inside the active segment.
  void values(double t, Eigen::VectorXd& u) const {
    u = u0_ + du_ * (t - t_lo_);
  }

 private:
  std::vector<PiecewiseLinear> signals_;
  double t_lo_ = 0.0;
  Eigen::VectorXd u0_, du_;
};

}  // namespace vsim::core
