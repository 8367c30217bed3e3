// Hand-coded double-wishbone full car (double_wishbone_full.urdf, thesis Ch. 8.2 / F.2). See
// handcoded_dw_full.hpp. Coordinates q = [zs, theta, phi, (a_i, b_i, c_i) for corners 1..4]:
// heave, pitch about +Y, then roll about the body +X (R = Ry(theta) Rx(phi)); per corner the
// upper-wishbone, lower-wishbone and upright-on-upper pin angles about the body X axis. Every
// corner has the lateral geometry of spec M8 (side 1, mirrored in Y for the left corners 2, 4)
// at X = +lf (front) or -lr (rear). Masses: the sprung body (ms at its origin, diagonal inertia
// Iphi, Itheta, Itheta + Iphi) and the uprights (m_i at P_i, isotropic inertia I_i); the
// wishbones are massless. The loop of corner i closes D_lower = D_upright in the body's (Y, Z).
//
// Equations of motion by d'Alembert: sum over bodies of J^T (m a) and the rotational terms in
// closed form, with the accelerations a of the upright centres from second-order Taylor jets of
// q(tau) = q + v tau + v' tau^2 / 2 (so a = J v' + J' v exactly). The Newton matrix is exact:
// forward-mode dual numbers through the same code for the q, v and actuator columns, closed
// form for the rest.
#include "handcoded_dw_full.hpp"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <type_traits>

