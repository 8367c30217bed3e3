// PNG plots of recorded signals over time through the gnuplot program: one panel per signal,
// every run overlaid (the first solid, the second dashed, ..., as in the thesis's figures).
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace vsim::render {

struct PlotRun {
  std::filesystem::path csv;  ///< a timeseries.csv
  std::string label;
};

struct PlotOptions {
  std::filesystem::path file;  ///< PNG, written as FILE.partial and renamed
  std::vector<std::string> signals;
  std::map<std::string, std::string> units;  ///< for the axis labels
  std::string title;
  int width = 1000, height = 0;  ///< height 0: 300 px per panel
  std::string x_column = "time";     ///< name of the first CSV column, the x axis
  std::string x_label = "time [s]";
  bool log_x = false;                ///< logarithmic x axis (Bode plots)
  bool log_y = false;                ///< logarithmic y axes (power spectral densities)
};

/// Line colours of the runs, in order (also what the tests look for).
const std::vector<std::array<unsigned char, 3>>& plot_colors();

/// Runs gnuplot on `commands` with the PNG terminal set up (`width` x `height`, pngcairo) and
/// its output going to FILE.partial, renamed to FILE once gnuplot has written it. Throws
/// RenderError with gnuplot's message.
void write_gnuplot_png(const std::filesystem::path& file, int width, int height,
                       const std::string& commands);

/// Throws RenderError naming the CSV and the missing signal, or gnuplot's message.
void write_plot(const std::vector<PlotRun>& runs, const PlotOptions& options);

}  // namespace vsim::render
