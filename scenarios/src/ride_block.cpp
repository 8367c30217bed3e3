#include "ride_block.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vsim/core/element.hpp"
#include "vsim/core/elements.hpp"
#include "vsim/tyres/elements.hpp"

namespace vsim::scenarios {
namespace {

// Number of joints between bodies a and b in the tree (-1 is ground).
int tree_distance(const core::Model& m, int a, int b) {
  std::vector<int> pa;
  for (int x = a; x >= 0; x = m.bodies[static_cast<std::size_t>(x)].parent) pa.push_back(x);
  pa.push_back(-1);
  int db = 0;
  for (int x = b;; x = m.bodies[static_cast<std::size_t>(x)].parent, ++db) {
    const auto it = std::find(pa.begin(), pa.end(), x);
    if (it != pa.end()) return db + static_cast<int>(it - pa.begin());
    if (x < 0) break;
  }
  return std::numeric_limits<int>::max();
}

int add_output(core::Model& model, const std::string& name, int element, int quantity,
               const std::string& unit) {
  core::Output o;
  o.name = name;
  o.unit = unit;
  o.kind = core::OutputKind::ElementQuantity;
  o.index = element;
  o.quantity = quantity;
  model.outputs.push_back(o);
  return static_cast<int>(model.outputs.size()) - 1;
}

}  // namespace

std::pair<int, int> tyre_force_quantity(const core::Model& model, const RoadWheel& w) {
  const int e = w.element.empty() ? -1 : model.find_element(w.element);
  if (e < 0) return {-1, -1};
  const auto* el = model.elements[static_cast<std::size_t>(e)].get();
  if (dynamic_cast<const core::PointSpring*>(el)) return {e, 0};          // force
  if (dynamic_cast<const tyres::VerticalContact*>(el)) return {e, 0};     // Fz
  if (dynamic_cast<const tyres::SlipRelaxationTyre*>(el)) return {e, 1};  // Fz
  return {-1, -1};
}

RideBlock::RideBlock(core::Model& model, const std::vector<RoadWheel>& wheels,
                     std::vector<double> static_loads, bool model_has_gravity,
                     const std::vector<int>& commanded, double from)
    : gravity_(model_has_gravity), from_(from) {
  std::vector<bool> strut_used(model.elements.size(), false);
  for (std::size_t i = 0; i < wheels.size(); ++i) {
    const auto& w = wheels[i];
    Corner c;
    c.input = w.input;
    c.element = w.element;
    c.static_load = i < static_loads.size() ? static_loads[i] : 0.0;
    const auto [e, q] = tyre_force_quantity(model, w);
    if (e >= 0) c.force_output = add_output(model, "ride:load:" + w.input, e, q, "N");
    // The suspension of this corner: the strut nearest the wheel in the tree.
    if (w.point >= 0) {
      const int wb = model.points[static_cast<std::size_t>(w.point)].body;
      int best = -1, best_d = std::numeric_limits<int>::max();
      for (std::size_t k = 0; k < model.elements.size(); ++k) {
        const auto* s = dynamic_cast<const core::Strut*>(model.elements[k].get());
        if (!s || strut_used[k]) continue;
        for (int p : {s->params().point1, s->params().point2}) {
          const int b = model.points[static_cast<std::size_t>(p)].body;
          if (b < 0) continue;
          const int d = tree_distance(model, wb, b);
          if (d < best_d) best_d = d, best = static_cast<int>(k);
        }
      }
      if (best >= 0) {
        strut_used[static_cast<std::size_t>(best)] = true;
        const auto* s =
            static_cast<const core::Strut*>(model.elements[static_cast<std::size_t>(best)].get());
        c.strut = s->name();
        c.deflection_output = add_output(model, "ride:deflection:" + w.input, best, 1, "m");
        const int a = s->params().actuator_input;
        if (a >= 0 && std::find(commanded.begin(), commanded.end(), a) != commanded.end()) {
          c.actuator_input = a;
          c.actuator = model.inputs[static_cast<std::size_t>(a)].name;
        }
      }
    }
    corners_.push_back(c);
  }
  for (const auto& c : corners_) {
    if (c.force_output >= 0) outputs_.push_back(c.force_output);
    if (c.deflection_output >= 0) outputs_.push_back(c.deflection_output);
  }
}

void RideBlock::add(double t, const double* values, const Eigen::VectorXd& u_plant) {
  if (t < from_ - 1e-12 * std::max(1.0, from_)) return;
  ++n_;
  std::size_t k = 0;
  for (auto& c : corners_) {
    if (c.force_output >= 0) {
      const double f = values[k++];
      // The dynamic load: the force less the static load (gravity models carry it in f).
      const double dyn = gravity_ ? f - c.static_load : f;
      c.sum_dyn2 += dyn * dyn;
      if (c.static_load + dyn <= 0.0) ++c.off;
    }
    if (c.deflection_output >= 0) {
      const double d = values[k++];
      c.sum_d2 += d * d;
      c.max_d = std::max(c.max_d, std::fabs(d));
    }
    if (c.actuator_input >= 0) {
      const double u = u_plant[c.actuator_input];
      c.sum_u2 += u * u;
    }
  }
}

nlohmann::ordered_json RideBlock::json() const {
  nlohmann::ordered_json j;
  j["from"] = from_;
  nlohmann::ordered_json corners;
  const double n = std::max<double>(1.0, static_cast<double>(n_));
  for (const auto& c : corners_) {
    nlohmann::ordered_json e;
    if (c.force_output >= 0) {
      e["tyre"] = c.element;
      e["static_load"] = c.static_load;
      e["dynamic_load_rms"] = std::sqrt(c.sum_dyn2 / n);
      e["dynamic_load_ratio"] =
          c.static_load > 0 ? nlohmann::ordered_json(std::sqrt(c.sum_dyn2 / n) / c.static_load)
                            : nlohmann::ordered_json();
      e["lift_off_fraction"] = static_cast<double>(c.off) / n;
    }
    if (c.deflection_output >= 0) {
      e["strut"] = c.strut;
      e["deflection_rms"] = std::sqrt(c.sum_d2 / n);
      e["deflection_max"] = c.max_d;
    }
    if (c.actuator_input >= 0) {
      e["actuator"] = c.actuator;
      e["actuator_rms"] = std::sqrt(c.sum_u2 / n);
    }
    corners[c.input] = e;
  }
  j["corners"] = corners;
  return j;
}

}  // namespace vsim::scenarios