namespace vsim::bench {
namespace {

constexpr int kC = 4;            // corners
constexpr int kNq = 3 + 3 * kC;  // 15 coordinates
constexpr int kNg = 2 * kC;      // 8 position constraints
constexpr int kV = kNq, kE = 2 * kNq, kEd = kE + kC, kL = kEd + kC, kMu = kL + kNg;
constexpr int kN = kMu + kNg;      // 54
constexpr int kND = 2 * kNq + kC;  // dual directions: q, v, e
constexpr int kNw = 11;            // Fs, Ttheta, Tphi, zr1..zr4, u1..u4
const std::array<const char*, kNw> kInputNames = {"Fs",  "Ttheta", "Tphi", "zr1", "zr2", "zr3",
                                                  "zr4", "u1",     "u2",   "u3",  "u4"};
constexpr double kZ0 = 0.35;  // body origin height at the nominal configuration

// ---- forward-mode dual numbers ------------------------------------------------------------
struct Dual {
  double v = 0.0;
  std::array<double, kND> d{};
  Dual() = default;
  Dual(double x) : v(x) {}  // NOLINT: constants promote implicitly
};
inline Dual operator+(Dual a, const Dual& b) {
  a.v += b.v;
  for (int i = 0; i < kND; ++i) a.d[i] += b.d[i];
  return a;
}
inline Dual operator-(Dual a, const Dual& b) {
  a.v -= b.v;
  for (int i = 0; i < kND; ++i) a.d[i] -= b.d[i];
  return a;
}
inline Dual operator-(Dual a) {
  a.v = -a.v;
  for (int i = 0; i < kND; ++i) a.d[i] = -a.d[i];
  return a;
}
inline Dual operator*(const Dual& a, const Dual& b) {
  Dual r(a.v * b.v);
  for (int i = 0; i < kND; ++i) r.d[i] = a.d[i] * b.v + a.v * b.d[i];
  return r;
}
inline Dual operator/(const Dual& a, const Dual& b) {
  Dual r(a.v / b.v);
  for (int i = 0; i < kND; ++i) r.d[i] = (a.d[i] - r.v * b.d[i]) / b.v;
  return r;
}
inline Dual operator+(Dual a, double b) {
  return a.v += b, a;
}
inline Dual operator+(double b, Dual a) {
  return a.v += b, a;
}
inline Dual operator-(Dual a, double b) {
  return a.v -= b, a;
}
inline Dual operator-(double b, const Dual& a) {
  return Dual(b) - a;
}
inline Dual operator*(Dual a, double b) {
  a.v *= b;
  for (int i = 0; i < kND; ++i) a.d[i] *= b;
  return a;
}
inline Dual operator*(double b, const Dual& a) {
  return a * b;
}
inline Dual sin(const Dual& a) {
  Dual r(std::sin(a.v));
  const double c = std::cos(a.v);
  for (int i = 0; i < kND; ++i) r.d[i] = c * a.d[i];
  return r;
}
inline Dual cos(const Dual& a) {
  Dual r(std::cos(a.v));
  const double s = -std::sin(a.v);
  for (int i = 0; i < kND; ++i) r.d[i] = s * a.d[i];
  return r;
}
inline Dual sqrt(const Dual& a) {
  Dual r(std::sqrt(a.v));
  for (int i = 0; i < kND; ++i) r.d[i] = a.d[i] / (2.0 * r.v);
  return r;
}
inline double val(double x) {
  return x;
}
inline double val(const Dual& x) {
  return x.v;
}

// ---- second-order Taylor jets in time: (x, x', x'') ---------------------------------------
template <class S>
struct Jet {
  S x, d1, d2;
};
template <class S>
Jet<S> operator+(const Jet<S>& a, const Jet<S>& b) {
  return {a.x + b.x, a.d1 + b.d1, a.d2 + b.d2};
}
template <class S>
Jet<S> operator-(const Jet<S>& a, const Jet<S>& b) {
  return {a.x - b.x, a.d1 - b.d1, a.d2 - b.d2};
}
template <class S>
Jet<S> operator*(const Jet<S>& a, const Jet<S>& b) {
  return {a.x * b.x, a.d1 * b.x + a.x * b.d1, a.d2 * b.x + 2.0 * (a.d1 * b.d1) + a.x * b.d2};
}
template <class S>
Jet<S> scale(double k, const Jet<S>& a) {
  return {k * a.x, k * a.d1, k * a.d2};
}
template <class S>
Jet<S> jsin(const Jet<S>& a) {
  using std::cos;
  using std::sin;
  const S s = sin(a.x), c = cos(a.x);
  return {s, c * a.d1, c * a.d2 - s * (a.d1 * a.d1)};
}
template <class S>
Jet<S> jcos(const Jet<S>& a) {
  using std::cos;
  using std::sin;
  const S s = sin(a.x), c = cos(a.x);
  return {c, -(s * a.d1), -(s * a.d2) - c * (a.d1 * a.d1)};
}
template <class S>
Jet<S> jconst(double k) {
  return {S(k), S(0.0), S(0.0)};
}

// ---- geometry (spec M8 side 1 in the body's (Y, Z); the left corners mirror Y) -------------
struct V2 {
  double y, z;
};
const V2 kB0{-0.94, 0.05}, kA0{-1.0, -0.25}, kR0{-1.04, 0.25};
const V2 kC_B{-0.46, -0.20}, kD_A{-0.40, 0.0};
const V2 kP_C{-0.10, -0.05}, kS_C{0.0, -0.05}, kT_C{-0.10, -0.20}, kD_C{0.0, -0.10};

struct Corner {
  double X, sy;  // X position and the Y sign (-1 right, +1 left)
  double m, I, k, c, kt, L0, Tz0, Pz0;
  V2 B0, A0, R0, C_B, D_A, P_C, S_C, T_C, D_C;
};

struct Params {
  double ms, Ix, Iy, Iz, wn, delta;
  std::array<Corner, kC> corner;
};

V2 mirror(const V2& r, double sy) {
  return {sy * -r.y, r.z};
}  // side 1 has Y < 0

template <class S>
struct R2 {
  S y, z;
};
template <class S>
R2<S> rot(const S& c, const S& s, const V2& r) {
  return {c * r.y - s * r.z, s * r.y + c * r.z};
}
template <class S>
R2<S> perp(const R2<S>& r) {
  return {-r.z, r.y};
}

// A point of the upright in the body frame, as a jet, for upper angle a and upright angle
// p = a + c: (X, B0 + rot(a) C_B + rot(p) r).
template <class S>
void upright_point_jet(const Corner& k, const Jet<S>& ca, const Jet<S>& sa, const Jet<S>& cp,
                       const Jet<S>& sp, const V2& r, Jet<S>& Y, Jet<S>& Z) {
  Y = jconst<S>(k.B0.y) + scale(k.C_B.y, ca) - scale(k.C_B.z, sa) + scale(r.y, cp) - scale(r.z, sp);
  Z = jconst<S>(k.B0.z) + scale(k.C_B.y, sa) + scale(k.C_B.z, ca) + scale(r.y, sp) + scale(r.z, cp);
}

// Everything at (q, v, e, v'): the generalised inertia forces (M v' + h) in `inertia`, the
// applied forces Q, the constraints g, G, the bias g'' at v' = 0, the mass matrix M (values)
// and the outputs.
template <class S>
struct Terms {
  S inertia[kNq], Q[kNq], g[kNg], G[kNg][kNq], gdd0[kNg];
  double M[kNq][kNq];
  S zu[kC], D[kC];
};

template <class S>
void evaluate(const Params& p, const S* q, const S* v, const S* e, const double* vp,
              const double* w, Terms<S>& o) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  for (int i = 0; i < kNq; ++i) {
    o.inertia[i] = S(0.0), o.Q[i] = S(0.0);
    for (int j = 0; j < kNq; ++j) o.M[i][j] = 0.0;
  }
  for (int r = 0; r < kNg; ++r)
    for (int j = 0; j < kNq; ++j) o.G[r][j] = S(0.0);
  // Sprung body.
  const S th = q[1], ph = q[2], thd = v[1], phd = v[2];
  const S ct = cos(th), st = sin(th), cph = cos(ph), sph = sin(ph);
  const double thdd = vp[1], phdd = vp[2];
  o.inertia[0] = p.ms * vp[0];
  o.M[0][0] += p.ms;
  {
    const S wx = phd, wy = thd * cph, wz = -(thd * sph);
    const S ax = S(phdd), ay = thdd * cph - thd * phd * sph, az = -(thdd * sph) - thd * phd * cph;
    const S tx = p.Ix * ax + (p.Iz - p.Iy) * (wy * wz);
    const S ty = p.Iy * ay + (p.Ix - p.Iz) * (wz * wx);
    const S tz = p.Iz * az + (p.Iy - p.Ix) * (wx * wy);
    o.inertia[1] = o.inertia[1] + ty * cph - tz * sph;
    o.inertia[2] = o.inertia[2] + tx;
    const double c2 = val(cph) * val(cph), s2 = val(sph) * val(sph);
    o.M[1][1] += p.Iy * c2 + p.Iz * s2;
    o.M[2][2] += p.Ix;
  }
  // Loads: Fs up at the body origin; Ttheta about the world Y and Tphi about the world X (the
  // model's vsim:moment elements, frame world), projected on the angular-velocity Jacobian
  // (theta: e_Y; phi: Ry(theta) e_X).
  o.Q[0] = o.Q[0] + w[0];
  o.Q[1] = o.Q[1] + w[1];
  o.Q[2] = o.Q[2] + w[2] * ct;

