// The immutable multibody model: a kinematic tree of bodies connected by single-axis joints,
// body-fixed points, force elements, named exogenous inputs and named outputs (sensors).
// Multi-axis joints (planar, floating) are stored as chains of single-axis joints through
// massless links, as AutoSim does, so that q' = v holds for every coordinate.
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "vsim/core/spatial.hpp"

namespace vsim::core {

class ForceElement;

/// Thrown for invalid models, inputs and solver failures; the message is meant for the user.
/// An error about one part of a model (Model::finalize) says which, so that a loader can point
/// at the line that declared it without searching the message.
class Error : public std::runtime_error {
 public:
  enum class Part { None, Body, Element, PositionConstraint, SpeedConstraint };
  explicit Error(const std::string& message) : std::runtime_error(message) {}
  /// `index` into model.bodies, model.elements, model.position_constraints or
  /// model.speed_constraints.
  Error(const std::string& message, Part part, int index)
      : std::runtime_error(message), part_(part), index_(index) {}
  Part part() const { return part_; }
  int index() const { return index_; }

 private:
  Part part_ = Part::None;
  int index_ = -1;
};

enum class JointType { Fixed, Revolute, Prismatic };

struct Body {
  std::string name;
  int parent = -1;             ///< index of the parent body, -1 for ground (the world frame)
  JointType joint = JointType::Fixed;
  std::string joint_name;      ///< name of the coordinate (empty for fixed joints)
  Transform X_tree;            ///< T_{parent, joint frame} at q = 0
  Vec3 axis = Vec3::UnitZ();   ///< unit joint axis in the joint (= body) frame
  int dof = -1;                ///< index into q and v, -1 for fixed joints
  double mass = 0.0;
  Vec3 com = Vec3::Zero();     ///< centre of mass in body coordinates
  Mat3 inertia = Mat3::Zero(); ///< rotational inertia about the centre of mass, body axes
  Mat6 I = Mat6::Zero();       ///< spatial inertia about the body origin (derived)
  bool virtual_link = false;   ///< massless link created to expand a multi-axis joint
};

/// A point fixed in a body.
struct Point {
  std::string name;
  int body = -1;               ///< -1 for a ground-fixed point
  Vec3 position = Vec3::Zero();///< body coordinates
};

/// A named exogenous input (load, road height, actuator command, ...).
struct Input {
  std::string name;
  std::string unit;
  std::string description;
};

enum class OutputKind {
  JointPosition,      ///< q of a coordinate (m or rad)
  JointVelocity,      ///< v of a coordinate
  JointAcceleration,  ///< v' of a coordinate, exact from the equations of motion
  JointSum,           ///< sum of the q of several coordinates (an absolute angle down a chain)
  PointPosition,      ///< displacement of a point from its nominal position, along `direction`
  PointVelocity,      ///< velocity of a point along `direction` (world axes)
  PointAcceleration,  ///< acceleration of a point along `direction` (world axes)
  ElementQuantity,    ///< a named quantity of a force element (deflection, force, ...)
  InputValue,         ///< the current value of an input
  Combination,        ///< sum of coefficients[k] x the earlier output indices[k] (warp, roll)
};

struct Output {
  std::string name;
  std::string unit;
  OutputKind kind = OutputKind::JointPosition;
  int index = -1;              ///< dof, point, element or input index
  std::vector<int> indices;    ///< dofs of a JointSum; earlier outputs of a Combination
  std::vector<double> coefficients;  ///< of a Combination, one per index
  int quantity = 0;            ///< element quantity index for ElementQuantity
  Vec3 direction = Vec3::UnitZ();
  double gain = 1.0;
};

/// Holonomic "no-movement" constraint (AutoSim): the points do not separate along a direction,
///   g(q) = d.(p2 - p1) - g_nominal = 0,
/// with d a unit vector fixed in the world (frame_body = -1) or in body frame_body.
struct PositionConstraint {
  std::string name;
  int point1 = -1, point2 = -1;
  Vec3 direction = Vec3::UnitX();  ///< unit, in world axes or frame_body axes
  int frame_body = -1;
  double nominal = 0.0;            ///< d.(p2 - p1) at q = 0 (derived by finalize)
  std::vector<int> preferred_dependent;  ///< dofs to make dependent first (may be empty)
};

/// Nonholonomic speed constraint: the velocity of the material point of `point`'s body at
/// p + offset (offset fixed in the world) along the unit direction d is zero,
///   d.(v_p + w x offset) = 0.
/// Rolling without slip of a wheel of radius r on ground with up direction n is point = wheel
/// centre, offset = -r n, d = the ground's forward direction.
struct SpeedConstraint {
  std::string name;
  int point = -1;
  Vec3 offset = Vec3::Zero();      ///< world axes
  Vec3 direction = Vec3::UnitX();  ///< unit, world axes or frame_body axes
  int frame_body = -1;
  std::vector<int> preferred_dependent;
};

class Model {
 public:
  Model() = default;
  Model(Model&&) noexcept = default;
  Model& operator=(Model&&) noexcept = default;
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;
  ~Model();

  std::string name;
  std::vector<Body> bodies;    ///< topologically ordered: parent index < child index
  std::vector<Point> points;
  std::vector<Input> inputs;
  std::vector<Output> outputs;
  std::vector<std::unique_ptr<ForceElement>> elements;
  Vec3 gravity = Vec3::Zero(); ///< world-frame gravitational acceleration
  std::vector<PositionConstraint> position_constraints;
  std::vector<SpeedConstraint> speed_constraints;

  int nv() const { return nv_; }
  int nq() const { return nv_; }
  /// Number of continuous states owned by force elements.
  int nx() const { return nx_; }
  int num_position_constraints() const { return static_cast<int>(position_constraints.size()); }
  int num_speed_constraints() const { return static_cast<int>(speed_constraints.size()); }
  bool constrained() const { return !position_constraints.empty() || !speed_constraints.empty(); }
  /// Size of the DAE state y = [q, v, x, lambda, mu, lambda_A] (the multipliers only with
  /// constraints: ng position multipliers, ng GGL stabilisation multipliers, na speed ones).
  int ny() const {
    return 2 * nv_ + nx_ + 2 * num_position_constraints() + num_speed_constraints();
  }
  /// Offset of lambda, mu and lambda_A in y.
  int lambda_offset() const { return 2 * nv_ + nx_; }
  int mu_offset() const { return lambda_offset() + num_position_constraints(); }
  int lambda_a_offset() const { return mu_offset() + num_position_constraints(); }
  /// Offset of element e's states in x.
  int state_offset(int e) const { return state_offset_[e]; }
  /// Body index of each coordinate.
  int dof_body(int dof) const { return dof_body_[dof]; }
  /// Coordinates whose motion moves body b (ancestors' dofs, ascending).
  const std::vector<int>& support(int b) const { return support_[b]; }

  int find_body(const std::string& n) const;
  int find_point(const std::string& n) const;
  int find_input(const std::string& n) const;
  int find_output(const std::string& n) const;
  int find_element(const std::string& n) const;
  /// Index of the coordinate named n (the joint name), or -1.
  int find_dof(const std::string& n) const;
  std::string dof_name(int dof) const { return bodies[dof_body_[dof]].joint_name; }

  /// Derives dof numbering, spatial inertias, supports and state offsets; validates the tree.
  /// Must be called once after all bodies, points and elements are added.
  void finalize();
  bool finalized() const { return finalized_; }

 private:
  int nv_ = 0, nx_ = 0;
  bool finalized_ = false;
  std::vector<int> state_offset_, dof_body_;
  std::vector<std::vector<int>> support_;
};

}  // namespace vsim::core
