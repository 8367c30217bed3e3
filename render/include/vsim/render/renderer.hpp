// Offscreen OpenGL rendering of a model in a given configuration, through OSMesa (software
// rendering: no display, no GPU). A Scene holds what to draw for a model (URDF visuals, or
// default shapes: tyres, a body box spanning the body's points, struts as spring and damper,
// the road under the tyre contacts, a ground grid); a Renderer owns the OSMesa context and
// draws a Scene for a configuration q and inputs u (road heights) from a camera preset.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vsim/core/model.hpp"
#include "vsim/render/image.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim::render {

enum class CameraPreset { Side, Rear, ThreeQuarter, Follow };

/// "side", "rear", "three-quarter" or "follow"; anything else is a RenderError naming them.
CameraPreset parse_camera(const std::string& name);
const char* camera_name(CameraPreset c);

/// A pinhole camera looking from `eye` at `target`, z up, vertical field of view in degrees.
struct Camera {
  core::Vec3 eye = core::Vec3(-5, -5, 3), target = core::Vec3::Zero(), up = core::Vec3::UnitZ();
  double fov_y_deg = 30.0;

  Eigen::Matrix4d view() const;                     ///< world -> eye (gluLookAt)
  Eigen::Matrix4d projection(double aspect) const;  ///< eye -> clip (gluPerspective)
  /// Pixel position (x right, y down, origin top-left) of a world point in a w x h image.
  Eigen::Vector2d project(const core::Vec3& p_world, int width, int height) const;
};

struct SceneOptions {
  std::string model_file;     ///< for messages (mesh errors)
  double wheel_radius = 0.3;  ///< tyre radius of the default wheel shapes (m)
  double tyre_width = 0.22;   ///< (m)
};

/// How a configuration is shown: the camera preset and the motion exaggeration K. The rendered
/// configuration is q_nominal + K (q - q_nominal) (q_nominal = 0, the geometry of the file), and
/// road heights are scaled by K too, so tyres stay on the road.
struct View {
  CameraPreset camera = CameraPreset::Side;
  double exaggeration = 1.0;
};

class Scene {
 public:
  /// Loads mesh visuals with assimp (errors name the model file, the link and the mesh).
  Scene(const core::Model& model, std::vector<vehicles::Visual> visuals, SceneOptions options = {});
  ~Scene();
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) = delete;

  const core::Model& model() const { return *model_; }
  /// The heaviest body that carries no tyre: the sprung mass (-1 if none).
  int sprung_body() const { return sprung_; }
  /// Bodies whose points carry a tyre (vsim:spring) contact: drawn as wheels by default.
  const std::vector<int>& wheel_bodies() const { return wheels_; }
  /// Corners of the default body box of `body` in body coordinates (min, max).
  std::pair<core::Vec3, core::Vec3> body_box(int body) const;
  /// The exaggerated configuration K q for rendering.
  Eigen::VectorXd rendered_q(const Eigen::VectorXd& q, double exaggeration) const;
  /// The camera used for configuration q (not yet exaggerated), image aspect w/h.
  Camera camera(const Eigen::VectorXd& q, const View& view, double aspect) const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  const core::Model* model_;
  int sprung_ = -1;
  std::vector<int> wheels_;
  std::unique_ptr<Impl> impl_;
};

/// The OSMesa context and its colour buffer. One context draws one image at a time.
class Renderer {
 public:
  /// Throws RenderError when OSMesa cannot create or bind the context.
  Renderer(int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  /// Draws the scene for coordinates q (size nq) and inputs u (size of the model's inputs).
  Image render(const Scene& scene, const Eigen::VectorXd& q, const Eigen::VectorXd& u,
               const View& view);

 private:
  int width_, height_;
  void* context_ = nullptr;  // OSMesaContext
  std::vector<unsigned char> buffer_;
};

}  // namespace vsim::render
