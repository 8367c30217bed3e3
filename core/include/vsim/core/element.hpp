// Force elements: everything that applies forces to bodies (struts, springs, loads, tyres).
// An element may own continuous states x_e with explicit rates x_e' = f_e(q, v, x_e, u); the
// DAE residual for them is x_e' - f_e.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "vsim/core/data.hpp"
#include "vsim/core/model.hpp"

namespace vsim::core {

/// Where an element writes its Jacobian contributions. The DAE residual rows are
/// [q' - v (nv rows); ID(q, v, v') - Q (nv rows); x' - f(x) (nx rows)], the columns
/// [q, v, x]. Elements add -dQ/d(q, v, x) to the dynamics rows and -df/d(q, v, x) to their
/// own state rows; the framework adds the mass matrix and the cj-terms.
/// Work matrices for add_jacobian, sized nv once by the DAE, so that the Newton matrix is
/// assembled without heap allocation: point Jacobians (3 x nv) and rows (1 x nv).
struct JacobianScratch {
  explicit JacobianScratch(int nv = 0)
      : J1(3, nv), J2(3, nv), J3(3, nv), r1(nv), r2(nv), r3(nv), r4(nv) {}
  Eigen::Matrix<double, 3, Eigen::Dynamic> J1, J2, J3;
  Eigen::RowVectorXd r1, r2, r3, r4;
};

struct JacobianView {
  Eigen::Ref<Eigen::MatrixXd> J;
  int nv;
  int x_offset;  ///< column/row of this element's first state in the DAE (2 nv + state_offset)
  JacobianScratch& scratch;  ///< shared by all elements of one assembly; contents undefined
};

/// World spatial force (moment about the world origin; force) of a force F applied at the
/// world point p: what an element adds to Data::f_ext.
inline Vec6 point_force(const Vec3& p, const Vec3& F) {
  Vec6 f;
  f.head<3>() = p.cross(F);
  f.tail<3>() = F;
  return f;
}

/// Adds the world spatial force f to body `body`'s external force; nothing for ground (-1).
inline void add_to_body(Data& data, int body, const Vec6& f) {
  if (body >= 0) data.f_ext[static_cast<std::size_t>(body)] += f;
}

class ForceElement {
 public:
  explicit ForceElement(std::string name) : name_(std::move(name)) {}
  virtual ~ForceElement() = default;

  const std::string& name() const { return name_; }
  virtual std::string_view type() const = 0;

  virtual int num_states() const { return 0; }
  virtual std::vector<std::string> state_names() const { return {}; }
  /// Quantities this element can report as outputs, in the order evaluate() writes them.
  virtual std::vector<std::string> quantity_names() const { return {}; }

  /// States at rest for constant inputs u (the initial state of a run); default zero.
  virtual void rest_states(const Eigen::VectorXd& /*u*/, double* x) const {
    for (int i = 0; i < num_states(); ++i) x[i] = 0.0;
  }

  /// Called once by Model::finalize(): resolve and check indices, compute nominal geometry.
  virtual void finalize(const Model& model) = 0;

  /// With data.pose and data.v current: adds spatial forces to data.f_ext, writes quantities to
  /// `values` (size quantity_names()) and state rates to `xdot` (size num_states()).
  virtual void evaluate(const Model& model, Data& data, const double* x, const Eigen::VectorXd& u,
                        double* xdot, double* values) const = 0;

  /// Adds this element's Jacobian terms (see JacobianView). data.S_world must be current.
  virtual void add_jacobian(const Model& model, const Data& data, const double* x,
                            const Eigen::VectorXd& u, JacobianView& jac) const = 0;

  /// Sets the static preload of elements that have one (preload="auto", preload_to_nominal);
  /// returns false for elements without a preload. Every element with a preload overrides it
  /// (core's Strut and PointSpring, the tyres' vertical contacts).
  virtual bool set_static_preload(double /*f*/) { return false; }

  /// Stored energy of conservative parts (springs), for energy checks.
  virtual double potential_energy(const Model&, const Data&, const double* /*x*/) const {
    return 0.0;
  }

 private:
  std::string name_;
};

}  // namespace vsim::core
