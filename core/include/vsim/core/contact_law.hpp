// The one vertical contact law of vsim: core::PointSpring (vsim:spring, the linear models'
// tyres) and the tyres' vertical contact (tyres::VerticalContact, SlipRelaxationTyre) apply it,
// so a spring that lifts off and a tyre that lifts off are the same law with the same energy.
// Stated as Drake states its linear_spring_damper.h: the law, the preconditions, the energy.
#pragma once

#include <utility>

namespace vsim::core {

/// A linear spring-damper pressed along one direction. With the deflection d (positive when
/// compressed: road height minus the point's displacement) and its rate d' = dd/dt,
///   spring part   Fs = preload + k d,
///   F = Fs + c d'                               without lift-off: it may pull (the thesis's
///                                               gravity-free linear tyres, T1 and T3);
///   F = 0 while Fs <= 0, else max(0, Fs + c d')  with lift-off: off the road there is no
///                                               force, also not from the damper; never a pull.
/// F pushes the point away from the road (along the road's up direction). The preload is the
/// force at zero deflection (preload="auto" chooses it for static equilibrium).
/// Preconditions (checked by the elements' finalize): k >= 0, c >= 0.
struct ContactLaw {
  double stiffness = 0.0;  ///< k (N/m)
  double damping = 0.0;    ///< c (N s/m)
  double preload = 0.0;    ///< Fs at d = 0 (N)
  bool lift_off = false;

  /// F at deflection d and rate d_rate.
  double force(double d, double d_rate) const;
  /// dF/dd and dF/d(d_rate) at (d, d_rate); zero while lifted off or clamped.
  std::pair<double, double> slopes(double d, double d_rate) const;
  /// The spring's potential energy U(d), with Fs = dU/dd where the spring acts: Fs^2 / (2 k)
  /// (k > 0), preload d (k = 0), and 0 while lifted off. Defined up to a constant; the damper
  /// and the clamp of the total force only dissipate.
  double potential_energy(double d) const;
};

}  // namespace vsim::core
