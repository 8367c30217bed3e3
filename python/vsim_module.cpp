// The Python module `vsim` (docs/python.md): models, runs, linear models, tyre curves, ride
// figures and sweeps as numpy arrays, with the CLI's names, files and messages.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <signal.h>
#include <stdlib.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <complex>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vsim/analysis/linear_export.hpp"
#include "vsim/analysis/linear_problem.hpp"
#include "vsim/controllers/controller.hpp"
#include "vsim/controllers/plugin.hpp"
#include "vsim/core/dae.hpp"
#include "vsim/core/element.hpp"
#include "vsim/files/error.hpp"
#include "vsim/lti/response.hpp"
#include "vsim/scenarios/ride_frequency.hpp"
#include "vsim/scenarios/road_input.hpp"
#include "vsim/scenarios/run_outputs.hpp"
#include "vsim/scenarios/scenario.hpp"
#include "vsim/scenarios/sweep.hpp"
#include "vsim/tyres/tyre.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace vsim::python {
namespace {

// ---------------------------------------------------------------------------------------------
// Exceptions: vsim.Error and its four kinds; bad arguments are ValueError or KeyError.

PyObject* g_error = nullptr;
PyObject* g_model_error = nullptr;
PyObject* g_scenario_error = nullptr;
PyObject* g_solver_error = nullptr;
PyObject* g_controller_error = nullptr;

[[noreturn]] void raise(PyObject* type, const std::string& message) {
  PyErr_SetString(type, message.c_str());
  throw py::error_already_set();
}

void translate(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const scenarios::SolverError& e) {
    PyErr_SetString(g_solver_error, e.what());
  } catch (const scenarios::ScenarioControllerError& e) {
    PyErr_SetString(g_controller_error, e.what());
  } catch (const scenarios::ScenarioError& e) {
    PyErr_SetString(g_scenario_error, e.what());
  } catch (const scenarios::SweepError& e) {
    PyErr_SetString(g_scenario_error, e.what());
  } catch (const controllers::ControllerError& e) {
    PyErr_SetString(g_controller_error, e.what());
  } catch (const vehicles::LoadError& e) {
    PyErr_SetString(g_model_error, e.what());
  } catch (const files::FileError& e) {
    PyErr_SetString(g_error, e.what());
  } catch (const core::Error& e) {
    // A model that cannot be assembled, or an equilibrium that does not converge.
    PyErr_SetString(g_solver_error, e.what());
  }
}

// The argument errors of the linear-problem set-up (an unknown input, a malformed --input-value)
// are plain std::runtime_error: here they are the caller's arguments.
template <class F>
auto arguments(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const files::FileError&) {
    throw;
  } catch (const core::Error&) {
    throw;
  } catch (const py::error_already_set&) {
    throw;
  } catch (const std::runtime_error& e) {
    raise(PyExc_ValueError, e.what());
  }
}

// ---------------------------------------------------------------------------------------------
// Arguments.

std::string text(const py::handle& v) {
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "1" : "0";
  if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
  if (py::isinstance<py::float_>(v)) {
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, v.cast<double>());
    return std::string(buf, r.ptr);
  }
  raise(PyExc_ValueError,
        "expected a number or a string, found " + py::str(py::type::of(v)).cast<std::string>());
}

std::string path_text(const py::handle& v, const char* what) {
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::hasattr(v, "__fspath__")) return py::str(v.attr("__fspath__")()).cast<std::string>();
  raise(PyExc_ValueError, std::string(what) + ": expected a path, found " +
                              py::str(py::type::of(v)).cast<std::string>());
}

// set={"ks": 20000, "cs": "2*1500"}: the --set overrides, in order.
std::vector<vehicles::Override> overrides(const py::dict& set) {
  std::vector<vehicles::Override> out;
  for (const auto& [k, v] : set) {
    const std::string name = py::str(k).cast<std::string>();
    out.push_back({name, text(v), "set['" + name + "']"});
  }
  return out;
}

std::vector<std::string> names(const py::object& v, const char* what) {
  std::vector<std::string> out;
  if (v.is_none()) return out;
  if (py::isinstance<py::str>(v))
    raise(PyExc_ValueError, std::string(what) +
                                ": expected a list of names, "
                                "found the string '" +
                                v.cast<std::string>() + "'");
  for (const auto& x : v) out.push_back(py::str(x).cast<std::string>());
  return out;
}

py::array_t<double> matrix_array(const Eigen::MatrixXd& m) {
  py::array_t<double> a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto w = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) w(i, j) = m(i, j);
  return a;
}

