// What the renderer draws, checked against the model without OpenGL: the suspension links end
// at the pivots and points forward kinematics gives (and, at the nominal pose, at the URDF's
// numbers); tread blocks turn by exactly the wheel's spin angle; the road surface interpolates
// the heights the wheels saw and scrolls by the integral of the road speed; the overlay font
// is proportional.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "vsim/core/algorithms.hpp"
#include "vsim/core/data.hpp"
#include "vsim/render/overlay.hpp"
#include "vsim/render/renderer.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim::render {
namespace {

using core::Vec3;
namespace fs = std::filesystem;

vehicles::Vehicle load(const char* name) {
  return vehicles::load_vehicle(fs::path(VSIM_SOURCE_DIR) / "vehicles/models" / name);
}

bool has_segment(const std::vector<LinkSegment>& segs, int body, const Vec3& a, const Vec3& b) {
  for (const auto& s : segs)
    if (s.body == body && (s.a - a).norm() < 1e-12 && (s.b - b).norm() < 1e-12) return true;
  return false;
}

TEST(SceneGeometry, WishboneAndUprightLinksEndAtThePivotsOfForwardKinematics) {
  const auto v = load("double_wishbone_full.urdf");
  const auto& m = *v.model;
  Scene scene(m, v.visuals);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
  q[m.find_dof("zs")] = 0.02;
  q[m.find_dof("ztheta")] = 0.03;
  q[m.find_dof("zphi")] = -0.04;
  q[m.find_dof("upper1")] = 0.06;
  q[m.find_dof("lower1")] = 0.05;
  q[m.find_dof("upright1")] = -0.02;
  const auto segs = scene.link_segments(q);
  core::Data data(m);
  core::forward_kinematics(m, data, q, Eigen::VectorXd::Zero(m.nv()));
  auto body = [&](const char* n) {
    for (std::size_t b = 0; b < m.bodies.size(); ++b)
      if (m.bodies[b].name == n) return static_cast<int>(b);
    return -1;
  };
  auto point = [&](const char* n) {
    for (std::size_t p = 0; p < m.points.size(); ++p)
      if (m.points[p].name == n) return core::point_position(m, data, static_cast<int>(p));
    ADD_FAILURE() << n;
    return Vec3(Vec3::Zero());
  };
  const int upper = body("upper1"), lower = body("lower1"), upright = body("upright1");
  const auto& Xu = data.pose[static_cast<std::size_t>(upper)];
  const auto& Xl = data.pose[static_cast<std::size_t>(lower)];
  const Vec3 ball_upper = data.pose[static_cast<std::size_t>(upright)].p;  // the upright's joint
  const Vec3 pin_u = Xu.R * Vec3(Scene::pin_half_length, 0, 0),
             pin_l = Xl.R * Vec3(Scene::pin_half_length, 0, 0);
  // Upper wishbone: an A-arm from its two inner bushes to the upper ball joint.
  EXPECT_TRUE(has_segment(segs, upper, Xu.p + pin_u, ball_upper));
  EXPECT_TRUE(has_segment(segs, upper, Xu.p - pin_u, ball_upper));
  // Lower wishbone: to the lower ball joint D1 (its point D1_lower).
  EXPECT_TRUE(has_segment(segs, lower, Xl.p + pin_l, point("D1_lower")));
  EXPECT_TRUE(has_segment(segs, lower, Xl.p - pin_l, point("D1_lower")));
  // Upright: from the upper ball joint to the strut mount, the hub and the lower ball joint (the
  // tyre spring's point T1 is not a part).
  for (const char* p : {"S1", "P1", "D1_upright"})
    EXPECT_TRUE(has_segment(segs, upright, ball_upper, point(p))) << p;
  EXPECT_FALSE(has_segment(segs, upright, ball_upper, point("T1")));
  // Four corners, each 2 + 2 + 3 pieces; nothing for the body, heave or pitch links.
  EXPECT_EQ(segs.size(), 28u);
  for (const auto& s : segs) EXPECT_NE(s.body, body("body"));
}

TEST(SceneGeometry, AtTheNominalPoseTheLinksEndAtTheUrdfNumbers) {
  const auto v = load("double_wishbone_full.urdf");
  const auto& m = *v.model;
  Scene scene(m, v.visuals);
  const auto segs = scene.link_segments(Eigen::VectorXd::Zero(m.nq()));
  // Corner 1 (lf = 1.5): upper pivot (1.5, -0.94, 0.35 + 0.05), upper ball joint 0.46 outboard
  // and 0.2 down; lower pivot (1.5, -1, 0.35 - 0.25), lower ball joint 0.4 outboard.
  int found = 0;
  for (const auto& s : segs) {
    if ((s.a - Vec3(1.5 + 0.12, -0.94, 0.40)).norm() < 1e-12 &&
        (s.b - Vec3(1.5, -1.40, 0.20)).norm() < 1e-12)
      ++found;
    if ((s.a - Vec3(1.5 - 0.12, -1.0, 0.10)).norm() < 1e-12 &&
        (s.b - Vec3(1.5, -1.40, 0.10)).norm() < 1e-12)
      ++found;
  }
  EXPECT_EQ(found, 2);
}

TEST(SceneGeometry, TreadBlocksTurnByTheWheelSpinAngle) {
  const auto v = load("full_car_nonlinear.urdf");
  const auto& m = *v.model;
  Scene scene(m, v.visuals);
  ASSERT_EQ(scene.tyre_count(), 4);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
  q[m.find_dof("x")] = 3.0;
  const auto before = scene.tread_marks(q, 0);
  const double spin = 0.7;
  q[m.find_dof("spin1")] = spin;
  const auto after = scene.tread_marks(q, 0);
  ASSERT_EQ(before.size(), static_cast<std::size_t>(Scene::tread_blocks));
  // Wheel 1's centre C1 from the URDF: (Lf, -tf, rw) = (1.15, -0.75, 0.3), moved 3 m forward.
  const Vec3 c(3.0 + 1.15, -0.75, 0.3);
  // A rotation by +spin about the wheel's +y axis (the joint axis spin1).
  const double cs = std::cos(spin), sn = std::sin(spin);
  for (std::size_t k = 0; k < before.size(); ++k) {
    const Vec3 d = before[k] - c;
    EXPECT_NEAR(std::hypot(d.x(), d.z()), 0.3, 1e-12);  // on the tread, at the radius rw
    const Vec3 turned = c + Vec3(cs * d.x() + sn * d.z(), d.y(), -sn * d.x() + cs * d.z());
    EXPECT_NEAR((after[k] - turned).norm(), 0.0, 1e-12) << k;
  }
  // Neighbouring blocks are 2 pi / tread_blocks apart.
  const Vec3 d0 = before[0] - c, d1 = before[1] - c;
  EXPECT_NEAR(
      std::fabs(std::atan2(d0.z() * d1.x() - d0.x() * d1.z(), d0.x() * d1.x() + d0.z() * d1.z())),
      2 * M_PI / Scene::tread_blocks, 1e-9);
}

TEST(RoadSurface, LinearAlongTracksAndBetweenThem) {
  RoadSurface r;
  r.tracks.push_back({-0.5, {0, 1, 2}, {0, 0.1, 0}});
  r.tracks.push_back({0.5, {0, 2}, {0.2, 0.2}});
  EXPECT_DOUBLE_EQ(r.height(0.5, -0.5), 0.05);
  EXPECT_DOUBLE_EQ(r.height(1.0, 0.5), 0.2);
  EXPECT_DOUBLE_EQ(r.height(1.0, 0.0), 0.15);  // halfway between 0.1 and 0.2
  EXPECT_DOUBLE_EQ(r.height(-3, -2), 0.0);     // held beyond the ends and outside the tracks
  EXPECT_DOUBLE_EQ(r.height(9, 2), 0.2);
  EXPECT_DOUBLE_EQ(RoadSurface{}.height(1, 1), 0.0);
}

TEST(RoadSurface, TravelIsTheIntegralOfTheSpeedTable) {
  EXPECT_DOUBLE_EQ(road_travel({}, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(road_travel({{0.0, 20.0}}, 1.5), 30.0);
  // v = 2 t on [0, 2], then 4 m/s: s(1) = 1, s(2) = 4, s(3) = 8.
  const std::vector<std::pair<double, double>> v = {{0, 0}, {2, 4}};
  EXPECT_DOUBLE_EQ(road_travel(v, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(road_travel(v, 2.0), 4.0);
  EXPECT_DOUBLE_EQ(road_travel(v, 3.0), 8.0);
}

TEST(RoadSurface, FromStatesTheWheelsSeeTheirOwnRecordedHeights) {
  // The half car at 10 m/s on a road that rises 1 cm per second: wheel 1 (front, x = l1 =
  // 1.15) and wheel 2 (rear, x = -l2 = -1.35) on one track at y = 0.
  const auto v = load("half_car.urdf");
  const auto& m = *v.model;
  Scene scene(m, v.visuals);
  Table t;
  t.columns = {"time"};
  for (int k = 0; k < m.nq(); ++k) t.columns.push_back("q:" + m.dof_name(k));
  t.columns.push_back("u:zr1");
  t.columns.push_back("u:zr2");
  const double speed = 10, delay = (1.15 + 1.35) / speed;
  for (int i = 0; i <= 100; ++i) {
    const double time = 0.01 * i;
    std::vector<double> row(t.columns.size(), 0.0);
    row[0] = time;
    row[row.size() - 2] = 0.01 * time;
    row[row.size() - 1] = 0.01 * std::max(0.0, time - delay);
    t.rows.push_back(row);
  }
  const RoadSurface r = scene.road_from_states(t, {{0.0, speed}});
  ASSERT_EQ(r.tracks.size(), 1u);
  EXPECT_NEAR(r.tracks[0].y, 0.0, 1e-12);
  // At time T the front wheel is at road coordinate 1.15 + 10 T and saw 0.01 T there.
  for (const double T : {0.2, 0.5, 0.9})
    EXPECT_NEAR(r.height(1.15 + speed * T, 0.0), 0.01 * T, 1e-12) << T;
  // The rear wheel's samples lie on the same road.
  EXPECT_NEAR(r.height(-1.35 + speed * 0.9, 0.0), 0.01 * (0.9 - delay), 1e-12);
}

TEST(Font, IsProportionalAndDrawsAntialiasedInk) {
  const Font f(default_font_file(), 20);
  EXPECT_LT(f.width("iiii"), f.width("MMMM") / 2);  // a fixed-pitch font has them equal
  EXPECT_GT(f.line_height(), 20);
  Image img(200, 40);
  f.draw(img, 2, 2, "t = 1.25 s", {255, 255, 255});
  int full = 0, partial = 0;
  for (std::size_t i = 0; i < img.rgb.size(); i += 3) {
    if (img.rgb[i] == 255)
      ++full;
    else if (img.rgb[i] > 0)
      ++partial;
  }
  EXPECT_GT(full + partial, 100);
  EXPECT_GT(partial, 20);  // anti-aliased edges
  EXPECT_THAT([] { Font("/nonexistent/font.ttf", 12); },
              ::testing::ThrowsMessage<RenderError>(::testing::HasSubstr("fonts-dejavu-core")));
}

}  // namespace
}  // namespace vsim::render
