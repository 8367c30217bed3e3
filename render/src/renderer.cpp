#include "vsim/render/renderer.hpp"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "vsim/core/algorithms.hpp"
#include "vsim/core/data.hpp"
#include "vsim/core/elements.hpp"
#include "vsim/tyres/elements.hpp"

namespace vsim::render {

using core::Vec3;
using Mat4 = Eigen::Matrix4d;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

// --- cameras ------------------------------------------------------------------------------

CameraPreset parse_camera(const std::string& name) {
  if (name == "side") return CameraPreset::Side;
  if (name == "rear") return CameraPreset::Rear;
  if (name == "three-quarter") return CameraPreset::ThreeQuarter;
  if (name == "follow") return CameraPreset::Follow;
  throw RenderError("camera \"" + name + "\": expected one of side, rear, three-quarter, follow");
}

const char* camera_name(CameraPreset c) {
  switch (c) {
    case CameraPreset::Side:
      return "side";
    case CameraPreset::Rear:
      return "rear";
    case CameraPreset::ThreeQuarter:
      return "three-quarter";
    case CameraPreset::Follow:
      return "follow";
  }
  return "?";
}

Mat4 Camera::view() const {
  const Vec3 f = (target - eye).normalized();
  const Vec3 s = f.cross(up).normalized();
  const Vec3 u = s.cross(f);
  Mat4 m = Mat4::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Mat4 Camera::projection(double aspect) const {
  const double dist = (target - eye).norm();
  const double n = std::max(0.05, dist / 50), fa = dist * 20;
  const double t = 1.0 / std::tan(fov_y_deg * kPi / 360.0);
  Mat4 p = Mat4::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (fa + n) / (n - fa);
  p(2, 3) = 2 * fa * n / (n - fa);
  p(3, 2) = -1;
  return p;
}

Eigen::Vector2d Camera::project(const Vec3& p, int width, int height) const {
  const Eigen::Vector4d c = projection(double(width) / height) * view() * p.homogeneous();
  return {(c.x() / c.w() + 1) * 0.5 * width, (1 - c.y() / c.w()) * 0.5 * height};
}

// --- scene --------------------------------------------------------------------------------

struct Triangle {
  Vec3 p[3];
  Vec3 n[3];
};

struct Scene::Impl {
  SceneOptions options;
  std::vector<vehicles::Visual> visuals;
  std::vector<std::vector<Triangle>> meshes;  // per visual (empty unless a mesh)
  std::vector<bool> has_visual;               // per body
  std::vector<std::pair<Vec3, Vec3>> boxes;   // default body box per body (body coordinates)
  std::vector<const core::Strut*> struts;
  // A wheel touching the road: a core::PointSpring at the contact point (the linear models'
  // tyre spring, radius from the options) or a tyre element of vsim::tyres at the wheel centre.
  struct Tyre {
    int point = -1;           // model point
    Vec3 up = Vec3::UnitZ();  // world road normal
    int road_input = -1;
    double radius = 0.0;           // drawn radius
    bool point_is_centre = false;  // true: point at the centre, false: at the contact
  };
  std::vector<Tyre> tyres;
  RoadSurface road;
  std::vector<bool> ancestor_of_sprung;  // per body: the sprung body or one of its ancestors
  double ground_z = 0.0;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // nominal bounds of everything drawn
};

namespace {

std::vector<Triangle> load_mesh(const vehicles::Visual& v, const std::string& model_file) {
  Assimp::Importer importer;
  const aiScene* s = importer.ReadFile(
      v.mesh.string(), aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                           aiProcess_PreTransformVertices | aiProcess_JoinIdenticalVertices);
  const std::string where = model_file + ": link '" + v.link + "': mesh '" + v.mesh.string() + "'";
  if (!s || !s->mRootNode) throw RenderError(where + ": assimp: " + importer.GetErrorString());
  std::vector<Triangle> tris;
  for (unsigned m = 0; m < s->mNumMeshes; ++m) {
    const aiMesh* mesh = s->mMeshes[m];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      Triangle t;
      for (int k = 0; k < 3; ++k) {
        const aiVector3D& p = mesh->mVertices[face.mIndices[k]];
        t.p[k] = Vec3(p.x, p.y, p.z).cwiseProduct(v.scale);
        if (mesh->mNormals) {
          const aiVector3D& n = mesh->mNormals[face.mIndices[k]];
          t.n[k] = Vec3(n.x, n.y, n.z).cwiseQuotient(v.scale).normalized();
        } else {
          t.n[k] = Vec3::UnitZ();
        }
      }
      tris.push_back(t);
    }
  }
  if (tris.empty()) throw RenderError(where + ": assimp found no triangles in it");
  return tris;
}

}  // namespace

Scene::Scene(const core::Model& model, std::vector<vehicles::Visual> visuals, SceneOptions options)
    : model_(&model), impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.options = std::move(options);
  d.visuals = std::move(visuals);
  const int nb = static_cast<int>(model.bodies.size());
  d.has_visual.assign(static_cast<std::size_t>(nb), false);
  for (const auto& v : d.visuals) {
    d.meshes.push_back(v.shape == vehicles::Visual::Shape::Mesh ? load_mesh(v, d.options.model_file)
                                                                : std::vector<Triangle>{});
    if (v.body >= 0) d.has_visual[static_cast<std::size_t>(v.body)] = true;
  }
  for (const auto& e : model.elements) {
    if (const auto* s = dynamic_cast<const core::Strut*>(e.get())) d.struts.push_back(s);
    if (const auto* t = dynamic_cast<const core::PointSpring*>(e.get())) {
      // A spring at a rolling wheel's centre (the thesis's trailing arm: the tyre spring acts at
      // the wheel centre, and vsim:rolling's offset -r up reaches the contact) draws that wheel
      // with the rolling radius, touching the road; otherwise the point is the contact.
      Impl::Tyre tyre{t->params().point, t->params().direction, t->params().road_input,
                      d.options.wheel_radius, false};
      for (const core::SpeedConstraint& c : model.speed_constraints)
        if (c.point == tyre.point && c.offset.norm() > 0.0 &&
            c.offset.normalized().dot(tyre.up) < -0.999) {
          tyre.radius = c.offset.norm();
          tyre.point_is_centre = true;
        }
      d.tyres.push_back(tyre);
    }
    const tyres::ContactGeometry* g = nullptr;
    if (const auto* t = dynamic_cast<const tyres::VerticalContact*>(e.get()))
      g = &t->params().contact;
    if (const auto* t = dynamic_cast<const tyres::SlipRelaxationTyre*>(e.get()))
      g = &t->params().contact;
    if (g) d.tyres.push_back({g->centre_point, g->up, g->road_input, g->radius, true});
  }
  // Wheels: bodies with a tyre contact point. The sprung body: the heaviest of the others.
  for (const auto& t : d.tyres) {
    const int b = model.points[static_cast<std::size_t>(t.point)].body;
    if (b >= 0 && std::find(wheels_.begin(), wheels_.end(), b) == wheels_.end())
      wheels_.push_back(b);
  }
  double heaviest = 0;
  for (int b = 0; b < nb; ++b) {
    const double m = model.bodies[static_cast<std::size_t>(b)].mass;
    if (m > heaviest && std::find(wheels_.begin(), wheels_.end(), b) == wheels_.end())
      heaviest = m, sprung_ = b;
  }
  d.ancestor_of_sprung.assign(static_cast<std::size_t>(nb), false);
  for (int b = sprung_; b >= 0; b = model.bodies[static_cast<std::size_t>(b)].parent)
    d.ancestor_of_sprung[static_cast<std::size_t>(b)] = true;
  // Default body boxes: the bounding box of the body's points, at least 0.6 m x 0.5 m in plan,
  // from just below its lowest point to 0.28 m above its highest.
  d.boxes.assign(static_cast<std::size_t>(nb), {Vec3::Zero(), Vec3::Zero()});
  for (int b = 0; b < nb; ++b) {
    Vec3 lo = model.bodies[static_cast<std::size_t>(b)].com, hi = lo;
    for (const auto& p : model.points)
      if (p.body == b) lo = lo.cwiseMin(p.position), hi = hi.cwiseMax(p.position);
    for (int k = 0; k < 2; ++k) {
      const double half = k == 0 ? 0.3 : 0.25, mid = 0.5 * (lo[k] + hi[k]);
      lo[k] = std::min(lo[k], mid - half);
      hi[k] = std::max(hi[k], mid + half);
    }
    const double r = d.options.wheel_radius;
    // Overhang past the outermost points (the axles) by a wheel radius, as a car body has.
    if (hi.x() - lo.x() > 1.0) lo.x() -= r + 0.1, hi.x() += r + 0.1;
    lo.z() -= 0.02;
    hi.z() += 0.28;
    d.boxes[static_cast<std::size_t>(b)] = {lo, hi};
  }
  // Nominal bounds and the ground height (the lowest tyre contact, else the lowest point).
  core::Data data(model);
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.nq());
  core::forward_kinematics(model, data, q0, q0);
  bool first = true;
  auto grow = [&](const Vec3& p) {
    if (first) d.lo = d.hi = p, first = false;
    d.lo = d.lo.cwiseMin(p), d.hi = d.hi.cwiseMax(p);
  };
  for (std::size_t p = 0; p < model.points.size(); ++p)
    grow(core::point_position(model, data, static_cast<int>(p)));
  if (sprung_ >= 0) {
    const auto& [lo, hi] = d.boxes[static_cast<std::size_t>(sprung_)];
    for (int c = 0; c < 8; ++c)
      grow(core::body_point_position(
          data, sprung_,
          Vec3(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(), c & 4 ? hi.z() : lo.z())));
  }
  // Visuals (the car-body shell) count as drawn extent.
  for (std::size_t i = 0; i < d.visuals.size(); ++i) {
    const auto& v = d.visuals[i];
    const core::Transform X =
        v.body >= 0 ? data.pose[static_cast<std::size_t>(v.body)] * v.origin : v.origin;
    for (const auto& tri : d.meshes[i])
      for (const auto& p : tri.p) grow(X.apply(p));
    if (v.shape == vehicles::Visual::Shape::Box)
      for (int c = 0; c < 8; ++c)
        grow(X.apply(0.5 * Vec3(c & 1 ? v.size.x() : -v.size.x(), c & 2 ? v.size.y() : -v.size.y(),
                                c & 4 ? v.size.z() : -v.size.z())));
  }
  if (first) grow(Vec3::Zero());
  d.ground_z = d.lo.z();
  if (!d.tyres.empty()) {
    d.ground_z = 1e300;
    for (const auto& t : d.tyres) {
      Vec3 p = core::point_position(model, data, t.point);
      if (t.point_is_centre) p -= t.radius * t.up;  // the contact point
      d.ground_z = std::min(d.ground_z, p.z());
    }
  }
  grow(Vec3(d.lo.x(), d.lo.y(), d.ground_z));
}

Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;

