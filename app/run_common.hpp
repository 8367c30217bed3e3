// vsim run and vsim render: the scenario and its compare: run, and the transaction of their
// outputs, from the scenarios library (vsim/scenarios/run_outputs.hpp).
#pragma once

#include "vsim/scenarios/run_outputs.hpp"

namespace vsim::app {

using scenarios::run_with_compare;
using scenarios::RunOutputs;

}  // namespace vsim::app
