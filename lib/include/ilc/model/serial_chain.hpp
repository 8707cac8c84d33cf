// General serial-chain dynamics M(q) q'' + C(q, q') q' + G(q) = tau for a chain of revolute and
// prismatic joints (a ChainSpec, e.g. from load_urdf_chain).
//
// Method (exact, not yet fast): forward kinematics gives each link's frame; the link's Jacobians
// (origin velocity and angular velocity, in link-frame axes) give its energy in the standard
// inertial parameters, so M is a sum of Jacobian products (O(n^3) per call) and G the gradient of
// the potential energy. C is the Christoffel form computed from dM/dq obtained by forward
// automatic differentiation (Eigen's AutoDiffScalar) of the same M, so Property 1
// x^T (Mdot - 2C) x = 0 holds to rounding. The regressor is built column by column from the same
// functions with unit parameter vectors (W column p = M_p v' + C_p v + G_p, all linear in theta):
// O(n^5) per call; an O(n) recursive regressor is a later step.
//
// Standard parameters: ten per link, link after link, in the order
//   [m, m c_x, m c_y, m c_z, I_xx, I_xy, I_xz, I_yy, I_yz, I_zz]
// with c the centre of mass and I the inertia about the LINK FRAME ORIGIN, both in link-frame
// axes: I_o = I_c + m (c^T c 1 - c c^T), I_c about the COM (ChainSpec's LinkSpec::inertia).
// Friction (JointSpec::damping, friction) is not part of M, C, G or W.
//
// No allocation in mass, mass_dot, coriolis, gravity or regressor: all work arrays are on the
// stack with a compile-time maximum of kMaxDof joints (the autodiff work arrays of mass_dot,
// coriolis and regressor take about 100 KB of stack: mind small thread stacks). The object is
// immutable and safe to share between threads. C and W are slow for now (tens of microseconds
// at 2-3 joints); the benchmark and the recursive regressor come with the next step.
#pragma once

#include <array>
#include <vector>

#include "ilc/model/manipulator.hpp"
#include "ilc/model/urdf_chain.hpp"

namespace ilc {

// The ten standard parameters of one link (see above) from its mass, COM and COM inertia.
Eigen::Matrix<double, 10, 1> standard_parameters(const LinkSpec& link);

class SerialChain final : public Manipulator {
 public:
  static constexpr int kMaxDof = 16;
  static constexpr int kParamsPerLink = 10;

  // Throws InputError when the spec has no joint, more than kMaxDof joints, sizes that differ
  // between joints and links, a zero axis, or a link with an impossible mass or inertia.
  explicit SerialChain(ChainSpec spec, std::string name = "serial_chain");

  std::string name() const override { return name_; }
  std::vector<std::string> joint_names() const override;
  int dof() const override { return n_; }
  int num_params() const override { return kParamsPerLink * n_; }
  Vec theta() const override { return theta_; }  // standard parameters, 10 n

  void mass(const Vec& q, Mat& M) const override;
  void mass_dot(const Vec& q, const Vec& dq, Mat& Mdot) const override;
  void coriolis(const Vec& q, const Vec& dq, Mat& C) const override;
  void gravity(const Vec& q, Vec& G) const override;
  void regressor(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv,
                 Mat& W) const override;
  // regressor_partials: not yet provided (the default throws InputError naming the model).

  // The pose of link i's frame in the base frame at q: rotation R (3x3) and origin p (3).
  void link_pose(const Vec& q, int i, Eigen::Matrix3d& R, Eigen::Vector3d& p) const;

  const ChainSpec& spec() const { return spec_; }

  // Internal per-joint constants, public only for the templated algorithms in the .cpp file.
  struct Joint {
    Eigen::Matrix3d origin_R;
    Eigen::Vector3d origin_p;
    Eigen::Vector3d axis;
    bool revolute;
  };
  struct LinkParams {  // standard parameters of one link
    double m;
    Eigen::Vector3d h;  // m c
    Eigen::Matrix3d I;  // about the link origin
  };

 private:
  ChainSpec spec_;
  std::string name_;
  int n_;
  std::array<Joint, kMaxDof> joints_;
  std::array<LinkParams, kMaxDof> params_;
  Vec theta_;
};

}  // namespace ilc
