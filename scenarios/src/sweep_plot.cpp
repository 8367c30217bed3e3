// The plots: of a sweep (docs/sweeps.md): a metric against a parameter (one line per value of
// another parameter or per controller), a trade-off of two metrics with the Pareto front
// marked, and a carpet plot over two parameters. Drawn from results.csv through gnuplot.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <set>

#include "sweep_csv.hpp"
#include "vsim/render/plot.hpp"
#include "vsim/scenarios/sweep.hpp"

namespace vsim::scenarios {

namespace fs = std::filesystem;

std::vector<std::size_t> pareto_front(const std::vector<std::array<double, 2>>& points,
                                      std::array<bool, 2> maximise) {
  // Both coordinates turned into "smaller is better"; sorted by x then y, a point is on the
  // front when its y is below every y before it (equal points: the first only).
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!std::isnan(points[i][0]) && !std::isnan(points[i][1])) order.push_back(i);
  const auto key = [&](std::size_t i, int k) {
    return maximise[static_cast<std::size_t>(k)] ? -points[i][static_cast<std::size_t>(k)]
                                                 : points[i][static_cast<std::size_t>(k)];
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return key(a, 0) < key(b, 0) || (key(a, 0) == key(b, 0) && key(a, 1) < key(b, 1));
  });
  std::vector<std::size_t> front;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i : order)
    if (key(i, 1) < best) {
      front.push_back(i);
      best = key(i, 1);
    }
  if (maximise[0]) std::reverse(front.begin(), front.end());  // increasing x
  return front;
}

namespace {

// results.csv, the rows with status ok.
struct Results {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  }
};

Results read_results(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw SweepError(file.string() + ": cannot read the sweep's results");
  Results r;
  std::string line;
  if (std::getline(in, line)) r.header = detail::csv_split(line);
  const int status = r.column("status");
  while (std::getline(in, line)) {
    auto f = detail::csv_split(line);
    if (status >= 0 && static_cast<std::size_t>(status) < f.size() &&
        f[static_cast<std::size_t>(status)] == "ok" && f.size() == r.header.size())
      r.rows.push_back(std::move(f));
  }
  return r;
}

