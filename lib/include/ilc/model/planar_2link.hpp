/// \file
/// \brief The paper's 2-link planar arm (43)-(44), (48).
///
/// Point masses m1, m2 at the ends of links of lengths r1, r2, gravity g, in the physically
/// correct form (docs/paper-in-code.md, 'The 2-link arm (44)').
#pragma once

#include "ilc/model/manipulator.hpp"

namespace ilc {

/// \brief The 2-link arm's physical parameters (the paper's values by default).
struct Planar2LinkParams {
  double m1 = 0.5;  ///< the first point mass, kg
  double m2 = 0.5;  ///< the second point mass, kg
  double r1 = 1.0;  ///< the first link's length, m
  double r2 = 0.8;  ///< the second link's length, m
  double g = 9.8;   ///< gravity, m/s^2
};

/// \brief The paper's planar 2-link arm (43)-(44) with the regressor (48).
class Planar2Link final : public Manipulator {
 public:
  /// \brief The arm with these parameters. \param p masses, lengths and gravity
  explicit Planar2Link(const Planar2LinkParams& p);

  std::string name() const override { return "planar_2link"; }
  int dof() const override { return 2; }
  int num_params() const override { return 3; }
  /// \brief The true parameters. \return theta = [(m1+m2) r1^2, m2 r2^2, m2 r1 r2]  (48)
  Vec theta() const override;

  void mass(const Vec& q, Mat& M) const override;
  void mass_dot(const Vec& q, const Vec& dq, Mat& Mdot) const override;
  void coriolis(const Vec& q, const Vec& dq, Mat& C) const override;
  void gravity(const Vec& q, Vec& G) const override;
  void regressor(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv,
                 Mat& W) const override;
  void dynamics(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv, Mat& M, Vec& cdq,
                Vec& G, Mat& W) const override;
  std::vector<std::string> parameter_names() const override;
  /// \copydoc Manipulator::regressor_partials
  ///
  /// By forward automatic differentiation (Eigen's AutoDiffScalar) of the regressor (48).
  void regressor_partials(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv,
                          const Vec& theta, Mat& Yq, Mat& Ydq, Mat& Yv, Mat& Ydv) const override;

  /// \brief The physical parameters. \return those the arm was built with
  const Planar2LinkParams& params() const { return p_; }

 private:
  struct Trig {
    double c1, c2, s2, c12;
  };
  static Trig trig(const Vec& q);
  void mass(const Trig& tr, Mat& M) const;
  void coriolis(const Trig& tr, const Vec& dq, Mat& C) const;
  void gravity(const Trig& tr, Vec& G) const;
  void regressor(const Trig& tr, const Vec& dq, const Vec& v, const Vec& dv, Mat& W) const;

  Planar2LinkParams p_;
  double th1_, th2_, th3_;  // theta, cached
};

}  // namespace ilc