#include "vsim/core/algorithms.hpp"
#include "vsim/core/data.hpp"
#include "vsim/core/equilibrium.hpp"

namespace vsim::scenarios {

void RideRun::row(const core::Data& data, const double* y, const double* yp, double t,
                  const Eigen::VectorXd& u_plant) {
  if (!block) return;
  evaluator->evaluate(data, y, yp, values.data());
  block->add(t, values.data(), u_plant);
}

namespace {

std::vector<double> static_tyre_loads(const Scenario& sc, const vehicles::LoadOptions& lo,
                                      const std::vector<RoadWheel>& wheels, bool& gravity) {
  std::vector<double> loads(wheels.size(), std::numeric_limits<double>::quiet_NaN());
  vehicles::Vehicle v = vehicles::load_vehicle(sc.model, lo);
  core::Model& m = *v.model;
  gravity = m.gravity.norm() > 0;
  if (!gravity) m.gravity = core::Vec3(0, 0, -9.81);
  try {
    const Eigen::VectorXd u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size()));
    const core::OperatingPoint op = core::static_equilibrium(m, core::nominal_point(m, u));
    core::Data data(m);
    const int nv = m.nv();
    core::forward_kinematics(m, data, op.y.head(nv), op.y.segment(nv, nv));
    data.u = op.u;
    for (std::size_t i = 0; i < wheels.size(); ++i) {
      const auto [e, q] = tyre_force_quantity(m, wheels[i]);
      if (e < 0) continue;
      const auto& el = *m.elements[static_cast<std::size_t>(e)];
      std::vector<double> xdot(static_cast<std::size_t>(std::max(1, el.num_states()))),
          vals(el.quantity_names().size());
      el.evaluate(m, data, op.y.data() + 2 * nv + m.state_offset(e), op.u, xdot.data(),
                  vals.data());
      loads[i] = vals[static_cast<std::size_t>(q)];
    }
  } catch (const core::Error&) {
    // No static equilibrium: the loads stay unknown (null ratios in the ride block).
  }
  return loads;
}

}  // namespace

