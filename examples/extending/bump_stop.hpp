// The worked example of docs/extending.md: a new force element, a bump stop, from the law to
// the model file. The doc quotes the parts between "doc: begin" and "doc: end" (the test
// tests/examples/test_extending.cpp keeps them equal). An element that ships with vsim goes
// into core/ (or tyres/) and its reader into vehicles/src/ with a row in element_table.cpp;
// this one stays outside the tree and registers its reader through LoadOptions::elements.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "vsim/core/algorithms.hpp"
#include "vsim/core/element.hpp"
#include "vsim/vehicles/build_context.hpp"

namespace bump_stop {

// doc: begin element
/// A bump stop between two points: a one-sided spring that engages when the distance x of the
/// points falls below the clearance x_c, and pushes them apart,
///   f = k (x_c - x)  while x < x_c,   f = 0 otherwise,
/// with the potential energy U = k (x_c - x)^2 / 2 while engaged (0 otherwise).
/// Preconditions: k >= 0, x_c > 0, two different points.
class BumpStop final : public vsim::core::ForceElement {
 public:
  struct Params {
    int point1 = -1, point2 = -1;
    double stiffness = 0.0;  ///< k (N/m)
    double clearance = 0.0;  ///< x_c (m)
  };
  BumpStop(std::string name, Params p) : ForceElement(std::move(name)), p_(p) {}

  std::string_view type() const override { return "bump_stop"; }
  /// force (N, positive pushes apart), length (m, x).
  std::vector<std::string> quantity_names() const override { return {"force", "length"}; }

  void finalize(const vsim::core::Model& model) override {
    const int n = static_cast<int>(model.points.size());
    if (p_.point1 < 0 || p_.point1 >= n || p_.point2 < 0 || p_.point2 >= n ||
        p_.point1 == p_.point2)
      throw vsim::core::Error("bump stop '" + name() + "' needs two different points");
    if (!(p_.stiffness >= 0) || !(p_.clearance > 0))
      throw vsim::core::Error("bump stop '" + name() + "' needs stiffness >= 0 and clearance > 0");
  }

  void evaluate(const vsim::core::Model& model, vsim::core::Data& data, const double*,
                const Eigen::VectorXd&, double*, double* values) const override {
    const Geometry g = geometry(model, data);
    const double f = force(g.length);
    vsim::core::add_to_body(data, g.body2, vsim::core::point_force(g.r2, f * g.n));
    vsim::core::add_to_body(data, g.body1, vsim::core::point_force(g.r1, -f * g.n));
    values[0] = f;
    values[1] = g.length;
  }

  // The generalised force is Q = G^T n f with G = J2 - J1 (the points' Jacobians). While
  // engaged, -dQ/dq = G^T (k n n^T - f/x (I - n n^T)) G (as core::Strut, whose df/dx is -k
  // too); the term f dG/dq is dropped (IDA needs only an approximate Newton matrix).
  void add_jacobian(const vsim::core::Model& model, const vsim::core::Data& data, const double*,
                    const Eigen::VectorXd&, vsim::core::JacobianView& jac) const override {
    const Geometry g = geometry(model, data);
    if (g.length >= p_.clearance) return;
    auto& J1 = jac.scratch.J1;
    auto& G = jac.scratch.J2;
    vsim::core::point_jacobian(model, data, g.body1, g.r1, J1);
    vsim::core::point_jacobian(model, data, g.body2, g.r2, G);
    G -= J1;
    auto& gn = jac.scratch.r1;  // n^T G
    auto& TG = jac.scratch.J3;
    gn.noalias() = g.n.transpose() * G;
    const vsim::core::Mat3 T =
        (force(g.length) / g.length) * (vsim::core::Mat3::Identity() - g.n * g.n.transpose());
    TG.noalias() = T * G;
    auto Jqq = jac.J.block(jac.nv, 0, jac.nv, jac.nv);  // dynamics rows, q columns
    Jqq.noalias() += p_.stiffness * gn.transpose() * gn;
    Jqq.noalias() -= G.transpose() * TG;
  }

  double potential_energy(const vsim::core::Model& model, const vsim::core::Data& data,
                          const double*) const override {
    const double c = p_.clearance - geometry(model, data).length;
    return c > 0 ? 0.5 * p_.stiffness * c * c : 0.0;
  }

  double force(double length) const {
    return length < p_.clearance ? p_.stiffness * (p_.clearance - length) : 0.0;
  }

 private:
  struct Geometry {
    int body1, body2;
    vsim::core::Vec3 r1, r2, n;  ///< world positions; n = unit(r2 - r1)
    double length;
  };
  Geometry geometry(const vsim::core::Model& model, const vsim::core::Data& data) const {
    const auto& P1 = model.points[static_cast<std::size_t>(p_.point1)];
    const auto& P2 = model.points[static_cast<std::size_t>(p_.point2)];
    Geometry g{P1.body,
               P2.body,
               vsim::core::body_point_position(data, P1.body, P1.position),
               vsim::core::body_point_position(data, P2.body, P2.position),
               vsim::core::Vec3::UnitZ(),
               0.0};
    g.length = (g.r2 - g.r1).norm();
    if (g.length > 0) g.n = (g.r2 - g.r1) / g.length;
    return g;
  }
  Params p_;
};
// doc: end element

// doc: begin reader
/// <vsim:bump_stop name="..." point1="..." point2="..." stiffness="N/m" clearance="m"/>
inline void read_bump_stop(vsim::vehicles::BuildContext& ctx, const tinyxml2::XMLElement* e) {
  const vsim::vehicles::Reader r = ctx.reader(e);
  r.allow({"name", "point1", "point2", "stiffness", "clearance"});
  BumpStop::Params p;
  const std::string name = ctx.element_name(r);
  p.point1 = ctx.point_ref(r, "point1");
  p.point2 = ctx.point_ref(r, "point2");
  if (p.point1 == p.point2) r.fail_attr("point2", "a point different from point1");
  p.stiffness = r.nonnegative("stiffness");
  p.clearance = r.positive("clearance");
  ctx.add_element(r, std::make_unique<BumpStop>(name, p));
}

/// The element table's row for vsim:bump_stop, read in the element pass.
inline vsim::vehicles::ElementKind element_kind() {
  return {"bump_stop", read_bump_stop};
}
// doc: end reader

}  // namespace bump_stop
