// The `ride` block of summary.json (docs/ride.md): per corner, the RMS dynamic tyre load over
// the static load, the fraction of time the tyre is off the ground, the RMS and largest
// suspension deflection and the RMS actuator command.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "vsim/core/model.hpp"
#include "vsim/scenarios/road_input.hpp"

namespace vsim::scenarios {

class RideBlock {
 public:
  /// Adds the outputs it needs (tyre loads, strut deflections) to `model` (before any
  /// evaluator of the model is made). `static_loads`: each wheel's static tyre load (N).
  /// `commanded`: input indices commanded by a controller (their RMS per corner).
  RideBlock(core::Model& model, const std::vector<RoadWheel>& wheels,
            std::vector<double> static_loads, bool model_has_gravity,
            const std::vector<int>& commanded, double from);
  /// Output indices to evaluate at every row, in order (values passed to add()).
  const std::vector<int>& outputs() const { return outputs_; }
  void add(double t, const double* values, const Eigen::VectorXd& u_plant);
  nlohmann::ordered_json json() const;

  /// The element force output of wheel w's tyre, or -1 (for a static-load computation).
  struct Corner {
    std::string input, element, strut, actuator;
    int force_output = -1, deflection_output = -1, actuator_input = -1;
    double static_load = 0.0;
    double sum_dyn2 = 0.0, sum_d2 = 0.0, max_d = 0.0, sum_u2 = 0.0;
    long off = 0;
  };
  const std::vector<Corner>& corners() const { return corners_; }

 private:
  std::vector<Corner> corners_;
  std::vector<int> outputs_;
  bool gravity_ = false;
  double from_ = 0.0;
  long n_ = 0;
};

/// The tyre force element quantity (element, quantity index) of a road wheel, or {-1, -1}.
std::pair<int, int> tyre_force_quantity(const core::Model& model, const RoadWheel& w);

}  // namespace vsim::scenarios

#include <memory>

#include "vsim/core/outputs.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim::scenarios {

/// What a run with a `road:` section adds to the runner: the generated profile, the wheels,
/// the road feedback (wrapping the controller) and the ride block.
struct RideRun {
  RoadProfile profile;
  std::vector<RoadWheel> wheels;
  int forward = -1;  ///< forward coordinate, -1: sampled at the speed
  std::unique_ptr<RoadFeedback> feedback;
  std::unique_ptr<RideBlock> block;
  std::unique_ptr<core::OutputEvaluator> evaluator;
  std::vector<double> values;
  nlohmann::ordered_json description;  ///< the road as summary.json reports it
  /// The largest step the integrator may take so that it cannot step over a road feature:
  /// the road's inputs are not breakpoints, so a bump met after a quiet start would otherwise
  /// pass unseen between two long steps. Shortest feature / (8 x top speed); for forward
  /// models (speed unknown beforehand) at most the output interval.
  double max_step = 0.0;

  /// Evaluates the ride outputs at the current row (data evaluated at y, as for the signals).
  void row(const core::Data& data, const double* y, const double* yp, double t,
           const Eigen::VectorXd& u_plant);
};

/// Sets the road up for `sc` (sc.road.present): finds the wheels, generates the ISO roads,
/// adds the contact and ride outputs to vehicle.model and wraps `loop` (may be null). Static
/// tyre loads come from a static equilibrium of the model loaded again with `lo` (with gravity
/// -9.81 m/s^2 along z added when the model has none, as for the thesis's linear models).
std::unique_ptr<RideRun> prepare_ride(const Scenario& sc, vehicles::Vehicle& vehicle,
                                      const vehicles::LoadOptions& lo, core::Feedback* loop,
                                      const std::vector<int>& commanded);

}  // namespace vsim::scenarios
