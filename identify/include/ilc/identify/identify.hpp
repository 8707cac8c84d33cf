/// \file
/// \brief ilc identify's entry: data, the two Ceres methods, validation, and the comparison with
/// what the adaptive law learns.
///
/// Data: synthetic from a designed excitation, or a user's log. Computes only: the front end
/// writes the result (ilc/front/identify_outputs.hpp).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ilc/identify/compare.hpp"
#include "ilc/identify/estimate.hpp"
#include "ilc/identify/excitation.hpp"
#include "ilc/identify/series.hpp"
#include "ilc/identify/spec.hpp"
#include "ilc/sim/scenario.hpp"

namespace ilc::identify {

/// \brief Which methods run.
enum class IdentifyMethod {
  kLeastSquares,  ///< inverse-dynamics least squares
  kOutputError,   ///< output error (starting from least squares)
  kBoth           ///< both; output error starts from least squares
};

/// \brief What `ilc identify` is asked for: the data, the methods, the filter, the comparison.
struct IdentifyOptions {
  std::string data;              ///< a user's log (CSV); empty: synthetic data of the scenario's arm
  IdentifyMethod method = IdentifyMethod::kBoth;  ///< the methods
  ///@{
  /// \brief Synthetic noise (standard deviations, rad and N m); unset: the IdentificationSpec's.
  std::optional<double> q_noise, tau_noise;
  ///@}
  std::uint64_t seed = 1;        ///< excitation design and noise; validation: validation_seed(seed)
  /// Filter cutoff; unset: the IdentificationSpec's cutoff_hz, whose 0 means 10 x the
  /// excitation's top harmonic for synthetic data (keeps the excitation, drops most noise) and
  /// 20 Hz for a log.
  std::optional<double> cutoff_hz;
  RobustLoss loss = RobustLoss::kNone;  ///< of least squares
  double loss_scale = 1.0;       ///< N m
  bool compare = true;           ///< the ILC runs from 0 and warm-started
  int ilc_draws = 8;             ///< ... on this many sequences of draws, seeds run.seed, run.seed + 1, ...
  /// Called with each stage's message ("least squares on 5001 samples..."); empty: silent.
  std::function<void(const std::string&)> progress;
  /// \brief InputError naming the option.
  void validate() const;
};

/// \brief Synthetic data: how the experiment was made (a log has none of this).
struct SyntheticSettings {
  ExcitationSpec excitation;     ///< the fitted record's design: limits, harmonics, seed
  ///@{
  double q_noise = 0.0, tau_noise = 0.0;  ///< the noise used, rad and N m
  ///@}
  double sample_step = 0.0;      ///< s, of both records
};

/// \brief Everything `ilc identify` computed, and the records and settings it used.
struct IdentifyResult {
  std::vector<Estimate> estimates;         ///< in the order least-squares, output-error
  std::vector<Vec> validation_rmse;        ///< per estimate: torque RMSE on the validation record
  std::vector<Vec> validation_rmse_truth;  ///< synthetic only: against the noiseless torque
  std::optional<Vec> truth;                ///< synthetic data: the scenario arm's theta
  std::optional<ExcitationDesign> excitation;  ///< synthetic data: the designed excitation
  ///@{
  /// \brief one output-error simulation (the first segment) without and with sensitivities, s: medians of 5
  double seconds_without_sensitivities = 0.0, seconds_with_sensitivities = 0.0;
  ///@}
  /// The parameters with sensitivities in that timing (m, plus 2n with segments).
  int sensitivity_parameters = 0;
  std::optional<Comparison> comparison;     ///< every run of the comparison, and their medians

  /// The records and settings used, and the per-sample series the outputs tabulate: the names of
  /// theta, the arm's.
  std::vector<std::string> parameter_names;
  ///@{
  Measurement fit, validation;               ///< the fitted and the validation record
  ///@}
  FilterOptions filter;                      ///< both methods' and the validation's filter
  OutputErrorOptions output_error;           ///< its loop (PD law or measured torque), segments, solver
  std::optional<SyntheticSettings> synthetic;  ///< synthetic data: how it was made
  FitResiduals residuals;                    ///< per estimate, on the fitted record
  ValidationTorque validation_torque;        ///< per estimate, on the validation record
};

/// \brief The seed of the validation record (excitation and noise) for a run with `seed`.
///
/// A splitmix64 hash, so that it is no other run's fitted record.
/// \param seed the run's seed
/// \return the validation record's seed
std::uint64_t validation_seed(std::uint64_t seed);

/// \brief Runs everything; writes nothing. InputError for bad options or data.
/// \param s the scenario (its arm, and its ILC for the comparison)
/// \param spec the scenario's identification section
/// \param o the options
/// \return the result
IdentifyResult identify(const Scenario& s, const IdentificationSpec& spec, const IdentifyOptions& o);

}  // namespace ilc::identify
