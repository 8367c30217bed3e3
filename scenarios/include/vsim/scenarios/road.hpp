// Road profiles: heights along the distance travelled, for a left and a right track
// (docs/ride.md). Profiles add together: an ISO 8608 random road, a measured profile from a
// CSV file, and events (bump, pothole, step, ramp, sine) at a distance.
//
// ISO 8608:2016 gives the displacement PSD of a road class as Gd(n) = Gd(n0) (n/n0)^-w with
// n0 = 0.1 cycles/m, w = 2 and Gd(n0) the class's geometric mean (A: 16e-6 m^3, each class
// four times the one before). vsim generates it as a sum of sinusoids with deterministic
// amplitudes and random phases (Shinozuka and Jan, J. Sound Vib. 25, 1972; Cebon, Handbook of
// Vehicle-Road Interaction, 1999, ch. 2):
//   z(s) = sum_k A_k cos(2 pi n_k s + phi_k),  n_k = k / L,  A_k^2 / 2 = integral of Gd over
//   [n_k - 1/(2L), n_k + 1/(2L)] clipped to the band [n_min, n_max] (~ Gd(n_k) / L),
// for every k whose bin meets the band, evaluated exactly on a uniform grid by an inverse FFT
// and interpolated by cubic Hermite splines (C1, so the integrator needs no breakpoints). The
// profile is periodic with period L (`length`). The phases come from std::mt19937_64 (whose
// output the C++ standard fixes) seeded with `seed`: the left track takes the first K phases,
// the right track the next K, so the two tracks are independent and the same seed gives the
// same road on every machine.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace vsim::scenarios {

/// ISO 8608 reference spatial frequency n0 (cycles/m).
inline constexpr double kIso8608N0 = 0.1;

/// Gd(n0) of an ISO 8608 class (m^3): the geometric mean of the class, 16e-6 * 4^(class - 'A').
/// Throws std::invalid_argument for anything but A..H.
double iso8608_gd0(char road_class);

/// An ISO 8608 road: class roughness, waviness and the band generated.
struct Iso8608 {
  char road_class = 'C';
  double gd0 = 256e-6;  ///< Gd(n0), m^3
  double waviness = 2.0;
  double n_min = 0.011, n_max = 2.83;  ///< cycles/m
  std::uint64_t seed = 1;
  double length = 0.0;  ///< m; the profile's period
};

/// One-sided displacement PSD Gd(n) (m^3) of the road in its band, 0 outside.
double iso8608_psd(const Iso8608& road, double n);
/// RMS height of the band-limited road (closed form of the integral of Gd over the band).
double iso8608_rms(const Iso8608& road);

/// Heights on a uniform grid (periodic), interpolated by cubic Hermite splines with central
/// difference slopes (Catmull-Rom): C1 everywhere.
class PeriodicGrid {
 public:
  PeriodicGrid() = default;
  PeriodicGrid(double ds, std::vector<double> z) : ds_(ds), z_(std::move(z)) {}
  double height(double s) const;
  double slope(double s) const;
  double spacing() const { return ds_; }
  const std::vector<double>& values() const { return z_; }
  bool empty() const { return z_.empty(); }

 private:
  double ds_ = 0.0;
  std::vector<double> z_;
};

/// The left and right tracks of an ISO 8608 road (independent, see above). The grid spacing is
/// at most 1/(10 n_max) and the number of points a power of two.
std::pair<PeriodicGrid, PeriodicGrid> generate_iso8608(const Iso8608& road);

/// A road event at a distance (m). Heights in m, up positive.
struct RoadEvent {
  enum class Kind { Bump, Pothole, Step, Ramp, Sine };
  Kind kind = Kind::Bump;
  double at = 0.0;  ///< where it starts
  double height =
      0.0;  ///< bump height, pothole depth (positive: down), step/ramp rise, sine amplitude
  double length = 0.0;      ///< bump/pothole length, step/ramp rise length, sine extent (0: no end)
  double wavelength = 0.0;  ///< sine only
  bool cosine = false;      ///< bump/pothole shape: half-sine (false) or 1 - cos (true)
  int tracks = 3;           ///< 1 left, 2 right, 3 both
  double height_at(double s) const;
  double slope_at(double s) const;
};

/// A measured profile: distance, left height, right height, interpolated linearly; the end
/// values are held outside the table.
struct RoadTable {
  std::vector<double> s, left, right;
  double height(double x, bool right_track) const;
  double slope(double x, bool right_track) const;
  bool empty() const { return s.empty(); }
};

/// Reads `file`: a CSV with a header line, then rows "distance,left,right" or "distance,height"
/// (both tracks); distances increasing. Errors name the file and the line.
RoadTable read_road_csv(const std::filesystem::path& file);

/// The sum of the profiles on both tracks.
struct RoadProfile {
  std::vector<Iso8608> iso;                                       ///< as given
  std::vector<std::pair<PeriodicGrid, PeriodicGrid>> iso_tracks;  ///< generated, one per iso
  std::vector<RoadTable> tables;
  std::vector<RoadEvent> events;
  /// Height of the left (right_track false) or right track at distance s.
  double height(double s, bool right_track) const;
  double slope(double s, bool right_track) const;
};

}  // namespace vsim::scenarios