  // Time jets of the body angles (q + v tau + v' tau^2 / 2).
  const Jet<S> jth{th, thd, S(thdd)}, jph{ph, phd, S(phdd)};
  const Jet<S> jct = jcos(jth), jst = jsin(jth), jcph = jcos(jph), jsph = jsin(jph);

  for (int i = 0; i < kC; ++i) {
    const Corner& k = p.corner[static_cast<std::size_t>(i)];
    const int ia = 3 + 3 * i, ib = ia + 1, ic = ia + 2;
    const S a = q[ia], b = q[ib], c = q[ic], ad = v[ia], bd = v[ib], cd = v[ic];
    const S ca = cos(a), sa = sin(a), cb = cos(b), sb = sin(b);
    const S pa = a + c, cpa = cos(pa), spa = sin(pa);
    const R2<S> uC = rot(ca, sa, k.C_B), lD = rot(cb, sb, k.D_A);
    const R2<S> wP = rot(cpa, spa, k.P_C), wS = rot(cpa, spa, k.S_C), wT = rot(cpa, spa, k.T_C),
                wD = rot(cpa, spa, k.D_C);
    const R2<S> nC = perp(uC), nP = perp(wP), nS = perp(wS), nT = perp(wT), nD = perp(wD),
                nL = perp(lD);

    // Loop: g = D_lower - D_upright in the body's (Y, Z).
    const int r0 = 2 * i, r1 = r0 + 1;
    o.g[r0] = k.A0.y + lD.y - (k.B0.y + uC.y + wD.y);
    o.g[r1] = k.A0.z + lD.z - (k.B0.z + uC.z + wD.z);
    o.G[r0][ia] = -(nC.y + nD.y), o.G[r0][ib] = nL.y, o.G[r0][ic] = -nD.y;
    o.G[r1][ia] = -(nC.z + nD.z), o.G[r1][ib] = nL.z, o.G[r1][ic] = -nD.z;
    const S pd = ad + cd, ad2 = ad * ad, bd2 = bd * bd, pd2 = pd * pd;
    o.gdd0[r0] = -(lD.y * bd2) + uC.y * ad2 + wD.y * pd2;
    o.gdd0[r1] = -(lD.z * bd2) + uC.z * ad2 + wD.z * pd2;

    // Upright centre P: body-frame (X, Y, Z), the columns of dP_world/dq over (zs, theta, phi,
    // a, c), and its world acceleration from the jets.
    const S Y = k.B0.y + uC.y + wP.y, Z = k.B0.z + uC.z + wP.z;
    const S Y1 = cph * Y - sph * Z, Z1 = sph * Y + cph * Z;
    auto body_dir = [&](const R2<S>& d, S out[3]) {  // Ry Rx (0, d.y, d.z)
      const S zz = sph * d.y + cph * d.z;
      out[0] = st * zz, out[1] = cph * d.y - sph * d.z, out[2] = ct * zz;
    };
    S col[5][3];
    col[0][0] = S(0.0), col[0][1] = S(0.0), col[0][2] = S(1.0);
    col[1][0] = -(st * k.X) + ct * Z1, col[1][1] = S(0.0), col[1][2] = -(ct * k.X) - st * Z1;
    col[2][0] = st * Y1, col[2][1] = -Z1, col[2][2] = ct * Y1;
    body_dir(R2<S>{nC.y + nP.y, nC.z + nP.z}, col[3]);
    body_dir(nP, col[4]);
    const int idx[5] = {0, 1, 2, ia, ic};

    const Jet<S> ja{a, ad, S(vp[ia])}, jpa{pa, pd, S(vp[ia] + vp[ic])};
    Jet<S> JY, JZ;
    upright_point_jet(k, jcos(ja), jsin(ja), jcos(jpa), jsin(jpa), k.P_C, JY, JZ);
    const Jet<S> JY1 = jcph * JY - jsph * JZ, JZ1 = jsph * JY + jcph * JZ;
    const Jet<S> jX = jconst<S>(k.X);
    const S acc[3] = {(jct * jX + jst * JZ1).d2, JY1.d2,
                      S(vp[0]) + (jconst<S>(0.0) - jst * jX + jct * JZ1).d2};
    for (int r = 0; r < 5; ++r) {
      o.inertia[idx[r]] =
          o.inertia[idx[r]] + k.m * (col[r][0] * acc[0] + col[r][1] * acc[1] + col[r][2] * acc[2]);
      for (int s = 0; s < 5; ++s)
        o.M[idx[r]][idx[s]] +=
            k.m * (val(col[r][0]) * val(col[s][0]) + val(col[r][1]) * val(col[s][1]) +
                   val(col[r][2]) * val(col[s][2]));
    }
    // Upright rotation (isotropic I): theta-dot e_Y + (phi + a + c)-dot n, n = Ry e_X.
    o.inertia[1] = o.inertia[1] + k.I * thdd;
    const double sum_dd = phdd + vp[ia] + vp[ic];
    const int rot_idx[3] = {2, ia, ic};
    o.M[1][1] += k.I;
    for (int r = 0; r < 3; ++r) {
      o.inertia[rot_idx[r]] = o.inertia[rot_idx[r]] + k.I * sum_dd;
      for (int s = 0; s < 3; ++s) o.M[rot_idx[r]][rot_idx[s]] += k.I;
    }

    // Strut R (body) - S (upright), both in the body frame: f = -k (L - L0 - e) - c L'.
    const R2<S> SR{k.B0.y + uC.y + wS.y - k.R0.y, k.B0.z + uC.z + wS.z - k.R0.z};
    const S L = sqrt(SR.y * SR.y + SR.z * SR.z);
    const R2<S> un{SR.y / L, SR.z / L};
    const S dLa = un.y * (nC.y + nS.y) + un.z * (nC.z + nS.z), dLc = un.y * nS.y + un.z * nS.z;
    const S Ld = dLa * ad + dLc * cd;
    const S f = -(k.k * (L - k.L0 - e[i])) - k.c * Ld;
    o.Q[ia] = o.Q[ia] + f * dLa;
    o.Q[ic] = o.Q[ic] + f * dLc;
    o.D[i] = L - k.L0;

    // Tyre: vertical spring at T, F = kt (zr - (T_z - T_z0)).
    const S YT = k.B0.y + uC.y + wT.y, ZT = k.B0.z + uC.z + wT.z;
    const S Y1T = cph * YT - sph * ZT, Z1T = sph * YT + cph * ZT;
    const S Tz = kZ0 + q[0] - st * k.X + ct * Z1T;
    const S Ft = k.kt * (w[3 + i] - (Tz - k.Tz0));
    S dir[3];
    o.Q[0] = o.Q[0] + Ft;
    o.Q[1] = o.Q[1] + Ft * (-(ct * k.X) - st * Z1T);
    o.Q[2] = o.Q[2] + Ft * (ct * Y1T);
    body_dir(R2<S>{nC.y + nT.y, nC.z + nT.z}, dir);
    o.Q[ia] = o.Q[ia] + Ft * dir[2];
    body_dir(nT, dir);
    o.Q[ic] = o.Q[ic] + Ft * dir[2];

    o.zu[i] = kZ0 + q[0] - st * k.X + ct * Z1 - k.Pz0;
  }
}

struct Model {
  Params p;
  double ta = 0.0, w0[kNw] = {}, slope[kNw] = {};
  void inputs(double t, double* w) const {
    for (int j = 0; j < kNw; ++j) w[j] = w0[j] + slope[j] * (t - ta);
  }
};

// The q, v, lambda, mu rows of F for scalar S (q, v, e of type S; the rest double).
template <class S>
void mechanical_rows(const Params& p, const S* q, const S* v, const S* e, const double* lam,
                     const double* mu, const double* qp, const double* vp, const double* w, S* F,
                     Terms<S>& o) {
  evaluate(p, q, v, e, vp, w, o);
  for (int i = 0; i < kNq; ++i) {
    S rq = qp[i] - v[i], rv = o.inertia[i] - o.Q[i];
    for (int k = 0; k < kNg; ++k) {
      rq = rq + o.G[k][i] * mu[k];
      rv = rv + o.G[k][i] * lam[k];
    }
    F[i] = rq;
    F[kV + i] = rv;
  }
  for (int k = 0; k < kNg; ++k) {
    S gv = S(0.0);
    for (int j = 0; j < kNq; ++j) gv = gv + o.G[k][j] * v[j];
    F[kL + k] = o.g[k];
    F[kMu + k] = gv;
  }
}

int residual(sunrealtype t, N_Vector yy, N_Vector yd, N_Vector rr, void* user) {
  const Model& m = *static_cast<const Model*>(user);
  const double* y = N_VGetArrayPointer(yy);
  const double* yp = N_VGetArrayPointer(yd);
  double* F = N_VGetArrayPointer(rr);
  double w[kNw];
  m.inputs(t, w);
  Terms<double> o;
  mechanical_rows(m.p, y, y + kV, y + kE, y + kL, y + kMu, yp, yp + kV, w, F, o);
  const double wn2 = m.p.wn * m.p.wn, two_dwn = 2 * m.p.delta * m.p.wn;
  for (int i = 0; i < kC; ++i) {
    F[kE + i] = yp[kE + i] - y[kEd + i];
    F[kEd + i] = yp[kEd + i] + two_dwn * y[kEd + i] + wn2 * (y[kE + i] - w[7 + i]);
  }
  return 0;
}

int jacobian(sunrealtype t, sunrealtype cj, N_Vector yy, N_Vector yd, N_Vector, SUNMatrix J,
             void* user, N_Vector, N_Vector, N_Vector) {
  const Model& m = *static_cast<const Model*>(user);
  const double* y = N_VGetArrayPointer(yy);
  const double* yp = N_VGetArrayPointer(yd);
  double w[kNw];
  m.inputs(t, w);
  Dual x[kND];
  for (int i = 0; i < kND; ++i) {
    x[i] = Dual(y[i]);  // q, v, e are y[0 .. kND)
    x[i].d[static_cast<std::size_t>(i)] = 1.0;
  }
  static thread_local Dual F[kN];
  static thread_local Terms<Dual> o;
  mechanical_rows(m.p, x, x + kV, x + kE, y + kL, y + kMu, yp, yp + kV, w, F, o);
  SUNMatZero(J);
  auto rows = {std::pair{0, kE}, std::pair{kL, kN}};
  for (const auto& [r0, r1] : rows)
    for (int r = r0; r < r1; ++r)
      for (int c = 0; c < kND; ++c) SM_ELEMENT_D(J, r, c) = F[r].d[static_cast<std::size_t>(c)];
  for (int i = 0; i < kNq; ++i) {
    SM_ELEMENT_D(J, i, i) += cj;
    for (int j = 0; j < kNq; ++j) SM_ELEMENT_D(J, kV + i, kV + j) += cj * o.M[i][j];
    for (int k = 0; k < kNg; ++k) {
      SM_ELEMENT_D(J, i, kMu + k) = o.G[k][i].v;
      SM_ELEMENT_D(J, kV + i, kL + k) = o.G[k][i].v;
    }
  }
  const double wn2 = m.p.wn * m.p.wn, two_dwn = 2 * m.p.delta * m.p.wn;
  for (int i = 0; i < kC; ++i) {
    SM_ELEMENT_D(J, kE + i, kE + i) = cj;
    SM_ELEMENT_D(J, kE + i, kEd + i) = -1.0;
    SM_ELEMENT_D(J, kEd + i, kEd + i) = cj + two_dwn;
    SM_ELEMENT_D(J, kEd + i, kE + i) = wn2;
  }
  return 0;
}

// Dense Gaussian elimination with partial pivoting, in place.
template <int N>
void solve_dense(double (&A)[N][N], double (&b)[N]) {
  for (int c = 0; c < N; ++c) {
    int piv = c;
    for (int r = c + 1; r < N; ++r)
      if (std::abs(A[r][c]) > std::abs(A[piv][c])) piv = r;
    if (!(std::abs(A[piv][c]) > 1e-300))
      throw std::runtime_error("run_handcoded_dw_full: singular constrained system");
    if (piv != c) {
      for (int k = 0; k < N; ++k) std::swap(A[c][k], A[piv][k]);
      std::swap(b[c], b[piv]);
    }
    for (int r = c + 1; r < N; ++r) {
      const double f = A[r][c] / A[c][c];
      for (int k = c; k < N; ++k) A[r][k] -= f * A[c][k];
      b[r] -= f * b[c];
    }
  }
  for (int r = N - 1; r >= 0; --r) {
    for (int k = r + 1; k < N; ++k) b[r] -= A[r][k] * b[k];
    b[r] /= A[r][r];
  }
}

// Consistent y' and multipliers at (q, v, e, e'): [M G^T; G 0] [v'; lambda] = [Q - h; -g''0].
void make_consistent(const Model& m, double t, double* y, double* yp) {
  double w[kNw];
  m.inputs(t, w);
  Terms<double> o;
  const double zero[kNq] = {};
  evaluate(m.p, y, y + kV, y + kE, zero, w, o);  // inertia = h at v' = 0
  constexpr int n = kNq + kNg;
  static thread_local double K[n][n], rhs[n];
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) K[i][j] = 0.0;
  for (int i = 0; i < kNq; ++i) {
    for (int j = 0; j < kNq; ++j) K[i][j] = o.M[i][j];
    for (int k = 0; k < kNg; ++k) K[i][kNq + k] = K[kNq + k][i] = o.G[k][i];
    rhs[i] = o.Q[i] - o.inertia[i];
  }
  for (int k = 0; k < kNg; ++k) rhs[kNq + k] = -o.gdd0[k];
  solve_dense(K, rhs);
  for (int i = 0; i < kNq; ++i) yp[i] = y[kV + i], yp[kV + i] = rhs[i];
  const double wn2 = m.p.wn * m.p.wn, two_dwn = 2 * m.p.delta * m.p.wn;
  for (int i = 0; i < kC; ++i) {
    yp[kE + i] = y[kEd + i];
    yp[kEd + i] = wn2 * (w[7 + i] - y[kE + i]) - two_dwn * y[kEd + i];
  }
  for (int k = 0; k < kNg; ++k) {
    y[kL + k] = rhs[kNq + k];
    y[kMu + k] = 0.0;
    yp[kL + k] = yp[kMu + k] = 0.0;
  }
}