std::unique_ptr<RideRun> prepare_ride(const Scenario& sc, vehicles::Vehicle& vehicle,
                                      const vehicles::LoadOptions& lo, core::Feedback* loop,
                                      const std::vector<int>& commanded) {
  const std::string file = sc.file.string();
  const std::string where = file + ":" + std::to_string(sc.road.line) + ": key 'road'";
  core::Model& model = *vehicle.model;
  auto r = std::make_unique<RideRun>();
  r->wheels = road_wheels(model, sc.road.wheels, file, where);
  r->forward = forward_coordinate(model, r->wheels);
  if (r->forward >= 0 && sc.road.speed_given)
    throw ScenarioError(file + ":" + std::to_string(sc.road.speed_line) +
                        ": key 'road.speed': model '" + model.name +
                        "' has a forward coordinate '" + model.dof_name(r->forward) +
                        "': the road is sampled under each tyre's actual contact point, so the "
                        "speed comes from the run (drive torques, initial velocity); remove "
                        "road.speed");
  if (r->forward < 0 && !sc.road.speed_given)
    throw ScenarioError(where + ": expected a 'speed' (m/s, or {table: [[t, v], ...]}): model '" +
                        model.name + "' has no forward coordinate");
  for (int i : commanded)
    for (const auto& w : r->wheels)
      if (w.input_index == i)
        throw ScenarioError(where + ": the road input '" + w.input +
                            "' is commanded by the controller");
  // The profile: ISO roads generated now that the run's length is known.
  r->profile = sc.road.profile;
  const double span =
      front_x(r->wheels) -
      std::min_element(r->wheels.begin(), r->wheels.end(),
                       [](const RoadWheel& a, const RoadWheel& b) { return a.x < b.x; })
          ->x;
  double travelled = 1000.0;
  if (r->forward < 0) {
    RoadFeedback probe(r->wheels, r->profile, &sc.road.speed, {}, nullptr);
    travelled = probe.distance(sc.duration);
  }
  nlohmann::ordered_json iso = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < r->profile.iso.size(); ++k) {
    Iso8608& road = r->profile.iso[k];
    if (road.length == 0) road.length = std::max(travelled + span + 10.0, 2.0 / road.n_min);
    try {
      r->profile.iso_tracks.push_back(generate_iso8608(road));
    } catch (const std::invalid_argument& e) {
      throw ScenarioError(file + ":" + std::to_string(sc.road.iso_lines[k]) +
                          ": key 'road.iso8608': " + e.what());
    }
    iso.push_back({{"class", std::string(1, road.road_class)},
                   {"gd_n0", road.gd0},
                   {"n0", kIso8608N0},
                   {"waviness", road.waviness},
                   {"n_min", road.n_min},
                   {"n_max", road.n_max},
                   {"seed", road.seed},
                   {"length", road.length},
                   {"rms", iso8608_rms(road)},
                   {"tracks", "independent left and right (sum of sinusoids, random phases)"}});
  }
  auto& d = r->description;
  if (r->forward >= 0)
    d["sampled"] =
        "under each contact point (forward coordinate " + model.dof_name(r->forward) + ")";
  else if (sc.road.speed.rows().size() == 1)
    d["speed"] = sc.road.speed.rows()[0].second;
  else {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const auto& [t, v] : sc.road.speed.rows()) rows.push_back({t, v});
    d["speed"] = {{"table", rows}};
  }
  if (!iso.empty()) d["iso8608"] = iso;
  if (!r->profile.tables.empty()) d["file"] = true;
  d["events"] = r->profile.events.size();
  nlohmann::ordered_json wheels;
  for (const auto& w : r->wheels)
    wheels[w.input] = {{"x", w.x},
                       {"y", w.y},
                       {"track", w.right ? "right" : "left"},
                       {"distance_behind_front", front_x(r->wheels) - w.x}};
  d["wheels"] = wheels;

  // Contact-point x outputs for forward models.
  std::vector<int> contact;
  if (r->forward >= 0)
    for (const auto& w : r->wheels) {
      core::Output o;
      o.name = "road:contact_x:" + w.input;
      o.unit = "m";
      o.kind = core::OutputKind::PointPosition;
      o.index = w.point;
      o.direction = core::Vec3::UnitX();
      model.outputs.push_back(o);
      contact.push_back(static_cast<int>(model.outputs.size()) - 1);
    }
  double shortest = std::numeric_limits<double>::infinity();
  for (const auto& e : r->profile.events)
    shortest = std::min(shortest, e.kind == RoadEvent::Kind::Sine ? e.wavelength : e.length);
  for (const auto& t : r->profile.tables)
    for (std::size_t k = 1; k < t.s.size(); ++k) shortest = std::min(shortest, t.s[k] - t.s[k - 1]);
  for (const auto& i : r->profile.iso) shortest = std::min(shortest, 1.0 / i.n_max);
  if (r->forward >= 0) {
    r->max_step = sc.output_dt;
  } else {
    double v_max = 0.0;
    for (const auto& row : sc.road.speed.rows()) v_max = std::max(v_max, row.second);
    if (v_max > 0 && std::isfinite(shortest)) r->max_step = shortest / (8 * v_max);
  }
  bool gravity = false;
  std::vector<double> loads = static_tyre_loads(sc, lo, r->wheels, gravity);
  r->block =
      std::make_unique<RideBlock>(model, r->wheels, loads, gravity, commanded, sc.metrics.from);
  r->evaluator = std::make_unique<core::OutputEvaluator>(model, r->block->outputs());
  r->values.resize(r->block->outputs().size());
  r->feedback = std::make_unique<RoadFeedback>(
      r->wheels, r->profile, r->forward >= 0 ? nullptr : &sc.road.speed, contact, loop);
  return r;
}

}  // namespace vsim::scenarios
