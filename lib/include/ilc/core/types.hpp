/// \file
/// \brief Shared vocabulary types and the kinds of failure kept apart (bad user input, numerical
/// failure; internal invariants are asserts).
///
/// Hot-path functions take Vec& / Mat& of the right size rather than Eigen::Ref: a Ref costs tens
/// of instructions per call, measured on the closed loop.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>

namespace ilc {

using Vec = Eigen::VectorXd;  ///< a vector of doubles, sized at run time
using Mat = Eigen::MatrixXd;  ///< a matrix of doubles, sized at run time

/// \brief Bad user input (scenario, command line, data file).
///
/// The message names the field, the value and the rule. Programs map it to exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief A numerical failure that the input did not rule out (CVODES gave up, a state became
/// non-finite).
///
/// Programs map it to exit code 1.
class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief Throws InputError("<what>: expected <expected> entries, got <got>") when sizes differ.
/// \param what names the vector or matrix in the message
/// \param got its size
/// \param expected the size it must have
void check_size(const std::string& what, Eigen::Index got, Eigen::Index expected);

}  // namespace ilc