std::pair<Vec3, Vec3> Scene::body_box(int body) const {
  return impl_->boxes.at(static_cast<std::size_t>(body));
}

std::vector<int> Scene::travel_dofs() const {
  // The vehicle's travel: horizontal translations of the floating base (a prismatic joint with
  // a horizontal axis whose ancestors are all massless links, or ground).
  std::vector<int> out;
  for (const auto& b : model_->bodies) {
    if (b.joint != core::JointType::Prismatic || b.dof < 0) continue;
    bool base_chain = true;
    Vec3 a = b.X_tree.R * b.axis;
    for (int p = b.parent; p >= 0; p = model_->bodies[static_cast<std::size_t>(p)].parent) {
      const auto& pb = model_->bodies[static_cast<std::size_t>(p)];
      if (!pb.virtual_link && pb.mass > 0.0) base_chain = false;
      a = pb.X_tree.R * a;
    }
    if (base_chain && std::fabs(a.z()) < 1e-9) out.push_back(b.dof);
  }
  return out;
}

Eigen::VectorXd Scene::rendered_q(const Eigen::VectorXd& q, double k) const {
  // Exaggerates the deviations from the nominal pose, except the vehicle's travel, which is
  // drawn true, so that a moving car covers its true distance and the ground passes at its
  // true speed.
  const Eigen::VectorXd q_nominal = Eigen::VectorXd::Zero(model_->nq());
  Eigen::VectorXd out = q_nominal + k * (q - q_nominal);
  for (const int dof : travel_dofs()) out[dof] = q[dof];
  return out;
}

