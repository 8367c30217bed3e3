#include "vsim/scenarios/road_input.hpp"

#include <algorithm>
#include <cmath>

#include "vsim/core/algorithms.hpp"
#include "vsim/core/data.hpp"
#include "vsim/core/element.hpp"
#include "vsim/core/elements.hpp"
#include "vsim/tyres/elements.hpp"

namespace vsim::scenarios {

std::vector<RoadWheel> road_wheels(const core::Model& model, const std::vector<WheelSpec>& declared,
                                   const std::string& file, const std::string& where) {
  // Rigid wheels (vsim:tyre type="rigid", kt = infinity) keep their centres at a fixed height
  // above a flat ground: a position constraint NAME.height to a ground point NAME.ground, which
  // no road height enters (a road would make it a constraint on the road under the moving
  // contact point, which the engine does not have). Their road inputs, if declared, are unused.
  std::string rigid;
  for (const auto& pc : model.position_constraints) {
    if (pc.point1 < 0 || !pc.name.ends_with(".height")) continue;
    const auto& ground = model.points[static_cast<std::size_t>(pc.point1)];
    if (ground.body == -1 && ground.name == pc.name.substr(0, pc.name.size() - 7) + ".ground")
      rigid += (rigid.empty() ? "" : ", ") + pc.name;
  }
  if (!rigid.empty())
    throw ScenarioError(where + ": model '" + model.name +
                        "' cannot take a road: its wheels are rigid (vsim:tyre type=\"rigid\", "
                        "kt = infinity), held at a fixed height above a flat road by the "
                        "constraints " +
                        rigid +
                        ", so no road height reaches them; a road needs tyres with a vertical "
                        "stiffness (e.g. trailing_arm.urdf, the same car with kt)");
  std::vector<RoadWheel> wheels;
  for (const auto& e : model.elements) {
    int input = -1, point = -1;
    core::Vec3 p;
    if (const auto* s = dynamic_cast<const core::PointSpring*>(e.get())) {
      input = s->params().road_input;
      point = s->params().point;
      if (point >= 0) p = core::nominal_point_position(model, point);
    } else if (const auto* v = dynamic_cast<const tyres::VerticalContact*>(e.get())) {
      const auto& c = v->params().contact;
      input = c.road_input;
      point = c.centre_point;
      if (point >= 0) p = core::nominal_point_position(model, point) - c.radius * c.up;
    } else if (const auto* m = dynamic_cast<const tyres::SlipRelaxationTyre*>(e.get())) {
      const auto& c = m->params().contact;
      input = c.road_input;
      point = c.centre_point;
      if (point >= 0) p = core::nominal_point_position(model, point) - c.radius * c.up;
    }
    if (input < 0 || point < 0) continue;
    if (std::any_of(wheels.begin(), wheels.end(),
                    [&](const RoadWheel& w) { return w.input_index == input; }))
      continue;  // one wheel per road input (the first element that takes it)
    RoadWheel w;
    w.input = model.inputs[static_cast<std::size_t>(input)].name;
    w.input_index = input;
    w.x = p.x();
    w.y = p.y();
    w.point = point;
    w.element = e->name();
    wheels.push_back(w);
  }
  for (const auto& d : declared) {
    const int i = model.find_input(d.input);
    if (i < 0) {
      std::string names;
      for (const auto& in : model.inputs) names += (names.empty() ? "" : ", ") + in.name;
      throw ScenarioError(file + ":" + std::to_string(d.line) + ": key 'road.wheels." + d.input +
                          "': model '" + model.name + "' has no input '" + d.input +
                          "'; its inputs are: " + names);
    }
    auto it = std::find_if(wheels.begin(), wheels.end(),
                           [&](const RoadWheel& w) { return w.input_index == i; });
    if (it == wheels.end()) {
      wheels.push_back({});
      it = wheels.end() - 1;
      it->input = d.input;
      it->input_index = i;
    }
    it->x = d.x;
    it->y = d.y;
    it->point = -1;
  }
  if (wheels.empty())
    throw ScenarioError(where + ": model '" + model.name +
                        "' has no road inputs (no tyre or spring takes a road height); declare "
                        "them as wheels: {INPUT: {x: X, y: Y}, ...}");
  std::sort(wheels.begin(), wheels.end(),
            [](const RoadWheel& a, const RoadWheel& b) { return a.input_index < b.input_index; });
  for (auto& w : wheels) w.right = w.y < 0;
  return wheels;
}

int forward_coordinate(const core::Model& model, const std::vector<RoadWheel>& wheels) {
  core::Data data(model);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(model.nv());
  core::forward_kinematics(model, data, z, z);
  core::update_motion_subspaces(model, data);
  for (int d = 0; d < model.nv(); ++d) {
    const int b = model.dof_body(d);
    if (model.bodies[static_cast<std::size_t>(b)].joint != core::JointType::Prismatic) continue;
    const core::Vec6& S = data.S_world[static_cast<std::size_t>(d)];
    if (S.head<3>().norm() > 1e-12 || std::fabs(S[3] - 1.0) > 1e-9 || S.tail<2>().norm() > 1e-9)
      continue;  // not a translation along world x
    bool carries_all = true;
    for (const auto& w : wheels) {
      if (w.point < 0) {
        carries_all = false;
        break;
      }
      const int wb = model.points[static_cast<std::size_t>(w.point)].body;
      const auto& sup = wb >= 0 ? model.support(wb) : std::vector<int>{};
      if (std::find(sup.begin(), sup.end(), d) == sup.end()) carries_all = false;
    }
    if (carries_all) return d;
  }
  return -1;
}

double front_x(const std::vector<RoadWheel>& wheels) {
  double x = -1e300;
  for (const auto& w : wheels) x = std::max(x, w.x);
  return x;
}

RoadFeedback::RoadFeedback(std::vector<RoadWheel> wheels, const RoadProfile& profile,
                           const core::PiecewiseLinear* speed, std::vector<int> contact_outputs,
                           core::Feedback* inner)
    : wheels_(std::move(wheels)),
      profile_(profile),
      contact_outputs_(std::move(contact_outputs)),
      inner_(inner) {
  x_front_ = front_x(wheels_);
  if (speed) {
    has_speed_ = true;
    speed_rows_ = speed->rows();
    if (speed_rows_.empty()) speed_rows_ = {{0.0, 0.0}};
    // Distance at each row: trapezoids of the piecewise-linear speed from t = 0 (the speed
    // before the first row is the first row's value).
    distance_at_rows_.resize(speed_rows_.size());
    double s = speed_rows_[0].second * speed_rows_[0].first;
    distance_at_rows_[0] = s;
    for (std::size_t k = 1; k < speed_rows_.size(); ++k) {
      const auto& [t0, v0] = speed_rows_[k - 1];
      const auto& [t1, v1] = speed_rows_[k];
      s += 0.5 * (v0 + v1) * (t1 - t0);
      distance_at_rows_[k] = s;
    }
  }
  if (inner_) {
    measured_ = inner_->measured_outputs();
    commanded_ = inner_->commanded_inputs();
  }
  n_inner_m_ = static_cast<int>(measured_.size());
  n_inner_u_ = static_cast<int>(commanded_.size());
  for (int o : contact_outputs_) measured_.push_back(o);
  for (const auto& w : wheels_) commanded_.push_back(w.input_index);
}

std::vector<std::string> RoadFeedback::state_names() const {
  return inner_ ? inner_->state_names() : std::vector<std::string>{};
}

double RoadFeedback::distance(double t) const {
  if (!has_speed_) return 0.0;
  const auto& r = speed_rows_;
  if (t <= r[0].first) return r[0].second * t;
  auto it =
      std::upper_bound(r.begin(), r.end(), t,
                       [](double x, const std::pair<double, double>& p) { return x < p.first; });
  const std::size_t k = static_cast<std::size_t>(it - r.begin()) - 1;
  const double t0 = r[k].first, v0 = r[k].second;
  double slope = 0.0;
  if (k + 1 < r.size()) slope = (r[k + 1].second - v0) / (r[k + 1].first - t0);
  const double dt = t - t0;
  return distance_at_rows_[k] + v0 * dt + 0.5 * slope * dt * dt;
}

double RoadFeedback::height(std::size_t i, double t, double dx) const {
  const auto& w = wheels_[i];
  const double s = (has_speed_ ? distance(t) : dx) + w.x - x_front_;
  return profile_.height(s, w.right);
}

void RoadFeedback::evaluate(double t, const double* x, const double* m, double* xdot,
                            double* u) const {
  if (inner_) inner_->evaluate(t, x, m, xdot, u);
  if (!u) return;
  for (std::size_t i = 0; i < wheels_.size(); ++i)
    u[n_inner_u_ + static_cast<int>(i)] =
        height(i, t, contact_outputs_.empty() ? 0.0 : m[n_inner_m_ + static_cast<int>(i)]);
}

void RoadFeedback::jacobians(double t, const double* x, const double* m, Eigen::MatrixXd& A,
                             Eigen::MatrixXd& B, Eigen::MatrixXd& C, Eigen::MatrixXd& D) const {
  const int nc = num_states(), nm = static_cast<int>(measured_.size()),
            nu = static_cast<int>(commanded_.size());
  A = Eigen::MatrixXd::Zero(nc, nc);
  B = Eigen::MatrixXd::Zero(nc, nm);
  C = Eigen::MatrixXd::Zero(nu, nc);
  D = Eigen::MatrixXd::Zero(nu, nm);
  if (inner_) {
    Eigen::MatrixXd a, b, c, d;
    inner_->jacobians(t, x, m, a, b, c, d);
    A = a;
    if (n_inner_m_ > 0) B.leftCols(n_inner_m_) = b;
    if (n_inner_u_ > 0) {
      C.topRows(n_inner_u_) = c;
      if (n_inner_m_ > 0) D.topLeftCorner(n_inner_u_, n_inner_m_) = d;
    }
  }
  if (!contact_outputs_.empty())
    for (std::size_t i = 0; i < wheels_.size(); ++i) {
      const double s = m[n_inner_m_ + static_cast<int>(i)] + wheels_[i].x - x_front_;
      D(n_inner_u_ + static_cast<int>(i), n_inner_m_ + static_cast<int>(i)) =
          profile_.slope(s, wheels_[i].right);
    }
}

bool RoadFeedback::linear_time_invariant() const {
  // The road part's matrices are zero when it is sampled in time (its values depend on t only).
  return contact_outputs_.empty() && (!inner_ || inner_->linear_time_invariant());
}

void RoadFeedback::initial_states(double t0, const double* m0, double* x0) const {
  if (inner_) inner_->initial_states(t0, m0, x0);
}

}  // namespace vsim::scenarios