py::object json_to_python(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

// A private temporary directory, removed with everything in it.
struct TempDir {
  fs::path dir;
  TempDir() {
    std::string templ = (fs::temp_directory_path() / "vsim-python-XXXXXX").string();
    if (!mkdtemp(templ.data()))
      throw std::runtime_error("cannot create a temporary directory in " +
                               fs::temp_directory_path().string());
    dir = templ;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw std::runtime_error(p.string() + ": cannot read");
  std::ostringstream os;
  os << f.rdbuf();
  return os.str();
}

// A CSV the runner wrote: a header of names and rows of numbers (shortest round-trip, so the
// doubles are the ones computed). Non-numeric cells (the sweep's status and error) as text.
struct Csv {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> numbers;       // by column
  std::vector<std::vector<std::string>> strings;  // by column, filled only for text columns
  std::vector<bool> numeric;
};

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(cell);
  return cells;
}

Csv read_csv(const fs::path& p) {
  Csv csv;
  std::istringstream is(read_text(p));
  std::string line;
  if (!std::getline(is, line)) return csv;
  csv.columns = split_csv_line(line);
  const std::size_t n = csv.columns.size();
  std::vector<std::vector<std::string>> cells(n);
  while (std::getline(is, line)) {
    if (line.empty()) continue;
    auto row = split_csv_line(line);
    row.resize(n);
    for (std::size_t c = 0; c < n; ++c) cells[c].push_back(std::move(row[c]));
  }
  csv.numbers.resize(n);
  csv.strings.resize(n);
  csv.numeric.assign(n, true);
  for (std::size_t c = 0; c < n; ++c) {
    auto& col = csv.numbers[c];
    for (const auto& s : cells[c]) {
      double v = std::nan("");
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      if (!s.empty() && (r.ec != std::errc() || r.ptr != s.data() + s.size())) {
        if (s == "inf" || s == "-inf" || s == "nan") {
          v = s == "nan" ? std::nan("") : (s[0] == '-' ? -HUGE_VAL : HUGE_VAL);
        } else {
          csv.numeric[c] = false;
          break;
        }
      }
      col.push_back(v);
    }
    if (!csv.numeric[c]) {
      col.clear();
      csv.strings[c] = std::move(cells[c]);
    }
  }
  return csv;
}

py::array_t<double> to_array(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// ---------------------------------------------------------------------------------------------
// Model, linear models.

struct Model {
  std::string path, params;
  std::vector<vehicles::Override> sets;
  py::dict set_dict;

  vehicles::Vehicle load() const {
    vehicles::LoadOptions lo;
    lo.parameter_set = params;
    lo.overrides = sets;
    return vehicles::load_vehicle(path, lo);
  }

  analysis::LinearProblemSpec spec(const py::dict& inputs_at, const std::string& at,
                                   const py::object& controller) const {
    analysis::LinearProblemSpec s;
    s.inputs_key = "inputs";
    s.outputs_key = "outputs";
    s.model = path;
    s.parameter_set = params;
    s.sets = sets;
    s.at = at;
    for (const auto& [k, v] : inputs_at)
      s.operating_inputs.push_back(py::str(k).cast<std::string>() + "=" + text(v));
    if (!controller.is_none()) s.controller = path_text(controller, "controller");
    return s;
  }
};

struct Linear {
  lti::StateSpace L;
  std::string model, model_file, parameter_set, operating_point;
};

py::dict model_info(const Model& m) {
  const vehicles::Vehicle v = m.load();
  const core::Model& md = *v.model;
  py::dict d;
  d["name"] = md.name;
  d["file"] = v.file;
  d["description"] = v.description;
  py::list bodies;
  for (const auto& b : md.bodies) {
    py::dict e;
    e["name"] = b.name;
    e["mass"] = b.mass;
    e["parent"] = b.parent >= 0 ? py::object(py::str(md.bodies[b.parent].name)) : py::none();
    e["joint"] = b.joint == core::JointType::Revolute    ? "revolute"
                 : b.joint == core::JointType::Prismatic ? "prismatic"
                                                         : "fixed";
    e["coordinate"] = b.dof >= 0 ? py::object(py::str(b.joint_name)) : py::none();
    bodies.append(e);
  }
  d["bodies"] = bodies;
  d["dof"] = md.nv();
  py::list coords;
  for (int k = 0; k < md.nv(); ++k) coords.append(md.dof_name(k));
  d["coordinates"] = coords;
  py::dict inputs, outputs, params, sets;
  for (const auto& in : md.inputs)
    inputs[py::str(in.name)] =
        py::dict(py::arg("unit") = in.unit, py::arg("description") = in.description);
  for (const auto& o : md.outputs) outputs[py::str(o.name)] = py::dict(py::arg("unit") = o.unit);
  for (const auto& p : v.parameters)
    params[py::str(p.name)] = py::dict(py::arg("value") = p.value, py::arg("unit") = p.unit,
                                       py::arg("source") = p.source, py::arg("doc") = p.doc);
  for (const auto& s : v.parameter_sets) {
    py::dict values;
    for (const auto& [n, val] : s.values) values[py::str(n)] = val;
    sets[py::str(s.name)] = py::dict(py::arg("doc") = s.doc, py::arg("values") = values);
  }
  d["inputs"] = inputs;
  d["outputs"] = outputs;
  d["parameters"] = params;
  d["parameter_set"] = v.active_set;
  d["sets"] = sets;
  return d;
}

Linear linearise(const Model& m, const py::object& inputs, const py::object& outputs,
                 const std::string& at, const py::dict& input_values,
                 const py::object& controller) {
  analysis::LinearProblemSpec s = m.spec(input_values, at, controller);
  s.inputs = names(inputs, "inputs");
  s.outputs = names(outputs, "outputs");
  return arguments([&] {
    const analysis::LinearProblem p = analysis::prepare_linear_problem(s);
    Linear l;
    l.L = analysis::linearise(p);
    l.model = p.vehicle.model->name;
    l.model_file = p.vehicle.file;
    l.parameter_set = p.vehicle.active_set;
    l.operating_point = p.point_description;
    return l;
  });
}

py::array freqresp(const Linear& l, const py::object& w_in) {
  const auto w = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(w_in);
  if (!w || w.ndim() != 1) raise(PyExc_ValueError, "freqresp: w must be a 1-D array of rad/s");
  const auto ny = static_cast<py::ssize_t>(l.L.num_outputs()),
             nu = static_cast<py::ssize_t>(l.L.num_inputs());
  py::array_t<std::complex<double>> out({w.shape(0), ny, nu});
  auto o = out.mutable_unchecked<3>();
  for (py::ssize_t k = 0; k < w.shape(0); ++k) {
    const Eigen::MatrixXcd g = lti::frequency_response(l.L, w.at(k));
    for (py::ssize_t i = 0; i < ny; ++i)
      for (py::ssize_t j = 0; j < nu; ++j) o(k, i, j) = g(i, j);
  }
  return out;
}

py::list model_modes(const Model& m, const std::string& at, const py::dict& input_values,
                     const py::object& controller) {
  const auto s = m.spec(input_values, at, controller);
  const auto modes = arguments(
      [&] { return lti::modes(analysis::linearise(analysis::prepare_linear_problem(s))); });
  py::list out;
  for (const auto& md : modes)
    out.append(
        py::dict(py::arg("eigenvalue") = md.eigenvalue,
                 py::arg("natural_frequency_rad_s") = md.natural_frequency,
                 py::arg("natural_frequency_hz") = md.natural_frequency / (2 * std::numbers::pi),
                 py::arg("damping_ratio") = md.damping_ratio,
                 py::arg("oscillatory") = md.eigenvalue.imag() != 0.0,
                 py::arg("dominant_state") = md.dominant_state));
  return out;
}

py::dict model_equilibrium(const Model& m, const py::dict& input_values) {
  const auto s = m.spec(input_values, "equilibrium", py::none());
  return arguments([&] {
    const analysis::LinearProblem p = analysis::prepare_linear_problem(s);
    const core::Model& md = *p.vehicle.model;
    Eigen::VectorXd yp(md.ny());
    core::MultibodyDae dae(md);
    dae.consistent_rates(p.point.y.data(), p.point.u, yp.data());
    const auto [g, gv] = dae.constraint_violation(p.point.y.data());
    py::dict positions, inputs;
    for (int d = 0; d < md.nv(); ++d) positions[py::str(md.dof_name(d))] = p.point.y[d] + 0.0;
    for (std::size_t i = 0; i < md.inputs.size(); ++i)
      inputs[py::str(md.inputs[i].name)] = p.point.u[static_cast<Eigen::Index>(i)];
    py::dict d;
    d["positions"] = positions;
    d["inputs"] = inputs;
    d["acceleration_residual"] = yp.segment(md.nv(), md.nv()).norm();
    d["position_constraint_violation"] = g;
    d["velocity_constraint_violation"] = gv;
    return d;
  });
}

// ---------------------------------------------------------------------------------------------
// A Python controller in the loop: step(t, y) -> u at `rate` Hz, zero-order hold.

struct SampledController {
  py::object step;
  double rate = 0.0;
  std::vector<std::string> inputs, outputs;
  std::string name = "python";
};

struct StepFailed {};  // step raised: the Python exception is in PyStep::error

class PyStep final : public controllers::Controller {
 public:
  PyStep(const SampledController& c)
      : step_(c.step),
        rate_(c.rate),
        nin_(static_cast<int>(c.inputs.size())),
        held_(c.outputs.size(), 0.0) {}
  ~PyStep() override {
    py::gil_scoped_acquire gil;
    step_ = py::object();
  }
  int num_inputs() const override { return nin_; }
  int num_outputs() const override { return static_cast<int>(held_.size()); }
  int num_states() const override { return 0; }
  bool direct_feedthrough() const override { return false; }
  void derivatives(double, const double*, const double*, double*) const override {}
  void outputs(double, const double*, const double*, double* u) const override {
    std::copy(held_.begin(), held_.end(), u);
  }
  double sample_period() const override { return 1.0 / rate_; }
  void sample(double t, const double*, const double* y) override {
    py::gil_scoped_acquire gil;  // the GIL only around the call
    try {
      py::array_t<double> ya(nin_);
      std::copy(y, y + nin_, ya.mutable_data());
      const py::object r = step_(t, ya);
      const auto u = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(r);
      if (!u || u.size() != static_cast<py::ssize_t>(held_.size()) || u.ndim() > 1)
        raise(PyExc_ValueError, "SampledController: step(t, y) returned " +
                                    py::repr(r).cast<std::string>() +
                                    " at t = " + std::to_string(t) + " s; expected " +
                                    std::to_string(held_.size()) + " numbers, one per output");
      for (std::size_t i = 0; i < held_.size(); ++i) {
        const double v = u.data()[i];
        if (!std::isfinite(v))
          raise(PyExc_ValueError,
                "SampledController: step(t, y) returned a value that is not "
                "finite for output " +
                    std::to_string(i) + " at t = " + std::to_string(t) + " s");
        held_[i] = v;
      }
    } catch (py::error_already_set&) {
      error = std::current_exception();
      throw StepFailed{};
    }
  }
  std::exception_ptr error;

 private:
  py::object step_;
  double rate_;
  int nin_;
  std::vector<double> held_;
};

// ---------------------------------------------------------------------------------------------
// Runs.

struct Run {
  py::array_t<double> time;
  py::dict signals, states, units;
  py::object summary;
  py::object out;  // the run directory, or None
  py::object compare = py::none();
  std::string label;
  double started = 0.0, finished = 0.0;  // time.monotonic() of the run's start and end
};

py::object run_result(const fs::path& dir, const std::string& label, bool keep_dir) {
  Run r;
  r.label = label;
  const Csv ts = read_csv(dir / "timeseries.csv");
  const Csv st = read_csv(dir / "states.csv");
  r.summary = json_to_python(read_text(dir / "summary.json"));
  if (!ts.columns.empty()) r.time = to_array(ts.numbers[0]);
  const py::dict sig = r.summary["signals"];
  for (std::size_t c = 1; c < ts.columns.size(); ++c) {
    r.signals[py::str(ts.columns[c])] = to_array(ts.numbers[c]);
    const py::str key(ts.columns[c]);
    r.units[key] = sig.contains(key) ? py::object(sig[key]["unit"]) : py::str("");
  }
  for (std::size_t c = 1; c < st.columns.size(); ++c)
    r.states[py::str(st.columns[c])] = to_array(st.numbers[c]);
  r.out = keep_dir ? py::object(py::str(dir.string())) : py::none();
  return py::cast(std::move(r));
}

double monotonic_now() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);  // Python's time.monotonic()
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

py::object run(const py::object& scenario, const py::dict& set, const py::object& params,
               const py::object& controller, const py::object& out) {
  scenarios::Scenario sc;
  if (py::isinstance<py::dict>(scenario)) {
    // A dict with the YAML's structure: as JSON, which is YAML; paths relative to the cwd.
    const std::string text =
        py::module_::import("json").attr("dumps")(scenario).cast<std::string>();
    sc = scenarios::load_scenario_from_string(text, "<dict>", fs::current_path());
  } else {
    sc = scenarios::load_scenario(path_text(scenario, "scenario"));
  }
  // Plots and videos are the renderer's (vsim render, or matplotlib here).
  sc.plots.clear();
  sc.render.present = false;
  scenarios::RunOptions ro;
  if (!params.is_none()) ro.parameter_set = py::str(params).cast<std::string>();
  ro.overrides = overrides(set);  // named set['k'] in errors
  std::shared_ptr<PyStep> step;
  if (py::isinstance<SampledController>(controller)) {
    const auto& c = controller.cast<const SampledController&>();
    step = std::make_shared<PyStep>(c);
    auto spec = std::make_shared<controllers::ControllerSpec>();
    spec->file = "<python>";
    spec->name = c.name;
    spec->inputs = c.inputs;
    spec->outputs = c.outputs;
    spec->controller = step;
    ro.controller = spec;
    sc.controller.clear();
  } else if (!controller.is_none()) {
    const std::string p = path_text(controller, "controller");
    sc.controller = p == "none" ? fs::path() : fs::absolute(p);
  }

  std::unique_ptr<TempDir> tmp;
  fs::path dir;
  if (out.is_none()) {
    tmp = std::make_unique<TempDir>();
    dir = tmp->dir / "run";
  } else {
    dir = path_text(out, "out");
    if (dir.empty()) raise(PyExc_ValueError, "out: expected a directory, found ''");
  }
  ro.out_dir = dir;
  std::vector<fs::path> dirs;
  double started = 0, finished = 0;
  try {
    py::gil_scoped_release nogil;
    started = monotonic_now();
    scenarios::RunOutputs outputs(sc, dir);
    // begin() installs the CLI's SIGINT/SIGTERM clean-up handlers; Python keeps its own
    // (Ctrl-C raises KeyboardInterrupt once the run returns; a failed run cleans up anyway).
    {
      static std::mutex signal_mutex;  // two threads' runs: save and restore in turn
      const std::lock_guard<std::mutex> lock(signal_mutex);
      struct Saved {
        struct sigaction old_int {};
        struct sigaction old_term {};
        Saved() {
          sigaction(SIGINT, nullptr, &old_int);
          sigaction(SIGTERM, nullptr, &old_term);
        }
        ~Saved() {
          sigaction(SIGINT, &old_int, nullptr);
          sigaction(SIGTERM, &old_term, nullptr);
        }
      } saved;
      outputs.begin();
    }
    dirs = scenarios::run_with_compare(sc, ro, nullptr);
    outputs.commit();
    finished = monotonic_now();
  } catch (const StepFailed&) {
    std::rethrow_exception(step->error);
  } catch (const std::invalid_argument& e) {
    raise(PyExc_ValueError, e.what());
  }
  py::object r = run_result(dirs[0], sc.label, !tmp);
  auto& main = r.cast<Run&>();
  main.started = started;
  main.finished = finished;
  if (dirs.size() > 1) main.compare = run_result(dirs[1], sc.compare.label, !tmp);
  return r;
}

py::object run_getitem(const Run& r, const std::string& name) {
  if (name == "time") return r.time;
  const py::str key(name);
  if (r.signals.contains(key)) return r.signals[key];
  if (r.states.contains(key)) return r.states[key];
  std::string known;
  for (const auto& [k, v] : r.signals)
    known += (known.empty() ? "" : ", ") + py::str(k).cast<std::string>();
  PyErr_SetObject(PyExc_KeyError,
                  py::str("no signal '" + name + "' in this run; its signals: " + known).ptr());
  throw py::error_already_set();
}

py::object run_to_pandas(const Run& r) {
  const py::module_ pd = py::module_::import("pandas");
  py::dict cols;
  for (const auto& [k, v] : r.signals) cols[k] = v;
  return pd.attr("DataFrame")(
      cols, py::arg("index") = pd.attr("Index")(r.time, py::arg("name") = "time"));
}

// ---------------------------------------------------------------------------------------------
// Tyres.

struct Tyre {
  std::shared_ptr<tyres::TyreModel> model;
};

py::dict tyre_forces(const Tyre& t, const py::object& fz, const py::object& slip,
                     const py::object& slip_angle, const py::object& camber, double speed) {
  const py::module_ np = py::module_::import("numpy");
  py::tuple b;
  try {
    b = np.attr("broadcast_arrays")(
        np.attr("asarray")(fz, "float64"), np.attr("asarray")(slip, "float64"),
        np.attr("asarray")(slip_angle, "float64"), np.attr("asarray")(camber, "float64"));
  } catch (py::error_already_set& e) {
    raise(PyExc_ValueError, std::string("Tyre.forces: fz, slip, slip_angle and camber must "
                                        "broadcast to one shape: ") +
                                e.what());
  }
  using Arr = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const Arr a_fz = Arr::ensure(np.attr("ascontiguousarray")(b[0])),
            a_k = Arr::ensure(np.attr("ascontiguousarray")(b[1])),
            a_a = Arr::ensure(np.attr("ascontiguousarray")(b[2])),
            a_g = Arr::ensure(np.attr("ascontiguousarray")(b[3]));
  const py::array bshape = b[0];  // the broadcast shape (0-d for scalars)
  std::vector<py::ssize_t> shape(bshape.shape(), bshape.shape() + bshape.ndim());
  Arr fx(shape), fy(shape), mz(shape), mx(shape), my(shape);
  const py::ssize_t n = a_fz.size();
  for (py::ssize_t i = 0; i < n; ++i) {
    tyres::SlipInput in;
    in.fz = a_fz.data()[i];
    in.kappa = a_k.data()[i];
    in.alpha = a_a.data()[i];
    in.gamma = a_g.data()[i];
    in.vx = speed;
    const tyres::TyreForces f = t.model->forces(in);
    fx.mutable_data()[i] = f.fx;
    fy.mutable_data()[i] = f.fy;
    mz.mutable_data()[i] = f.mz;
    mx.mutable_data()[i] = f.mx;
    my.mutable_data()[i] = f.my;
  }
  py::dict d;
  d["fx"] = fx;
  d["fy"] = fy;
  d["mz"] = mz;
  d["mx"] = mx;
  d["my"] = my;
  return d;
}

// ---------------------------------------------------------------------------------------------
// vsim ride and vsim sweep.

py::dict ride(const std::string& model, const std::string& road_text, double speed,
              const py::object& params, const py::dict& set, const std::string& at,
              const py::dict& input_values, const py::object& outputs, const py::object& controller,
              double n_min, double n_max) {
  const std::string prefix = "iso8608:";
  if (road_text.rfind(prefix, 0) != 0 || road_text.size() != prefix.size() + 1 ||
      road_text.back() < 'A' || road_text.back() > 'H')
    raise(PyExc_ValueError,
          "road: expected iso8608:CLASS with CLASS A to H, e.g. iso8608:C, "
          "found '" +
              road_text + "'");
  if (!(speed > 0)) raise(PyExc_ValueError, "speed: expected a positive speed in m/s");
  if (!(n_min >= 0) || !(n_max > n_min))
    raise(PyExc_ValueError, "n_min, n_max: expected 0 <= n_min < n_max");
  scenarios::Iso8608 road;
  road.road_class = road_text.back();
  road.gd0 = scenarios::iso8608_gd0(road.road_class);
  road.n_min = n_min;
  road.n_max = n_max;
  Model m{model, params.is_none() ? "" : py::str(params).cast<std::string>(), overrides(set), set};
  analysis::LinearProblemSpec spec = m.spec(input_values, at, controller);
  spec.outputs = names(outputs, "outputs");
  return arguments([&] {
    const vehicles::Vehicle v = m.load();
    const auto wheels = scenarios::road_wheels(*v.model, {}, model, model);
    for (const auto& w : wheels) spec.inputs.push_back(w.input);
    const analysis::LinearProblem p = analysis::prepare_linear_problem(spec);
    const lti::StateSpace L = analysis::linearise(p);
    std::vector<std::string> units;
    for (const auto& o : L.outputs) {
      const int k = p.vehicle.model->find_output(o);
      units.push_back(k >= 0 ? p.vehicle.model->outputs[static_cast<std::size_t>(k)].unit : "");
    }
    const auto figures = scenarios::ride_figures(L, units, wheels, road, speed);
    py::dict d, outs, wj;
    d["road"] =
        py::dict(py::arg("class") = std::string(1, road.road_class), py::arg("gd_n0") = road.gd0,
                 py::arg("n0") = scenarios::kIso8608N0, py::arg("waviness") = road.waviness,
                 py::arg("n_min") = road.n_min, py::arg("n_max") = road.n_max);
    d["speed"] = speed;
    d["model"] = p.vehicle.model->name;
    d["parameter_set"] = p.vehicle.active_set;
    d["controller"] =
        p.controller ? py::object(py::str(p.controller->spec().name)) : py::object(py::none());
    d["operating_point"] = p.point_description;
    for (const auto& w : wheels)
      wj[py::str(w.input)] = py::dict(py::arg("x") = w.x, py::arg("y") = w.y,
                                      py::arg("track") = w.right ? "right" : "left");
    d["wheels"] = wj;
    for (const auto& f : figures) {
      py::dict e;
      e["unit"] = f.unit;
      e["rms"] = f.rms;
      if (f.weighted) {
        e["rms_wk"] = f.rms_wk;
        e["weighting"] = f.weighting == scenarios::Weighting::Wk ? "Wk" : "We";
      }
      outs[py::str(f.name)] = e;
    }
    d["outputs"] = outs;
    return d;
  });
}

struct Table {
  std::vector<std::string> columns;
  py::dict data;
  py::object summary;  // sweep.json
  py::object out;
};

py::object sweep(const py::object& file, const py::object& out, int jobs, bool resume) {
  const auto sw = scenarios::load_sweep(path_text(file, "sweep"));
  std::unique_ptr<TempDir> tmp;
  scenarios::SweepRunOptions ro;
  if (out.is_none()) {
    if (resume) raise(PyExc_ValueError, "resume=True needs out= (the earlier results.csv)");
    tmp = std::make_unique<TempDir>();
    ro.out_dir = tmp->dir / "sweep";
  } else {
    ro.out_dir = path_text(out, "out");
  }
  if (jobs < 0) raise(PyExc_ValueError, "jobs: expected 0 (every core) or more");
  ro.threads = jobs;
  ro.resume = resume;
  scenarios::SweepSummary s;
  {
    py::gil_scoped_release nogil;
    s = scenarios::run_sweep(sw, ro);
  }
  Table t;
  const Csv csv = read_csv(s.results);
  t.columns = csv.columns;
  for (std::size_t c = 0; c < csv.columns.size(); ++c) {
    if (csv.numeric[c])
      t.data[py::str(csv.columns[c])] = to_array(csv.numbers[c]);
    else
      t.data[py::str(csv.columns[c])] = py::cast(csv.strings[c]);
  }
  t.summary = json_to_python(read_text(s.sweep_json));
  t.out = tmp ? py::none() : py::object(py::str(ro.out_dir.string()));
  return py::cast(std::move(t));
}

}  // namespace
}  // namespace vsim::python

