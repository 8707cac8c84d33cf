/// \file
/// \brief ilc-toolkit: the library's public headers in one include.
///
/// The scheme is the paper's: "Robust Learning Control for Robot Manipulators With Random Initial
/// Errors and Iteration-Varying Reference Trajectories", IEEE Access, 2019,
/// DOI 10.1109/ACCESS.2019.2904171 (the authors as listed at the DOI). Equation numbers in the
/// comments of these headers are the paper's.
///
/// The library simulates the paper's error-tracking adaptive iterative learning control, and the
/// initial-rectifying scheme it is compared with, on a robot arm: the paper's planar 2-link arm or
/// a serial chain read from a URDF file (model/), the reference, desired-error and rectified
/// trajectories (trajectory/), the control and learning laws in closed loop with the arm
/// (control/), the arm integrated by SUNDIALS CVODES or a fixed-step RK4 (plant/), and runs of
/// many iterations from a scenario with seeded random draws (sim/). Where the code reads the
/// printed paper differently, and why: docs/paper-in-code.md.
#pragma once

#include "ilc/model/manipulator.hpp"
#include "ilc/model/planar_2link.hpp"
#include "ilc/model/urdf_chain.hpp"

#include "ilc/trajectory/desired_error.hpp"
#include "ilc/trajectory/rectified_reference.hpp"
#include "ilc/trajectory/reference.hpp"

#include "ilc/control/closed_loop.hpp"

#include "ilc/plant/cvodes_plant.hpp"
#include "ilc/plant/rk4_plant.hpp"

#include "ilc/sim/draws.hpp"
#include "ilc/sim/paper_scenario.hpp"
#include "ilc/sim/runner.hpp"
#include "ilc/sim/scenario.hpp"
