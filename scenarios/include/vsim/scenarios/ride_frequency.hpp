// Ride figures from a linear model (vsim ride, docs/ride.md): the RMS of each output over an
// ISO 8608 road at constant speed, by integrating the road PSD through the frequency
// responses. With wheel i a distance d_i behind the front wheel, its road input is the front
// one delayed by d_i / v, exactly: U_i(jw) = Z_track(jw) e^{-jw d_i / v}. The left and right
// tracks are independent (as the generator makes them), so the one-sided output PSD is
//   G_y(f) = G_z(f) (|sum_{i left} H_i e^{-jw d_i/v}|^2 + |sum_{i right} H_i e^{-jw d_i/v}|^2),
// G_z(f) = Gd(f / v) / v, w = 2 pi f, and the variance its integral over the band
// f = v n_min .. v n_max (composite 8-point Gauss-Legendre on log-spaced panels that also
// resolve the delay's ripple).
#pragma once

#include <string>
#include <vector>

#include "vsim/lti/state_space.hpp"
#include "vsim/scenarios/ride_metrics.hpp"
#include "vsim/scenarios/road.hpp"
#include "vsim/scenarios/road_input.hpp"

namespace vsim::scenarios {

struct RideFigure {
  std::string name, unit;
  double rms = 0.0;
  bool weighted = false;  ///< an acceleration: rms_wk is set
  Weighting weighting = Weighting::Wk;
  double rms_wk = 0.0;
};

/// PSD of every output on a grid (for plots): frequency (Hz), one-sided PSD (unit^2/Hz).
struct RideSpectrum {
  std::vector<double> frequency;
  std::vector<std::vector<double>> psd;  ///< [output][frequency]
};

/// `L`: a linear model whose inputs include every wheel's road input (by name) and whose
/// outputs are the figures wanted; `units`: one per output of L. n_min may be 0 and n_max
/// infinite (a white road-velocity spectrum for w = 2); the integral then runs over
/// [1e-6, 1e6] times the model's pole frequencies, with the 1/f^2 tail above added.
std::vector<RideFigure> ride_figures(const lti::StateSpace& L,
                                     const std::vector<std::string>& units,
                                     const std::vector<RoadWheel>& wheels, const Iso8608& road,
                                     double speed, RideSpectrum* spectrum = nullptr);

/// The one-sided PSD G_y(f) of every output of L at f (Hz), as above.
std::vector<double> ride_psd(const lti::StateSpace& L, const std::vector<RoadWheel>& wheels,
                             const Iso8608& road, double speed, double f);

}  // namespace vsim::scenarios
