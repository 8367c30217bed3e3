// Offscreen OpenGL rendering of a model in a given configuration, through OSMesa (software
// rendering: no display, no GPU). A Scene holds what to draw for a model (URDF visuals such as
// the car-body mesh, or default shapes: tyres with sidewalls, tread and rims; the suspension
// links between their pivots; struts as coil spring and damper; a body box spanning the body's
// points) and the road (a surface with markings that follows the recorded road heights, or a
// pad under each tyre); a Renderer owns the OSMesa context and draws a Scene for a
// configuration q and inputs u (road heights) from a camera preset, with planar shadows.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vsim/core/model.hpp"
#include "vsim/render/image.hpp"
#include "vsim/render/table.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim::render {

/// side: from the right, for pitch (squat, dive); rear: the rear three-quarter view from behind
/// and to the right, for roll and warp; three-quarter: high rear right, everything at once;
/// follow: side-on, tracking the car's travel.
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

/// The road drawn under a run with a road: section (issue 14): per wheel track (lateral
/// position y), the heights the wheels saw, as a function of the road's own longitudinal
/// coordinate s. It is drawn at world x = s - travel(t), where travel is the distance the
/// road has moved back under a model without a forward coordinate (0 for a model that drives
/// over it). Without tracks the road is flat and each tyre stands on a pad at its road height.
struct RoadSurface {
  struct Track {
    double y = 0;
    std::vector<double> s, z;  ///< sorted by s
  };
  std::vector<Track> tracks;  ///< sorted by y
  /// Linear in s along each track (held beyond its ends), linear in y between tracks.
  double height(double s, double y) const;
};

/// Distance the road has moved back by time t under a model without a forward coordinate: the
/// integral of the speed table (t, v), linear between rows and held beyond them; 0 if empty.
double road_travel(const std::vector<std::pair<double, double>>& speed, double t);

/// One straight piece of a suspension link as drawn, in world coordinates: from a pivot of
/// `body` (its joint, or one of the two ends of a revolute joint's pin) to one of its points
/// or the joint of a child body.
struct LinkSegment {
  int body = -1;
  core::Vec3 a, b;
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
  /// The coordinates of the vehicle's travel (horizontal translations of the floating base).
  std::vector<int> travel_dofs() const;
  /// The exaggerated configuration K q for rendering.
  Eigen::VectorXd rendered_q(const Eigen::VectorXd& q, double exaggeration) const;
  /// The suspension links as drawn for the rendered configuration q_r: every body that is
  /// neither the sprung body nor an ancestor of it, and has no visual: straight pieces from its
  /// pivot to each of its points (but the tyres' points) and to each child body's joint. An arm
  /// pinned to the sprung body by a revolute joint (a wishbone, a trailing arm) pivots on a pin of
  /// +-pin_half_length along its axis (its two inner bushes); other joints are one point.
  std::vector<LinkSegment> link_segments(const Eigen::VectorXd& q_rendered) const;
  static constexpr double pin_half_length = 0.12;
  /// Number of drawn tyres (tyre springs and tyre elements), in model element order.
  int tyre_count() const;
  /// World positions of the centres of tyre `i`'s tread blocks for the rendered configuration
  /// (tread_blocks of them, evenly spaced, on the tread at the tyre's radius). They are fixed
  /// in the wheel body, so they turn by exactly the wheel's spin angle.
  std::vector<core::Vec3> tread_marks(const Eigen::VectorXd& q_rendered, int i) const;
  static constexpr int tread_blocks = 28;
  /// Sets the road surface (RoadSurface) drawn for this scene; empty: pads.
  void set_road(RoadSurface road);
  /// The road a run's wheels saw, from its states table (coordinates q:..., road inputs u:...):
  /// per track the contact points' longitudinal positions plus the road's travel, against the
  /// road height. `speed`: the road: section's speed table (t, v) for a model without a forward
  /// coordinate; empty for one that drives over the road.
  RoadSurface road_from_states(const Table& states,
                               const std::vector<std::pair<double, double>>& speed) const;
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
  /// `road_travel`: how far the road has moved back under a model without a forward coordinate.
  Image render(const Scene& scene, const Eigen::VectorXd& q, const Eigen::VectorXd& u,
               const View& view, double road_travel = 0.0);

 private:
  int width_, height_;
  void* context_ = nullptr;  // OSMesaContext
  std::vector<unsigned char> buffer_;
};

}  // namespace vsim::render