Camera Scene::camera(const Eigen::VectorXd& q, const View& view, double aspect) const {
  const Impl& d = *impl_;
  const Vec3 c = 0.5 * (d.lo + d.hi), half = 0.5 * (d.hi - d.lo);
  Camera cam;
  const double t = std::tan(cam.fov_y_deg * kPi / 360.0);
  auto distance = [&](double horizontal, double vertical, double depth) {
    return std::max(1.2 * horizontal / (t * aspect), 1.3 * vertical / t) + depth;
  };
  Vec3 target = c, dir;
  double dist = 0;
  const double radius = half.norm();
  switch (view.camera) {
    case CameraPreset::Side:  // from the right (-y): the nose points right, pitch is in plane
      dir = Vec3(0, -1, 0.12);
      dist = distance(half.x() + 0.2, half.z() + 0.2, half.y());
      break;
    case CameraPreset::Rear:  // rear three-quarter: behind (-x), a little right and above, for
      // roll and warp (all four wheels and the road twist in view); the right side on the right
      dir = Vec3(-1, -0.42, 0.38);
      dist = distance(half.y() + 0.3, half.z() + 0.2, half.x());
      break;
    case CameraPreset::ThreeQuarter:
      dir = Vec3(-0.75, -0.65, 0.45);
      dist = distance(radius, radius * 0.7, 0);
      break;
    case CameraPreset::Follow: {
      // From the right and a little behind and above, tracking the sprung body's horizontal
      // position only: heave and pitch stay visible against the ground and the frame, and the
      // view is side-on enough for squat and dive. The travel is the true one (the horizontal
      // translation is not exaggerated, see rendered_q), so the ground moves at the true speed.
      dir = Vec3(-0.45, -1.0, 0.3);
      dist = distance(half.x() + 0.4, half.z() + 0.3, half.y());
      if (sprung_ >= 0) {
        core::Data data(*model_);
        const Eigen::VectorXd qr = rendered_q(q, view.exaggeration);
        core::forward_kinematics(*model_, data, qr, Eigen::VectorXd::Zero(model_->nv()));
        core::Data data0(*model_);
        const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model_->nq());
        core::forward_kinematics(*model_, data0, q0, q0);
        Vec3 shift = data.pose[static_cast<std::size_t>(sprung_)].p -
                     data0.pose[static_cast<std::size_t>(sprung_)].p;
        shift.z() = 0.0;
        target = c + shift;
      }
      break;
    }
  }
  cam.target = target;
  cam.eye = target + dist * dir.normalized();
  if (view.camera == CameraPreset::Rear) {
    // Seen obliquely, the near end of the car is much larger than the far one: move back until
    // the corners of the nominal extent fit in the frame (92 % of the width, 90 % of the height).
    for (int i = 0; i < 60; ++i) {
      bool fits = true;
      for (int k = 0; k < 8 && fits; ++k) {
        const Vec3 p(k & 1 ? d.hi.x() : d.lo.x(), k & 2 ? d.hi.y() : d.lo.y(),
                     k & 4 ? d.hi.z() : d.lo.z());
        const Eigen::Vector4d h = cam.projection(aspect) * cam.view() * p.homogeneous();
        fits = h.w() > 0 && std::fabs(h.x() / h.w()) < 0.92 && std::fabs(h.y() / h.w()) < 0.9;
      }
      if (fits) break;
      dist *= 1.06;
      cam.eye = target + dist * dir.normalized();
    }
  }
  return cam;
}

double RoadSurface::height(double s, double y) const {
  if (tracks.empty()) return 0.0;
  auto along = [s](const Track& t) {
    if (t.s.empty()) return 0.0;
    if (s <= t.s.front()) return t.z.front();
    if (s >= t.s.back()) return t.z.back();
    const auto it = std::upper_bound(t.s.begin(), t.s.end(), s);
    const std::size_t i = static_cast<std::size_t>(it - t.s.begin());
    const double f = (s - t.s[i - 1]) / (t.s[i] - t.s[i - 1]);
    return t.z[i - 1] + f * (t.z[i] - t.z[i - 1]);
  };
  if (y <= tracks.front().y) return along(tracks.front());
  if (y >= tracks.back().y) return along(tracks.back());
  for (std::size_t i = 1; i < tracks.size(); ++i)
    if (y <= tracks[i].y) {
      const double f = (y - tracks[i - 1].y) / (tracks[i].y - tracks[i - 1].y);
      return (1 - f) * along(tracks[i - 1]) + f * along(tracks[i]);
    }
  return along(tracks.back());
}

void Scene::set_road(RoadSurface road) {
  impl_->road = std::move(road);
}

double road_travel(const std::vector<std::pair<double, double>>& v, double t) {
  if (v.empty()) return 0.0;
  if (v.size() == 1 || t <= v.front().first) return v.front().second * t;
  double s = v.front().second * v.front().first;  // before the first row: held
  for (std::size_t i = 1; i < v.size(); ++i) {
    const auto [t0, v0] = v[i - 1];
    const auto [t1, v1] = v[i];
    if (t <= t1) {
      const double vt = v0 + (v1 - v0) * (t - t0) / (t1 - t0);
      return s + 0.5 * (v0 + vt) * (t - t0);
    }
    s += 0.5 * (v0 + v1) * (t1 - t0);
  }
  return s + v.back().second * (t - v.back().first);
}

