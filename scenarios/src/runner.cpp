#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "ride_block.hpp"
#include "vsim/controllers/controller_file.hpp"
#include "vsim/core/element.hpp"
#include "vsim/core/linearise.hpp"
#include "vsim/core/outputs.hpp"
#include "vsim/files/atomic_file.hpp"
#include "vsim/files/expression.hpp"
#include "vsim/scenarios/ride_metrics.hpp"
#include "vsim/scenarios/scenario.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim::scenarios {

using files::AtomicFile;
namespace {

namespace fs = std::filesystem;

std::string list_names(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& n : v) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// Online statistics of one signal.
struct SignalStats {
  double min = std::numeric_limits<double>::infinity(), t_min = 0.0;
  double max = -std::numeric_limits<double>::infinity(), t_max = 0.0;
  double final = 0.0, sum_sq = 0.0;
  long n = 0;
  void add(double t, double v) {
    if (v < min) min = v, t_min = t;
    if (v > max) max = v, t_max = t;
    final = v;
    sum_sq += v * v;
    ++n;
  }
};

// Levenshtein distance, for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cur = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return d[b.size()];
}

// "; did you mean 'x'?" for the closest name within a third of the length, or "".
std::string did_you_mean(const std::string& name, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, name.size() / 3) + 1;
  for (const auto& n : names)
    if (const std::size_t d = edit_distance(name, n); d < best_d) best_d = d, best = n;
  return best.empty() ? "" : "; did you mean '" + best + "'?";
}

// A controller that an event can switch off (commands zero, states held) and on again.
class SwitchableFeedback final : public core::Feedback {
 public:
  explicit SwitchableFeedback(core::Feedback& inner) : f_(inner) {}
  bool on = true;
  int num_states() const override { return f_.num_states(); }
  std::vector<std::string> state_names() const override { return f_.state_names(); }
  const std::vector<int>& measured_outputs() const override { return f_.measured_outputs(); }
  const std::vector<int>& commanded_inputs() const override { return f_.commanded_inputs(); }
  bool direct_feedthrough() const override { return f_.direct_feedthrough(); }
  void evaluate(double t, const double* x, const double* m, double* xdot,
                double* u) const override {
    if (on) return f_.evaluate(t, x, m, xdot, u);
    if (xdot) std::fill(xdot, xdot + f_.num_states(), 0.0);
    if (u) std::fill(u, u + f_.commanded_inputs().size(), 0.0);
  }
  void jacobians(double t, const double* x, const double* m, Eigen::MatrixXd& A, Eigen::MatrixXd& B,
                 Eigen::MatrixXd& C, Eigen::MatrixXd& D) const override {
    if (on) return f_.jacobians(t, x, m, A, B, C, D);
    const auto nx = f_.num_states();
    const auto nm = static_cast<Eigen::Index>(f_.measured_outputs().size());
    const auto nu = static_cast<Eigen::Index>(f_.commanded_inputs().size());
    A.setZero(nx, nx);
    B.setZero(nx, nm);
    C.setZero(nu, nx);
    D.setZero(nu, nm);
  }
  bool linear_time_invariant() const override { return false; }  // switched: not constant
  void initial_states(double t0, const double* m0, double* x0) const override {
    f_.initial_states(t0, m0, x0);
  }
  double sample_period() const override { return f_.sample_period(); }
  void sample(double t, const double* x, const double* m) override {
    if (on) f_.sample(t, x, m);
  }

 private:
  core::Feedback& f_;
};

}  // namespace

