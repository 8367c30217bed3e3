// Checks and inputs of the design chain (vsim design): the annihilation U2 T = 0 over
// frequency, and the loop-shaping weight W1 given as text, a YAML block or a controller file.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "vsim/controllers/controller_file.hpp"
#include "vsim/lti/state_space.hpp"

namespace vsim::analysis {

/// max over the grid of ||U(jw) T(jw)|| / (||U(jw)|| ||T(jw)||), and the frequency where it is.
std::pair<double, double> annihilation_residual(const lti::StateSpace& U, const lti::StateSpace& T,
                                                const std::vector<double>& grid);

/// The weight W1 of `--weight TEXT` for a plant with `channels` inputs: a controller file (if
/// TEXT names an existing file), a YAML block "{tf: ...}", or "NUM/DEN" coefficient lists
/// ("10,800/1,8" is 10(s+80)/(s+8)) realised by lti::realise (the scaled realisation of
/// controller files). A SISO weight is repeated on the diagonal. Errors (std::runtime_error)
/// start with "--weight".
lti::StateSpace parse_weight(const std::string& text, int channels,
                             const controllers::ParameterLookup& parameters = {});

}  // namespace vsim::analysis