RoadSurface Scene::road_from_states(const Table& states,
                                    const std::vector<std::pair<double, double>>& speed) const {
  const core::Model& m = *model_;
  const Impl& d = *impl_;
  std::vector<int> qc;
  for (int k = 0; k < m.nq(); ++k) {
    const int c = states.find("q:" + m.dof_name(k));
    if (c < 0)
      throw RenderError(states.file.string() + ": expected a column 'q:" + m.dof_name(k) + "'");
    qc.push_back(c);
  }
  // Tracks: the tyres' nominal lateral positions, within 5 cm.
  core::Data data(m);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
  core::forward_kinematics(m, data, q, Eigen::VectorXd::Zero(m.nv()));
  auto contact = [&](const Impl::Tyre& t) {
    Vec3 p = core::point_position(m, data, t.point);
    if (t.point_is_centre) p -= t.radius * t.up;
    return p;
  };
  RoadSurface road;
  std::vector<int> track_of;
  std::vector<int> input_col;
  for (const auto& t : d.tyres) {
    input_col.push_back(
        t.road_input >= 0
            ? states.find("u:" + m.inputs[static_cast<std::size_t>(t.road_input)].name)
            : -1);
    const double y = contact(t).y();
    int k = -1;
    for (std::size_t i = 0; i < road.tracks.size(); ++i)
      if (std::fabs(road.tracks[i].y - y) < 0.05) k = static_cast<int>(i);
    if (k < 0) {
      road.tracks.push_back({y, {}, {}});
      k = static_cast<int>(road.tracks.size()) - 1;
    }
    track_of.push_back(k);
  }
  std::vector<std::vector<std::pair<double, double>>> samples(road.tracks.size());
  for (const auto& row : states.rows) {
    for (int k = 0; k < m.nq(); ++k)
      q[k] = row[static_cast<std::size_t>(qc[static_cast<std::size_t>(k)])];
    core::forward_kinematics(m, data, q, Eigen::VectorXd::Zero(m.nv()));
    const double travel = road_travel(speed, row[0]);
    for (std::size_t i = 0; i < d.tyres.size(); ++i) {
      if (input_col[i] < 0) continue;
      samples[static_cast<std::size_t>(track_of[i])].push_back(
          {contact(d.tyres[i]).x() + travel, row[static_cast<std::size_t>(input_col[i])]});
    }
  }
  for (std::size_t k = 0; k < road.tracks.size(); ++k) {
    auto& sm = samples[k];
    std::sort(sm.begin(), sm.end());
    auto& tr = road.tracks[k];
    for (const auto& [sx, z] : sm)
      if (tr.s.empty() || sx > tr.s.back() + 1e-6) tr.s.push_back(sx), tr.z.push_back(z);
  }
  std::sort(road.tracks.begin(), road.tracks.end(),
            [](const RoadSurface::Track& a, const RoadSurface::Track& b) { return a.y < b.y; });
  road.tracks.erase(std::remove_if(road.tracks.begin(), road.tracks.end(),
                                   [](const RoadSurface::Track& t) { return t.s.empty(); }),
                    road.tracks.end());
  return road;
}

int Scene::tyre_count() const {
  return static_cast<int>(impl_->tyres.size());
}

std::vector<LinkSegment> Scene::link_segments(const Eigen::VectorXd& qr) const {
  const core::Model& m = *model_;
  const Impl& d = *impl_;
  core::Data data(m);
  core::forward_kinematics(m, data, qr, Eigen::VectorXd::Zero(m.nv()));
  std::vector<LinkSegment> out;
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    const int bi = static_cast<int>(b);
    if (d.ancestor_of_sprung[b] || d.has_visual[b]) continue;
    const auto& body = m.bodies[b];
    const core::Transform& X = data.pose[b];
    // Pivots in body coordinates: the joint at the body's origin; a revolute joint's pin.
    std::vector<Vec3> pivots;
    if (body.joint == core::JointType::Revolute && body.axis.norm() > 0 && body.parent >= 0 &&
        d.ancestor_of_sprung[static_cast<std::size_t>(body.parent)]) {
      const Vec3 a = body.axis.normalized();
      pivots = {pin_half_length * a, -pin_half_length * a};
    } else {
      pivots = {Vec3::Zero()};
    }
    std::vector<Vec3> ends;
    // The tyres' points (a contact on the road, a wheel centre inside the tyre) are not ends.
    for (std::size_t p = 0; p < m.points.size(); ++p)
      if (m.points[p].body == bi &&
          std::none_of(d.tyres.begin(), d.tyres.end(),
                       [&](const Impl::Tyre& t) { return t.point == static_cast<int>(p); }))
        ends.push_back(m.points[p].position);
    for (const auto& c : m.bodies)
      if (c.parent == bi) ends.push_back(c.X_tree.p);
    for (const Vec3& e : ends)
      for (const Vec3& pv : pivots) {
        if ((e - pv).norm() < 0.01 || e.norm() < 0.01) continue;
        out.push_back({bi, X.apply(pv), X.apply(e)});
      }
  }
  return out;
}

