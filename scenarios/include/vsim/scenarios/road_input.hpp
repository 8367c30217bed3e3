// Road inputs of a model driven over a road profile (docs/ride.md): where each road input's
// wheel is, which track it runs on, and the feedback block that feeds the road height under
// every wheel into the simulation.
#pragma once

#include <string>
#include <vector>

#include "vsim/core/feedback.hpp"
#include "vsim/core/model.hpp"
#include "vsim/core/signal.hpp"
#include "vsim/scenarios/road.hpp"
#include "vsim/scenarios/scenario.hpp"

namespace vsim::scenarios {

/// A road input and its wheel: the contact point's position at the nominal configuration
/// (vehicle axes, ISO 8855: x forward, y left) and its track (y < 0: right, else left).
struct RoadWheel {
  std::string input;
  int input_index = -1;
  double x = 0.0, y = 0.0;
  bool right = false;
  int point = -1;       ///< model point whose x the road is sampled under (forward models), or -1
  std::string element;  ///< the tyre or spring element the input feeds ("" when declared)
};

/// The road inputs of `model`: every input a tyre or spring element takes as its road height,
/// at its element's contact point, in input order; `declared` (the scenario's `wheels:`)
/// replaces or adds entries. Throws ScenarioError (naming `where`) for a model without road
/// inputs and for declared names that are not inputs.
std::vector<RoadWheel> road_wheels(const core::Model& model, const std::vector<WheelSpec>& declared,
                                   const std::string& file, const std::string& where);

/// The forward coordinate of the model: a prismatic coordinate along world x that carries every
/// wheel (the trailing arm's x, E.1's x), or -1.
int forward_coordinate(const core::Model& model, const std::vector<RoadWheel>& wheels);

/// Wheelbase-style distances: the road distance of wheel i is s_ref(t) + x_i - x_front, so the
/// front-most wheel starts at distance 0 and the others behind it.
double front_x(const std::vector<RoadWheel>& wheels);

/// A feedback block (core::Feedback) that commands the road inputs: u_i = z_track(s_i). With a
/// speed, s_i(t) = integral of the speed + x_i - x_front; for forward models, s_i is the contact
/// point's actual x (measured through a PointPosition output along x) - x_front. A controller
/// in the loop is wrapped: its states, measurements and commands come first.
class RoadFeedback final : public core::Feedback {
 public:
  /// `contact_outputs`: output index of each wheel's contact x displacement (forward models),
  /// else empty. `inner` may be null; not owned.
  RoadFeedback(std::vector<RoadWheel> wheels, const RoadProfile& profile,
               const core::PiecewiseLinear* speed, std::vector<int> contact_outputs,
               core::Feedback* inner);

  int num_states() const override { return inner_ ? inner_->num_states() : 0; }
  std::vector<std::string> state_names() const override;
  const std::vector<int>& measured_outputs() const override { return measured_; }
  const std::vector<int>& commanded_inputs() const override { return commanded_; }
  bool direct_feedthrough() const override { return inner_ && inner_->direct_feedthrough(); }
  void evaluate(double t, const double* x, const double* m, double* xdot, double* u) const override;
  void jacobians(double t, const double* x, const double* m, Eigen::MatrixXd& A, Eigen::MatrixXd& B,
                 Eigen::MatrixXd& C, Eigen::MatrixXd& D) const override;
  bool linear_time_invariant() const override;
  void initial_states(double t0, const double* m0, double* x0) const override;
  double sample_period() const override { return inner_ ? inner_->sample_period() : 0.0; }
  void sample(double t, const double* x, const double* m) override {
    if (inner_) inner_->sample(t, x, m);
  }

  /// Distance travelled by the reference (s_ref) at t.
  double distance(double t) const;
  /// The road height wheel i sees at t for contact displacement dx (forward models).
  double height(std::size_t i, double t, double dx) const;

 private:
  std::vector<RoadWheel> wheels_;
  const RoadProfile& profile_;
  std::vector<std::pair<double, double>> speed_rows_;  // empty: forward model
  std::vector<double> distance_at_rows_;
  bool has_speed_ = false;
  std::vector<int> contact_outputs_;
  core::Feedback* inner_;
  std::vector<int> measured_, commanded_;
  int n_inner_m_ = 0, n_inner_u_ = 0;
  double x_front_ = 0.0;
};

}  // namespace vsim::scenarios
