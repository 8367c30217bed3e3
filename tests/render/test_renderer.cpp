// Pixels of rendered configurations: where the body is, which way a pitched body tilts (image
// moments), and that the exaggeration factor scales the tilt.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "vsim/render/renderer.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim::render {
namespace {

// A body on heave and pitch joints with four corner points and nothing else, so the only
// blue pixels are its default box. Pitch about +Y: positive is nose (+x) down.
const char* kBody = R"(<robot name="body">
  <link name="world"/><link name="heave"/>
  <link name="sprung"><inertial><mass value="1000"/>
    <inertia ixx="400" ixy="0" ixz="0" iyy="1000" iyz="0" izz="1400"/></inertial></link>
  <joint name="zs" type="prismatic"><parent link="world"/><child link="heave"/>
    <origin xyz="0 0 0.6"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="pitch" type="continuous"><parent link="heave"/><child link="sprung"/><axis xyz="0 1 0"/></joint>
  <vsim:point name="fr" link="sprung" xyz="1.2 -0.7 0"/><vsim:point name="fl" link="sprung" xyz="1.2 0.7 0"/>
  <vsim:point name="rr" link="sprung" xyz="-1.2 -0.7 0"/><vsim:point name="rl" link="sprung" xyz="-1.2 0.7 0"/>
  <vsim:point name="ground" link="world" xyz="0 0 0"/>
</robot>)";

bool is_body(const std::uint8_t* p) {
  return p[2] > p[0] + 40 && p[2] > p[1] + 30;
}

struct Blob {
  long n = 0;
  double cx = 0, cy = 0, angle = 0;  // angle of the principal axis, image y down
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};

Blob body_pixels(const Image& img) {
  Blob b;
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (is_body(img.at(x, y))) {
        ++b.n;
        sx += x, sy += y, sxx += double(x) * x, syy += double(y) * y, sxy += double(x) * y;
        b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x);
        b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
      }
  if (b.n == 0) return b;
  const double n = double(b.n);
  b.cx = sx / n, b.cy = sy / n;
  const double mu20 = sxx / n - b.cx * b.cx, mu02 = syy / n - b.cy * b.cy,
               mu11 = sxy / n - b.cx * b.cy;
  b.angle = 0.5 * std::atan2(2 * mu11, mu20 - mu02);
  return b;
}

class RenderBody : public ::testing::Test {
 protected:
  RenderBody()
      : vehicle_(vehicles::load_vehicle_from_string(kBody, "body.urdf")),
        scene_(*vehicle_.model, vehicle_.visuals) {}
  Image render(double pitch, double k, CameraPreset cam = CameraPreset::Side) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(2), u(0);
    q[vehicle_.model->find_dof("pitch")] = pitch;
    return renderer_.render(scene_, q, u, {cam, k});
  }
  vehicles::Vehicle vehicle_;
  Scene scene_;
  Renderer renderer_{480, 320};
};

TEST_F(RenderBody, NominalBodyFillsItsProjectedBox) {
  const Image img = render(0, 1);
  const Blob b = body_pixels(img);
  ASSERT_GT(b.n, 1000);
  // The projection of the body box's corners, computed without OpenGL.
  const auto [lo, hi] = scene_.body_box(scene_.sprung_body());
  const Camera cam = scene_.camera(Eigen::VectorXd::Zero(2), {CameraPreset::Side, 1}, 480.0 / 320);
  double px0 = 1e9, py0 = 1e9, px1 = -1e9, py1 = -1e9;
  for (int c = 0; c < 8; ++c) {
    const core::Vec3 p(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(),
                       0.6 + (c & 4 ? hi.z() : lo.z()));
    const Eigen::Vector2d s = cam.project(p, 480, 320);
    px0 = std::min(px0, s.x()), px1 = std::max(px1, s.x());
    py0 = std::min(py0, s.y()), py1 = std::max(py1, s.y());
  }
  EXPECT_NEAR(b.x0, px0, 2.0);
  EXPECT_NEAR(b.x1, px1, 2.0);
  EXPECT_NEAR(b.y0, py0, 2.0);
  EXPECT_NEAR(b.y1, py1, 2.0);
  // Framed: inside the picture, roughly centred horizontally, level.
  EXPECT_GT(b.x0, 0);
  EXPECT_LT(b.x1, 479);
  EXPECT_NEAR(b.cx, 240, 15);
  EXPECT_NEAR(b.angle, 0.0, 0.01);
}

