#include "vsim/render/plot.hpp"

#include <cstdio>
#include <sstream>

#include "process.hpp"
#include "vsim/files/atomic_file.hpp"
#include "vsim/render/image.hpp"
#include "vsim/render/table.hpp"

namespace vsim::render {

namespace fs = std::filesystem;

const std::vector<std::array<unsigned char, 3>>& plot_colors() {
  static const std::vector<std::array<unsigned char, 3>> c = {
      {0xc0, 0x10, 0x10}, {0x10, 0x30, 0xd0}, {0x10, 0x90, 0x20}, {0x90, 0x40, 0xa0}};
  return c;
}

namespace {

// A gnuplot single-quoted string: only ' needs escaping, as ''.
std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string list(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 1; i < v.size(); ++i) s += (i > 1 ? ", " : "") + v[i];
  return s;
}

}  // namespace

void write_gnuplot_png(const fs::path& file, int width, int height, const std::string& commands) {
  files::AtomicFile out(file, false);  // gnuplot writes out.partial()
  const fs::path& partial = out.partial();
  const std::string script = "set terminal pngcairo size " + std::to_string(width) + "," +
                             std::to_string(height) + " noenhanced font 'DejaVu Sans,10'\n" +
                             "set output " + quote(partial.string()) + "\n" + commands +
                             "\nset output\n";
  try {
    detail::PipedProcess gnuplot({"gnuplot"}, "gnuplot-nox");
    gnuplot.write(script.data(), script.size());
    gnuplot.finish();
  } catch (const RenderError& e) {
    throw RenderError(file.string() + ": " + e.what());
  }
  if (!fs::exists(partial)) throw RenderError(file.string() + ": gnuplot wrote no image");
  out.commit();
}

void write_plot(const std::vector<PlotRun>& runs, const PlotOptions& opt) {
  if (runs.empty()) throw RenderError(opt.file.string() + ": no runs to plot");
  if (opt.signals.empty()) throw RenderError(opt.file.string() + ": no signals to plot");
  // Column numbers (1-based for gnuplot) of every signal in every run; a missing one is an error.
  std::vector<std::vector<int>> col(runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const Table t = read_table(runs[r].csv, opt.x_column);
    for (const auto& s : opt.signals) {
      const int c = t.find(s);
      if (c <= 0)
        throw RenderError(runs[r].csv.string() + ": no signal '" + s + "'; recorded signals: " +
                          list(t.columns));
      col[r].push_back(c + 1);
    }
  }
  const int panels = static_cast<int>(opt.signals.size());
  const int height = opt.height > 0 ? opt.height : 300 * panels + (opt.title.empty() ? 0 : 30);
  files::AtomicFile out(opt.file, false);  // gnuplot writes out.partial()
  const fs::path& partial = out.partial();
  std::ostringstream gp;
  gp << "set terminal pngcairo size " << opt.width << "," << height
     << " noenhanced font 'DejaVu Sans,10'\n"
     << "set output " << quote(partial.string()) << "\n"
     << "set datafile separator ','\n"
     << "set grid\nset key top right\n"
     << (opt.log_x ? "set logscale x\n" : "") << (opt.log_y ? "set logscale y\n" : "")
     << "set multiplot layout " << panels << ",1"
     << (opt.title.empty() ? "" : " title " + quote(opt.title)) << "\n";
  for (int p = 0; p < panels; ++p) {
    const std::string& s = opt.signals[static_cast<std::size_t>(p)];
    const auto u = opt.units.find(s);
    gp << "set xlabel " << quote(p == panels - 1 ? opt.x_label : "") << "\n"
       << "set ylabel " << quote(s + (u != opt.units.end() && !u->second.empty() ? " [" + u->second + "]" : "")) << "\n"
       << "plot ";
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const auto& c = plot_colors()[r % plot_colors().size()];
      char rgb[16];
      std::snprintf(rgb, sizeof rgb, "#%02x%02x%02x", c[0], c[1], c[2]);
      gp << (r ? ", " : "") << quote(runs[r].csv.string()) << " skip 1 using 1:"
         << col[r][static_cast<std::size_t>(p)] << " with lines lw 2 dt " << (r % 4) + 1
         << " lc rgb '" << rgb << "' title " << quote(runs[r].label);
    }
    gp << "\n";
  }
  gp << "unset multiplot\nset output\n";
  const std::string script = gp.str();
  try {
    detail::PipedProcess gnuplot({"gnuplot"}, "gnuplot-nox");
    gnuplot.write(script.data(), script.size());
    gnuplot.finish();
  } catch (const RenderError& e) {
    throw RenderError(opt.file.string() + ": " + e.what());
  }
  if (!fs::exists(partial)) throw RenderError(opt.file.string() + ": gnuplot wrote no image");
  out.commit();
}

}  // namespace vsim::render
