// Checks the hand-derived reference models against independent closed forms from the spec.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "linear_models.hpp"

namespace vsim::reference {
namespace {

using cd = std::complex<double>;

std::vector<double> log_space(double lo, double hi, int n) {
  std::vector<double> w;
  for (int k = 0; k < n; ++k) w.push_back(lo * std::pow(hi / lo, k / double(n - 1)));
  return w;
}

// Size of the terms summed in each entry of C X + D, X = (j omega I - A)^{-1} B: the scale of the
// round-off in that entry (accelerations, for instance, cancel to O(omega^2) at low frequency).
Eigen::MatrixXd term_size(const LinearModel& m, double omega) {
  const Eigen::Index n = m.A.rows();
  const Eigen::MatrixXcd X = (cd(0.0, omega) * Eigen::MatrixXcd::Identity(n, n) - m.A.cast<cd>())
                                 .fullPivLu()
                                 .solve(m.B.cast<cd>());
  return m.C.cwiseAbs() * X.cwiseAbs() + m.D.cwiseAbs();
}

// Entry-wise |a - b| <= rel |b| + 1e-12 scale_ij + 1e-13 |C_i|_1 P_j. scale comes from term_size
// (for plain coordinate outputs scale ~ |b|, so the test is relative there); P_j is the largest
// coordinate output (zs, zu, ...) in input column j, which sets the round-off level of structural
// zeros such as zs/Tphi or Fr1/zr2 at d.c.
void expect_matrix_near(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b,
                        const Eigen::MatrixXd& scale, double rel, const LinearModel& names,
                        const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  ASSERT_EQ(scale.rows(), b.rows());
  ASSERT_EQ(scale.cols(), b.cols());
  Eigen::RowVectorXd P = Eigen::RowVectorXd::Zero(b.cols());
  for (Eigen::Index i = 0; i < b.rows(); ++i) {
    const bool coordinate = names.C.row(i).cwiseAbs().sum() == 1.0 &&
                            names.C.row(i).cwiseAbs().maxCoeff() == 1.0 && names.D.row(i).isZero();
    if (coordinate) P = P.cwiseMax(b.row(i).cwiseAbs());
  }
  for (Eigen::Index i = 0; i < b.rows(); ++i) {
    for (Eigen::Index j = 0; j < b.cols(); ++j) {
      EXPECT_LE(std::abs(a(i, j) - b(i, j)), rel * std::abs(b(i, j)) + 1e-12 * scale(i, j) +
                                                 1e-13 * names.C.row(i).cwiseAbs().sum() * P[j])
          << what << ": output " << names.outputs[i] << " / input " << names.inputs[j] << ": got "
          << a(i, j) << ", expected " << b(i, j);
    }
  }
}

double gain(const Eigen::MatrixXcd& G, const LinearModel& m, const std::string& out,
            const std::string& in) {
  return G(m.output_index(out), m.input_index(in)).real();
}

void expect_rel(double got, double want, double rel, const std::string& what) {
  EXPECT_NEAR(got, want, rel * std::abs(want) + 1e-15) << what;
}

// Frequency response by solving the Laplace-domain equations written as residuals R(X, w) = 0
// (linear in the coordinates X and the inputs w) and evaluating Y(X, w).
using Residual = std::function<Eigen::VectorXcd(const Eigen::VectorXcd&, const Eigen::VectorXcd&)>;
Eigen::MatrixXcd laplace_response(int nx, int nw, const Residual& R, const Residual& Y) {
  const Eigen::VectorXcd x0 = Eigen::VectorXcd::Zero(nx), w0 = Eigen::VectorXcd::Zero(nw);
  const Eigen::Index ny = Y(x0, w0).size();
  Eigen::MatrixXcd Mx(nx, nx), Mw(nx, nw), Yx(ny, nx), Yw(ny, nw);
  for (int k = 0; k < nx; ++k) {
    Mx.col(k) = R(Eigen::VectorXcd::Unit(nx, k), w0);
    Yx.col(k) = Y(Eigen::VectorXcd::Unit(nx, k), w0);
  }
  for (int k = 0; k < nw; ++k) {
    Mw.col(k) = R(x0, Eigen::VectorXcd::Unit(nw, k));
    Yw.col(k) = Y(x0, Eigen::VectorXcd::Unit(nw, k));
  }
  const Eigen::MatrixXcd X = -Mx.fullPivLu().solve(Mw);
  return Yx * X + Yw;
}

cd gamma_of(cd s, double wn, double delta) {
  return wn * wn / (s * s + 2.0 * delta * wn * s + wn * wn);
}

// ---------------------------------------------------------------------------------------------
TEST(Reference, NamesAndShapes) {
  const LinearModel q = quarter_car(quarter_car_defaults());
  EXPECT_EQ(q.inputs, (std::vector<std::string>{"Fs", "zr", "u"}));
  EXPECT_EQ(q.outputs, (std::vector<std::string>{"zs", "zu", "D", "Fr", "zs_ddot", "zu_ddot"}));
  EXPECT_EQ(q.A.rows(), 6);
  const LinearModel h = half_car(half_car_defaults());
  EXPECT_EQ(h.inputs, (std::vector<std::string>{"Fs", "Fpsi", "zr1", "zr2", "u1", "u2"}));
  EXPECT_EQ(h.outputs, (std::vector<std::string>{"zs", "zpsi", "zu1", "zu2", "D1", "D2", "Fr1",
                                                 "Fr2", "zs_ddot", "zpsi_ddot"}));
  EXPECT_EQ(h.A.rows(), 12);
  const LinearModel f = full_car(full_car_defaults());
  EXPECT_EQ(f.inputs, (std::vector<std::string>{"Fs", "Ttheta", "Tphi", "zr1", "zr2", "zr3", "zr4",
                                                "u1", "u2", "u3", "u4"}));
  EXPECT_EQ(f.outputs, (std::vector<std::string>{"zs", "ztheta", "zphi", "zu1", "zu2", "zu3", "zu4",
                                                 "D1", "D2", "D3", "D4", "Fr1", "Fr2", "Fr3", "Fr4",
                                                 "zs_ddot", "ztheta_ddot", "zphi_ddot"}));
  EXPECT_EQ(f.A.rows(), 22);
  EXPECT_EQ(f.B.cols(), 11);
  EXPECT_EQ(f.C.rows(), 18);
  EXPECT_EQ(f.input_index("u3"), 9);
  EXPECT_EQ(f.output_index("zphi_ddot"), 17);
  try {
    (void)f.input_index("Fpsi");
    ADD_FAILURE() << "expected std::out_of_range";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("Fpsi"), std::string::npos);
  }
  EXPECT_THROW((void)q.output_index("zs_dot"), std::out_of_range);
  Params missing = full_car_defaults();
  missing.erase("ktr");
  EXPECT_THROW((void)full_car(missing), std::out_of_range);
}

TEST(Reference, AllModelsStable) {
  for (const LinearModel& m : {quarter_car(quarter_car_defaults()), half_car(half_car_defaults()),
                               full_car(full_car_defaults())}) {
    const Eigen::VectorXcd ev = m.A.eigenvalues();
    EXPECT_LT(ev.real().maxCoeff(), -0.5);
  }
}

// (a) Quarter car against the polynomial transfer functions (5.7)-(5.9).
TEST(Reference, QuarterCarTransferFunctions) {
  const Params p = quarter_car_defaults();
  const double ms = p.at("ms"), mu = p.at("mu"), ks = p.at("ks"), cs = p.at("cs"), kt = p.at("kt");
  const LinearModel m = quarter_car(p);
  for (double w : log_space(0.1, 1000.0, 20)) {
    const cd s(0.0, w);
    const cd g = gamma_of(s, p.at("wn"), p.at("delta"));
    const cd d = ms * mu * std::pow(s, 4) + cs * (ms + mu) * std::pow(s, 3) +
                 (ms * (ks + kt) + mu * ks) * s * s + cs * kt * s + ks * kt;
    // Columns zr, Fs, u (the order of (5.7)); rows zs, zu.
    const cd zs_zr = kt * (cs * s + ks) / d, zs_Fs = (mu * s * s + cs * s + ks + kt) / d,
             zs_u = g * ks * (mu * s * s + kt) / d;
    const cd zu_zr = kt * (ms * s * s + cs * s + ks) / d, zu_Fs = (cs * s + ks) / d,
             zu_u = -g * ks * ms * s * s / d;
    // Measurement rows follow from these (M2): D = zs - zu, accelerations s^2 z, Fr = kt(zr - zu).
    Eigen::MatrixXcd want(6, 3);                      // columns Fs, zr, u as in the model
    want << zs_Fs, zs_zr, zs_u,                       // zs
        zu_Fs, zu_zr, zu_u,                           // zu
        zs_Fs - zu_Fs, zs_zr - zu_zr, zs_u - zu_u,    // D
        -kt * zu_Fs, kt * (1.0 - zu_zr), -kt * zu_u,  // Fr
        s * s * zs_Fs, s * s * zs_zr, s * s * zs_u,   // zs_ddot
        s * s * zu_Fs, s * s * zu_zr, s * s * zu_u;   // zu_ddot
    expect_matrix_near(freq_response(m, w), want, term_size(m, w), 1e-10, m,
                       "omega=" + std::to_string(w));
  }
  // P22 of (5.7): D/u = gamma ks ((mu + ms) s^2 + kt) / d.
  const cd s(0.0, 7.0);
  const cd d = ms * mu * std::pow(s, 4) + cs * (ms + mu) * std::pow(s, 3) +
               (ms * (ks + kt) + mu * ks) * s * s + cs * kt * s + ks * kt;
  const cd want = gamma_of(s, p.at("wn"), p.at("delta")) * ks * ((mu + ms) * s * s + kt) / d;
  EXPECT_LE(std::abs(freq_response(m, 7.0)(m.output_index("D"), m.input_index("u")) - want),
            1e-10 * std::abs(want));
}

// (f) Half and full car against their Laplace-domain equations written out literally.
TEST(Reference, HalfCarLaplaceEquations) {
  Params p = half_car_defaults();
  p["m2"] = 80.0, p["k2"] = 30e3, p["c2"] = 7e3, p["kt2"] = 400e3, p["delta"] = 0.5;
  const LinearModel m = half_car(p);
  const double ms = p["ms"], I = p["Ipsi"], m1 = p["m1"], m2 = p["m2"], k1 = p["k1"], k2 = p["k2"],
               c1 = p["c1"], c2 = p["c2"], kt1 = p["kt1"], kt2 = p["kt2"], l1 = p["l1"],
               l2 = p["l2"];
  for (double w : log_space(0.1, 1000.0, 20)) {
    const cd s(0.0, w);
    const cd g = gamma_of(s, p["wn"], p["delta"]);
    struct Q {
      cd D1, D2, up1, up2, Fr1, Fr2;
    };
    // X = [zs, zpsi, zu1, zu2], W = [Fs, Fpsi, zr1, zr2, u1, u2].
    auto forces = [=](const Eigen::VectorXcd& X, const Eigen::VectorXcd& W) {
      Q q;
      q.D1 = X[0] + l1 * X[1] - X[2];
      q.D2 = X[0] - l2 * X[1] - X[3];
      const cd za1 = X[0] + l1 * X[1] - g * W[4], za2 = X[0] - l2 * X[1] - g * W[5];
      q.up1 = c1 * s * q.D1 + k1 * (za1 - X[2]);  // M4 up_i
      q.up2 = c2 * s * q.D2 + k2 * (za2 - X[3]);
      q.Fr1 = kt1 * (W[2] - X[2]);
      q.Fr2 = kt2 * (W[3] - X[3]);
      return q;
    };
    auto R = [=](const Eigen::VectorXcd& X, const Eigen::VectorXcd& W) {
      const Q q = forces(X, W);
      Eigen::VectorXcd r(4);
      r << ms * s * s * X[0] - (W[0] - q.up1 - q.up2),          // M4 bounce
          I * s * s * X[1] - (W[1] - l1 * q.up1 + l2 * q.up2),  // M4 pitch
          m1 * s * s * X[2] - (q.up1 + q.Fr1),                  // M4 wheel 1
          m2 * s * s * X[3] - (q.up2 + q.Fr2);                  // M4 wheel 2
      return r;
    };
    auto Y = [=](const Eigen::VectorXcd& X, const Eigen::VectorXcd& W) {
      const Q q = forces(X, W);
      Eigen::VectorXcd y(10);
      y << X[0], X[1], X[2], X[3], q.D1, q.D2, q.Fr1, q.Fr2, (W[0] - q.up1 - q.up2) / ms,
          (W[1] - l1 * q.up1 + l2 * q.up2) / I;
      return y;
    };
    expect_matrix_near(freq_response(m, w), laplace_response(4, 6, R, Y), term_size(m, w), 1e-10, m,
                       "half car omega=" + std::to_string(w));
  }
}

Params asymmetric_full_car() {
  Params p = full_car_defaults();
  p["mr"] = 60.0, p["kr"] = 26e3, p["cr"] = 4e3, p["ktr"] = 270e3, p["tr"] = 0.8;
  p["delta"] = 0.6;
  return p;
}

TEST(Reference, FullCarLaplaceEquations) {
  Params p = asymmetric_full_car();
  const LinearModel m = full_car(p);
  const double ms = p["ms"], It = p["Itheta"], Ip = p["Iphi"], lf = p["lf"], lr = p["lr"],
               tf = p["tf"], tr = p["tr"];
  const double mc[4] = {p["mf"], p["mf"], p["mr"], p["mr"]};
  const double kc[4] = {p["kf"], p["kf"], p["kr"], p["kr"]};
  const double cc[4] = {p["cf"], p["cf"], p["cr"], p["cr"]};
  const double ktc[4] = {p["ktf"], p["ktf"], p["ktr"], p["ktr"]};
  for (double w : log_space(0.1, 1000.0, 20)) {
    const cd s(0.0, w);
    const cd g = gamma_of(s, p["wn"], p["delta"]);
    struct Q {
      cd D[4], up[4], Fr[4];
    };
    // X = [zs, zth, zph, zu1..zu4], W = [Fs, Tth, Tph, zr1..zr4, u1..u4].
    auto forces = [=](const Eigen::VectorXcd& X, const Eigen::VectorXcd& W) {
      const cd zs = X[0], zth = X[1], zph = X[2];
      const cd corner[4] = {zs - lf * zth + tf * zph, zs - lf * zth - tf * zph,
                            zs + lr * zth + tr * zph, zs + lr * zth - tr * zph};
      Q q;
      for (int i = 0; i < 4; ++i) {
        const cd zu = X[3 + i], zr = W[3 + i], u = W[7 + i];
        q.D[i] = corner[i] - zu;
        const cd za = corner[i] - g * u;
        q.up[i] = cc[i] * s * q.D[i] + kc[i] * (za - zu);  // M5 up_i
        q.Fr[i] = ktc[i] * (zr - zu);
      }
      return q;
    };
    auto body = [=](const Q& q, const Eigen::VectorXcd& W) {
      Eigen::Vector3cd f;
      f << W[0] - q.up[0] - q.up[1] - q.up[2] - q.up[3],                     // M5 bounce
          W[1] + lf * (q.up[0] + q.up[1]) - lr * (q.up[2] + q.up[3]),        // M5 pitch
          W[2] - tf * q.up[0] + tf * q.up[1] - tr * q.up[2] + tr * q.up[3];  // M5 roll
      return f;
    };
    auto R = [=](const Eigen::VectorXcd& X, const Eigen::VectorXcd& W) {
      const Q q = forces(X, W);
      const Eigen::Vector3cd f = body(q, W);
      Eigen::VectorXcd r(7);
      r[0] = ms * s * s * X[0] - f[0];
      r[1] = It * s * s * X[1] - f[1];
      r[2] = Ip * s * s * X[2] - f[2];
      for (int i = 0; i < 4; ++i) r[3 + i] = mc[i] * s * s * X[3 + i] - (q.up[i] + q.Fr[i]);
      return r;
    };
    auto Y = [=](const Eigen::VectorXcd& X, const Eigen::VectorXcd& W) {
      const Q q = forces(X, W);
      const Eigen::Vector3cd f = body(q, W);
      Eigen::VectorXcd y(18);
      y << X[0], X[1], X[2], X[3], X[4], X[5], X[6], q.D[0], q.D[1], q.D[2], q.D[3], q.Fr[0],
          q.Fr[1], q.Fr[2], q.Fr[3], f[0] / ms, f[1] / It, f[2] / Ip;
      return y;
    };
    expect_matrix_near(freq_response(m, w), laplace_response(7, 11, R, Y), term_size(m, w), 1e-10,
                       m, "full car omega=" + std::to_string(w));
  }
}

// (b) D.c. gains against static compliances. At each corner the static strut force up_i = k_i D_i
// equals -Fr_i = kt_i zu_i, so the body corner moves by up_i (1/k_i + 1/kt_i).
TEST(Reference, QuarterCarStaticGains) {
  const Params p = quarter_car_defaults();
  const LinearModel m = quarter_car(p);
  const Eigen::MatrixXcd G0 = freq_response(m, 0.0);
  const double ks = p.at("ks"), kt = p.at("kt");
  expect_rel(gain(G0, m, "zs", "Fs"), 1.0 / ks + 1.0 / kt, 1e-12, "zs/Fs");
  expect_rel(gain(G0, m, "zu", "Fs"), 1.0 / kt, 1e-12, "zu/Fs");
  expect_rel(gain(G0, m, "D", "Fs"), 1.0 / ks, 1e-12, "D/Fs");
  expect_rel(gain(G0, m, "Fr", "Fs"), -1.0, 1e-12, "Fr/Fs");
  expect_rel(gain(G0, m, "zs", "zr"), 1.0, 1e-12, "zs/zr");
  expect_rel(gain(G0, m, "zu", "zr"), 1.0, 1e-12, "zu/zr");
  expect_rel(gain(G0, m, "zs", "u"), 1.0, 1e-12, "zs/u");  // gamma(0) = 1, actuator extends by u
  expect_rel(gain(G0, m, "D", "u"), 1.0, 1e-12, "D/u");
  EXPECT_NEAR(gain(G0, m, "zu", "u"), 0.0, 1e-12);
  EXPECT_NEAR(gain(G0, m, "Fr", "u"), 0.0, 1e-9);
  EXPECT_NEAR(gain(G0, m, "zs_ddot", "Fs"), 0.0, 1e-12);
}

// Half car: the corner loads follow from vertical and moment balance; the body moves as the line
// through the two corner displacements c1 = zs + l1 zpsi, c2 = zs - l2 zpsi.
void check_half_car_static(const Params& p) {
  const LinearModel m = half_car(p);
  const Eigen::MatrixXcd G0 = freq_response(m, 0.0);
  const double l1 = p.at("l1"), l2 = p.at("l2"), L = l1 + l2;
  const double kap1 = 1.0 / p.at("k1") + 1.0 / p.at("kt1");
  const double kap2 = 1.0 / p.at("k2") + 1.0 / p.at("kt2");
  struct Case {
    std::string input;
    double up1, up2;
  };
  // Fs: up1 + up2 = Fs, l1 up1 = l2 up2. Fpsi: up1 + up2 = 0, Fpsi = l1 up1 - l2 up2.
  for (const Case& c : {Case{"Fs", l2 / L, l1 / L}, Case{"Fpsi", 1.0 / L, -1.0 / L}}) {
    const double c1 = c.up1 * kap1, c2 = c.up2 * kap2;
    const std::string w = " (" + c.input + ")";
    expect_rel(gain(G0, m, "zs", c.input), (l2 * c1 + l1 * c2) / L, 1e-11, "zs" + w);
    expect_rel(gain(G0, m, "zpsi", c.input), (c1 - c2) / L, 1e-11, "zpsi" + w);
    expect_rel(gain(G0, m, "zu1", c.input), c.up1 / p.at("kt1"), 1e-11, "zu1" + w);
    expect_rel(gain(G0, m, "zu2", c.input), c.up2 / p.at("kt2"), 1e-11, "zu2" + w);
    expect_rel(gain(G0, m, "D1", c.input), c.up1 / p.at("k1"), 1e-11, "D1" + w);
    expect_rel(gain(G0, m, "D2", c.input), c.up2 / p.at("k2"), 1e-11, "D2" + w);
    expect_rel(gain(G0, m, "Fr1", c.input), -c.up1, 1e-11, "Fr1" + w);
    expect_rel(gain(G0, m, "Fr2", c.input), -c.up2, 1e-11, "Fr2" + w);
  }
}

TEST(Reference, HalfCarStaticGains) {
  check_half_car_static(half_car_defaults());
  Params p = half_car_defaults();
  p["m2"] = 80.0, p["k2"] = 30e3, p["kt2"] = 400e3, p["l2"] = 1.6;
  check_half_car_static(p);
}

// Full car (left-right symmetric corners). Fs and Ttheta: symmetric loads, front corners up_f each,
// rear up_r each. Tphi: antisymmetric loads (up1 = -up2 = a, up3 = -up4 = b) with the rigid-body
// compatibility c1 - c2 = 2 tf zphi, c3 - c4 = 2 tr zphi, so Tphi = 2 zphi (tf^2/kf' + tr^2/kr')
// with kf' = 1/kap_f, kr' = 1/kap_r the series corner stiffnesses.
void check_full_car_static(const Params& p) {
  const LinearModel m = full_car(p);
  const Eigen::MatrixXcd G0 = freq_response(m, 0.0);
  const double lf = p.at("lf"), lr = p.at("lr"), L = lf + lr, tf = p.at("tf"), tr = p.at("tr");
  const double kapf = 1.0 / p.at("kf") + 1.0 / p.at("ktf");
  const double kapr = 1.0 / p.at("kr") + 1.0 / p.at("ktr");
  struct Case {
    std::string input;
    double upf, upr;
  };
  // Fs: 2 upf + 2 upr = Fs, lf upf = lr upr. Ttheta: upf = -upr, Ttheta + 2 L upf = 0
  // (M5 pitch equation).
  for (const Case& c :
       {Case{"Fs", lr / (2 * L), lf / (2 * L)}, Case{"Ttheta", -1.0 / (2 * L), 1.0 / (2 * L)}}) {
    const double cf = c.upf * kapf, cr = c.upr * kapr;  // cf = zs - lf zth, cr = zs + lr zth
    const std::string w = " (" + c.input + ")";
    expect_rel(gain(G0, m, "zs", c.input), (lr * cf + lf * cr) / L, 1e-11, "zs" + w);
    expect_rel(gain(G0, m, "ztheta", c.input), (cr - cf) / L, 1e-11, "ztheta" + w);
    EXPECT_NEAR(gain(G0, m, "zphi", c.input), 0.0, 1e-15) << "zphi" + w;
    for (const char* i : {"1", "2"}) {
      expect_rel(gain(G0, m, std::string("zu") + i, c.input), c.upf / p.at("ktf"), 1e-11, w);
      expect_rel(gain(G0, m, std::string("D") + i, c.input), c.upf / p.at("kf"), 1e-11, w);
      expect_rel(gain(G0, m, std::string("Fr") + i, c.input), -c.upf, 1e-11, w);
    }
    for (const char* i : {"3", "4"}) {
      expect_rel(gain(G0, m, std::string("zu") + i, c.input), c.upr / p.at("ktr"), 1e-11, w);
      expect_rel(gain(G0, m, std::string("D") + i, c.input), c.upr / p.at("kr"), 1e-11, w);
      expect_rel(gain(G0, m, std::string("Fr") + i, c.input), -c.upr, 1e-11, w);
    }
  }
  const double zphi = 1.0 / (2.0 * (tf * tf / kapf + tr * tr / kapr));
  expect_rel(gain(G0, m, "zphi", "Tphi"), zphi, 1e-11, "zphi (Tphi)");
  EXPECT_NEAR(gain(G0, m, "zs", "Tphi"), 0.0, 1e-15);
  EXPECT_NEAR(gain(G0, m, "ztheta", "Tphi"), 0.0, 1e-15);
  const double a = tf * zphi / kapf, b = tr * zphi / kapr;
  expect_rel(gain(G0, m, "Fr1", "Tphi"), -a, 1e-11, "Fr1 (Tphi)");
  expect_rel(gain(G0, m, "Fr2", "Tphi"), a, 1e-11, "Fr2 (Tphi)");
  expect_rel(gain(G0, m, "Fr3", "Tphi"), -b, 1e-11, "Fr3 (Tphi)");
  expect_rel(gain(G0, m, "Fr4", "Tphi"), b, 1e-11, "Fr4 (Tphi)");
}

TEST(Reference, FullCarStaticGains) {
  check_full_car_static(full_car_defaults());
  check_full_car_static(asymmetric_full_car());
}

// freq_response(0) agrees with -C A^{-1} B + D.
TEST(Reference, DcGainEqualsStateSpaceFormula) {
  for (const LinearModel& m : {quarter_car(quarter_car_defaults()), half_car(half_car_defaults()),
                               full_car(asymmetric_full_car())}) {
    const Eigen::MatrixXd G0 = -m.C * m.A.fullPivLu().solve(m.B) + m.D;
    expect_matrix_near(freq_response(m, 0.0), G0.cast<cd>(), term_size(m, 0.0), 1e-10, m, "dc");
  }
}

// (c) Step responses: zero before t0, direct feedthrough at t0, d.c. gain at large t.
void check_step_limits(const LinearModel& m) {
  const double t0 = 0.5, amp = 2.5;
  const std::vector<double> times = {0.0, 0.4999, t0, t0 + 60.0};
  const Eigen::MatrixXd G0 = freq_response(m, 0.0).real();
  for (const std::string& in : m.inputs) {
    const int j = m.input_index(in);
    const Eigen::MatrixXd y = step_response(m, in, amp, t0, times);
    ASSERT_EQ(y.rows(), 4);
    ASSERT_EQ(y.cols(), static_cast<Eigen::Index>(m.outputs.size()));
    EXPECT_EQ(y.row(0).cwiseAbs().maxCoeff(), 0.0) << in;
    EXPECT_EQ(y.row(1).cwiseAbs().maxCoeff(), 0.0) << in;
    // Final state -A^{-1} b amp: its size sets the round-off floor of each output.
    const double xdc = amp * m.A.fullPivLu().solve(m.B.col(j)).cwiseAbs().maxCoeff();
    for (Eigen::Index o = 0; o < y.cols(); ++o) {
      const double feed = amp * m.D(o, j), dc = amp * G0(o, j);
      EXPECT_NEAR(y(2, o), feed, 1e-12 * std::abs(feed)) << in << " -> " << m.outputs[o];
      const double floor = 1e-10 * (m.C.row(o).cwiseAbs().sum() * xdc + std::abs(feed));
      EXPECT_NEAR(y(3, o), dc, 1e-9 * std::abs(dc) + floor) << in << " -> " << m.outputs[o];
    }
  }
}

TEST(Reference, StepResponseLimits) {
  check_step_limits(quarter_car(quarter_car_defaults()));
  check_step_limits(half_car(half_car_defaults()));
  check_step_limits(full_car(full_car_defaults()));
  check_step_limits(full_car(asymmetric_full_car()));
}

// Step response against an independent fixed-step RK4 integration of x' = A x + B e_j amp.
TEST(Reference, StepResponseMatchesRk4) {
  const LinearModel m = full_car(asymmetric_full_car());
  for (const std::string in : {"zr1", "u3", "Tphi"}) {
    const int j = m.input_index(in);
    const double amp = 0.01, h = 2e-5;
    const Eigen::VectorXd b = amp * m.B.col(j);
    const std::vector<double> times = {0.02, 0.1, 0.5, 1.5};
    const Eigen::MatrixXd y = step_response(m, in, amp, 0.0, times);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(m.A.rows());
    auto f = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd { return m.A * v + b; };
    double t = 0.0;
    for (std::size_t k = 0; k < times.size(); ++k) {
      const long nsteps = std::lround((times[k] - t) / h);
      for (long i = 0; i < nsteps; ++i) {
        const Eigen::VectorXd k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2),
                              k4 = f(x + h * k3);
        x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      }
      t = times[k];
      const Eigen::VectorXd yr = m.C * x + amp * m.D.col(j);
      for (Eigen::Index o = 0; o < yr.size(); ++o) {
        const double scale = std::max(yr.cwiseAbs().maxCoeff(), 1e-300);
        EXPECT_NEAR(y(static_cast<Eigen::Index>(k), o), yr[o],
                    1e-9 * std::abs(yr[o]) + 1e-10 * scale)
            << in << " -> " << m.outputs[o] << " at t=" << t;
      }
    }
  }
}

