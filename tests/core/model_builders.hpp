// Small models built in code for the core tests.
#pragma once

#include <random>

#include "vsim/core/elements.hpp"
#include "vsim/core/model.hpp"

namespace vsim::core::testing {

inline Mat3 random_inertia(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.2, 2.0), a(-3.0, 3.0);
  const Mat3 R = (Eigen::AngleAxisd(a(rng), Vec3::UnitZ()) * Eigen::AngleAxisd(a(rng), Vec3::UnitY()) *
                  Eigen::AngleAxisd(a(rng), Vec3::UnitX()))
                     .toRotationMatrix();
  // Principal moments from a box: satisfy the triangle inequality by construction.
  const double x = u(rng), y = u(rng), z = u(rng);
  const Vec3 d(y * y + z * z, x * x + z * z, x * x + y * y);
  return R * d.asDiagonal() * R.transpose();
}

/// A branched tree of `n` bodies with random single-axis joints (revolute, prismatic, some
/// fixed), random frames, masses, centres of mass and inertias, and gravity.
inline void random_tree(Model& m, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), mass(0.5, 5.0);
  m.name = "random_tree";
  m.gravity = Vec3(0.3, -0.2, -9.81);
  for (int i = 0; i < n; ++i) {
    Body b;
    b.name = "b" + std::to_string(i);
    b.parent = i == 0 ? -1 : static_cast<int>(std::uniform_int_distribution<int>(-1, i - 1)(rng));
    const int kind = i % 5 == 3 ? 2 : i % 2;  // revolute, prismatic, sometimes fixed
    b.joint = kind == 0 ? JointType::Revolute : kind == 1 ? JointType::Prismatic : JointType::Fixed;
    b.joint_name = b.joint == JointType::Fixed ? "" : "q" + std::to_string(i);
    b.X_tree.R = (Eigen::AngleAxisd(u(rng) * 3, Vec3(u(rng), u(rng), u(rng)).normalized()))
                     .toRotationMatrix();
    b.X_tree.p = Vec3(u(rng), u(rng), u(rng));
    b.axis = Vec3(u(rng), u(rng), u(rng)).normalized();
    b.mass = mass(rng);
    b.com = 0.3 * Vec3(u(rng), u(rng), u(rng));
    b.inertia = random_inertia(rng);
    m.bodies.push_back(b);
  }
}

}  // namespace vsim::core::testing