// A gnuplot single-quoted string.
std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string color(std::size_t k) {
  static const char* c[] = {"#c01010", "#1030d0", "#109020", "#9040a0",
                            "#d08000", "#008080", "#606060", "#a06040"};
  return c[k % 8];
}

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string short_num(double v) {
  char b[40];
  if (std::fabs(v) >= 1000 && std::fabs(v) < 1e7)
    std::snprintf(b, sizeof b, "%.0f", v);
  else
    std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

struct Drawer {
  const Sweep& s;
  const Results& res;
  const SweepPlot& p;
  std::size_t index;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw SweepError(s.file.string(), p.line,
                     "key 'plots[" + std::to_string(index) + "]." + key + "'", what);
  }

  // A column: a metric (the results' columns after "error") or a parameter.
  int metric(const std::string& key, const std::string& name) const {
    const int c = res.column(name);
    const int first = res.column("error") + 1;
    if (c >= first) return c;
    std::string list;
    for (std::size_t k = static_cast<std::size_t>(first); k < res.header.size(); ++k)
      list += (list.empty() ? "" : ", ") + res.header[k];
    fail(key, "expected a metric of results.csv (" + list + "), found \"" + name + "\"");
  }
  int parameter(const std::string& name) const { return res.column(name); }

  double value(const std::vector<std::string>& row, int c) const {
    const std::string& f = row[static_cast<std::size_t>(c)];
    return f.empty() ? std::nan("") : std::strtod(f.c_str(), nullptr);
  }

  // The columns that vary among the rows and are neither the given ones nor metrics: what
  // tells the lines of a plot apart besides `lines`.
  std::vector<int> other_inputs(const std::set<int>& exclude) const {
    std::vector<int> out;
    const int last = res.column("status");
    for (int c = 1; c < last; ++c) {
      if (exclude.count(c)) continue;
      std::set<std::string> seen;
      for (const auto& r : res.rows) seen.insert(r[static_cast<std::size_t>(c)]);
      if (seen.size() > 1) out.push_back(c);
    }
    return out;
  }

  std::string label_of(const std::vector<std::string>& row, const std::vector<int>& cols) const {
    std::string l;
    for (int c : cols) {
      const std::string& name = res.header[static_cast<std::size_t>(c)];
      const std::string& f = row[static_cast<std::size_t>(c)];
      std::string v = f;
      if (name == "controller") {
        v = fs::path(f).stem().string();
      } else {
        v = short_num(std::strtod(f.c_str(), nullptr));
      }
      l += (l.empty() ? "" : ", ") + (name == "controller" ? v : name + " = " + v);
    }
    return l;
  }

  std::string axis(const std::string& which, const std::string& name) const {
    return "set " + which + "label " + quote(name) + "\n";
  }

  // Groups of rows with the same values in `cols`, in the order they first appear.
  std::vector<std::pair<std::string, std::vector<std::size_t>>> groups(
      const std::vector<int>& cols) const {
    std::vector<std::pair<std::string, std::vector<std::size_t>>> g;
    std::map<std::string, std::size_t> group_of;
    for (std::size_t i = 0; i < res.rows.size(); ++i) {
      const std::string l = label_of(res.rows[i], cols);
      auto [it, added] = group_of.emplace(l, g.size());
      if (added) g.push_back({l, {}});
      g[it->second].second.push_back(i);
    }
    return g;
  }

  std::string header_lines() const {
    std::string h = "set datafile separator whitespace\nset grid\nset key outside right top\n";
    if (!p.title.empty()) h += "set title " + quote(p.title) + "\n";
    if (p.log_x) h += "set logscale x\n";
    if (p.log_y) h += "set logscale y\n";
    return h;
  }

  std::string lines_plot() const {
    const int xc = parameter(p.x), yc = metric("y", p.y);
    std::set<int> ex = {xc};
    std::vector<int> by;
    if (!p.lines.empty()) {
      const int lc = parameter(p.lines);
      by.push_back(lc);
      ex.insert(lc);
    }
    const bool sampled =
        s.combine == Sweep::Combine::Random || s.combine == Sweep::Combine::LatinHypercube;
    // A grid's other parameters split the lines; random samples are one cloud of points.
    if (!sampled)
      for (int c : other_inputs(ex)) by.push_back(c);
    std::string data, cmd = "plot ";
    const auto g = groups(by);
    for (std::size_t k = 0; k < g.size(); ++k) {
      auto idx = g[k].second;
      std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
        return value(res.rows[a], xc) < value(res.rows[b], xc);
      });
      data += "$g" + std::to_string(k) + " << EOD\n";
      for (std::size_t i : idx)
        data += num(value(res.rows[i], xc)) + " " + num(value(res.rows[i], yc)) + "\n";
      data += "EOD\n";
      cmd += std::string(k ? ", " : "") + "$g" + std::to_string(k) + " using 1:2 with " +
             (sampled ? "points pt 7 ps 0.6" : "linespoints pt 7 ps 0.8 lw 2") + " lc rgb '" +
             color(k) + "' title " + quote(g[k].first.empty() ? p.y : g[k].first);
    }
    return data + header_lines() + axis("x", p.x) + axis("y", p.y) + cmd + "\n";
  }

  std::string tradeoff_plot() const {
    const int xc = metric("x", p.x), yc = metric("y", p.y);
    std::vector<int> by;
    if (!p.lines.empty()) by.push_back(parameter(p.lines));
    std::vector<std::array<double, 2>> pts;
    for (const auto& r : res.rows) pts.push_back({value(r, xc), value(r, yc)});
    const std::array<bool, 2> maximise = {
        std::count(p.maximise.begin(), p.maximise.end(), p.x) > 0,
        std::count(p.maximise.begin(), p.maximise.end(), p.y) > 0};
    const auto front = pareto_front(pts, maximise);
    std::string data, cmd = "plot ";
    const auto g = groups(by);
    for (std::size_t k = 0; k < g.size(); ++k) {
      data += "$g" + std::to_string(k) + " << EOD\n";
      for (std::size_t i : g[k].second) data += num(pts[i][0]) + " " + num(pts[i][1]) + "\n";
      data += "EOD\n";
      cmd += std::string(k ? ", " : "") + "$g" + std::to_string(k) +
             " using 1:2 with points pt 7 ps 0.9 lc rgb '" + color(k) + "' title " +
             quote(g[k].first.empty() ? "cases" : g[k].first);
    }
    data += "$front << EOD\n";
    for (std::size_t i : front) data += num(pts[i][0]) + " " + num(pts[i][1]) + "\n";
    data += "EOD\n";
    // The front as a staircase: between two of its points, the region the better of them
    // dominates.
    cmd += std::string(", $front using 1:2 with ") +
           (!maximise[0] && !maximise[1] ? "steps" : "lines") +
           " lw 1.5 dt 2 lc rgb 'black' notitle";
    cmd += ", $front using 1:2 with points pt 6 ps 2 lw 2 lc rgb 'black' title " +
           quote("Pareto front (" + std::to_string(front.size()) + " of " +
                 std::to_string(pts.size()) + " cases)");
    const std::string dir = std::string(maximise[0] ? "max " : "min ") + p.x + ", " +
                            (maximise[1] ? "max " : "min ") + p.y;
    std::string h = header_lines();
    if (p.title.empty()) h += "set title " + quote("trade-off: " + dir) + "\n";
    return data + h + axis("x", p.x) + axis("y", p.y) + cmd + "\n";
  }

  // Carpet: y over the grid of parameters x (index i) and lines (index j), drawn against a
  // "cheater" axis X = i + j * shift, as lines of constant x and lines of constant `lines`,
  // each labelled at its end. One carpet per value of the other varying columns.
  std::string carpet_plot(int& panels) const {
    const int xc = parameter(p.x), lc = parameter(p.lines), yc = metric("y", p.y);
    const auto others = other_inputs({xc, lc});
    const auto g = groups(others);
    panels = static_cast<int>(g.size());
    std::string out = "set multiplot layout 1," + std::to_string(g.size()) +
                      (p.title.empty() ? "" : " title " + quote(p.title)) + "\n";
    std::string h =
        "set datafile separator whitespace\nset grid ytics\nset key off\n"
        "set xtics format ''\nunset xtics\n";
    if (p.log_y) h += "set logscale y\n";
    out += h;
    for (std::size_t k = 0; k < g.size(); ++k) {
      std::vector<double> xs, ls;
      for (std::size_t i : g[k].second) {
        xs.push_back(value(res.rows[i], xc));
        ls.push_back(value(res.rows[i], lc));
      }
      std::sort(xs.begin(), xs.end());
      xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
      std::sort(ls.begin(), ls.end());
      ls.erase(std::unique(ls.begin(), ls.end()), ls.end());
      const std::size_t ni = xs.size(), nj = ls.size();
      std::vector<double> y(ni * nj, std::nan(""));
      std::vector<int> count(ni * nj, 0);
      for (std::size_t r : g[k].second) {
        const auto i = static_cast<std::size_t>(
            std::lower_bound(xs.begin(), xs.end(), value(res.rows[r], xc)) - xs.begin());
        const auto j = static_cast<std::size_t>(
            std::lower_bound(ls.begin(), ls.end(), value(res.rows[r], lc)) - ls.begin());
        y[i * nj + j] = value(res.rows[r], yc);
        ++count[i * nj + j];
      }
      if (std::any_of(count.begin(), count.end(), [](int c) { return c > 1; }))
        fail("x", "a carpet needs one case per pair of " + p.x + " and " + p.lines);
      const double shift = ni > 1 ? 0.35 * static_cast<double>(ni - 1) /
                                        std::max<double>(1.0, static_cast<double>(nj - 1))
                                  : 1.0;
      const auto X = [&](std::size_t i, std::size_t j) {
        return static_cast<double>(i) + static_cast<double>(j) * shift;
      };
      std::string data, labels, cmd = "plot ";
      const std::string tag = std::to_string(k);
      // Lines of constant `lines` (over x), then of constant x (over lines); blank lines
      // separate them so gnuplot draws each on its own.
      data += "$a" + tag + " << EOD\n";
      for (std::size_t j = 0; j < nj; ++j) {
        for (std::size_t i = 0; i < ni; ++i)
          if (!std::isnan(y[i * nj + j])) data += num(X(i, j)) + " " + num(y[i * nj + j]) + "\n";
        data += "\n";
        for (std::size_t i = ni; i-- > 0;)
          if (!std::isnan(y[i * nj + j])) {
            labels += "set label " + quote(p.lines + " = " + short_num(ls[j])) + " at " +
                      num(X(i, j)) + "," + num(y[i * nj + j]) + " offset 1,0 left tc rgb '" +
                      color(1) + "'\n";
            break;
          }
      }
      data += "EOD\n$b" + tag + " << EOD\n";
      for (std::size_t i = 0; i < ni; ++i) {
        for (std::size_t j = 0; j < nj; ++j)
          if (!std::isnan(y[i * nj + j])) data += num(X(i, j)) + " " + num(y[i * nj + j]) + "\n";
        data += "\n";
        for (std::size_t j = nj; j-- > 0;)
          if (!std::isnan(y[i * nj + j])) {
            labels += "set label " + quote(p.x + " = " + short_num(xs[i])) + " at " + num(X(i, j)) +
                      "," + num(y[i * nj + j]) + " offset 0,1.2 center tc rgb '" + color(0) + "'\n";
            break;
          }
      }
      data += "EOD\n";
      const double xmax = X(ni ? ni - 1 : 0, nj ? nj - 1 : 0);
      out += data + "unset label\n" + labels + "set xrange [-0.3:" + num(xmax + 0.6 * (1 + shift)) +
             "]\nset offsets 0,0,graph 0.08,graph 0.08\n" + "set title " +
             quote(g[k].first.empty() ? "carpet of " + p.y : g[k].first) + "\n" + "set xlabel " +
             quote("lines of constant " + p.x + " (red) and " + p.lines + " (blue)") +
             "\nset ylabel " + quote(p.y) + "\n" + cmd + "$a" + tag +
             " using 1:2 with linespoints pt 7 lw 2 lc rgb '" + color(1) + "', $b" + tag +
             " using 1:2 with lines lw 2 lc rgb '" + color(0) + "'\n";
    }
    return out + "unset multiplot\n";
  }
};

}  // namespace

std::vector<fs::path> write_sweep_plots(const Sweep& s, const fs::path& out_dir) {
  std::vector<fs::path> written;
  if (s.plots.empty()) return written;
  const Results res = read_results(out_dir / "results.csv");
  for (std::size_t k = 0; k < s.plots.size(); ++k) {
    const SweepPlot& p = s.plots[k];
    const Drawer d{s, res, p, k};
    if (res.rows.empty())
      d.fail("y", "no case of the sweep succeeded: nothing to plot (results.csv has the errors)");
    std::string script;
    int width = 900, height = 600;
    switch (p.kind) {
      case SweepPlot::Kind::Lines:
        script = d.lines_plot();
        break;
      case SweepPlot::Kind::Tradeoff:
        script = d.tradeoff_plot();
        break;
      case SweepPlot::Kind::Carpet: {
        int panels = 1;
        script = d.carpet_plot(panels);
        width = 700 * panels;
        break;
      }
    }
    const fs::path file = out_dir / p.file;
    if (!file.parent_path().empty()) fs::create_directories(file.parent_path());
    render::write_gnuplot_png(file, width, height, script);
    written.push_back(file);
  }
  return written;
}

}  // namespace vsim::scenarios
