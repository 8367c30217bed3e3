// Videos and frame sequences of one or more runs: each run is drawn into its own panel (two
// runs: left and right halves), with an overlay of its label, the time, the exaggeration
// factor and chosen signals. Frames are at t = k / fps, k = 0 ... floor(duration * fps),
// with the recorded states interpolated linearly between output rows.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "vsim/render/renderer.hpp"
#include "vsim/render/table.hpp"

namespace vsim::render {

struct RunView {
  const Scene* scene = nullptr;
  const Table* states = nullptr;   ///< states.csv: time, q:<coordinate>..., u:<input>...
  const Table* signals = nullptr;  ///< timeseries.csv, for the overlay values (may be null)
  std::map<std::string, std::string> units;  ///< signal units for the overlay
  std::string label;
  /// The road: section's speed (t, v) for a model without a forward coordinate: the road
  /// scrolls back by its integral (road_travel). Empty: the road does not move.
  std::vector<std::pair<double, double>> road_speed;
};

struct MovieOptions {
  int width = 1280, height = 720, fps = 30;
  View view;
  std::vector<std::string> overlay_signals;
  /// Overlay values in rad, rad/s, rad/s^2 shown in degrees (°, °/s, °/s^2) instead.
  bool overlay_degrees = false;
  std::filesystem::path video;       ///< MP4 file; empty: no video
  std::filesystem::path frames_dir;  ///< PNG frames frame_00000.png ...; empty: none
};

/// Number of frames for a duration: floor(duration * fps) + 1.
int frame_count(double duration, int fps);

/// Coordinates q and inputs u of `run` at time t, from its states table. Throws when the
/// table lacks a column of the model.
void state_at(const RunView& run, double t, Eigen::VectorXd& q, Eigen::VectorXd& u);

/// Renders every frame; returns the number of frames.
int make_movie(const std::vector<RunView>& runs, const MovieOptions& options);

}  // namespace vsim::render
