// Controller blocks: LTI controllers (static gains, tf, zpk, ss blocks realised by vsim/lti) and
// series, parallel, diagonal and stacked compositions of any controllers
// (docs/controller-format.md).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vsim/controllers/controller.hpp"
#include "vsim/lti/state_space.hpp"

namespace vsim::controllers {

/// An LTI controller x' = A x + B y, u = C x + D y. Throws ControllerError on size mismatch or
/// non-finite entries.
class LtiController final : public Controller {
 public:
  explicit LtiController(lti::StateSpace ss, std::vector<std::string> state_names = {});
  int num_inputs() const override { return ss_.num_inputs(); }
  int num_outputs() const override { return ss_.num_outputs(); }
  int num_states() const override { return ss_.num_states(); }
  bool direct_feedthrough() const override { return ss_.D.cwiseAbs().maxCoeff() > 0.0; }
  std::vector<std::string> state_names() const override;
  void derivatives(double t, const double* x, const double* y, double* xdot) const override;
  void outputs(double t, const double* x, const double* y, double* u) const override;
  const lti::StateSpace* linear() const override { return &ss_; }

 private:
  lti::StateSpace ss_;
  std::vector<std::string> names_;
};

/// Compositions of any controllers (LTI or not); compose() below returns an LtiController when
/// all parts are linear.
enum class Composition { Series, Parallel, Diag, Stack };

class CompositeController final : public Controller {
 public:
  /// Sizes must agree (series: outputs of part k = inputs of part k+1; parallel: equal sizes;
  /// stack: equal inputs); throws ControllerError naming the part and the sizes.
  CompositeController(Composition kind, std::vector<std::shared_ptr<Controller>> parts,
                      std::vector<std::string> part_names = {});
  int num_inputs() const override { return ny_; }
  int num_outputs() const override { return nu_; }
  int num_states() const override { return nx_; }
  bool direct_feedthrough() const override;
  std::vector<std::string> state_names() const override;
  void derivatives(double t, const double* x, const double* y, double* xdot) const override;
  void outputs(double t, const double* x, const double* y, double* u) const override;
  double sample_period() const override;
  void sample(double t, const double* x, const double* y) override;

 private:
  Composition kind_;
  std::vector<std::shared_ptr<Controller>> parts_;
  std::vector<std::string> names_;
  int ny_ = 0, nu_ = 0, nx_ = 0;
  /// Evaluates every part: the input each part sees (into ins) and its output (into outs).
  void propagate(double t, const double* x, const double* y, std::vector<Eigen::VectorXd>& ins,
                 std::vector<Eigen::VectorXd>& outs) const;
};

/// The composition of `parts`: an LtiController (state-space algebra) when every part is
/// linear, a CompositeController otherwise.
std::shared_ptr<Controller> compose(Composition kind,
                                    const std::vector<std::shared_ptr<Controller>>& parts,
                                    const std::vector<std::string>& part_names = {});

}  // namespace vsim::controllers
