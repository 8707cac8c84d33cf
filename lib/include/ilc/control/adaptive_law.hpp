/// \file
/// \brief The adaptive ILC laws shared by both schemes.
///
/// The error-tracking scheme (7)-(19) and the initial-rectifying scheme (53)-(55) are the same
/// laws applied to a different tracked trajectory q_r (q_d + q~* for the first, the rectified
/// reference for the second) and a different boundary-layer width (phi, nu). Each function below
/// is one equation.
#pragma once

#include <string>

#include "ilc/core/types.hpp"

namespace ilc {

/// \brief The gains of the laws.
struct Gains {
  double mu = 5.0;        ///< feedback gain of (17)
  double gamma1 = 1.2;    ///< parameter learning gain of (18)
  double gamma2 = 0.6;    ///< disturbance-bound learning gain of (19)
  double alpha = 5.0;     ///< sliding-variable slope of (7); not given by the paper
  double phi = 0.0005;    ///< boundary layer of the error-tracking scheme (8)
  double nu = 0.0005;     ///< boundary layer of the initial-rectifying scheme (below (52))
  double thetabar = 20.0; ///< projection bound of (18)
  double dbar = 5.0;      ///< projection bound of (19)
};

/// \brief Every gain once: its key, its member, whether the tuner may search it, whether a
/// scenario file must give it, and its meaning.
///
/// The scenario reader and writer, validate() (each must be > 0), the JSON echo and the tuner all
/// read this table (kGainFields): a new gain is a member of Gains, a row there and the law that
/// uses it.
struct GainField {
  const char* key;  ///< controller.KEY in a scenario file
  double Gains::*member;  ///< its member of Gains
  bool tunable;  ///< whether the tuner may search it
  /// whether a scenario file must give it (a gain added later is optional, so that earlier files
  /// still read, with the default of Gains)
  bool required;
  const char* meaning;  ///< its meaning
};
/// \brief The table of GainField rows, one per gain.
inline constexpr GainField kGainFields[] = {
    {"mu", &Gains::mu, true, true, "feedback gain of (17)"},
    {"gamma1", &Gains::gamma1, true, true, "parameter learning gain of (18)"},
    {"gamma2", &Gains::gamma2, true, true, "disturbance-bound learning gain of (19)"},
    {"alpha", &Gains::alpha, true, true, "slope of the sliding variable (7); the paper gives none"},
    {"phi", &Gains::phi, true, true, "boundary layer of the error-tracking scheme (8)"},
    {"nu", &Gains::nu, false, true, "boundary layer of the initial-rectifying scheme (below (52))"},
    {"thetabar", &Gains::thetabar, false, true, "projection bound of (18)"},
    {"dbar", &Gains::dbar, false, true, "projection bound of (19)"},
};

/// \brief The gain a tuned parameter names (a tunable row's key).
/// \param g the gains
/// \param name the parameter's name
/// \return the member of g; nullptr for another name
double* tunable_gain(Gains& g, const std::string& name);
/// \brief Whether a name is a tunable row's key.
/// \param name the parameter's name
/// \return true when the tuner may search it
bool is_tunable_gain(const std::string& name);
/// \brief The tunable gains' names, from kGainFields. \return "mu, gamma1, ..."
std::string tunable_gain_names();

/// \brief (7): z = q - q_r, dz = q' - q_r', s = dz + alpha z.
/// \param q the joint angles
/// \param dq the joint velocities
/// \param qr the tracked trajectory q_r
/// \param dqr q_r'
/// \param alpha the slope
/// \param[out] z q - q_r
/// \param[out] dz q' - q_r'
/// \param[out] s the sliding variable
void sliding_variable(const Vec& q, const Vec& dq, const Vec& qr, const Vec& dqr,
                      double alpha, Vec& z, Vec& dz, Vec& s);

/// \brief (8) componentwise, and sat_1(s/phi) used by (17).
/// \param s the sliding variable
/// \param phi the boundary layer's width
/// \param[out] s_phi s_phi of (8)
/// \param[out] sat_s sat_1(s/phi)
void boundary_layer(const Vec& s, double phi, Vec& s_phi, Vec& sat_s);

/// \brief (11): q_z' = q_r' - alpha z, q_z'' = q_r'' - alpha dz, the regressor's v, v' in (15).
/// \param dqr q_r'
/// \param ddqr q_r''
/// \param z q - q_r
/// \param dz q' - q_r'
/// \param alpha the slope
/// \param[out] v q_z'
/// \param[out] dv q_z''
void reference_velocity(const Vec& dqr, const Vec& ddqr, const Vec& z, const Vec& dz,
                        double alpha, Vec& v, Vec& dv);

/// \brief (18): thetahat_k = sat(thetahat_{k-1}) - gamma1 W^T s_phi;
/// theta_k = sat_thetabar(thetahat_k).
/// \param theta_prev the stored sat(thetahat_{k-1})(t)
/// \param W the regressor
/// \param s_phi s_phi of (8)
/// \param gamma1 the learning gain
/// \param thetabar the projection bound
/// \param[out] thetahat thetahat_k
/// \param[out] theta theta_k
void parameter_update(const Vec& theta_prev, const Mat& W, const Vec& s_phi, double gamma1,
                      double thetabar, Vec& thetahat, Vec& theta);

/// \brief (19): d*_{j,k} = sat(d*_{j,k-1}) + gamma2 |s_phi_j|; dhat_{j,k} = sat_dbar(d*_{j,k}).
/// \param d_prev the stored sat(d*_{k-1})(t)
/// \param s_phi s_phi of (8)
/// \param gamma2 the learning gain
/// \param dbar the projection bound
/// \param[out] dstar d*_k
/// \param[out] dhat dhat_k
void disturbance_update(const Vec& d_prev, const Vec& s_phi, double gamma2, double dbar,
                        Vec& dstar, Vec& dhat);

/// \brief (17): tau = -mu s_phi + W theta - diag(dhat) sat_1(s/phi).
///
/// The paper prints W thetahat_k; the proof ((20), (24)) needs the saturated theta_k, which the
/// caller passes by default.
/// \param s_phi s_phi of (8)
/// \param W the regressor
/// \param theta the parameter estimate
/// \param dhat the disturbance-bound estimate
/// \param sat_s sat_1(s/phi)
/// \param mu the feedback gain
/// \param[out] tau the control torque
void control_law(const Vec& s_phi, const Mat& W, const Vec& theta, const Vec& dhat,
                 const Vec& sat_s, double mu, Vec& tau);

}  // namespace ilc
