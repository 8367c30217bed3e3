// Controller blocks: static gains, LTI systems from transfer functions, zero-pole-gain or state
// space, and their series, parallel, diagonal and stacked compositions (docs/controller-format.md).
#pragma once

#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "vsim/controllers/controller.hpp"

namespace vsim::controllers {

/// A polynomial in s, coefficients in descending powers.
using Polynomial = std::vector<double>;

/// A SISO transfer function num(s)/den(s).
struct TransferFunction {
  Polynomial num, den;
};

/// num(s)/den(s) of a zero-pole-gain form k prod(s - z_i) / prod(s - p_i). Complex roots must
/// come in conjugate pairs (checked to 1e-9 relative); throws ControllerError otherwise.
TransferFunction zpk_to_tf(const std::vector<std::complex<double>>& zeros,
                           const std::vector<std::complex<double>>& poles, double gain);

/// Controllable canonical realisation of a proper SISO transfer function (leading zero
/// coefficients dropped; den normalised to monic), diagonally scaled for conditioning. It has
/// deg(den) states, which is minimal when num and den have no common root (no cancellation is
/// attempted). Throws ControllerError for an improper or zero-denominator function.
StateSpace realise(const TransferFunction& tf);

/// A matrix of SISO transfer functions (entries[i][j]: input j -> output i), each entry
/// realised on its own (realise()) and the realisations combined block-diagonally.
StateSpace realise(const std::vector<std::vector<TransferFunction>>& entries);

/// State-space algebra (y passes a first, then b).
StateSpace ss_series(const StateSpace& a, const StateSpace& b);
StateSpace ss_parallel(const StateSpace& a, const StateSpace& b);
StateSpace ss_diag(const StateSpace& a, const StateSpace& b);
StateSpace ss_stack(const StateSpace& a, const StateSpace& b);

/// Transfer matrix C (sI - A)^-1 B + D at a complex s.
Eigen::MatrixXcd evaluate_tf(const StateSpace& ss, std::complex<double> s);

/// An LTI controller x' = A x + B y, u = C x + D y. Throws ControllerError on size mismatch or
/// non-finite entries.
class LtiController final : public Controller {
 public:
  explicit LtiController(StateSpace ss, std::vector<std::string> state_names = {});
  int num_inputs() const override { return ss_.num_inputs(); }
  int num_outputs() const override { return ss_.num_outputs(); }
  int num_states() const override { return ss_.num_states(); }
  bool direct_feedthrough() const override { return ss_.D.cwiseAbs().maxCoeff() > 0.0; }
  std::vector<std::string> state_names() const override;
  void derivatives(double t, const double* x, const double* y, double* xdot) const override;
  void outputs(double t, const double* x, const double* y, double* u) const override;
  const StateSpace* linear() const override { return &ss_; }

 private:
  StateSpace ss_;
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