// (d) Bounce/pitch half car of M5 "Derived sub-models" (Table 7.1): with left-right symmetric
// inputs the full car equals M4 with m1 = 2mf, m2 = 2mr, k, c, kt doubled, l1 = lf, l2 = lr,
// Ipsi = Itheta, zpsi = -ztheta, Fpsi = -Ttheta; wheel quantities are axle means (Lf,1), tyre
// forces axle sums.
TEST(Reference, FullCarBouncePitchEqualsHalfCar) {
  for (const Params& pf : {full_car_defaults(), asymmetric_full_car()}) {
    Params ph = {{"ms", pf.at("ms")},       {"Ipsi", pf.at("Itheta")}, {"m1", 2 * pf.at("mf")},
                 {"m2", 2 * pf.at("mr")},   {"k1", 2 * pf.at("kf")},   {"k2", 2 * pf.at("kr")},
                 {"c1", 2 * pf.at("cf")},   {"c2", 2 * pf.at("cr")},   {"kt1", 2 * pf.at("ktf")},
                 {"kt2", 2 * pf.at("ktr")}, {"l1", pf.at("lf")},       {"l2", pf.at("lr")},
                 {"wn", pf.at("wn")},       {"delta", pf.at("delta")}};
    const LinearModel full = full_car(pf), half = half_car(ph);
    // Full-car inputs for each half-car input column.
    Eigen::MatrixXd Tin = Eigen::MatrixXd::Zero(11, 6);
    auto in = [&](const char* h, const char* f, double v) {
      Tin(full.input_index(f), half.input_index(h)) = v;
    };
    in("Fs", "Fs", 1), in("Fpsi", "Ttheta", -1);
    in("zr1", "zr1", 1), in("zr1", "zr2", 1), in("zr2", "zr3", 1), in("zr2", "zr4", 1);
    in("u1", "u1", 1), in("u1", "u2", 1), in("u2", "u3", 1), in("u2", "u4", 1);
    // Half-car outputs from full-car outputs.
    Eigen::MatrixXd Tout = Eigen::MatrixXd::Zero(10, 18);
    auto out = [&](const char* h, const char* f, double v) {
      Tout(half.output_index(h), full.output_index(f)) = v;
    };
    out("zs", "zs", 1), out("zpsi", "ztheta", -1);
    out("zu1", "zu1", 0.5), out("zu1", "zu2", 0.5), out("zu2", "zu3", 0.5), out("zu2", "zu4", 0.5);
    out("D1", "D1", 0.5), out("D1", "D2", 0.5), out("D2", "D3", 0.5), out("D2", "D4", 0.5);
    out("Fr1", "Fr1", 1), out("Fr1", "Fr2", 1), out("Fr2", "Fr3", 1), out("Fr2", "Fr4", 1);
    out("zs_ddot", "zs_ddot", 1), out("zpsi_ddot", "ztheta_ddot", -1);
    for (double w : {0.0, 0.3, 1.0, 4.0, 12.0, 60.0, 300.0}) {
      const Eigen::MatrixXcd Gf = freq_response(full, w);
      const Eigen::MatrixXcd Gh = freq_response(half, w);
      expect_matrix_near(Tout.cast<cd>() * Gf * Tin.cast<cd>(), Gh,
                         Tout.cwiseAbs() * term_size(full, w) * Tin.cwiseAbs() + term_size(half, w),
                         1e-10, half, "bounce/pitch omega=" + std::to_string(w));
      // No roll under symmetric inputs (round-off relative to the bounce/pitch coordinates).
      const Eigen::RowVectorXcd roll = Gf.row(full.output_index("zphi")) * Tin.cast<cd>();
      for (Eigen::Index j = 0; j < roll.size(); ++j) {
        EXPECT_LE(std::abs(roll[j]), 1e-13 * Gh.col(j).head(4).cwiseAbs().maxCoeff())
            << "zphi / " << half.inputs[j] << " omega=" << w;
      }
    }
  }
}

