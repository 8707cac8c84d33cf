/// \file
/// \brief The per-sample series an identification's tables show, computed from its estimates.
///
/// The fitted record's residuals and the validation record's measured against predicted torque.
#pragma once

#include <vector>

#include "ilc/identify/estimate.hpp"

namespace ilc::identify {

/// \brief The fitted record's residuals, per estimate (in the order given), samples x n.
///
/// Least squares: the filtered torque minus W(q, q', q', q'') theta on the interior samples
/// [trim, samples - trim), where it fitted (NaN outside). Output error: simulated minus measured
/// q (all NaN where its simulation fails).
struct FitResiduals {
  int trim = 0;  ///< samples dropped at each end for least squares
  std::vector<Mat> per_estimate;  ///< samples x n each
};

/// \brief The residuals of every estimate on the fitted record.
/// \param arm the model
/// \param fit the fitted record
/// \param filter the filter both methods used
/// \param oe the output-error model's loop and solver
/// \param estimates the estimates
/// \return the residuals
FitResiduals fit_residuals(const Manipulator& arm, const Measurement& fit, const FilterOptions& filter,
                           const OutputErrorOptions& oe, const std::vector<Estimate>& estimates);

/// \brief The validation record's interior samples [first, samples - first), as its RMSE counts
/// them: the filtered measured torque and, per estimate, W theta (rows x n each).
struct ValidationTorque {
  int first = 0;  ///< the first interior sample
  Mat measured;   ///< the filtered measured torque
  std::vector<Mat> predicted;  ///< W theta, per estimate
};

/// \brief The measured and predicted torque on the validation record.
/// \param arm the model
/// \param val the validation record
/// \param filter the filter
/// \param estimates the estimates
/// \return the torques
ValidationTorque validation_torque(const Manipulator& arm, const Measurement& val, const FilterOptions& filter,
                                   const std::vector<Estimate>& estimates);

}  // namespace ilc::identify
