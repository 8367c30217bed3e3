// Controllers in the loop (thesis Ch. 4-9; docs/controllers.md, docs/controller-format.md).
//
// A Controller maps a measurement vector y (named model outputs) to a command vector u (named
// model inputs) through continuous states x:
//   x' = f(t, x, y),   u = g(t, x, y).
// Feedback convention: positive feedback, u = K y (controllers.md §1.1).
// Its states are integrated in the same IDA problem as the vehicle (core::Feedback): f and g
// are evaluated inside the DAE residual, never by sub-stepping, and accelerations in y are the
// exact ones of y'. Implementations: the LTI blocks and compositions of blocks.hpp, classes
// registered by name (ControllerRegistry), and shared-library plug-ins (plugin.hpp).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vsim/core/feedback.hpp"
#include "vsim/core/model.hpp"
#include "vsim/files/error.hpp"
#include "vsim/lti/state_space.hpp"

namespace vsim::controllers {

/// A user-facing controller error (file, block, sizes, what was expected).
class ControllerError : public files::FileError {
 public:
  using files::FileError::FileError;
};

class Controller {
 public:
  virtual ~Controller() = default;

  virtual int num_inputs() const = 0;   ///< size of y
  virtual int num_outputs() const = 0;  ///< size of u
  virtual int num_states() const = 0;   ///< size of x
  /// True when g depends on y directly (a non-zero D).
  virtual bool direct_feedthrough() const = 0;
  /// Names of the states (used as column names in outputs); default x1, x2, ...
  virtual std::vector<std::string> state_names() const;

  /// x' = f(t, x, y) into xdot (size num_states()).
  virtual void derivatives(double t, const double* x, const double* y, double* xdot) const = 0;
  /// u = g(t, x, y) into u (size num_outputs()).
  virtual void outputs(double t, const double* x, const double* y, double* u) const = 0;

  /// df/dx, df/dy, dg/dx, dg/dy as J = (A, B, C, D) of x' = A x + B y, u = C x + D y (resized
  /// here). Default: central differences of derivatives() and outputs(); LTI controllers give
  /// their exact matrices.
  virtual void jacobians(double t, const double* x, const double* y, lti::StateSpace& J) const;

  /// The exact matrices when the controller is linear and time-invariant; nullptr otherwise.
  virtual const lti::StateSpace* linear() const { return nullptr; }

  /// Initial states for the first measurements y0 (default zero, the thesis's choice).
  virtual void initial_states(double t0, const double* y0, double* x0) const;

  /// Sampled controllers (zero-order hold): period in s, 0 for continuous controllers. At each
  /// sample time sample() is called with the measurements; outputs() must then not depend on y.
  virtual double sample_period() const { return 0.0; }
  virtual void sample(double /*t*/, const double* /*x*/, const double* /*y*/) {}
};

/// Parameters handed to a registered controller's factory (from the file's `parameters:` of
/// the block, expressions already evaluated).
using ControllerParameters = std::map<std::string, double>;
using ControllerFactory =
    std::function<std::unique_ptr<Controller>(const ControllerParameters& parameters)>;

/// Controllers compiled into vsim, by name (file block `{registered: {name: ..., parameters:
/// {...}}}`). Register once at start-up, e.g. from a static initialiser:
///   static bool r = ControllerRegistry::instance().add("my_ctrl", make_my_ctrl);
class ControllerRegistry {
 public:
  static ControllerRegistry& instance();
  /// Returns true; throws ControllerError if the name is taken or empty.
  bool add(const std::string& name, ControllerFactory factory);
  bool contains(const std::string& name) const;
  std::vector<std::string> names() const;
  /// Throws ControllerError naming the known controllers when `name` is unknown.
  std::unique_ptr<Controller> create(const std::string& name,
                                     const ControllerParameters& parameters) const;

 private:
  std::map<std::string, ControllerFactory> factories_;
};

/// A controller with its signals: what a controller file describes.
struct ControllerSpec {
  std::string file;  ///< for messages
  std::string name, description;
  std::string model;                 ///< the model it belongs to (file stem), may be empty
  std::vector<std::string> inputs;   ///< model output names (y)
  std::vector<std::string> outputs;  ///< model input names (u)
  std::shared_ptr<Controller> controller;
  int inputs_line = 0, outputs_line = 0;
};

/// A controller bound to a model's outputs and inputs: the core::Feedback that MultibodyDae
/// integrates. Throws ControllerError naming the unknown signal (with the model's list), a
/// commanded input measured back directly, or mismatched sizes.
class LoopController final : public core::Feedback {
 public:
  LoopController(const core::Model& model, const ControllerSpec& spec);

  int num_states() const override { return controller_->num_states(); }
  std::vector<std::string> state_names() const override;
  const std::vector<int>& measured_outputs() const override { return measured_; }
  const std::vector<int>& commanded_inputs() const override { return commanded_; }
  bool direct_feedthrough() const override { return controller_->direct_feedthrough(); }
  void evaluate(double t, const double* x, const double* m, double* xdot, double* u) const override;
  void jacobians(double t, const double* x, const double* m, Eigen::MatrixXd& A, Eigen::MatrixXd& B,
                 Eigen::MatrixXd& C, Eigen::MatrixXd& D) const override;
  void initial_states(double t0, const double* m0, double* x0) const override;
  double sample_period() const override { return controller_->sample_period(); }
  void sample(double t, const double* x, const double* m) override { controller_->sample(t, x, m); }
  bool linear_time_invariant() const override {
    return controller_->linear() != nullptr && controller_->sample_period() == 0.0;
  }
  const ControllerSpec& spec() const { return spec_; }

 private:
  ControllerSpec spec_;
  std::shared_ptr<Controller> controller_;
  std::vector<int> measured_, commanded_;
};

}  // namespace vsim::controllers
