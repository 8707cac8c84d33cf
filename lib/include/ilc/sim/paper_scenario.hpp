/// \file
/// \brief The paper's Section V as a Scenario built in code, for a C++ user without the scenario
/// files.
///
/// The same scenario examples/paper_2link/scenario.yaml describes (a test compares the two).
#pragma once

#include "ilc/sim/scenario.hpp"

namespace ilc {

/// \brief The paper's Section V.
///
/// The planar 2-link arm of (43)-(44), the alternating references (46)-(47), the initial states
/// and disturbances of (45), the paper's gains (alpha 5: the paper gives none), 21 iterations.
/// \return the scenario
Scenario paper_scenario();

}  // namespace ilc