PYBIND11_MODULE(vsim, m) {
  using namespace vsim::python;
  m.doc() = "vsim, the multibody vehicle simulator, from Python (docs/python.md)";
  m.attr("__version__") = VSIM_VERSION;
  // numpy's C API now, with the GIL: its first use from a thread (a run's results) would take
  // pybind11's function-local static while another thread holds the GIL (a deadlock).
  py::module_::import("numpy");
  (void)py::detail::npy_api::get();
  (void)py::dtype::of<double>();

  g_error = PyErr_NewExceptionWithDoc("vsim.Error", "Every vsim error.", PyExc_Exception, nullptr);
  auto sub = [&](const char* name, const char* doc) {
    return PyErr_NewExceptionWithDoc(name, doc, g_error, nullptr);
  };
  g_model_error = sub("vsim.ModelError", "A model file (URDF, tyre file) or its parameters.");
  g_scenario_error = sub("vsim.ScenarioError", "A scenario or sweep file.");
  g_solver_error = sub("vsim.SolverError", "A run (or an equilibrium) that failed.");
  g_controller_error = sub("vsim.ControllerError", "A controller file or plug-in.");
  m.attr("Error") = py::handle(g_error);
  m.attr("ModelError") = py::handle(g_model_error);
  m.attr("ScenarioError") = py::handle(g_scenario_error);
  m.attr("SolverError") = py::handle(g_solver_error);
  m.attr("ControllerError") = py::handle(g_controller_error);
  py::register_exception_translator(&translate);

  py::class_<Linear>(m, "Linear", "A linear state-space model: dx/dt = A x + B u, y = C x + D u")
      .def_property_readonly("A", [](const Linear& l) { return matrix_array(l.L.A); })
      .def_property_readonly("B", [](const Linear& l) { return matrix_array(l.L.B); })
      .def_property_readonly("C", [](const Linear& l) { return matrix_array(l.L.C); })
      .def_property_readonly("D", [](const Linear& l) { return matrix_array(l.L.D); })
      .def_property_readonly("states", [](const Linear& l) { return l.L.states; })
      .def_property_readonly("inputs", [](const Linear& l) { return l.L.inputs; })
      .def_property_readonly("outputs", [](const Linear& l) { return l.L.outputs; })
      .def_readonly("operating_point", &Linear::operating_point)
      .def(
          "to_scipy",
          [](const Linear& l) {
            return py::module_::import("scipy.signal")
                .attr("StateSpace")(matrix_array(l.L.A), matrix_array(l.L.B), matrix_array(l.L.C),
                                    matrix_array(l.L.D));
          },
          "The model as a scipy.signal.StateSpace")
      .def("freqresp", &freqresp, py::arg("w"),
           "G(jw) for every w (rad/s): a complex array of shape (len(w), outputs, inputs)")
      .def(
          "to_json",
          [](const Linear& l) {
            return vsim::analysis::to_json(
                l.L, {l.model, l.model_file, l.parameter_set, l.operating_point});
          },
          "The text `vsim linearise` writes")
      .def("__repr__", [](const Linear& l) {
        return "<vsim.Linear " + l.model + ": " + std::to_string(l.L.num_states()) + " states, " +
               std::to_string(l.L.num_inputs()) + " inputs, " + std::to_string(l.L.num_outputs()) +
               " outputs>";
      });

  py::class_<Model>(m, "Model", "A vehicle model (.urdf) with a parameter set and overrides")
      .def(py::init([](const py::object& path, const py::object& params, const py::dict& set) {
             Model md{path_text(path, "path"),
                      params.is_none() ? "" : py::str(params).cast<std::string>(), overrides(set),
                      set};
             (void)md.load();  // errors now, naming the file
             return md;
           }),
           py::arg("path"), py::arg("params") = py::none(), py::arg("set") = py::dict())
      .def_property_readonly("info", &model_info)
      .def_readonly("path", &Model::path)
      .def("linearise", &linearise, py::arg("inputs") = py::none(), py::arg("outputs") = py::none(),
           py::arg("at") = "equilibrium", py::arg("input_values") = py::dict(),
           py::arg("controller") = py::none(),
           "As `vsim linearise`: inputs, outputs (None: all the model declares), at "
           "('equilibrium', 'nominal' or an operating-point file), input_values (the operating "
           "inputs, --input-value), controller (a controller file: the closed loop)")
      .def("modes", &model_modes, py::arg("at") = "equilibrium",
           py::arg("input_values") = py::dict(), py::arg("controller") = py::none(),
           "As `vsim modes --format json`: one dict per mode, by natural frequency")
      .def("equilibrium", &model_equilibrium, py::arg("inputs") = py::dict(),
           "As `vsim equilibrium --input-value NAME=VALUE`: positions and inputs by name")
      .def("__repr__", [](const Model& md) { return "<vsim.Model " + md.path + ">"; });

  py::class_<SampledController>(m, "SampledController",
                                "A Python controller in the loop: step(t, y) -> u at `rate` Hz, "
                                "zero-order hold, as a sampled plug-in")
      .def(py::init([](py::object step, double rate, const py::object& inputs,
                       const py::object& outputs, const std::string& name) {
             if (!PyCallable_Check(step.ptr()))
               raise(PyExc_ValueError, "SampledController: step must be callable step(t, y) -> u");
             if (!(rate > 0) || !std::isfinite(rate))
               raise(PyExc_ValueError, "SampledController: rate must be a positive number of Hz");
             SampledController c{std::move(step), rate, names(inputs, "inputs"),
                                 names(outputs, "outputs"), name};
             if (c.outputs.empty())
               raise(PyExc_ValueError,
                     "SampledController: outputs must name at least one "
                     "model input to command");
             return c;
           }),
           py::arg("step"), py::arg("rate"), py::arg("inputs"), py::arg("outputs"),
           py::arg("name") = "python")
      .def_readonly("rate", &SampledController::rate)
      .def_readonly("inputs", &SampledController::inputs)
      .def_readonly("outputs", &SampledController::outputs);

  py::class_<Run>(m, "Run", "The results of vsim.run")
      .def_readonly("time", &Run::time)
      .def_readonly("signals", &Run::signals)
      .def_readonly("states", &Run::states)
      .def_readonly("units", &Run::units)
      .def_readonly("summary", &Run::summary)
      .def_readonly("out", &Run::out)
      .def_readonly("compare", &Run::compare)
      .def_readonly("label", &Run::label)
      .def_readonly("started", &Run::started)
      .def_readonly("finished", &Run::finished)
      .def("__getitem__", &run_getitem)
      .def("__contains__",
           [](const Run& r, const std::string& n) {
             return n == "time" || r.signals.contains(py::str(n)) || r.states.contains(py::str(n));
           })
      .def("to_pandas", &run_to_pandas, "The signals as a pandas.DataFrame indexed by time");

  m.def("run", &run, py::arg("scenario"), py::arg("set") = py::dict(),
        py::arg("params") = py::none(), py::arg("controller") = py::none(),
        py::arg("out") = py::none(),
        "As `vsim run`: scenario is a path or a dict with the YAML's structure; set the --set "
        "overrides, params the parameter set; controller a controller file, 'none' or a "
        "SampledController. Nothing is kept on disk unless out= names a directory.");

  py::class_<Tyre>(m, "Tyre", "A tyre: the built-in 'mf1987' or a .tir file, as `vsim tyre`")
      .def(py::init([](const py::object& path, const std::string& equations,
                       const std::string& limits, double pressure) {
             vsim::tyres::TyreOptions o;
             o.equations = equations;
             o.limits = limits;
             o.pressure = pressure;
             Tyre t;
             const std::string p = path_text(path, "tyre");
             try {
               t.model = vsim::tyres::make_tyre(p, o);
             } catch (const vsim::files::FileError& e) {
               raise(g_model_error, e.what());
             } catch (const std::runtime_error& e) {
               raise(g_model_error, e.what());
             }
             return t;
           }),
           py::arg("path_or_name"), py::arg("equations") = "mf-tyre", py::arg("limits") = "clip",
           py::arg("pressure") = 0.0)
      .def("forces", &tyre_forces, py::arg("fz"), py::arg("slip"), py::arg("slip_angle") = 0.0,
           py::arg("camber") = 0.0, py::arg("speed") = 10.0,
           "fx, fy, mz, mx, my (N, N m; ISO W-axes) for loads fz (N), slip ratios, slip angles "
           "and cambers (rad), broadcast like numpy");

  m.def("ride", &ride, py::arg("model"), py::arg("road"), py::arg("speed"),
        py::arg("params") = py::none(), py::arg("set") = py::dict(), py::arg("at") = "equilibrium",
        py::arg("input_values") = py::dict(), py::arg("outputs") = py::none(),
        py::arg("controller") = py::none(), py::arg("n_min") = 0.011, py::arg("n_max") = 2.83,
        "As `vsim ride MODEL --road iso8608:C --speed 20`: the figures as a dict");

  py::class_<Table>(m, "SweepResult", "The results table of vsim.sweep (results.csv)")
      .def_readonly("columns", &Table::columns)
      .def_readonly("data", &Table::data)
      .def_readonly("summary", &Table::summary)
      .def_readonly("out", &Table::out)
      .def("__getitem__",
           [](const Table& t, const std::string& c) -> py::object {
             if (!t.data.contains(py::str(c))) {
               std::string known;
               for (const auto& n : t.columns) known += (known.empty() ? "" : ", ") + n;
               PyErr_SetObject(PyExc_KeyError,
                               py::str("no column '" + c + "'; the columns: " + known).ptr());
               throw py::error_already_set();
             }
             return t.data[py::str(c)];
           })
      .def("__len__",
           [](const Table& t) {
             return t.columns.empty() ? py::ssize_t(0) : py::len(t.data[py::str(t.columns[0])]);
           })
      .def("to_pandas", [](const Table& t) {
        return py::module_::import("pandas").attr("DataFrame")(t.data,
                                                               py::arg("columns") = t.columns);
      });

  m.def("sweep", &sweep, py::arg("sweep"), py::arg("out") = py::none(), py::arg("jobs") = 0,
        py::arg("resume") = false,
        "As `vsim sweep SWEEP.yaml`: runs the cases on worker threads and returns the results "
        "table; nothing is kept on disk unless out= names a directory");
}