void check(int flag, const char* fn) {
  if (flag < 0)
    throw std::runtime_error(std::string(fn) + " failed with flag " + std::to_string(flag));
}

template <class T>
T* check_ptr(T* p, const char* fn) {
  if (p == nullptr) throw std::runtime_error(std::string(fn) + " returned NULL");
  return p;
}

double get(const std::map<std::string, double>& p, const std::string& key) {
  auto it = p.find(key);
  if (it == p.end()) throw std::invalid_argument("run_handcoded_dw_full: missing parameter " + key);
  return it->second;
}

Params make_params(const std::map<std::string, double>& pm) {
  Params p;
  p.ms = get(pm, "ms");
  p.Ix = get(pm, "Iphi");
  p.Iy = get(pm, "Itheta");
  p.Iz = p.Ix + p.Iy;
  p.wn = get(pm, "wn");
  p.delta = get(pm, "delta");
  const double lf = get(pm, "lf"), lr = get(pm, "lr");
  for (int i = 0; i < kC; ++i) {
    Corner& k = p.corner[static_cast<std::size_t>(i)];
    const std::string n = std::to_string(i + 1);
    k.X = i < 2 ? lf : -lr;
    k.sy = (i % 2 == 0) ? -1.0 : 1.0;
    k.m = get(pm, "m" + n), k.I = get(pm, "I" + n), k.k = get(pm, "k" + n);
    k.c = get(pm, "c" + n), k.kt = get(pm, "kt" + n);
    // Side-1 geometry has Y < 0; mirror(r, -1) keeps it, mirror(r, +1) flips it.
    k.B0 = mirror(kB0, k.sy), k.A0 = mirror(kA0, k.sy), k.R0 = mirror(kR0, k.sy);
    k.C_B = mirror(kC_B, k.sy), k.D_A = mirror(kD_A, k.sy), k.P_C = mirror(kP_C, k.sy);
    k.S_C = mirror(kS_C, k.sy), k.T_C = mirror(kT_C, k.sy), k.D_C = mirror(kD_C, k.sy);
    const double sy = k.B0.y + k.C_B.y + k.S_C.y - k.R0.y, sz = k.B0.z + k.C_B.z + k.S_C.z - k.R0.z;
    k.L0 = std::sqrt(sy * sy + sz * sz);
    k.Tz0 = kZ0 + k.B0.z + k.C_B.z + k.T_C.z;
    k.Pz0 = kZ0 + k.B0.z + k.C_B.z + k.P_C.z;
  }
  return p;
}