TEST_F(RenderBody, NoseDownPitchTiltsTheNoseDownInTheSideView) {
  // Side view from the right: the nose (+x) is on the right of the image, so nose down
  // (positive pitch about +Y) turns the principal axis clockwise on screen: a positive angle
  // with y pointing down.
  const Blob down = body_pixels(render(0.08, 1));
  const Blob up = body_pixels(render(-0.08, 1));
  EXPECT_GT(down.angle, 0.05);
  EXPECT_LT(up.angle, -0.05);
  EXPECT_NEAR(down.angle, -up.angle, 0.01);
  // Seen nearly square-on, the on-screen tilt is close to the pitch angle.
  EXPECT_NEAR(down.angle, 0.08, 0.02);
}

TEST_F(RenderBody, ExaggerationScalesTheTilt) {
  const Image small = render(0.016, 1), scaled = render(0.016, 5), large = render(0.08, 1);
  EXPECT_EQ(scaled.rgb, large.rgb);  // K q is rendered: the same pixels as 5x the pitch
  const double a1 = body_pixels(small).angle, a5 = body_pixels(scaled).angle;
  EXPECT_GT(a1, 0.005);
  EXPECT_NEAR(a5 / a1, 5.0, 0.5);
}

TEST_F(RenderBody, RearViewIsTheRearThreeQuarterViewWithTheBodyInFrame) {
  // The rear preset looks from behind, a little to the right and above (roll and warp), at
  // the centre of the nominal extent, which is the image centre.
  const Camera cam = scene_.camera(Eigen::VectorXd::Zero(2), {CameraPreset::Rear, 1}, 480.0 / 320);
  const core::Vec3 d = cam.eye - cam.target;
  EXPECT_LT(d.x(), 0);        // behind
  EXPECT_LT(d.y(), 0);        // to the right
  EXPECT_GT(d.z(), 0);        // above
  EXPECT_GT(-d.x(), -d.y());  // more behind than beside
  const Eigen::Vector2d c = cam.project(cam.target, 480, 320);
  EXPECT_NEAR(c.x(), 240, 1e-9);
  EXPECT_NEAR(c.y(), 160, 1e-9);
  const Blob b = body_pixels(render(0, 1, CameraPreset::Rear));
  ASSERT_GT(b.n, 1000);
  EXPECT_GT(b.x0, 0);
  EXPECT_LT(b.x1, 479);
  EXPECT_GT(b.y0, 0);
  EXPECT_LT(b.y1, 319);
}

TEST(Camera, UnknownPresetIsAClearError) {
  EXPECT_THAT([] { parse_camera("top"); },
              ::testing::ThrowsMessage<RenderError>(
                  ::testing::HasSubstr("expected one of side, rear, three-quarter, follow")));
}

TEST(Renderer, FullCarShowsBodyAndDarkTyres) {
  const auto v =
      vehicles::load_vehicle(std::string(VSIM_SOURCE_DIR) + "/vehicles/models/full_car.urdf");
  Scene scene(*v.model, v.visuals);
  EXPECT_EQ(scene.wheel_bodies().size(), 4u);
  EXPECT_EQ(v.model->bodies[static_cast<std::size_t>(scene.sprung_body())].name, "sprung");
  Renderer r(320, 240);
  const Image img =
      r.render(scene, Eigen::VectorXd::Zero(v.model->nq()),
               Eigen::VectorXd::Zero(static_cast<Eigen::Index>(v.model->inputs.size())),
               {CameraPreset::ThreeQuarter, 1});
  long body = 0, tyre = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto* p = img.at(x, y);
      body += is_body(p);
      tyre += p[0] < 45 && p[1] < 45 && p[2] < 45;
    }
  EXPECT_GT(body, 2000);
  EXPECT_GT(tyre, 300);
}

TEST(Renderer, UrdfVisualsReplaceTheDefaultBox) {
  // A red box visual and a green OBJ mesh (loaded by assimp) on the body.
  const auto dir = std::filesystem::temp_directory_path() / "vsim_visual_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "tri.obj") << "v -0.5 0 0\nv 0.5 0 0\nv 0 0 0.8\nv 0 0.3 0.3\n"
                                    "f 1 2 3\nf 1 3 4\nf 2 4 3\nf 1 4 2\n";
  std::string urdf = kBody;
  urdf.replace(urdf.find("</link>\n  <joint name=\"zs\""), 7,
               R"(<visual><origin xyz="0 0 0.1"/><geometry><box size="2 1 0.3"/></geometry>
                  <material name="red"><color rgba="1 0 0 1"/></material></visual>
                <visual><origin xyz="0 -0.6 0.3"/><geometry><mesh filename="tri.obj"/></geometry>
                  <material name="green"><color rgba="0 0.8 0 1"/></material></visual></link>)");
  const auto v = vehicles::load_vehicle_from_string(urdf, (dir / "body.urdf").string());
  ASSERT_EQ(v.visuals.size(), 2u);
  EXPECT_EQ(v.visuals[0].shape, vehicles::Visual::Shape::Box);
  EXPECT_TRUE(v.visuals[0].has_color);
  EXPECT_EQ(v.visuals[1].mesh, dir / "tri.obj");
  Scene scene(*v.model, v.visuals);
  Renderer r(320, 240);
  const Image img = r.render(scene, Eigen::VectorXd::Zero(2), Eigen::VectorXd(0), {});
  long red = 0, green = 0, blue = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto* p = img.at(x, y);
      red += p[0] > p[1] + 60 && p[0] > p[2] + 60;
      green += p[1] > p[0] + 60 && p[1] > p[2] + 60;
      blue += is_body(p);
    }
  EXPECT_GT(red, 1000);
  EXPECT_GT(green, 100);
  EXPECT_EQ(blue, 0);
  std::filesystem::remove_all(dir);
}