namespace {

// Tread block k of tyre radius r and width w, in the wheel's drawing frame (axle along z):
// the centre of the block on the tread, staggered left and right of the centre line.
Vec3 tread_block_centre(int k, double r, double w) {
  const double a = 2 * kPi * k / Scene::tread_blocks;
  const double z = (k % 2 ? 0.2 : -0.2) * w;
  return Vec3(r * std::cos(a), r * std::sin(a), z);
}

// The frame of tyre t's drawing (axle along z, origin at the wheel centre) for body pose X.
core::Transform tyre_frame(const core::Model& model, const core::Transform& X, const Vec3& up_world,
                           int point, double radius, bool point_is_centre) {
  const auto& pt = model.points[static_cast<std::size_t>(point)];
  const Vec3 up = X.R.transpose() * up_world;  // body coordinates
  core::Transform W;
  W.p = point_is_centre ? pt.position : Vec3(pt.position + radius * up);
  W.R = core::axis_rotation(Vec3::UnitX(), -kPi / 2);  // drawing z -> body y
  return X * W;
}

}  // namespace

std::vector<Vec3> Scene::tread_marks(const Eigen::VectorXd& qr, int i) const {
  const Impl& d = *impl_;
  const auto& t = d.tyres.at(static_cast<std::size_t>(i));
  core::Data data(*model_);
  core::forward_kinematics(*model_, data, qr, Eigen::VectorXd::Zero(model_->nv()));
  const int body = model_->points[static_cast<std::size_t>(t.point)].body;
  const core::Transform F =
      tyre_frame(*model_, body >= 0 ? data.pose[static_cast<std::size_t>(body)] : core::Transform(),
                 t.up, t.point, t.radius, t.point_is_centre);
  std::vector<Vec3> out;
  for (int k = 0; k < tread_blocks; ++k)
    out.push_back(F.apply(tread_block_centre(k, t.radius, d.options.tyre_width)));
  return out;
}

// --- drawing ------------------------------------------------------------------------------

namespace {

void color(const double rgb[3], double a = 1.0) {
  glColor4d(rgb[0], rgb[1], rgb[2], a);
}

void push(const core::Transform& T) {
  double m[16] = {T.R(0, 0), T.R(1, 0), T.R(2, 0), 0, T.R(0, 1), T.R(1, 1), T.R(2, 1), 0,
                  T.R(0, 2), T.R(1, 2), T.R(2, 2), 0, T.p.x(),   T.p.y(),   T.p.z(),   1};
  glPushMatrix();
  glMultMatrixd(m);
}

void box(const Vec3& lo, const Vec3& hi) {
  const Vec3 c[8] = {{lo.x(), lo.y(), lo.z()}, {hi.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), lo.z()},
                     {lo.x(), hi.y(), lo.z()}, {lo.x(), lo.y(), hi.z()}, {hi.x(), lo.y(), hi.z()},
                     {hi.x(), hi.y(), hi.z()}, {lo.x(), hi.y(), hi.z()}};
  const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                       {2, 3, 7, 6}, {1, 2, 6, 5}, {3, 0, 4, 7}};
  const Vec3 n[6] = {-Vec3::UnitZ(), Vec3::UnitZ(), -Vec3::UnitY(),
                     Vec3::UnitY(),  Vec3::UnitX(), -Vec3::UnitX()};
  glBegin(GL_QUADS);
  for (int i = 0; i < 6; ++i) {
    glNormal3d(n[i].x(), n[i].y(), n[i].z());
    for (int k = 0; k < 4; ++k) glVertex3d(c[f[i][k]].x(), c[f[i][k]].y(), c[f[i][k]].z());
  }
  glEnd();
}

// A tube about z from z0 to z1 with outer radius ro and, when ri > 0, a hole of radius ri
// (tyres); closed at both ends.
void tube(double ro, double ri, double z0, double z1, int segments = 40) {
  auto ring = [&](double r, double sign) {
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= segments; ++i) {
      const double a = 2 * kPi * i / segments, ca = std::cos(a), sa = std::sin(a);
      glNormal3d(sign * ca, sign * sa, 0);
      glVertex3d(r * ca, r * sa, z0);
      glVertex3d(r * ca, r * sa, z1);
    }
    glEnd();
  };
  ring(ro, 1);
  if (ri > 0) ring(ri, -1);
  for (const double z : {z0, z1}) {
    const double nz = z == z1 ? 1 : -1;
    glBegin(GL_QUAD_STRIP);
    glNormal3d(0, 0, nz);
    for (int i = 0; i <= segments; ++i) {
      const double a = 2 * kPi * i / segments, ca = std::cos(a), sa = std::sin(a);
      glVertex3d(ri * ca, ri * sa, z);
      glVertex3d(ro * ca, ro * sa, z);
    }
    glEnd();
  }
}

void sphere(double r, int n = 20) {
  for (int i = 0; i < n; ++i) {
    const double a0 = kPi * (double(i) / n - 0.5), a1 = kPi * (double(i + 1) / n - 0.5);
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= 2 * n; ++j) {
      const double b = kPi * j / n;
      for (const double a : {a0, a1}) {
        const Vec3 p(std::cos(a) * std::cos(b), std::cos(a) * std::sin(b), std::sin(a));
        glNormal3d(p.x(), p.y(), p.z());
        glVertex3d(r * p.x(), r * p.y(), r * p.z());
      }
    }
    glEnd();
  }
}

// A frame whose z axis runs from a to b.
core::Transform frame_along(const Vec3& a, const Vec3& b) {
  const Vec3 z = (b - a).normalized();
  const Vec3 x = z.unitOrthogonal(), y = z.cross(x);
  core::Transform T;
  T.R.col(0) = x, T.R.col(1) = y, T.R.col(2) = z;
  T.p = a;
  return T;
}