// Roll quarter car of M5 "Derived sub-models" (Table 7.2), valid under (7.13) (true for the
// defaults): pure-roll inputs zr = theta [tf, -tf, tr, -tr] (same for u), roll coordinate
// x_roll = ((x1 - x2)/2 + (x3 - x4)/2)/(tf + tr) (Lf,1 then Lf,2), roll tyre moment
// tf (Fr1 - Fr2) + tr (Fr3 - Fr4).
TEST(Reference, FullCarRollEqualsQuarterCar) {
  const Params pf = full_car_defaults();
  const double tf = pf.at("tf"), tr = pf.at("tr");
  const Params pq = {{"ms", pf.at("Iphi")},
                     {"mu", 2 * (pf.at("mf") * tf * tf + pf.at("mr") * tr * tr)},
                     {"ks", 2 * (pf.at("kf") * tf * tf + pf.at("kr") * tr * tr)},
                     {"cs", 2 * (pf.at("cf") * tf * tf + pf.at("cr") * tr * tr)},
                     {"kt", 2 * (pf.at("ktf") * tf * tf + pf.at("ktr") * tr * tr)},
                     {"wn", pf.at("wn")},
                     {"delta", pf.at("delta")}};
  EXPECT_DOUBLE_EQ(pq.at("mu"), 112.5);
  EXPECT_DOUBLE_EQ(pq.at("ks"), 45000.0);
  EXPECT_DOUBLE_EQ(pq.at("kt"), 562500.0);
  const LinearModel full = full_car(pf), quarter = quarter_car(pq);
  Eigen::MatrixXd Tin = Eigen::MatrixXd::Zero(11, 3);
  Tin(full.input_index("Tphi"), quarter.input_index("Fs")) = 1;
  const double pattern[4] = {tf, -tf, tr, -tr};
  for (int i = 0; i < 4; ++i) {
    const std::string c = std::to_string(i + 1);
    Tin(full.input_index("zr" + c), quarter.input_index("zr")) = pattern[i];
    Tin(full.input_index("u" + c), quarter.input_index("u")) = pattern[i];
  }
  Eigen::MatrixXd Tout = Eigen::MatrixXd::Zero(5, 18);  // zs, zu, D, Fr, zs_ddot
  Tout(0, full.output_index("zphi")) = 1;
  Tout(4, full.output_index("zphi_ddot")) = 1;
  const double sgn[4] = {1, -1, 1, -1};
  for (int i = 0; i < 4; ++i) {
    const std::string c = std::to_string(i + 1);
    Tout(1, full.output_index("zu" + c)) = 0.5 * sgn[i] / (tf + tr);
    Tout(2, full.output_index("D" + c)) = 0.5 * sgn[i] / (tf + tr);
    Tout(3, full.output_index("Fr" + c)) = pattern[i];
  }
  for (double w : {0.0, 0.5, 3.0, 10.0, 40.0, 200.0}) {
    const Eigen::MatrixXcd Gq = freq_response(quarter, w).topRows(5);
    const Eigen::MatrixXcd Gf = Tout.cast<cd>() * freq_response(full, w) * Tin.cast<cd>();
    const Eigen::MatrixXd scale =
        Tout.cwiseAbs() * term_size(full, w) * Tin.cwiseAbs() + term_size(quarter, w).topRows(5);
    expect_matrix_near(Gf, Gq, scale, 1e-10, quarter, "roll omega=" + std::to_string(w));
  }
}

}  // namespace
}  // namespace vsim::reference