TEST(Renderer, MissingMeshNamesTheModelLinkAndFile) {
  std::string urdf = kBody;
  urdf.replace(
      urdf.find("</link>\n  <joint name=\"zs\""), 7,
      R"(<visual><geometry><mesh filename="/nonexistent/m.stl"/></geometry></visual></link>)");
  const auto v = vehicles::load_vehicle_from_string(urdf, "body.urdf");
  SceneOptions so;
  so.model_file = "body.urdf";
  EXPECT_THAT([&] { Scene s(*v.model, v.visuals, so); },
              ::testing::ThrowsMessage<RenderError>(::testing::HasSubstr(
                  "body.urdf: link 'sprung': mesh '/nonexistent/m.stl': assimp:")));
}

}  // namespace
}  // namespace vsim::render

namespace vsim::render {
namespace {

// The nonlinear full car (tyre elements at the wheel centres, a floating base x, y, zs, ...).
class RenderNonlinearCar : public ::testing::Test {
 protected:
  RenderNonlinearCar()
      : vehicle_(vehicles::load_vehicle(std::filesystem::path(VSIM_SOURCE_DIR) /
                                        "vehicles/models/full_car_nonlinear.urdf")),
        scene_(*vehicle_.model, vehicle_.visuals) {}
  vehicles::Vehicle vehicle_;
  Scene scene_;
};

TEST_F(RenderNonlinearCar, ExaggerationScalesTheMotionButNotTheTravel) {
  const auto& m = *vehicle_.model;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
  q[m.find_dof("x")] = 40.0;
  q[m.find_dof("y")] = -2.0;
  q[m.find_dof("zs")] = 0.01;
  q[m.find_dof("ztheta")] = 0.02;
  q[m.find_dof("zu1")] = -0.003;
  const Eigen::VectorXd r = scene_.rendered_q(q, 5.0);
  EXPECT_EQ(r[m.find_dof("x")], 40.0);  // horizontal floating-base translations drawn true
  EXPECT_EQ(r[m.find_dof("y")], -2.0);
  EXPECT_DOUBLE_EQ(r[m.find_dof("zs")], 0.05);
  EXPECT_DOUBLE_EQ(r[m.find_dof("ztheta")], 0.1);
  EXPECT_DOUBLE_EQ(r[m.find_dof("zu1")], -0.015);
}

TEST_F(RenderNonlinearCar, WheelsOfTyreElementsAreDrawnAndTheFollowCameraKeepsTheCarFramed) {
  EXPECT_EQ(scene_.wheel_bodies().size(), 4u);
  Renderer renderer(480, 320);
  const auto& m = *vehicle_.model;
  auto tyre_pixels = [](const Image& img) {  // the default tyres' dark rubber
    long n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const std::uint8_t* p = img.at(x, y);
        if (p[0] < 60 && p[1] < 60 && p[2] < 60) ++n;
      }
    return n;
  };
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq()),
                  u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size()));
  const Image at_rest = renderer.render(scene_, q, u, {CameraPreset::Follow, 1.0});
  const Blob b0 = body_pixels(at_rest);
  ASSERT_GT(b0.n, 1000);
  EXPECT_GT(tyre_pixels(at_rest), 500);
  // 60 m further on, the follow camera shows the same picture of the car.
  q[m.find_dof("x")] = 60.0;
  const Image moved = renderer.render(scene_, q, u, {CameraPreset::Follow, 1.0});
  const Blob b1 = body_pixels(moved);
  EXPECT_NEAR(double(b1.n), double(b0.n), 0.02 * double(b0.n));
  EXPECT_NEAR(b1.cx, b0.cx, 2.0);
  EXPECT_NEAR(b1.cy, b0.cy, 2.0);
  // A fixed side camera loses it.
  const Blob side = body_pixels(renderer.render(scene_, q, u, {CameraPreset::Side, 1.0}));
  EXPECT_LT(side.n, b0.n / 10);
}

}  // namespace
}  // namespace vsim::render