struct Ida {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr, yp = nullptr, id = nullptr, atol = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  Ida() = default;
  Ida(const Ida&) = delete;
  Ida& operator=(const Ida&) = delete;
  ~Ida() {
    if (mem) IDAFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    for (N_Vector v : {atol, id, yp, y})
      if (v) N_VDestroy(v);
    if (ctx) SUNContext_Free(&ctx);
  }
};

}  // namespace

std::vector<std::string> DwFullResult::names() {
  return {"zs", "ztheta", "zphi", "zu1", "zu2", "zu3", "zu4", "D1", "D2", "D3", "D4"};
}

DwFullResult run_handcoded_dw_full(const std::map<std::string, double>& params,
                                   const HandcodedInputs& in, double t_end, double rtol,
                                   double atol, double dt_out, int max_order,
                                   const SolverParts& parts) {
  if (!(t_end > 0.0) || !(dt_out > 0.0))
    throw std::invalid_argument("run_handcoded_dw_full: t_end and dt_out must be positive");
  std::array<const Table*, kNw> tables{};
  for (const auto& [name, table] : in.tables) {
    auto it = std::find_if(kInputNames.begin(), kInputNames.end(),
                           [&](const char* s) { return name == s; });
    if (it == kInputNames.end())
      throw std::invalid_argument("run_handcoded_dw_full: unknown input " + name);
    for (std::size_t r = 1; r < table.rows.size(); ++r)
      if (table.rows[r].first < table.rows[r - 1].first)
        throw std::invalid_argument("run_handcoded_dw_full: table " + name + " not sorted");
    tables[static_cast<std::size_t>(it - kInputNames.begin())] = &table;
  }
  Model model;
  model.p = make_params(params);

  std::vector<double> ends;
  for (const Table* tab : tables) {
    if (!tab) continue;
    for (const auto& row : tab->rows)
      if (row.first > 0.0 && row.first < t_end) ends.push_back(row.first);
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  ends.push_back(t_end);
  auto set_segment = [&](double ta, double tb) {
    model.ta = ta;
    for (int j = 0; j < kNw; ++j) {
      const Table* tab = tables[static_cast<std::size_t>(j)];
      const double wa = tab ? tab->at(ta) : 0.0, wb = tab ? tab->left_limit(tb) : 0.0;
      model.w0[j] = wa;
      model.slope[j] = (wb - wa) / (tb - ta);
    }
  };

  Ida ida;
  check(SUNContext_Create(nullptr, &ida.ctx), "SUNContext_Create");
  ida.y = check_ptr(N_VNew_Serial(kN, ida.ctx), "N_VNew_Serial");
  ida.yp = check_ptr(N_VNew_Serial(kN, ida.ctx), "N_VNew_Serial");
  ida.id = check_ptr(N_VNew_Serial(kN, ida.ctx), "N_VNew_Serial");
  ida.atol = check_ptr(N_VNew_Serial(kN, ida.ctx), "N_VNew_Serial");
  if (parts.vector_ops) {  // before IDAInit, which clones y for its work vectors
    for (N_Vector v : {ida.y, ida.yp, ida.id, ida.atol}) parts.vector_ops(v);
  }
  double* y = N_VGetArrayPointer(ida.y);
  double* yp = N_VGetArrayPointer(ida.yp);
  double* id = N_VGetArrayPointer(ida.id);
  double* at = N_VGetArrayPointer(ida.atol);
  for (int i = 0; i < kN; ++i) {
    const bool algebraic = i >= kL;
    id[i] = algebraic ? 0.0 : 1.0;
    at[i] = algebraic ? 1e6 : atol;  // as vsim's Simulator
  }
  N_VConst(0.0, ida.y);
  set_segment(0.0, ends.front());
  make_consistent(model, 0.0, y, yp);

  ida.mem = check_ptr(IDACreate(ida.ctx), "IDACreate");
  check(IDAInit(ida.mem, residual, 0.0, ida.y, ida.yp), "IDAInit");
  check(IDASVtolerances(ida.mem, rtol, ida.atol), "IDASVtolerances");
  check(IDASetUserData(ida.mem, &model), "IDASetUserData");
  ida.A = check_ptr(SUNDenseMatrix(kN, kN, ida.ctx), "SUNDenseMatrix");
  if (parts.matrix_zero) parts.matrix_zero(ida.A);
  ida.LS = check_ptr(
      parts.dense_solver ? parts.dense_solver(kN, ida.ctx) : SUNLinSol_Dense(ida.y, ida.A, ida.ctx),
      "SUNLinSol_Dense");
  check(IDASetLinearSolver(ida.mem, ida.LS, ida.A), "IDASetLinearSolver");
  check(IDASetJacFn(ida.mem, jacobian), "IDASetJacFn");
  check(IDASetMaxOrd(ida.mem, max_order), "IDASetMaxOrd");
  check(IDASetMaxNumSteps(ida.mem, 1000000), "IDASetMaxNumSteps");
  check(IDASetId(ida.mem, ida.id), "IDASetId");
  check(IDASetSuppressAlg(ida.mem, SUNTRUE), "IDASetSuppressAlg");

  DwFullResult res;
  res.columns.assign(DwFullResult::names().size(), {});
  auto record = [&](double t) {
    double w[kNw];
    model.inputs(t, w);
    Terms<double> o;
    const double zero[kNq] = {};
    evaluate(model.p, y, y + kV, y + kE, zero, w, o);
    res.times.push_back(t);
    for (int j = 0; j < 3; ++j) res.columns[static_cast<std::size_t>(j)].push_back(y[j]);
    for (int i = 0; i < kC; ++i) {
      res.columns[static_cast<std::size_t>(3 + i)].push_back(o.zu[i]);
      res.columns[static_cast<std::size_t>(7 + i)].push_back(o.D[i]);
    }
    for (int k = 0; k < kNg; ++k) res.max_g = std::max(res.max_g, std::abs(o.g[k]));
  };
  auto add_stats = [&]() {
    long n = 0;
    check(IDAGetNumSteps(ida.mem, &n), "IDAGetNumSteps");
    res.steps += n;
    check(IDAGetNumResEvals(ida.mem, &n), "IDAGetNumResEvals");
    res.residual_evals += n;
    check(IDAGetNumJacEvals(ida.mem, &n), "IDAGetNumJacEvals");
    res.jac_evals += n;
    check(IDAGetNumNonlinSolvConvFails(ida.mem, &n), "IDAGetNumNonlinSolvConvFails");
    res.nonlinear_failures += n;
    check(IDAGetNumErrTestFails(ida.mem, &n), "IDAGetNumErrTestFails");
    res.error_test_failures += n;
  };

  const long n_out = static_cast<long>(std::floor(t_end / dt_out * (1.0 + 1e-12))) + 1;
  record(0.0);
  long k = 1;
  double t = 0.0;
  for (std::size_t s = 0; s < ends.size(); ++s) {
    const double tb = ends[s];
    const double eps = 1e-12 * std::max(1.0, std::abs(tb));
    check(IDASetStopTime(ida.mem, tb), "IDASetStopTime");
    for (; k < n_out && static_cast<double>(k) * dt_out <= tb + eps; ++k) {
      const double tk = static_cast<double>(k) * dt_out;
      check(IDASolve(ida.mem, tb - tk <= eps ? tb : tk, &t, ida.y, ida.yp, IDA_NORMAL), "IDASolve");
      record(tk);
    }
    if (t < tb) check(IDASolve(ida.mem, tb, &t, ida.y, ida.yp, IDA_NORMAL), "IDASolve");
    add_stats();
    if (s + 1 < ends.size()) {
      set_segment(tb, ends[s + 1]);
      make_consistent(model, tb, y, yp);
      check(IDAReInit(ida.mem, tb, ida.y, ida.yp), "IDAReInit");
    }
  }
  return res;
}

}  // namespace vsim::bench
