/// \file
/// \brief The random numbers of a run: per iteration k, 3n uniforms on [0, 1) in a fixed order.
///
/// r_1..r_n the disturbance scales of joints 1..n, then for each joint j the pair
/// (q_j(0), q_j'(0)) of (45). For the paper's arm that is r1, r2 (disturbances) and r3..r6 =
/// q1(0), q1'(0), q2(0), q2'(0), the paper's own numbering.
///
/// Generator: one std::mt19937_64 seeded with the run's seed, consumed in that order for
/// k = 0, 1, ...; each uniform is (u64 >> 11) * 2^-53, so the numbers are the same with every
/// compiler and standard library.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ilc/core/types.hpp"
#include "ilc/sim/scenario.hpp"

namespace ilc {

/// \brief The draws of a run, iteration by iteration.
struct Draws {
  int n = 0;               ///< joints
  std::vector<Vec> r;      ///< r[k], length 3n
  /// \brief The number of iterations drawn. \return r.size()
  int iterations() const { return static_cast<int>(r.size()); }
};

/// \brief Draws from a seed, in the order and with the generator above.
/// \param n joints
/// \param iterations how many iterations
/// \param seed the run's seed
/// \return the draws
Draws draw_uniform(int n, int iterations, std::uint64_t seed);

/// \brief Initial state of (45) from one iteration's draws.
/// \param spec the scenario's initial-state ranges
/// \param r the iteration's draws, 3n
/// \param[out] q0 q(0), n
/// \param[out] dq0 q'(0), n
void initial_state(const InitialStateSpec& spec, const Vec& r, Vec& q0, Vec& dq0);
/// \brief The disturbance scales r_1..r_n of one iteration's draws.
/// \param r the iteration's draws, 3n
/// \param n joints
/// \return r_1..r_n
Vec disturbance_scales(const Vec& r, int n);

/// \brief draws.csv: header k,r1..r{3n}; one row per iteration.
/// \param d the draws
/// \return the file's text
std::string draws_csv(const Draws& d);
/// \brief Reads draws.csv.
///
/// Refuses a malformed file with the row and column named: k not the iteration's digits, a draw
/// that is not a plain decimal (ilc::parse_decimal: no hex, spaces, inf, nan) or not in [0, 1], a
/// line longer than ilc::kMaxCsvLineBytes, a file larger than 256 MiB (one for 100000 iterations
/// of a 16-joint arm is 123 MB). Rows after the first `iterations` are not read.
/// \param path the file
/// \param n joints
/// \param iterations how many iterations to read
/// \return the draws
Draws read_draws_csv(const std::string& path, int n, int iterations);

/// \brief The run's random numbers: the scenario's explicit draws, else drawn from its seed.
/// \param s the scenario
/// \return the draws
Draws scenario_draws(const Scenario& s);

}  // namespace ilc