// A strut: a damper body on the lower half, a rod on the upper half, spring seats and a coil
// spring (a helix of wire) around both.
void strut(const Vec3& a, const Vec3& b, double scale) {
  const double len = (b - a).norm();
  if (len < 1e-9) return;
  push(frame_along(a, b));
  const double dark[3] = {0.22, 0.22, 0.24}, rod[3] = {0.82, 0.82, 0.85},
               coil[3] = {0.95, 0.5, 0.08};
  color(dark);
  tube(0.03 * scale, 0, 0, 0.55 * len, 16);
  color(rod);
  tube(0.012 * scale, 0, 0.5 * len, len, 12);
  const double rc = 0.055 * scale, wire = 0.009 * scale;
  color(dark);  // the spring seats
  tube(rc + 0.012 * scale, 0, 0.04 * len, 0.06 * len, 20);
  tube(rc + 0.012 * scale, 0, 0.94 * len, 0.96 * len, 20);
  color(coil);
  const int turns = 6, per_turn = 14;
  Vec3 prev(rc, 0, 0.06 * len);
  for (int i = 1; i <= turns * per_turn; ++i) {
    const double s = double(i) / (turns * per_turn), a2 = 2 * kPi * turns * s;
    const Vec3 p(rc * std::cos(a2), rc * std::sin(a2), (0.06 + 0.88 * s) * len);
    push(frame_along(prev, p));
    tube(wire, 0, 0, (p - prev).norm(), 6);
    glPopMatrix();
    prev = p;
  }
  glPopMatrix();
}

// A rod from a to b (suspension links) with a ball at each end.
void rod_between(const Vec3& a, const Vec3& b, double radius) {
  const double len = (b - a).norm();
  if (len < 1e-9) return;
  push(frame_along(a, b));
  tube(radius, 0, 0, len, 12);
  glPopMatrix();
  for (const Vec3& p : {a, b}) {
    glPushMatrix();
    glTranslated(p.x(), p.y(), p.z());
    sphere(1.5 * radius, 8);
    glPopMatrix();
  }
}

// A surface of revolution about z through the profile (radius, z), closed or open.
void revolve(const std::vector<std::pair<double, double>>& prof, int segments) {
  for (std::size_t j = 0; j + 1 < prof.size(); ++j) {
    const auto [r0, z0] = prof[j];
    const auto [r1, z1] = prof[j + 1];
    // The profile's normal in the (r, z) plane.
    double nr = z1 - z0, nz = -(r1 - r0);
    const double l = std::hypot(nr, nz);
    if (l < 1e-12) continue;
    nr /= l, nz /= l;
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= segments; ++i) {
      const double a = 2 * kPi * i / segments, ca = std::cos(a), sa = std::sin(a);
      glNormal3d(nr * ca, nr * sa, nz);
      glVertex3d(r0 * ca, r0 * sa, z0);
      glVertex3d(r1 * ca, r1 * sa, z1);
    }
    glEnd();
  }
}

// A tyre in its drawing frame (axle along z): rounded sidewalls, tread blocks (fixed in the
// wheel: they turn with its spin), a yellow mark on the outer sidewall, and a five-spoke rim.
void tyre_shape(double r, double w, bool shadow) {
  const double rr = 0.64 * r, h = 0.5 * w;
  if (!shadow) glColor3d(0.10, 0.10, 0.11);
  revolve({{rr, -0.42 * h},
           {0.80 * r, -h},
           {0.95 * r, -0.92 * h},
           {r, -0.75 * h},
           {r, 0.75 * h},
           {0.95 * r, 0.92 * h},
           {0.80 * r, h},
           {rr, 0.42 * h}},
          48);
  if (!shadow) glColor3d(0.24, 0.24, 0.25);
  for (int k = 0; k < Scene::tread_blocks; ++k) {
    const Vec3 c = tread_block_centre(k, r, w);
    const double a = std::atan2(c.y(), c.x());
    glPushMatrix();
    glRotated(a * 180 / kPi, 0, 0, 1);
    const double half_arc = 0.55 * kPi * r / Scene::tread_blocks;
    box(Vec3(r - 0.004, -half_arc, c.z() - 0.17 * w), Vec3(r + 0.012, half_arc, c.z() + 0.17 * w));
    glPopMatrix();
  }
  if (shadow) return;
  glColor3d(0.95, 0.78, 0.10);  // the sidewall mark, outboard (+z and -z both: either side)
  for (const double z : {-h - 0.002, h + 0.002}) {
    glBegin(GL_QUADS);
    glNormal3d(0, 0, z > 0 ? 1 : -1);
    glVertex3d(0.74 * r, -0.05 * r, z);
    glVertex3d(0.92 * r, -0.05 * r, z);
    glVertex3d(0.92 * r, 0.05 * r, z);
    glVertex3d(0.74 * r, 0.05 * r, z);
    glEnd();
  }
  glColor3d(0.72, 0.73, 0.76);  // rim: barrel, hub, spokes
  tube(rr, 0.58 * r, -0.38 * h, 0.38 * h, 40);
  tube(0.16 * r, 0, -0.42 * h, 0.42 * h, 16);
  for (int k = 0; k < 5; ++k) {
    glPushMatrix();
    glRotated(72.0 * k, 0, 0, 1);
    box(Vec3(0.14 * r, -0.05 * r, 0.2 * h), Vec3(0.6 * r, 0.05 * r, 0.36 * h));
    box(Vec3(0.14 * r, -0.05 * r, -0.36 * h), Vec3(0.6 * r, 0.05 * r, -0.2 * h));
    glPopMatrix();
  }
}

void check_gl(const char* what) {
  if (const GLenum e = glGetError(); e != GL_NO_ERROR)
    throw RenderError(std::string("OpenGL error ") + std::to_string(e) + " while " + what);
}

}  // namespace

Renderer::Renderer(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw RenderError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                      ": expected 1 to 16384 pixels each way");
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx)
    throw RenderError(
        "OSMesa: cannot create an offscreen OpenGL context (is libosmesa6 "
        "installed and working? scripts/install-deps.sh installs it)");
  context_ = ctx;
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(ctx);
    throw RenderError("OSMesa: cannot bind a " + std::to_string(width) + "x" +
                      std::to_string(height) + " colour buffer to the context");
  }
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 at the top, as images are stored
  if (!glGetString(GL_VERSION)) {
    OSMesaDestroyContext(ctx);
    throw RenderError("OSMesa: the context gives no OpenGL version; it is not usable");
  }
}

