/// \file
/// \brief A starting scenario for a user's URDF arm (`ilc init`): every value chosen from the arm
/// itself, so that a first run and a first tuning are sensible before the user has edited
/// anything.
#pragma once

#include <string>

#include "ilc/front/scenario_file.hpp"

namespace ilc {

/// \brief The scenario of the chain base_link -> tip_link of the URDF at `urdf_file`.
///
/// Its choices:
/// - references: per joint a cosine about the middle of the joint's range (0 for a joint without
///   limits), a quarter of the half-range (at most 0.5 rad or 0.05 m), its peak speed at most
///   half the joint's velocity limit; two sets, alternating, the second at most 0.6 times the
///   first at twice the frequency (the paper's iteration-varying references);
/// - initial_state: q(0) within 0.025 rad (2.5 mm) of the first set's q_d(0), q'(0) within 0.025
///   of rest;
/// - disturbance: 3% of |G_j| at initial_state.q.base, at least 1% of the joint's effort limit
///   (or 0.01);
/// - controller: the paper's gains; thetabar and dbar the smallest 1, 2 or 5 x 10^k at least twice
///   the largest |theta_i| and disturbance bound;
/// - tuning: the five tunable gains on log boxes around the paper's, 40 evaluations a gain,
///   2 training and 4 held-out draws.
///
/// Throws InputError for a chain that cannot be read.
/// \param urdf_file the URDF file, read from the working directory when relative, and written to
/// the scenario as given
/// \param base_link the link the chain starts from
/// \param tip_link the link the chain ends at
/// \param name names the scenario (its output folders)
/// \return the scenario file's content
ScenarioFile starting_scenario(const std::string& urdf_file, const std::string& base_link,
                               const std::string& tip_link, const std::string& name);

}  // namespace ilc
