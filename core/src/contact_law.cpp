#include "vsim/core/contact_law.hpp"

#include <algorithm>

namespace vsim::core {

double ContactLaw::force(double d, double d_rate) const {
  const double spring = preload + stiffness * d;
  if (!lift_off) return spring + damping * d_rate;
  if (spring <= 0.0) return 0.0;  // off the road: no force, also not from the damper
  return std::max(0.0, spring + damping * d_rate);
}

std::pair<double, double> ContactLaw::slopes(double d, double d_rate) const {
  const double spring = preload + stiffness * d;
  if (!lift_off) return {stiffness, damping};
  if (spring <= 0.0 || spring + damping * d_rate <= 0.0) return {0.0, 0.0};
  return {stiffness, damping};
}

double ContactLaw::potential_energy(double d) const {
  const double spring = preload + stiffness * d;
  if (lift_off && spring <= 0.0) return 0.0;
  if (stiffness <= 0.0) return preload * d;
  return 0.5 * spring * spring / stiffness;
}

}  // namespace vsim::core
