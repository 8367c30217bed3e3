// The block-diagram algebra of state-space systems (Zhou, Doyle & Glover, "Robust and Optimal
// Control", 1996, §3.6). Results carry no names except where noted; the states of a
// combination are those of its parts, in order. Sizes that do not fit throw Error.
#pragma once

#include <string>
#include <vector>

#include "vsim/lti/state_space.hpp"

namespace vsim::lti {

/// u -> first -> second: the product second * first.
StateSpace series(const StateSpace& first, const StateSpace& second);
/// Same input, outputs summed.
StateSpace parallel(const StateSpace& a, const StateSpace& b);
/// Inputs and outputs stacked: diag(a, b).
StateSpace block_diagonal(const StateSpace& a, const StateSpace& b);
/// Same input, outputs stacked: [a; b].
StateSpace stack_outputs(const StateSpace& a, const StateSpace& b);
/// Outputs summed, inputs stacked: [a, b].
StateSpace stack_inputs(const StateSpace& a, const StateSpace& b);
/// k copies of g on the diagonal.
StateSpace repeat_diagonal(const StateSpace& g, int k);
/// k g (the outputs scaled).
StateSpace scaled(const StateSpace& g, double k);

/// The sub-system from the chosen inputs to the chosen outputs (names kept when present).
StateSpace subsystem(const StateSpace& g, const std::vector<int>& outputs,
                     const std::vector<int>& inputs);
/// The sub-system by channel names; throws Error naming an unknown one and listing the names.
StateSpace channels(const StateSpace& g, const std::vector<std::string>& outputs,
                    const std::vector<std::string>& inputs);

/// The lower LFT with positive feedback u = K y (controllers.md §1.1): the plant P has inputs
/// [w; u] and outputs [z; y], the last `n_u` inputs and `n_y` outputs being u and y. The
/// result maps w to z; its state is [x_P; x_K]. Throws Error if I - D_yu D_K is singular (an
/// algebraic loop without a solution).
StateSpace lower_lft(const StateSpace& P, const StateSpace& K, int n_y, int n_u);

/// The positive feedback loop v = G (r + H v), i.e. (I - G H)^-1 G, from r to v: forward G,
/// back H; state [x_G; x_H]. The lower LFT of P = [G G; G G] with K = H. Throws Error when the
/// sizes do not fit or the loop is not well posed (I - D_G D_H singular).
StateSpace feedback(const StateSpace& forward, const StateSpace& back);

}  // namespace vsim::lti
