#include "vsim/core/model.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "vsim/core/algorithms.hpp"
#include "vsim/core/constraints.hpp"
#include "vsim/core/data.hpp"
#include "vsim/core/element.hpp"

namespace vsim::core {

Model::~Model() = default;

namespace {
template <class Seq>
int find_named(const Seq& seq, const std::string& n) {
  for (std::size_t i = 0; i < seq.size(); ++i)
    if (seq[i].name == n) return static_cast<int>(i);
  return -1;
}
}  // namespace

int Model::find_body(const std::string& n) const { return find_named(bodies, n); }
int Model::find_point(const std::string& n) const { return find_named(points, n); }
int Model::find_input(const std::string& n) const { return find_named(inputs, n); }
int Model::find_output(const std::string& n) const { return find_named(outputs, n); }
int Model::find_element(const std::string& n) const {
  for (std::size_t i = 0; i < elements.size(); ++i)
    if (elements[i]->name() == n) return static_cast<int>(i);
  return -1;
}
int Model::find_dof(const std::string& n) const {
  for (int d = 0; d < nv_; ++d)
    if (bodies[dof_body_[d]].joint_name == n) return d;
  return -1;
}

void Model::finalize() {
  if (finalized_) throw Error("model '" + name + "' is already finalized");
  nv_ = 0;
  dof_body_.clear();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    Body& b = bodies[i];
    const int bi = static_cast<int>(i);
    if (b.parent >= bi)
      throw Error("body '" + b.name + "' is listed before its parent", Error::Part::Body, bi);
    if (b.joint != JointType::Fixed) {
      if (b.axis.norm() < 1e-12)
        throw Error("joint '" + b.joint_name + "' has a zero axis", Error::Part::Body, bi);
      b.axis.normalize();
      b.dof = nv_++;
      dof_body_.push_back(static_cast<int>(i));
    } else {
      b.dof = -1;
    }
    if (b.mass < 0) throw Error("body '" + b.name + "' has negative mass", Error::Part::Body, bi);
    b.I = spatial_inertia(b.mass, b.com, b.inertia);
  }
  support_.assign(bodies.size(), {});
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    for (int j = static_cast<int>(i); j >= 0; j = bodies[j].parent)
      if (bodies[j].dof >= 0) support_[i].push_back(bodies[j].dof);
    std::reverse(support_[i].begin(), support_[i].end());
  }
  for (const Point& p : points)
    if (p.body >= static_cast<int>(bodies.size()))
      throw Error("point '" + p.name + "' refers to a missing body");
  nx_ = 0;
  state_offset_.clear();
  for (auto& e : elements) {
    state_offset_.push_back(nx_);
    nx_ += e->num_states();
  }
  finalized_ = true;
  for (std::size_t k = 0; k < elements.size(); ++k) {
    try {
      elements[k]->finalize(*this);
    } catch (const Error& e) {
      if (e.part() != Error::Part::None) throw;
      throw Error(e.what(), Error::Part::Element, static_cast<int>(k));
    }
  }

  const int nb = static_cast<int>(bodies.size()), np = static_cast<int>(points.size());
  auto check_constraint = [&](const std::string& cname, std::initializer_list<int> pts, int frame,
                              const Vec3& dir, const std::vector<int>& dep, Error::Part part,
                              int index) {
    auto fail = [&](const std::string& what) {
      throw Error("constraint '" + cname + "' " + what, part, index);
    };
    for (int p : pts)
      if (p < 0 || p >= np) fail("refers to a missing point");
    if (frame >= nb) fail("refers to a missing body");
    if (std::abs(dir.norm() - 1.0) > 1e-9) fail("needs a unit direction");
    for (int d : dep)
      if (d < 0 || d >= nv_) fail("names a missing coordinate");
  };
  for (std::size_t k = 0; k < position_constraints.size(); ++k) {
    auto& c = position_constraints[k];
    check_constraint(c.name, {c.point1, c.point2}, c.frame_body, c.direction,
                     c.preferred_dependent, Error::Part::PositionConstraint, static_cast<int>(k));
    c.nominal = position_constraint_nominal(*this, c);
  }
  for (std::size_t k = 0; k < speed_constraints.size(); ++k) {
    const auto& c = speed_constraints[k];
    check_constraint(c.name, {c.point}, c.frame_body, c.direction, c.preferred_dependent,
                     Error::Part::SpeedConstraint, static_cast<int>(k));
  }

  if (nv_ > 0) {
    Data data(*this);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nv_);
    forward_kinematics(*this, data, zero, zero);
    crba(*this, data);
    if (!constrained()) {
      // Every coordinate must move some mass, or M(q) is singular (MuJoCo's compiler checks
      // the same at load). Test at the nominal configuration.
      for (int d = 0; d < nv_; ++d)
        if (!(data.M(d, d) > 0.0))
          throw Error("coordinate '" + dof_name(d) +
                          "' moves no mass or inertia (a prismatic joint needs mass below it, a "
                          "revolute joint a moment of inertia about its axis); give a body below "
                          "it mass or inertia",
                      Error::Part::Body, dof_body_[static_cast<std::size_t>(d)]);
      Eigen::LLT<Eigen::MatrixXd> llt(data.M);
      if (llt.info() != Eigen::Success)
        throw Error("the mass matrix of model '" + name +
                    "' is singular at the nominal configuration: two coordinates describe the "
                    "same motion");
    } else {
      // With constraints M may be singular (massless links closing a loop); what must hold is
      // that the constraint rows are independent and M is positive definite on their null
      // space, so that the KKT matrix [M C^T; C 0] of the accelerations is regular.
      update_motion_subspaces(*this, data);
      ConstraintTerms ct;
      evaluate_constraints(*this, data, ct, false);
      Eigen::MatrixXd C(ct.G.rows() + ct.A.rows(), nv_);
      C << ct.G, ct.A;
      Eigen::FullPivLU<Eigen::MatrixXd> lu(C);
      lu.setThreshold(1e-9);
      if (lu.rank() < C.rows())
        throw Error("the constraints of model '" + name +
                    "' are not independent at the nominal configuration (" +
                    std::to_string(C.rows()) + " constraints, rank " + std::to_string(lu.rank()) +
                    "): remove redundant ones");
      if (lu.rank() < nv_) {
        const Eigen::MatrixXd Z = lu.kernel();
        const Eigen::MatrixXd Mz = Z.transpose() * data.M * Z;
        Eigen::LLT<Eigen::MatrixXd> llt(Mz);
        const double scale = std::max(1.0, data.M.diagonal().cwiseAbs().maxCoeff());
        if (llt.info() != Eigen::Success ||
            Mz.ldlt().vectorD().minCoeff() < 1e-12 * scale)
          throw Error("model '" + name +
                      "' has a motion allowed by its constraints that moves no mass or inertia; "
                      "give the bodies involved mass or inertia, or constrain the motion");
      }
    }
  }
}

Data::Data(const Model& model) {
  const auto nb = model.bodies.size();
  X_up.assign(nb, Transform::identity());
  pose.assign(nb, Transform::identity());
  v.assign(nb, Vec6::Zero());
  vJ.assign(nb, Vec6::Zero());
  a.assign(nb, Vec6::Zero());
  f.assign(nb, Vec6::Zero());
  f_ext.assign(nb, Vec6::Zero());
  Ic.assign(nb, Mat6::Zero());
  tau = Eigen::VectorXd::Zero(model.nv());
  M = Eigen::MatrixXd::Zero(model.nv(), model.nv());
  S_world.assign(model.nv(), Vec6::Zero());
  element_values.resize(model.elements.size());
  for (std::size_t e = 0; e < model.elements.size(); ++e)
    element_values[e].assign(model.elements[e]->quantity_names().size(), 0.0);
  u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.inputs.size()));
  changed.assign(nb, 0);
}

}  // namespace vsim::core