Renderer::~Renderer() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

Image Renderer::render(const Scene& scene, const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                       const View& view, double road_travel) {
  const core::Model& model = scene.model();
  const Scene::Impl& d = scene.impl();
  if (q.size() != model.nq() || u.size() != static_cast<Eigen::Index>(model.inputs.size()))
    throw RenderError("render: expected " + std::to_string(model.nq()) + " coordinates and " +
                      std::to_string(model.inputs.size()) + " inputs");
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                         width_, height_))
    throw RenderError("OSMesa: cannot make the context current");
  OSMesaPixelStore(OSMESA_Y_UP, 0);

  const double K = view.exaggeration;
  const Eigen::VectorXd qr = scene.rendered_q(q, K);
  core::Data data(model);
  core::forward_kinematics(model, data, qr, Eigen::VectorXd::Zero(model.nv()));
  const Camera cam = scene.camera(q, view, double(width_) / height_);

  glViewport(0, 0, width_, height_);
  glClearColor(0.80f, 0.86f, 0.93f, 1.0f);  // sky
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_CULL_FACE);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  const Mat4 P = cam.projection(double(width_) / height_), V = cam.view();
  glLoadMatrixd(P.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(V.data());

  // A key light from above, front right (it casts the shadows), a weaker fill light from the
  // other side and an ambient term; both sides lit so the inside of a tyre is not black.
  const Vec3 key = Vec3(0.25, -0.35, 1.0).normalized();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glEnable(GL_NORMALIZE);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  const GLfloat ambient[4] = {0.34f, 0.34f, 0.36f, 1}, diffuse[4] = {0.72f, 0.71f, 0.68f, 1},
                fill[4] = {0.22f, 0.23f, 0.26f, 1}, zero[4] = {0, 0, 0, 1},
                key_dir[4] = {float(key.x()), float(key.y()), float(key.z()), 0},
                fill_dir[4] = {-0.5f, 0.8f, 0.3f, 0};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, zero);
  glLightfv(GL_LIGHT0, GL_POSITION, key_dir);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);
  glLightfv(GL_LIGHT1, GL_SPECULAR, zero);
  glLightfv(GL_LIGHT1, GL_POSITION, fill_dir);
  check_gl("setting up the camera and lights");

  const double size = std::max(1.0, (d.hi - d.lo).head<2>().norm());
  const double gz = d.ground_z;
  const double ext = 4 * size;
  const Vec3 c = cam.target;
  const bool surface = !d.road.tracks.empty();
  auto road_z = [&](double x, double y) {
    return surface ? gz + K * d.road.height(x + road_travel, y) : gz;
  };

  // --- the road: verges, asphalt following the road heights, markings; pads otherwise.
  {
    const double yc = 0.5 * (d.lo.y() + d.hi.y());
    const double lane = std::max(2.2, 0.5 * (d.hi.y() - d.lo.y()) + 0.8);
    const double x0 = c.x() - ext, x1 = c.x() + ext;
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 2.0f);
    glColor3d(0.55, 0.62, 0.47);  // verges
    glBegin(GL_QUADS);
    glNormal3d(0, 0, 1);
    for (const auto& [ya, yb] :
         {std::pair{c.y() - ext, yc - lane}, std::pair{yc + lane, c.y() + ext}}) {
      glVertex3d(x0, ya, gz - 0.002);
      glVertex3d(x1, ya, gz - 0.002);
      glVertex3d(x1, yb, gz - 0.002);
      glVertex3d(x0, yb, gz - 0.002);
    }
    glEnd();
    // Asphalt: a grid whose heights are the road's, so bumps and the profile are visible.
    const int nx = surface ? std::clamp(static_cast<int>(2 * ext / 0.08), 50, 600) : 1;
    const int ny = surface ? 24 : 1;
    glColor3d(0.47, 0.47, 0.49);
    for (int j = 0; j < ny; ++j) {
      const double ya = yc - lane + 2 * lane * j / ny, yb = yc - lane + 2 * lane * (j + 1) / ny;
      glBegin(GL_QUAD_STRIP);
      for (int i = 0; i <= nx; ++i) {
        const double x = x0 + (x1 - x0) * i / nx;
        for (const double y : {yb, ya}) {  // counter-clockwise seen from above: front faces up
          const double h = 0.02;
          const double zx = road_z(x + h, y) - road_z(x - h, y),
                       zy = road_z(x, y + h) - road_z(x, y - h);
          glNormal3d(-zx, -zy, 2 * h);
          glVertex3d(x, y, road_z(x, y));
        }
      }
      glEnd();
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    // Markings: a solid edge line on the right, a dashed lane line on the left (3 m dashes every
    // 9 m of road), drawn on the surface.
    glColor3d(0.96, 0.96, 0.94);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -2.0f);
    auto stripe = [&](double xa, double xb, double y, double w) {
      const int n = std::max(1, static_cast<int>((xb - xa) / 0.1));
      glBegin(GL_QUAD_STRIP);
      glNormal3d(0, 0, 1);
      for (int i = 0; i <= n; ++i) {
        const double x = xa + (xb - xa) * i / n;
        glVertex3d(x, y + 0.5 * w, road_z(x, y + 0.5 * w) + 0.002);
        glVertex3d(x, y - 0.5 * w, road_z(x, y - 0.5 * w) + 0.002);
      }
      glEnd();
    };
    stripe(x0, x1, yc - lane + 0.25, 0.12);
    const double period = 9.0, dash = 3.0;
    for (double s0 = std::floor((x0 + road_travel) / period) * period; s0 < x1 + road_travel;
         s0 += period) {
      const double xa = std::max(x0, s0 - road_travel), xb = std::min(x1, s0 + dash - road_travel);
      if (xb > xa) stripe(xa, xb, yc + lane - 0.25, 0.12);
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    if (!surface) {
      // A pad under each tyre whose top is the (exaggerated) road height: a four-post rig.
      const double w = d.options.tyre_width;
      for (const auto& tp : d.tyres) {
        const auto& pt = model.points[static_cast<std::size_t>(tp.point)];
        const Vec3 at =
            pt.body >= 0 ? core::body_point_position(data, pt.body, pt.position) : pt.position;
        const double top = gz + K * (tp.road_input >= 0 ? u[tp.road_input] : 0.0);
        glColor3d(0.36, 0.37, 0.40);
        box(Vec3(at.x() - 1.2 * tp.radius, at.y() - 0.75 * w, std::min(top, gz) - 0.06),
            Vec3(at.x() + 1.2 * tp.radius, at.y() + 0.75 * w, top));
      }
    }
  }

  // --- the vehicle, drawn twice: flattened onto the ground as its shadow, then lit.
  const std::vector<int>& wheels = scene.wheel_bodies();
  const std::vector<LinkSegment> links = scene.link_segments(qr);
  const double w = d.options.tyre_width;
  const double strut_scale = std::clamp(size / 3.0, 0.6, 1.5);
  auto draw_vehicle = [&](bool shadow, bool translucent) {
    for (std::size_t i = 0; i < d.visuals.size(); ++i) {
      const auto& v = d.visuals[i];
      if (!shadow && (v.rgba[3] < 0.999) != translucent) continue;
      const core::Transform X =
          v.body >= 0 ? data.pose[static_cast<std::size_t>(v.body)] * v.origin : v.origin;
      push(X);
      glColor4d(v.rgba[0], v.rgba[1], v.rgba[2], v.rgba[3]);
      switch (v.shape) {
        case vehicles::Visual::Shape::Box:
          box(-0.5 * v.size, 0.5 * v.size);
          break;
        case vehicles::Visual::Shape::Cylinder:
          tube(v.radius, 0, -0.5 * v.length, 0.5 * v.length);
          break;
        case vehicles::Visual::Shape::Sphere:
          sphere(v.radius);
          break;
        case vehicles::Visual::Shape::Mesh:
          glBegin(GL_TRIANGLES);
          for (const auto& tri : d.meshes[i])
            for (int k = 0; k < 3; ++k) {
              glNormal3d(tri.n[k].x(), tri.n[k].y(), tri.n[k].z());
              glVertex3d(tri.p[k].x(), tri.p[k].y(), tri.p[k].z());
            }
          glEnd();
          break;
      }
      glPopMatrix();
    }
    if (translucent) return;
    for (const auto& t : d.tyres) {  // default tyres, about the body's lateral axis
      const auto& pt = model.points[static_cast<std::size_t>(t.point)];
      if (pt.body < 0 || d.has_visual[static_cast<std::size_t>(pt.body)]) continue;
      push(tyre_frame(model, data.pose[static_cast<std::size_t>(pt.body)], t.up, t.point, t.radius,
                      t.point_is_centre));
      tyre_shape(t.radius, w, shadow);
      glPopMatrix();
    }
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
      const auto& body = model.bodies[b];
      const int bi = static_cast<int>(b);
      if (d.has_visual[b] || body.mass <= 0 ||
          std::find(wheels.begin(), wheels.end(), bi) != wheels.end() || !d.ancestor_of_sprung[b])
        continue;
      push(data.pose[b]);
      glColor3d(0.20, 0.35, 0.80);
      box(d.boxes[b].first, d.boxes[b].second);
      glPopMatrix();
    }
    glColor3d(0.40, 0.42, 0.46);  // suspension links and uprights
    for (const auto& l : links) rod_between(l.a, l.b, 0.016 * strut_scale);
    for (const auto* st : d.struts) {
      const Vec3 a = core::point_position(model, data, st->params().point1);
      const Vec3 b = core::point_position(model, data, st->params().point2);
      strut(a, b, strut_scale);
    }
  };

  // Shadows: the vehicle projected along the key light onto the ground plane, blended once per
  // pixel (stencil), under the lit geometry. The lights are black and the material's alpha
  // gives the darkening, so the shapes' own colours do not matter here.
  {
    Mat4 S = Mat4::Identity();
    S(0, 2) = -key.x() / key.z();
    S(0, 3) = key.x() / key.z() * gz;
    S(1, 2) = -key.y() / key.z();
    S(1, 3) = key.y() / key.z() * gz;
    S(2, 2) = 0;
    S(2, 3) = gz + 0.003;
    glPushMatrix();
    glMultMatrixd(S.data());
    glDisable(GL_COLOR_MATERIAL);
    const GLfloat shade[4] = {0, 0, 0, 0.42f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, shade);
    GLfloat no_ambient[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, no_ambient);
    glDisable(GL_LIGHT0);
    glDisable(GL_LIGHT1);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glDepthMask(GL_FALSE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-2.0f, -4.0f);
    draw_vehicle(true, false);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDepthMask(GL_TRUE);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_COLOR_MATERIAL);
    glPopMatrix();
  }
  draw_vehicle(false, false);
  // Translucent visuals (the car body shell) last, back faces then front faces, so the
  // suspension inside stays visible.
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glEnable(GL_CULL_FACE);
  for (const GLenum face : {GL_FRONT, GL_BACK}) {
    glCullFace(face);
    draw_vehicle(false, true);
  }
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  check_gl("drawing the scene");
  glFinish();
  check_gl("finishing the frame");

  Image img(width_, height_);
  for (std::size_t i = 0, n = static_cast<std::size_t>(width_) * height_; i < n; ++i) {
    img.rgb[3 * i] = buffer_[4 * i];
    img.rgb[3 * i + 1] = buffer_[4 * i + 1];
    img.rgb[3 * i + 2] = buffer_[4 * i + 2];
  }
  return img;
}

}  // namespace vsim::render
