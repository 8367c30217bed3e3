#include "vsim/lti/algebra.hpp"

#include <Eigen/LU>

namespace vsim::lti {

using Eigen::MatrixXd;

namespace {

// The matrices of a combination with states [x_a; x_b]; B, C, D are filled by the caller.
StateSpace two_blocks(const StateSpace& a, const StateSpace& b, Eigen::Index inputs,
                      Eigen::Index outputs) {
  const int n = a.num_states() + b.num_states();
  StateSpace g{MatrixXd::Zero(n, n), MatrixXd::Zero(n, inputs), MatrixXd::Zero(outputs, n),
               MatrixXd::Zero(outputs, inputs)};
  g.A.topLeftCorner(a.num_states(), a.num_states()) = a.A;
  g.A.bottomRightCorner(b.num_states(), b.num_states()) = b.A;
  return g;
}

// m.block(row, col, rows, cols) as a matrix. Eigen 3.4.0 forms a block's data pointer by
// offsetting the matrix's even when the matrix is empty and its pointer null (a plant without
// states has C of 2p x 0): undefined behaviour, found by UBSan (pointer-overflow).
MatrixXd sub(const MatrixXd& m, Eigen::Index row, Eigen::Index col, Eigen::Index rows,
             Eigen::Index cols) {
  if (m.size() == 0) return MatrixXd(rows, cols);
  return m.block(row, col, rows, cols);
}

}  // namespace

StateSpace stack_inputs(const StateSpace& a, const StateSpace& b) {
  if (a.num_outputs() != b.num_outputs())
    throw Error("stack_inputs: output counts differ (" + std::to_string(a.num_outputs()) + " and " +
                std::to_string(b.num_outputs()) + ")");
  StateSpace g = two_blocks(a, b, a.num_inputs() + b.num_inputs(), a.num_outputs());
  g.B.topLeftCorner(a.num_states(), a.num_inputs()) = a.B;
  g.B.bottomRightCorner(b.num_states(), b.num_inputs()) = b.B;
  g.C << a.C, b.C;
  g.D << a.D, b.D;
  return g;
}

StateSpace stack_outputs(const StateSpace& a, const StateSpace& b) {
  if (a.num_inputs() != b.num_inputs())
    throw Error("stack_outputs: input counts differ (" + std::to_string(a.num_inputs()) + " and " +
                std::to_string(b.num_inputs()) + ")");
  StateSpace g = two_blocks(a, b, a.num_inputs(), a.num_outputs() + b.num_outputs());
  g.B << a.B, b.B;
  g.C.topLeftCorner(a.num_outputs(), a.num_states()) = a.C;
  g.C.bottomRightCorner(b.num_outputs(), b.num_states()) = b.C;
  g.D << a.D, b.D;
  return g;
}

StateSpace block_diagonal(const StateSpace& a, const StateSpace& b) {
  StateSpace g =
      two_blocks(a, b, a.num_inputs() + b.num_inputs(), a.num_outputs() + b.num_outputs());
  g.B.topLeftCorner(a.num_states(), a.num_inputs()) = a.B;
  g.B.bottomRightCorner(b.num_states(), b.num_inputs()) = b.B;
  g.C.topLeftCorner(a.num_outputs(), a.num_states()) = a.C;
  g.C.bottomRightCorner(b.num_outputs(), b.num_states()) = b.C;
  g.D.topLeftCorner(a.num_outputs(), a.num_inputs()) = a.D;
  g.D.bottomRightCorner(b.num_outputs(), b.num_inputs()) = b.D;
  return g;
}

StateSpace series(const StateSpace& first, const StateSpace& second) {
  if (first.num_outputs() != second.num_inputs())
    throw Error("series: " + std::to_string(first.num_outputs()) + " outputs feed a block with " +
                std::to_string(second.num_inputs()) + " inputs");
  // x = [x1; x2]: x1' = A1 x1 + B1 u, x2' = A2 x2 + B2 (C1 x1 + D1 u), y = C2 x2 + D2 (C1 x1 + D1
  // u).
  const int n1 = first.num_states(), n2 = second.num_states();
  StateSpace g{MatrixXd::Zero(n1 + n2, n1 + n2), MatrixXd(n1 + n2, first.num_inputs()),
               MatrixXd(second.num_outputs(), n1 + n2), second.D * first.D};
  g.A.topLeftCorner(n1, n1) = first.A;
  g.A.bottomLeftCorner(n2, n1) = second.B * first.C;
  g.A.bottomRightCorner(n2, n2) = second.A;
  g.B << first.B, second.B * first.D;
  g.C << second.D * first.C, second.C;
  return g;
}

StateSpace parallel(const StateSpace& a, const StateSpace& b) {
  if (a.num_inputs() != b.num_inputs() || a.num_outputs() != b.num_outputs())
    throw Error("parallel: sizes differ (" + dims(a.D) + " and " + dims(b.D) + ")");
  StateSpace g = two_blocks(a, b, a.num_inputs(), a.num_outputs());
  g.B << a.B, b.B;
  g.C << a.C, b.C;
  g.D = a.D + b.D;
  return g;
}

StateSpace repeat_diagonal(const StateSpace& g, int k) {
  if (k < 1) throw Error("repeat_diagonal: need at least one copy");
  StateSpace r = g;
  for (int i = 1; i < k; ++i) r = block_diagonal(r, g);
  r.states.clear();
  r.inputs.clear();
  r.outputs.clear();
  return r;
}

StateSpace scaled(const StateSpace& g, double k) {
  StateSpace r = g;
  r.C *= k;
  r.D *= k;
  return r;
}

StateSpace subsystem(const StateSpace& g, const std::vector<int>& outputs,
                     const std::vector<int>& inputs) {
  const auto no = static_cast<Eigen::Index>(outputs.size());
  const auto ni = static_cast<Eigen::Index>(inputs.size());
  for (int i : inputs)
    if (i < 0 || i >= g.num_inputs())
      throw Error("subsystem: input " + std::to_string(i) + " of " +
                  std::to_string(g.num_inputs()));
  for (int o : outputs)
    if (o < 0 || o >= g.num_outputs())
      throw Error("subsystem: output " + std::to_string(o) + " of " +
                  std::to_string(g.num_outputs()));
  StateSpace r{g.A, MatrixXd(g.num_states(), ni), MatrixXd(no, g.num_states()), MatrixXd(no, ni)};
  r.states = g.states;
  for (Eigen::Index j = 0; j < ni; ++j) {
    const int c = inputs[static_cast<std::size_t>(j)];
    r.B.col(j) = g.B.col(c);
    if (!g.inputs.empty()) r.inputs.push_back(g.inputs[static_cast<std::size_t>(c)]);
  }
  for (Eigen::Index i = 0; i < no; ++i) {
    const int o = outputs[static_cast<std::size_t>(i)];
    r.C.row(i) = g.C.row(o);
    for (Eigen::Index j = 0; j < ni; ++j) r.D(i, j) = g.D(o, inputs[static_cast<std::size_t>(j)]);
    if (!g.outputs.empty()) r.outputs.push_back(g.outputs[static_cast<std::size_t>(o)]);
  }
  return r;
}

StateSpace channels(const StateSpace& g, const std::vector<std::string>& outputs,
                    const std::vector<std::string>& inputs) {
  auto find = [](const std::vector<std::string>& names, const std::string& n, const char* what) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return static_cast<int>(i);
    std::string all;
    for (const auto& x : names) all += (all.empty() ? "" : ", ") + x;
    throw Error(std::string("the linear model has no ") + what + " '" + n + "'; it has: " + all);
  };
  std::vector<int> o, i;
  for (const auto& n : outputs) o.push_back(find(g.outputs, n, "output"));
  for (const auto& n : inputs) i.push_back(find(g.inputs, n, "input"));
  return subsystem(g, o, i);
}

