#include "mujoco_full_car.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#ifdef VSIM_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace vsim::bench {

#ifndef VSIM_HAVE_MUJOCO

MujocoResult run_mujoco_full_car(const std::map<std::string, double>&, const HandcodedInputs&,
                                 double, double, double, const std::string&) {
  return {};
}
std::string mujoco_version() {
  return "not built";
}

#else

namespace {

double get(const std::map<std::string, double>& p, const std::string& key) {
  auto it = p.find(key);
  if (it == p.end()) throw std::invalid_argument("run_mujoco_full_car: missing parameter " + key);
  return it->second;
}

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

// Corners as in full_car.urdf: 1 front right (lf, -tf), 2 front left (lf, tf), 3 rear right
// (-lr, -tr), 4 rear left (-lr, tr); sprung body at 2 r, unsprung masses at r.
std::string mjcf(const std::map<std::string, double>& p, double h) {
  const double lf = get(p, "lf"), lr = get(p, "lr"), tf = get(p, "tf"), tr = get(p, "tr");
  const double r = p.count("r") ? p.at("r") : 0.3;
  const double x[4] = {lf, lf, -lr, -lr}, y[4] = {-tf, tf, -tr, tr};
  const double m[4] = {get(p, "mf"), get(p, "mf"), get(p, "mr"), get(p, "mr")};
  const double k[4] = {get(p, "kf"), get(p, "kf"), get(p, "kr"), get(p, "kr")};
  const double c[4] = {get(p, "cf"), get(p, "cf"), get(p, "cr"), get(p, "cr")};
  const double kt[4] = {get(p, "ktf"), get(p, "ktf"), get(p, "ktr"), get(p, "ktr")};
  const double Iphi = get(p, "Iphi"), Itheta = get(p, "Itheta");
  std::string s = "<mujoco model=\"full_car\">\n<compiler angle=\"radian\"/>\n";
  s += "<option timestep=\"" + num(h) + "\" integrator=\"RK4\" gravity=\"0 0 0\"/>\n";
  s += "<worldbody>\n<body name=\"sprung\" pos=\"0 0 " + num(2 * r) + "\">\n";
  s += "<joint name=\"zs\" type=\"slide\" axis=\"0 0 1\"/>\n";
  s += "<joint name=\"ztheta\" type=\"hinge\" axis=\"0 1 0\"/>\n";
  s += "<joint name=\"zphi\" type=\"hinge\" axis=\"-1 0 0\"/>\n";
  s += "<inertial pos=\"0 0 0\" mass=\"" + num(get(p, "ms")) + "\" diaginertia=\"" + num(Iphi) +
       " " + num(Itheta) + " " + num(Itheta + Iphi) + "\"/>\n";
  for (int i = 0; i < 4; ++i)
    s += "<site name=\"top" + std::to_string(i + 1) + "\" pos=\"" + num(x[i]) + " " + num(y[i]) +
         " 0\"/>\n";
  s += "</body>\n";
  for (int i = 0; i < 4; ++i) {
    const std::string n = std::to_string(i + 1);
    s += "<body name=\"unsprung" + n + "\" pos=\"" + num(x[i]) + " " + num(y[i]) + " " + num(r) +
         "\">\n<joint name=\"zu" + n + "\" type=\"slide\" axis=\"0 0 1\" stiffness=\"" +
         num(kt[i]) + "\"/>\n<inertial pos=\"0 0 0\" mass=\"" + num(m[i]) +
         "\" diaginertia=\"1e-3 1e-3 1e-3\"/>\n<site name=\"bottom" + n +
         "\" pos=\"0 0 0\"/>\n</body>\n";
  }
  s += "</worldbody>\n<tendon>\n";
  for (int i = 0; i < 4; ++i) {
    const std::string n = std::to_string(i + 1);
    s += "<spatial name=\"strut" + n + "\" stiffness=\"" + num(k[i]) + "\" damping=\"" + num(c[i]) +
         "\"><site site=\"bottom" + n + "\"/><site site=\"top" + n + "\"/></spatial>\n";
  }
  s += "</tendon>\n</mujoco>\n";
  return s;
}

struct Owned {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  ~Owned() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

}  // namespace

std::string mujoco_version() {
  char b[32];
  const int v = mj_version();
  std::snprintf(b, sizeof b, "MuJoCo %d.%d.%d", v / 100, (v / 10) % 10, v % 10);
  return b;
}

MujocoResult run_mujoco_full_car(const std::map<std::string, double>& params,
                                 const HandcodedInputs& in, double t_end, double dt_out, double h,
                                 const std::string& scratch_dir) {
  const std::string file = scratch_dir + "/mujoco_full_car.xml";
  {
    std::ofstream f(file);
    f << mjcf(params, h);
    if (!f) throw std::runtime_error(file + ": cannot write");
  }
  Owned o;
  char err[1000] = "";
  o.m = mj_loadXML(file.c_str(), nullptr, err, sizeof err);
  if (!o.m) throw std::runtime_error("MuJoCo: " + std::string(err));
  o.d = mj_makeData(o.m);
  mjModel* m = o.m;
  mjData* d = o.d;
  const int body = mj_name2id(m, mjOBJ_BODY, "sprung");
  int zu_adr[4], strut[4];
  for (int i = 0; i < 4; ++i) {
    const std::string n = std::to_string(i + 1);
    zu_adr[i] = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, ("zu" + n).c_str())];
    strut[i] = mj_name2id(m, mjOBJ_TENDON, ("strut" + n).c_str());
  }
  double rest[4];
  for (int i = 0; i < 4; ++i) rest[i] = m->tendon_lengthspring[strut[i]];
  auto table = [&](const char* name, double t) {
    auto it = in.tables.find(name);
    return it == in.tables.end() ? 0.0 : it->second.at(t);
  };
  const char* zr[4] = {"zr1", "zr2", "zr3", "zr4"};
  const char* u[4] = {"u1", "u2", "u3", "u4"};
  const double wn = get(params, "wn"), two_dwn = 2 * get(params, "delta") * wn;
  double e[4] = {}, ed[4] = {};  // Sharp actuators: e'' = wn^2 (u - e) - 2 delta wn e'

  MujocoResult res;
  res.built = true;
  const long n_steps = std::lround(t_end / h);
  const long every = std::max(1L, std::lround(dt_out / h));
  auto record = [&](long step) {
    res.times.push_back(static_cast<double>(step) * h);
    res.zs_ztheta_zphi.push_back({d->qpos[0], d->qpos[1], d->qpos[2]});
  };
  record(0);
  for (long s = 0; s < n_steps; ++s) {
    const double t = static_cast<double>(s) * h;
    for (int i = 0; i < 4; ++i) {
      m->qpos_spring[zu_adr[i]] = table(zr[i], t);
      m->tendon_lengthspring[strut[i]] = rest[i] + e[i];
    }
    // Moments about world axes (the model's vsim:moment, frame world): Ttheta about +Y, Tphi
    // about -X.
    d->xfrc_applied[6 * body + 3] = -table("Tphi", t);
    d->xfrc_applied[6 * body + 4] = table("Ttheta", t);
    d->xfrc_applied[6 * body + 2] = table("Fs", t);
    mj_step(m, d);
    // The actuator filter, RK4 with the command held over the step (as MuJoCo's inputs).
    for (int i = 0; i < 4; ++i) {
      const double ui = table(u[i], t);
      auto f = [&](double x, double v, double& dx, double& dv) {
        dx = v;
        dv = wn * wn * (ui - x) - two_dwn * v;
      };
      double k1x, k1v, k2x, k2v, k3x, k3v, k4x, k4v;
      f(e[i], ed[i], k1x, k1v);
      f(e[i] + 0.5 * h * k1x, ed[i] + 0.5 * h * k1v, k2x, k2v);
      f(e[i] + 0.5 * h * k2x, ed[i] + 0.5 * h * k2v, k3x, k3v);
      f(e[i] + h * k3x, ed[i] + h * k3v, k4x, k4v);
      e[i] += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
      ed[i] += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
    ++res.steps;
    if ((s + 1) % every == 0) record(s + 1);
  }
  return res;
}

#endif

}  // namespace vsim::bench
