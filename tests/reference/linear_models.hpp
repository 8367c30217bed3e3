// Hand-derived linear state-space reference models (spec models.md M2, M4, M5).
//
// Independent of the vsim engine: every model is written directly from the spec equations and is
// used to test the engine. Conventions (spec §0.2a): vertical displacements and forces up-positive,
// suspension forces up_i tension-positive, Sharp actuator in series with the spring:
//   corner_i - za_i = gamma(s) u_i,  gamma(s) = wn^2 / (s^2 + 2 delta wn s + wn^2),
// realised with the actuator extension e_i (e'' + 2 delta wn e' + wn^2 e = wn^2 u_i, za_i =
// corner_i - e_i), so up_i = c_i D_i' + k_i (D_i - e_i) with D_i = corner_i - zu_i, and the tyre
// force Fr_i = kt_i (zr_i - zu_i).
#pragma once

#include <Eigen/Dense>
#include <map>
#include <string>
#include <vector>

namespace vsim::reference {

// x' = A x + B w, y = C x + D w, with named states, inputs w and outputs y.
struct LinearModel {
  std::vector<std::string> states, inputs, outputs;
  Eigen::MatrixXd A, B, C, D;

  // Index of a named input / output; throws std::out_of_range (message contains the name).
  int input_index(const std::string& name) const;
  int output_index(const std::string& name) const;
};

using Params = std::map<std::string, double>;

// Quarter car with Sharp actuator, spec M2 (5.1)-(5.9). Keys: ms, mu, ks, cs, kt, wn, delta.
// States zs, zu, zs_dot, zu_dot, e, e_dot. Inputs Fs, zr, u.
// Outputs zs, zu, D, Fr, zs_ddot, zu_ddot.
LinearModel quarter_car(const Params& p);

// Pitch-plane half car, spec M4 (6.1)-(6.6). Keys: ms, Ipsi, m1, m2, k1, k2, c1, c2, kt1, kt2, l1,
// l2, wn, delta. States zs, zpsi, zu1, zu2, their rates (_dot), e1, e2, e1_dot, e2_dot.
// Inputs Fs, Fpsi, zr1, zr2, u1, u2.
// Outputs zs, zpsi, zu1, zu2, D1, D2, Fr1, Fr2, zs_ddot, zpsi_ddot.
LinearModel half_car(const Params& p);

// Full car, spec M5 (7.1)-(7.9). Keys: ms, Itheta, Iphi, mf, mr, kf, kr, cf, cr, ktf, ktr, lf, lr,
// tf, tr, wn, delta. Corners 1, 2 front; 3, 4 rear. States zs, ztheta, zphi, zu1..zu4, their rates
// (_dot), e1..e4, e1_dot..e4_dot (22 states).
// Inputs Fs, Ttheta, Tphi, zr1..zr4, u1..u4.
// Outputs zs, ztheta, zphi, zu1..zu4, D1..D4, Fr1..Fr4, zs_ddot, ztheta_ddot, zphi_ddot.
LinearModel full_car(const Params& p);

// Parameter sets of Ex. 5.1 (M2), Ex. 6.1 (M4) and Ch. 7 (M5), SI units.
Params quarter_car_defaults();
Params half_car_defaults();
Params full_car_defaults();

// Response of every output to a step of height `amplitude` in `input`, applied at t = t0 (zero
// before, full height at t = t0), from zero initial state. Closed form via the exponential of the
// augmented matrix [[A, b], [0, 0]]. Returns a (times.size() x outputs.size()) matrix.
Eigen::MatrixXd step_response(const LinearModel& m, const std::string& input, double amplitude,
                              double t0, const std::vector<double>& times);

// G(j omega) = C (j omega I - A)^{-1} B + D; (outputs x inputs).
Eigen::MatrixXcd freq_response(const LinearModel& m, double omega);

}  // namespace vsim::reference
