// Ride metrics (docs/ride.md): RMS, ISO 2631-1 frequency-weighted RMS and the vibration dose
// value of recorded signals.
//
// ISO 2631-1:1997 Annex A builds each weighting from four filters (f in Hz, w = 2 pi f):
//   band limiting  Hh = s^2 / (s^2 + w1 s / Q1 + w1^2),  Hl = w2^2 / (s^2 + w2 s / Q2 + w2^2),
//   a-v transition Ht = (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2),
//   upward step    Hs = (1 + s/(Q5 w5) + s^2/w5^2) / (1 + s/(Q6 w6) + s^2/w6^2) (w5/w6)^2,
// with Q1 = Q2 = 1/sqrt 2, f1 = 0.4, f2 = 100 and (Table A.2)
//   Wk (vertical):   f3 = 12.5, f4 = 12.5, Q4 = 0.63, f5 = 2.37, Q5 = 0.91, f6 = 3.35, Q6 = 0.91;
//   We (rotational): f3 = 1.0,  f4 = 1.0,  Q4 = 0.63, no upward step.
// In the time domain the product is realised as a cascade of second-order sections and
// discretised exactly for inputs linear between samples (first-order hold), so the weighted
// signal is as exact as the recorded samples are.
#pragma once

#include <complex>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace vsim::scenarios {

enum class Weighting { Wk, We };

/// The analog weighting W(j 2 pi f) of ISO 2631-1 Annex A.
std::complex<double> weighting_response(Weighting w, double f_hz);

/// The weighting of a signal unit: Wk for translational accelerations (m/s^2), We for
/// rotational ones (rad/s^2); false for anything else.
bool weighting_for_unit(const std::string& unit, Weighting& w);

/// The weighting as a time-domain filter on samples dt apart (first-order hold discretisation).
class WeightingFilter {
 public:
  WeightingFilter(Weighting w, double dt);
  /// Starts the filter at rest for the input value a0 (the weighted value of a constant is 0).
  void reset(double a0);
  /// Feeds the next sample; returns the weighted value at its time.
  double step(double a);

 private:
  Eigen::MatrixXd phi_, gamma1_, gamma2_;  // x+ = Phi x + G1 u + G2 (u+ - u)
  Eigen::RowVectorXd c_;
  double d_ = 0.0, u_ = 0.0;
  Eigen::VectorXd x_, x_rest_;
};

/// Running metrics of one signal: RMS over the samples at or after `from`, and for
/// accelerations the weighted RMS and the VDV = (sum aw^4 dt)^(1/4) over the same window.
/// The samples are expected dt apart (the output rate of a run).
class SignalMetrics {
 public:
  SignalMetrics(double from, double dt, const std::string& unit);
  void add(double t, double v);
  double rms() const;
  bool weighted() const { return weighted_; }
  double rms_weighted() const;
  double vdv() const;
  Weighting weighting() const { return weighting_; }

 private:
  double from_, dt_;
  bool weighted_ = false, started_ = false;
  Weighting weighting_ = Weighting::Wk;
  std::vector<WeightingFilter> filter_;  // 0 or 1
  double sum_sq_ = 0.0, sum_w2_ = 0.0, sum_w4_ = 0.0;
  long n_ = 0;
};

/// A one-sided power spectral density estimated by welch_psd.
struct Spectrum {
  std::vector<double> frequency;  ///< Hz: k / (segment_samples dt), k = 0 .. segment_samples / 2
  std::vector<double> psd;        ///< unit^2 / Hz, at each frequency
  int segments = 0;               ///< how many segments were averaged
  int segment_samples = 0;        ///< samples per segment
};

/// The PSD of samples x taken dt seconds apart, by Welch's method (P. D. Welch, IEEE Trans.
/// Audio Electroacoust. 15, 1967): segments of `segment_samples` samples (cut to x's length if
/// longer), 50 % overlap (start every segment_samples / 2 samples; the last samples that do not
/// fill a segment are left out), each segment's mean removed and multiplied by the periodic
/// Hann window w_i = (1 - cos(2 pi i / N)) / 2, and P_k = c_k |X_k|^2 dt / sum w_i^2 averaged
/// over the segments (c_k = 2, and 1 at k = 0 and at N/2 for even N). So the PSD integrates
/// (sum P_k df, df = 1 / (N dt)) to the mean over segments of sum (w_i x_i)^2 / sum w_i^2, the
/// window-weighted variance (Parseval). Throws std::invalid_argument for dt <= 0 or fewer
/// than 8 samples per segment.
Spectrum welch_psd(const std::vector<double>& x, double dt, int segment_samples);

/// The unit of a PSD of a signal in `unit`: each factor's power doubled, per hertz
/// ("m/s^2" -> "m^2/s^4/Hz", "rad" -> "rad^2/Hz", "" -> "1/Hz"); units it cannot read as
/// factors separated by '/' become "(unit)^2/Hz".
std::string psd_unit(const std::string& unit);

}  // namespace vsim::scenarios
