#include "vsim/analysis/ride_linear.hpp"

#include <stdexcept>

namespace vsim::analysis {

scenarios::Iso8608 parse_iso8608_road(const std::string& text) {
  const std::string prefix = "iso8608:";
  if (text.rfind(prefix, 0) != 0 || text.size() != prefix.size() + 1 || text.back() < 'A' ||
      text.back() > 'H')
    throw std::invalid_argument(text +
                                ": expected iso8608:CLASS with CLASS A to H, e.g. iso8608:C");
  scenarios::Iso8608 r;
  r.road_class = text.back();
  r.gd0 = scenarios::iso8608_gd0(r.road_class);
  return r;
}

RideLinear ride_linear(LinearProblemSpec spec, const scenarios::Iso8608& road, double speed,
                       scenarios::RideSpectrum* spectrum) {
  RideLinear r;
  // The road inputs of the model, with their contact points; linearise from them.
  vehicles::LoadOptions lo;
  lo.parameter_set = spec.parameter_set;
  lo.overrides = spec.sets;
  const vehicles::Vehicle v = vehicles::load_vehicle(spec.model, lo);
  r.wheels = scenarios::road_wheels(*v.model, {}, spec.model, spec.model);
  spec.inputs.clear();
  for (const auto& w : r.wheels) spec.inputs.push_back(w.input);
  r.problem = prepare_linear_problem(spec);
  r.model = linearise(r.problem);
  for (const auto& o : r.model.outputs) {
    const int k = r.problem.vehicle.model->find_output(o);
    r.units.push_back(k >= 0 ? r.problem.vehicle.model->outputs[static_cast<std::size_t>(k)].unit
                             : "");
  }
  r.figures = scenarios::ride_figures(r.model, r.units, r.wheels, road, speed, spectrum);
  return r;
}

}  // namespace vsim::analysis