StateSpace lower_lft(const StateSpace& P, const StateSpace& K, int n_y, int n_u) {
  const int nw = P.num_inputs() - n_u, nz = P.num_outputs() - n_y;
  if (nw < 0 || nz < 0 || K.num_inputs() != n_y || K.num_outputs() != n_u)
    throw Error("lower LFT: the controller is " + std::to_string(K.num_outputs()) + "x" +
                std::to_string(K.num_inputs()) + ", the plant's control part " +
                std::to_string(n_u) + " inputs, " + std::to_string(n_y) + " outputs");
  const int np = P.num_states(), nk = K.num_states();
  const MatrixXd B1 = sub(P.B, 0, 0, np, nw), B2 = sub(P.B, 0, nw, np, n_u);
  const MatrixXd C1 = sub(P.C, 0, 0, nz, np), C2 = sub(P.C, nz, 0, n_y, np);
  const MatrixXd D11 = sub(P.D, 0, 0, nz, nw), D12 = sub(P.D, 0, nw, nz, n_u);
  const MatrixXd D21 = sub(P.D, nz, 0, n_y, nw), D22 = sub(P.D, nz, nw, n_y, n_u);
  // y = C2 x + D21 w + D22 u, u = Ck xk + Dk y  =>  (I - D22 Dk) y = C2 x + D22 Ck xk + D21 w.
  const MatrixXd R = MatrixXd::Identity(n_y, n_y) - D22 * K.D;
  Eigen::FullPivLU<MatrixXd> lu(R);
  if (!lu.isInvertible())
    throw Error("the loop is not well posed (I - D_plant D_controller is singular)");
  // (Eigen 3.4.0's LU solve of a right-hand side without columns binds a reference to its null
  // data pointer: UBSan. Such a solve is the empty matrix.)
  const auto solve = [&](const MatrixXd& rhs) -> MatrixXd {
    if (rhs.size() == 0) return MatrixXd(n_y, rhs.cols());
    return lu.solve(rhs);
  };
  const MatrixXd Y_x = solve(C2), Y_k = solve(D22 * K.C), Y_w = solve(D21);
  // u = Ck xk + Dk y.
  const MatrixXd U_x = K.D * Y_x, U_k = K.C + K.D * Y_k, U_w = K.D * Y_w;
  StateSpace g{MatrixXd(np + nk, np + nk), MatrixXd(np + nk, nw), MatrixXd(nz, np + nk),
               MatrixXd(nz, nw)};
  g.A << P.A + B2 * U_x, B2 * U_k, K.B * Y_x, K.A + K.B * Y_k;
  g.B << B1 + B2 * U_w, K.B * Y_w;
  g.C << C1 + D12 * U_x, D12 * U_k;
  g.D = D11 + D12 * U_w;
  return g;
}

StateSpace feedback(const StateSpace& G, const StateSpace& H) {
  if (H.num_inputs() != G.num_outputs() || H.num_outputs() != G.num_inputs())
    throw Error("feedback: the back block must have " + std::to_string(G.num_outputs()) +
                " inputs and " + std::to_string(G.num_inputs()) +
                " outputs (the forward block's outputs and inputs), it has " +
                std::to_string(H.num_inputs()) + " and " + std::to_string(H.num_outputs()));
  // P: inputs [r; u], outputs [v; y], both outputs G (r + u); then u = H y.
  const int m = G.num_inputs(), p = G.num_outputs();
  StateSpace P{G.A, MatrixXd(G.num_states(), 2 * m), MatrixXd(2 * p, G.num_states()),
               MatrixXd(2 * p, 2 * m)};
  P.B << G.B, G.B;
  P.C << G.C, G.C;
  P.D << G.D, G.D, G.D, G.D;
  try {
    return lower_lft(P, H, p, m);
  } catch (const Error&) {
    throw Error("feedback: the loop is not well posed (I - D_forward D_back is singular)");
  }
}

}  // namespace vsim::lti