RunResult run_scenario(const Scenario& sc, const RunOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::string file = sc.file.string();

  vehicles::LoadOptions lo;
  lo.parameter_set = opt.parameter_set.empty() ? sc.parameter_set : opt.parameter_set;
  lo.parameter_set_origin =
      opt.parameter_set.empty() ? sc.parameter_set_origin : "--params " + opt.parameter_set;
  for (std::size_t i = 0; i < sc.parameters.size(); ++i) {
    const int line = i < sc.parameter_lines.size() ? sc.parameter_lines[i] : 0;
    lo.overrides.push_back(
        {sc.parameters[i].first, sc.parameters[i].second,
         file + ":" + std::to_string(line) + ": key 'parameters." + sc.parameters[i].first + "'"});
  }
  lo.overrides.insert(lo.overrides.end(), opt.overrides.begin(), opt.overrides.end());
  if (!fs::exists(sc.model))
    throw ScenarioError(file + ":" + std::to_string(sc.model_line) + ": key 'model': the file '" +
                        sc.model.string() +
                        "' does not exist (paths are relative to the "
                        "scenario file)");
  vehicles::Vehicle vehicle = vehicles::load_vehicle(sc.model, lo);
  const core::Model& model = *vehicle.model;

  // Controller in the loop.
  std::unique_ptr<controllers::LoopController> loop;
  if (!sc.controller.empty()) {
    const std::string where =
        file + ":" + std::to_string(sc.controller_line) + ": key 'controller'";
    if (!fs::exists(sc.controller))
      throw ScenarioError(where + ": the file '" + sc.controller.string() +
                          "' does not exist (paths are relative to the scenario file)");
    const std::string stem = sc.model.stem().string();
    const std::string intended = controllers::controller_model(sc.controller);
    if (!intended.empty() && intended != stem && !sc.allow_other_model)
      throw ScenarioError(where + ": the controller file '" + sc.controller.string() +
                          "' is for model '" + intended + "', the scenario's model is '" + stem +
                          "' (set allow_other_model: true to run it anyway)");
    try {
      auto spec = controllers::load_controller(
          sc.controller,
          [&](const std::string& n) {
            const auto* p = vehicle.find_parameter(n);
            return p ? std::optional<double>(p->value) : std::nullopt;
          },
          controllers::nominal_linearisation(model));
      if (!spec.model.empty() && spec.model != stem && !sc.allow_other_model)
        throw ScenarioError(where + ": the controller '" + spec.name + "' (" +
                            sc.controller.string() + ") is for model '" + spec.model +
                            "', the scenario's model is '" + stem +
                            "' (set allow_other_model: true to run it anyway)");
      loop = std::make_unique<controllers::LoopController>(model, spec);
    } catch (const controllers::ControllerError& e) {
      throw ScenarioControllerError(e.what());
    }
  }
  if (opt.controller) {
    try {
      loop = std::make_unique<controllers::LoopController>(model, *opt.controller);
    } catch (const controllers::ControllerError& e) {
      throw std::invalid_argument(e.what());
    }
  }

  // A road driven over at speed (docs/ride.md): its feedback commands the road inputs and
  // wraps the controller. It adds outputs to the model; the signals are the model's own.
  const std::size_t n_model_outputs = model.outputs.size();
  std::unique_ptr<RideRun> ride;
  if (sc.road.present)
    ride = prepare_ride(sc, vehicle, lo, loop.get(),
                        loop ? loop->commanded_inputs() : std::vector<int>{});
  if (sc.metrics.from > sc.duration)
    throw ScenarioError(file + ":" + std::to_string(sc.metrics.line) +
                        ": key 'metrics.from': expected at most the duration");

  // Inputs.
  core::InputSchedule schedule(model.inputs.size());
  std::vector<std::string> input_names;
  for (const auto& in : model.inputs) input_names.push_back(in.name);
  for (const auto& spec : sc.inputs) {
    const int i = model.find_input(spec.name);
    if (i < 0)
      throw ScenarioError(file + ":" + std::to_string(spec.line) + ": key 'inputs." + spec.name +
                          "': model '" + model.name + "' has no input '" + spec.name +
                          "'; its inputs are: " + list_names(input_names));
    if (loop) {
      const auto& cmd = loop->commanded_inputs();
      if (std::find(cmd.begin(), cmd.end(), i) != cmd.end())
        throw ScenarioError(file + ":" + std::to_string(spec.line) + ": key 'inputs." + spec.name +
                            "': the input is commanded by the controller '" + loop->spec().name +
                            "' (" + loop->spec().file + "); remove it from the scenario's inputs");
    }
    if (ride)
      for (const auto& w : ride->wheels)
        if (w.input_index == i)
          throw ScenarioError(file + ":" + std::to_string(spec.line) + ": key 'inputs." +
                              spec.name +
                              "': the input follows the road (road: section); remove "
                              "it from the scenario's inputs");
    schedule.set(static_cast<std::size_t>(i), spec.signal);
  }
  std::vector<std::string> ctrl_states;
  if (loop) ctrl_states = loop->state_names();

  // Signals: model outputs, or inputs by name.
  std::vector<std::string> signals = sc.signals;
  if (signals.empty()) {
    for (std::size_t o = 0; o < n_model_outputs; ++o) signals.push_back(model.outputs[o].name);
    // With a controller, its commands too; with a road, the height under every wheel.
    if (loop)
      for (int i : loop->commanded_inputs()) signals.push_back(model.inputs[i].name);
    if (ride)
      for (const auto& w : ride->wheels) signals.push_back(w.input);
  }
  std::vector<int> output_sel, input_sel;
  // >= 0: position in output_sel, < 0: -(input index) - 1, <= kStateBase: controller state
  std::vector<int> column_source;
  constexpr int kStateBase = -1000000, kNoState = std::numeric_limits<int>::min();
  for (const auto& s : signals) {
    if (auto it = std::find(ctrl_states.begin(), ctrl_states.end(), s); it != ctrl_states.end()) {
      column_source.push_back(kStateBase - static_cast<int>(it - ctrl_states.begin()));
    } else if (!loop && s.rfind("ctrl:", 0) == 0) {
      // A controller state in a run without a controller (the passive compare twin): zeros,
      // so both runs have the same columns.
      column_source.push_back(kNoState);
    } else if (const int o = model.find_output(s); o >= 0) {
      column_source.push_back(static_cast<int>(output_sel.size()));
      output_sel.push_back(o);
    } else if (const int i = model.find_input(s); i >= 0) {
      column_source.push_back(-i - 1);
    } else {
      std::vector<std::string> outs;
      for (const auto& x : model.outputs) outs.push_back(x.name);
      throw ScenarioError(
          file + ":" + std::to_string(sc.signals_line) + ": key 'output.signals': '" + s +
          "' is neither an output nor an input of model '" + model.name +
          "'; outputs: " + list_names(outs) + "; inputs: " + list_names(input_names));
    }
  }
  core::OutputEvaluator evaluator(model, output_sel);

  // Events (`when:`): the signal each trigger tests, and the inputs its actions change.
  struct EventRun {
    const EventSpec* spec = nullptr;
    int source = 0;  ///< as column_source; kNoState: a time trigger
    bool armed = false, active = true;
    struct NewInput {
      int input;
      core::PiecewiseLinear signal;
      bool from_trigger;  ///< start: the profile's times count from the trigger
    };
    std::vector<NewInput> inputs;
    std::vector<double> fire_times;  ///< of the current burst (chattering check)
  };
  std::vector<EventRun> events;
  std::vector<int> event_output_sel;
  bool controller_events = false;
  {
    std::vector<std::string> names;  // every signal a trigger may test
    for (const auto& x : model.outputs) names.push_back(x.name);
    names.insert(names.end(), input_names.begin(), input_names.end());
    names.insert(names.end(), ctrl_states.begin(), ctrl_states.end());
    for (const auto& e : sc.events) {
      EventRun ev;
      ev.spec = &e;
      ev.source = kNoState;
      const std::string where = file + ":" + std::to_string(e.line) + ": key 'when[" +
                                std::to_string(&e - sc.events.data()) + "]";
      if (!e.signal.empty()) {
        if (auto it = std::find(ctrl_states.begin(), ctrl_states.end(), e.signal);
            it != ctrl_states.end()) {
          ev.source = kStateBase - static_cast<int>(it - ctrl_states.begin());
        } else if (const int o = model.find_output(e.signal); o >= 0) {
          ev.source = static_cast<int>(event_output_sel.size());
          event_output_sel.push_back(o);
        } else if (const int i = model.find_input(e.signal); i >= 0) {
          ev.source = -i - 1;
        } else {
          throw ScenarioError(file + ":" + std::to_string(e.signal_line) + ": key 'when[" +
                              std::to_string(&e - sc.events.data()) + "].signal': '" + e.signal +
                              "' is not a signal of model '" + model.name + "'" +
                              did_you_mean(e.signal, names) + " (outputs: " + list_names(names) +
                              ")");
        }
      }
      auto input_index = [&](const std::string& name, int line, const std::string& key) {
        const int i = model.find_input(name);
        const std::string at = file + ":" + std::to_string(line) + ": key '" + key + "'";
        if (i < 0)
          throw ScenarioError(at + ": model '" + model.name + "' has no input '" + name + "'" +
                              did_you_mean(name, input_names) +
                              "; its inputs are: " + list_names(input_names));
        if (loop) {
          const auto& cmd = loop->commanded_inputs();
          if (std::find(cmd.begin(), cmd.end(), i) != cmd.end())
            throw ScenarioError(at + ": the input '" + name + "' is commanded by the controller '" +
                                loop->spec().name + "'");
        }
        if (ride)
          for (const auto& w : ride->wheels)
            if (w.input_index == i)
              throw ScenarioError(at + ": the input '" + name +
                                  "' follows the road (road: section)");
        return i;
      };
      const std::string k = where.substr(where.find("key '") + 5);
      for (std::size_t j = 0; j < e.stop.size(); ++j)
        ev.inputs.push_back(
            {input_index(e.stop[j], e.line, k + ".stop"), core::PiecewiseLinear(0.0), false});
      for (const auto& in : e.start)
        ev.inputs.push_back(
            {input_index(in.name, in.line, k + ".start." + in.name), in.signal, true});
      for (const auto& in : e.replace)
        ev.inputs.push_back(
            {input_index(in.name, in.line, k + ".replace." + in.name), in.signal, false});
      if (e.controller >= 0) {
        controller_events = true;
        if (ride && loop)
          throw ScenarioError(where +
                              ".controller': switching the controller is not supported "
                              "in a run with a road: section");
      }
      events.push_back(std::move(ev));
    }
  }
  core::OutputEvaluator event_evaluator(model, event_output_sel);
  std::vector<double> event_outs(event_output_sel.size());
  std::unique_ptr<SwitchableFeedback> switchable;
  if (controller_events && loop && !ride) switchable = std::make_unique<SwitchableFeedback>(*loop);

  // Initial state: nominal configuration at rest, plus any given coordinates.
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(model.ny());
  auto set_coords = [&](const std::map<std::string, double>& values,
                        const std::map<std::string, int>& lines, const char* part, int offset) {
    for (const auto& [name, value] : values) {
      const int d = model.find_dof(name);
      if (d < 0) {
        std::vector<std::string> coords;
        for (int k = 0; k < model.nv(); ++k) coords.push_back(model.dof_name(k));
        const auto l = lines.find(name);
        throw ScenarioError(
            file + ":" + std::to_string(l != lines.end() ? l->second : sc.initial_line) +
            ": key 'initial." + part + "." + name + "': model '" + model.name +
            "' has no coordinate '" + name + "'; its coordinates are: " + list_names(coords));
      }
      y0[offset + d] = value;
    }
  };
  set_coords(sc.initial_positions, sc.initial_position_lines, "positions", 0);
  set_coords(sc.initial_velocities, sc.initial_velocity_lines, "velocities", model.nv());
  // Coordinates given in the file are kept when the constraints are made consistent.
  std::vector<bool> keep_q(static_cast<std::size_t>(model.nv()), false), keep_v = keep_q;
  for (const auto& [name, value] : sc.initial_positions)
    keep_q[static_cast<std::size_t>(model.find_dof(name))] = true;
  for (const auto& [name, value] : sc.initial_velocities)
    keep_v[static_cast<std::size_t>(model.find_dof(name))] = true;
  // Actuators and other element states start at rest for the initial inputs.
  {
    Eigen::VectorXd u0(static_cast<Eigen::Index>(model.inputs.size()));
    for (std::size_t i = 0; i < model.inputs.size(); ++i) u0[i] = schedule.signal(i).value(0.0);
    for (std::size_t e = 0; e < model.elements.size(); ++e)
      model.elements[e]->rest_states(
          u0, y0.data() + 2 * model.nv() + model.state_offset(static_cast<int>(e)));
    if (sc.initial_equilibrium) {
      try {
        y0 = core::static_equilibrium(model, core::nominal_point(model, u0)).y;
      } catch (const core::Error& e) {
        throw ScenarioError(file + ":" + std::to_string(sc.initial_line) +
                            ": key 'initial': " + e.what());
      }
    }
  }

  // Output files.
  const fs::path out_dir = opt.out_dir.empty() ? fs::path("runs") / sc.name : opt.out_dir;
  std::error_code ec;
  const bool existed = fs::exists(out_dir);
  fs::create_directories(out_dir, ec);
  if (ec)
    throw ScenarioError(out_dir.string() + ": cannot create the output directory: " + ec.message());
  // A failed run removes the directory again if it created it and left it empty.
  struct DirGuard {
    fs::path dir;
    bool keep;
    ~DirGuard() {
      std::error_code e;
      if (!keep && fs::is_empty(dir, e)) fs::remove(dir, e);
    }
  } dir_guard{out_dir, existed};
  RunResult result;
  result.out_dir = out_dir;
  result.timeseries = out_dir / "timeseries.csv";
  result.summary = out_dir / "summary.json";
  result.states = out_dir / "states.csv";
  AtomicFile csv(result.timeseries);
  auto& os = csv.stream();
  os << "time";
  for (const auto& s : signals) os << "," << s;
  os << "\n";
  // The full configuration and the inputs at the same rows, so a run can be rendered later.
  AtomicFile states_csv(result.states);
  auto& ss = states_csv.stream();
  ss << "time";
  for (int d = 0; d < model.nq(); ++d) ss << ",q:" << model.dof_name(d);
  for (const auto& in : model.inputs) ss << ",u:" << in.name;
  ss << "\n";

  core::Feedback* feedback = ride         ? static_cast<core::Feedback*>(ride->feedback.get())
                             : switchable ? static_cast<core::Feedback*>(switchable.get())
                                          : loop.get();
  core::SolverOptions solver = sc.solver;
  if (ride && ride->max_step > 0 && (solver.max_step == 0 || solver.max_step > ride->max_step))
    solver.max_step = ride->max_step;
  core::Simulator sim(model, schedule, solver, feedback);
  // The events' root function: for event e, component 2e is the trigger's signal minus its
  // threshold (1 while the event is not armed or has fired), 2e + 1 is t - after until the
  // event is armed.
  auto event_signal = [&](const EventRun& ev, double t, const double* y, const double* yp) {
    const Eigen::VectorXd& up = sim.plant_inputs_at(t, y, yp);
    if (ev.source >= 0) {
      event_evaluator.evaluate(sim.dae().data(), y, yp, event_outs.data());
      return event_outs[static_cast<std::size_t>(ev.source)];
    }
    if (ev.source > kStateBase) return up[-ev.source - 1];
    return y[model.ny() + (kStateBase - ev.source)];
  };
  auto event_g = [&](const EventRun& ev, double t, const double* y, const double* yp) {
    return event_signal(ev, t, y, yp) - ev.spec->value;
  };
  if (!events.empty()) {
    std::vector<int> dirs;
    for (const auto& ev : events) {
      const auto kind = ev.spec->kind;
      dirs.push_back(kind == EventSpec::Kind::Above ? 1 : kind == EventSpec::Kind::Below ? -1 : 0);
      dirs.push_back(1);
    }
    sim.set_root_function(
        static_cast<int>(2 * events.size()),
        [&](double t, const double* y, const double* yp, double* g) {
          for (std::size_t e = 0; e < events.size(); ++e) {
            const auto& ev = events[e];
            g[2 * e] = ev.armed && ev.active && ev.source != kNoState ? event_g(ev, t, y, yp) : 1.0;
            g[2 * e + 1] = !ev.armed && ev.active ? t - ev.spec->after : 1.0;
          }
        },
        dirs);
  }
  std::vector<SignalStats> stats(signals.size());
  // RMS, weighted RMS and VDV from metrics.from on (ride_metrics.hpp).
  auto column_unit = [&](std::size_t c) {
    const int src = column_source[c];
    return src >= 0           ? model.outputs[output_sel[static_cast<std::size_t>(src)]].unit
           : src > kStateBase ? model.inputs[static_cast<std::size_t>(-src - 1)].unit
                              : std::string();
  };
  std::vector<SignalMetrics> metrics;
  for (std::size_t c = 0; c < signals.size(); ++c)
    metrics.emplace_back(sc.metrics.from, sc.output_dt, column_unit(c));
  std::vector<double> outs(output_sel.size());
  double max_pos_violation = 0.0, max_vel_violation = 0.0;
  // Numbers are written shortest round-trip (std::to_chars): read back, they are the doubles
  // vsim computed. A row is formatted into one buffer and written with one call. The time is
  // first rounded to 12 significant digits so that the output grid k * dt reads 0.3, not
  // 0.30000000000000004.
  // A column whose value is bit for bit the previous row's (a held input, a resting coordinate)
  // reuses that row's text instead of formatting it again: the same bytes, without to_chars.
  std::string row;
  struct CachedText {
    std::uint64_t bits = 0;
    bool valid = false;
    std::uint8_t size = 0;
    char text[32];
  };
  std::vector<CachedText> ts_cache(signals.size()),
      st_cache(static_cast<std::size_t>(model.nq()) + model.inputs.size());
  auto put_cached = [&row](CachedText& c, double v) {
    v += 0.0;  // no "-0" in the files
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    if (!c.valid || c.bits != bits) {
      c.size =
          static_cast<std::uint8_t>(std::to_chars(c.text, c.text + sizeof c.text, v).ptr - c.text);
      c.bits = bits;
      c.valid = true;
    }
    row += ',';
    row.append(c.text, c.size);
  };
  auto put_time = [&row](double t) {
    char buf[40];
    const char* p = std::to_chars(buf, buf + sizeof buf, t + 0.0).ptr;  // + 0.0: no "-0"
    row.append(buf, static_cast<std::size_t>(p - buf));
  };
  const std::string context = "scenario '" + sc.name + "' (" + file + ")";
  // No silent NaN: a value that is not finite stops the run, and nothing is written.
  auto non_finite = [&](const std::string& what, double v, double t) {
    throw SolverError(context + ": " + what + " is not finite (" +
                      (std::isnan(v) ? "nan"
                       : v > 0       ? "inf"
                                     : "-inf") +
                      ") at t = " + files::format_number(t) + " s");
  };
  // A full disk (ENOSPC) or a file-size limit (EFBIG; SIGXFSZ is ignored): errno is the
  // write's, read right after the stream failed.
  auto write_failed = [](const fs::path& f) {
    const int e = errno;
    throw ScenarioError(f.string() + ": write failed" +
                        (e ? " (" + std::string(std::strerror(e)) + ")" : std::string()));
  };
  auto write_row = [&]() {
    // The commands in place, with IDA's rates at the output time (no re-solve per row); the
    // kinematics evaluated there also serve the constraint check.
    const Eigen::VectorXd& u_plant = sim.sample_plant_inputs();
    const auto [gpos, gvel] = sim.dae().constraint_violation_at_kinematics();
    max_pos_violation = std::max(max_pos_violation, gpos);
    max_vel_violation = std::max(max_vel_violation, gvel);
    evaluator.evaluate(sim.dae().data(), sim.y().data(), sim.yp().data(), outs.data());
    char tbuf[40];
    const auto r12 =
        std::to_chars(tbuf, tbuf + sizeof tbuf, sim.time(), std::chars_format::general, 12);
    double t = 0.0;
    std::from_chars(tbuf, r12.ptr, t);  // the time as written, also for summary.json
    row.clear();
    put_time(t);
    const std::size_t time_text = row.size();  // reused for states.csv
    for (std::size_t c = 0; c < signals.size(); ++c) {
      const int src = column_source[c];
      const double v = src >= 0           ? outs[static_cast<std::size_t>(src)]
                       : src > kStateBase ? u_plant[-src - 1]
                       : src == kNoState  ? 0.0
                                          : sim.y()[model.ny() + (kStateBase - src)];
      if (!std::isfinite(v)) non_finite("signal '" + signals[c] + "'", v, t);
      put_cached(ts_cache[c], v);
      stats[c].add(t, v + 0.0);
      metrics[c].add(t, v + 0.0);
    }
    if (ride) ride->row(sim.dae().data(), sim.y().data(), sim.yp().data(), t, u_plant);
    row += '\n';
    os.write(row.data(), static_cast<std::streamsize>(row.size()));
    if (!os) write_failed(result.timeseries);
    row.resize(time_text);
    for (int d = 0; d < model.nq(); ++d) {
      if (!std::isfinite(sim.y()[d]))
        non_finite("coordinate '" + model.dof_name(d) + "'", sim.y()[d], t);
      put_cached(st_cache[static_cast<std::size_t>(d)], sim.y()[d]);
    }
    for (Eigen::Index i = 0; i < u_plant.size(); ++i) {
      if (!std::isfinite(u_plant[i]))
        non_finite("input '" + model.inputs[static_cast<std::size_t>(i)].name + "'", u_plant[i], t);
      put_cached(st_cache[static_cast<std::size_t>(model.nq() + i)], u_plant[i]);
    }
    row += '\n';
    ss.write(row.data(), static_cast<std::streamsize>(row.size()));
    if (!ss) write_failed(result.states);
    ++result.rows;
  };

  // What an event does, once it fires: its actions, then IDA restarts there. An action that
  // moves another (or the same) trigger's signal across its threshold fires that one too, at
  // the same instant. Chattering protection: an event that fires kChatter times within
  // kChatterWindow s stops the run with an error.
  bool ended = false;
  constexpr int kChatter = 100;
  const double kChatterWindow = 1e-6 * std::max(1.0, sc.duration);
  auto describe = [&](const EventSpec& e) {
    std::string d;
    if (!e.signal.empty()) {
      const char* k = e.kind == EventSpec::Kind::Above   ? " above "
                      : e.kind == EventSpec::Kind::Below ? " below "
                                                         : " crosses ";
      d = e.signal + k + files::format_number(e.value);
      if (e.after > 0) d += " after " + files::format_number(e.after) + " s";
    } else {
      d = "after " + files::format_number(e.after) + " s";
    }
    std::vector<std::string> acts;
    if (!e.stop.empty()) acts.push_back("stop " + list_names(e.stop));
    for (const auto* part : {&e.start, &e.replace}) {
      std::vector<std::string> n;
      for (const auto& in : *part) n.push_back(in.name);
      if (!n.empty()) acts.push_back((part == &e.start ? "start " : "replace ") + list_names(n));
    }
    if (e.controller >= 0) acts.push_back(e.controller ? "controller on" : "controller off");
    if (e.end) acts.push_back("end");
    return d + ": " + list_names(acts);
  };
  auto condition = [&](const EventRun& ev) {
    if (ev.source == kNoState) return true;
    const double g = event_g(ev, sim.time(), sim.y().data(), sim.yp().data());
    return ev.spec->kind == EventSpec::Kind::Above   ? g > 0
           : ev.spec->kind == EventSpec::Kind::Below ? g < 0
                                                     : false;
  };
  auto fire_all = [&](std::vector<std::size_t> fire) {
    while (!fire.empty()) {
      std::sort(fire.begin(), fire.end());
      fire.erase(std::unique(fire.begin(), fire.end()), fire.end());
      const double t = sim.time();
      // Trigger values before the actions, to see which the actions move across.
      std::vector<double> before(events.size(), 0.0);
      for (std::size_t e = 0; e < events.size(); ++e)
        if (events[e].armed && events[e].active && events[e].source != kNoState)
          before[e] = event_g(events[e], t, sim.y().data(), sim.yp().data());
      for (std::size_t e : fire) {
        auto& ev = events[e];
        const EventSpec& spec = *ev.spec;
        auto& ft = ev.fire_times;
        ft.push_back(t);
        while (!ft.empty() && t - ft.front() > kChatterWindow) ft.erase(ft.begin());
        if (static_cast<int>(ft.size()) >= kChatter)
          throw ScenarioError(file + ":" + std::to_string(spec.line) + ": key 'when[" +
                              std::to_string(e) + "]': the event chatters: it fired " +
                              std::to_string(kChatter) + " times between t = " +
                              files::format_number(ft.front()) + " and " + files::format_number(t) +
                              " s (its actions cross a trigger's threshold back at once; give "
                              "the opposite triggers different thresholds, or drop repeat)");
        if (!spec.repeat) ev.active = false;
        for (const auto& in : ev.inputs) {
          auto rows = in.signal.rows();
          if (in.from_trigger)
            for (auto& r : rows) r.first += t;
          sim.set_input_signal(static_cast<std::size_t>(in.input),
                               rows.size() <= 1 ? core::PiecewiseLinear(in.signal.value(0.0))
                                                : core::PiecewiseLinear(std::move(rows)));
        }
        if (spec.controller >= 0 && switchable) switchable->on = spec.controller == 1;
        result.events.push_back({static_cast<int>(e), t, describe(spec)});
        if (spec.end) ended = true;
      }
      if (ended) return;
      sim.restart();
      std::vector<std::size_t> next;
      for (std::size_t e = 0; e < events.size(); ++e) {
        const auto& ev = events[e];
        if (!ev.armed || !ev.active || ev.source == kNoState) continue;
        if (std::find(fire.begin(), fire.end(), e) != fire.end()) continue;
        const double after = event_g(ev, t, sim.y().data(), sim.yp().data());
        const double tol = 1e-10 * (1 + std::fabs(ev.spec->value));
        const auto kind = ev.spec->kind;
        const bool up = before[e] <= 0 && after > tol, down = before[e] >= 0 && after < -tol;
        if ((kind == EventSpec::Kind::Above && up) || (kind == EventSpec::Kind::Below && down) ||
            (kind == EventSpec::Kind::Crosses && (up || down)))
          next.push_back(e);
      }
      fire = std::move(next);
    }
  };
  // Arms the events whose `after` has come; a time trigger fires, a signal trigger whose
  // condition (above, below) already holds fires.
  auto arm_due = [&](bool from_root) {
    std::vector<std::size_t> fire;
    for (std::size_t e = 0; e < events.size(); ++e) {
      auto& ev = events[e];
      if (ev.armed || !ev.active) continue;
      const bool due = from_root ? sim.roots_found()[2 * e + 1] != 0 : ev.spec->after <= 0;
      if (!due) continue;
      ev.armed = true;
      if (condition(ev)) fire.push_back(e);
    }
    return fire;
  };
  auto at_root = [&]() {
    std::vector<std::size_t> fire = arm_due(true);
    for (std::size_t e = 0; e < events.size(); ++e)
      if (sim.roots_found()[2 * e] != 0 && events[e].armed && events[e].active) fire.push_back(e);
    if (fire.empty())
      sim.restart();  // an armed trigger whose condition does not hold yet
    else
      fire_all(fire);
  };
  auto advance = [&](double t) {
    for (;;) {
      sim.advance_to(t);
      if (!sim.stopped_at_root()) return;
      at_root();
      if (ended) return;
    }
  };

  try {
    sim.initialize(0.0, y0, keep_q, keep_v);
    if (!events.empty()) fire_all(arm_due(false));
    write_row();
    const long n_out = static_cast<long>(std::floor(sc.duration / sc.output_dt + 1e-9));
    for (long k = 1; k <= n_out && !ended; ++k) {
      advance(std::min(static_cast<double>(k) * sc.output_dt, sc.duration));
      write_row();
    }
    if (!ended && sim.time() < sc.duration * (1 - 1e-12)) {
      advance(sc.duration);
      write_row();
    }
  } catch (const core::Error& e) {
    // Errors of the model during the run (e.g. a tyre's pressure input going negative) say
    // when; the solver's own failures already do.
    const std::string what = e.what();
    if (what.find("at t = ") != std::string::npos) throw SolverError(context + ": " + what);
    char when[48];
    std::snprintf(when, sizeof when, "at t = %.9g s: ", sim.time());
    throw SolverError(context + ": " + when + what);
  }
  if (!os) throw ScenarioError(result.timeseries.string() + ": write failed");
  if (!ss) throw ScenarioError(result.states.string() + ": write failed");

  result.stats = sim.stats();
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  nlohmann::ordered_json j;
  j["vsim_version"] = VSIM_VERSION;
  j["scenario"] = sc.name;
  j["scenario_file"] = file;
  j["model"] = model.name;
  j["model_file"] = sc.model.string();
  j["parameter_set"] = vehicle.active_set;
  j["label"] = sc.label;
  j["controller"] = loop ? nlohmann::ordered_json(loop->spec().name) : nlohmann::ordered_json();
  j["controller_file"] =
      loop ? nlohmann::ordered_json(sc.controller.string()) : nlohmann::ordered_json();
  nlohmann::ordered_json params;
  for (const auto& p : vehicle.parameters) params[p.name] = p.value;
  j["parameters"] = params;
  j["duration"] = sc.duration;
  result.end_time = sim.time();
  if (!sc.events.empty()) {
    nlohmann::ordered_json ev = nlohmann::ordered_json::array();
    for (const auto& r : result.events)
      ev.push_back({{"when", r.index},
                    {"line", sc.events[static_cast<std::size_t>(r.index)].line},
                    {"time", r.time},
                    {"event", r.what}});
    j["events"] = ev;
    j["end_time"] = result.end_time;
  }
  j["output_dt"] = sc.output_dt;
  j["rows"] = result.rows;
  nlohmann::ordered_json sig;
  for (std::size_t c = 0; c < signals.size(); ++c) {
    const auto& st = stats[c];
    nlohmann::ordered_json e;
    const int src = column_source[c];
    e["unit"] = src >= 0           ? model.outputs[output_sel[src]].unit
                : src > kStateBase ? model.inputs[-src - 1].unit
                                   : std::string();
    e["min"] = st.min;
    e["t_min"] = st.t_min;
    e["max"] = st.max;
    e["t_max"] = st.t_max;
    e["peak_abs"] = std::max(std::fabs(st.min), std::fabs(st.max));
    e["final"] = st.final;
    const auto& mt = metrics[c];
    e["rms"] = mt.rms();
    if (mt.weighted()) {
      e["rms_wk"] = mt.rms_weighted();
      e["weighting"] = mt.weighting() == Weighting::Wk ? "Wk" : "We";
      e["vdv"] = mt.vdv();
    }
    sig[signals[c]] = e;
    result.signals.push_back({signals[c], e["unit"], st.min, st.t_min, st.max, st.t_max, st.final,
                              mt.rms(), mt.weighted(), mt.rms_weighted(), mt.vdv()});
  }
  j["metrics"] = {{"from", sc.metrics.from},
                  {"rms", "over the output rows at or after from"},
                  {"rms_wk", "ISO 2631-1 Wk (m/s^2) or We (rad/s^2) weighted RMS"},
                  {"vdv", "ISO 2631-1 vibration dose value, m/s^1.75 (rad/s^1.75)"}};
  if (ride) {
    j["road"] = ride->description;
    j["ride"] = ride->block->json();
  }
  j["signals"] = sig;
  const auto& s = result.stats;
  const char* linear_solver =
      sc.solver.linear_solver == core::LinearSolver::Structured   ? "structured"
      : sc.solver.linear_solver == core::LinearSolver::EigenDense ? "eigen"
                                                                  : "sundials";
  j["solver"] = {
      {"integrator", "SUNDIALS IDA (BDF), direct linear solver"},
      {"formulation", !model.constrained() ? "ODE (no constraints)"
                      : sim.minimal()      ? "minimal coordinates"
                                           : "GGL stabilised index 2"},
      {"linear_solver", linear_solver},
      {"jacobian", sc.solver.analytic_jacobian ? "analytic" : "finite_difference"},
      {"newton_matrix", !sc.solver.analytic_jacobian ? "ida_difference_quotients"
                        : sc.solver.newton_matrix == core::NewtonMatrix::Difference ? "difference"
                                                                                    : "analytic"},
      {"rtol", sc.solver.rtol},
      {"newton_convergence", sc.solver.newton_convergence},
      {"atol", sc.solver.atol},
      {"max_step", solver.max_step},
      {"steps", s.steps},
      {"residual_evals", s.residual_evals},
      {"jacobian_evals", s.jacobian_evals},
      {"nonlinear_iterations", s.nonlinear_iterations},
      {"nonlinear_convergence_failures", s.nonlinear_failures},
      {"error_test_failures", s.error_test_failures},
      {"breakpoint_restarts", s.reinitialisations}};
  // Sampled at the output rows (m and m/s); zero for models without constraints.
  j["max_position_constraint_violation"] = max_pos_violation;
  j["max_velocity_constraint_violation"] = max_vel_violation;
  j["wall_time_s"] = result.wall_time;
  j["real_time_factor"] = result.wall_time > 0 ? sc.duration / result.wall_time : 0.0;
  j["status"] = "ok";

  AtomicFile summary(result.summary);
  // Names and labels come from the user's files: invalid UTF-8 is replaced, not an exception.
  summary.stream() << j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace)
                   << "\n";
  csv.commit();
  states_csv.commit();
  summary.commit();
  dir_guard.keep = true;
  return result;
}

}  // namespace vsim::scenarios
