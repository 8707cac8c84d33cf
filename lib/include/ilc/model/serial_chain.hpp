/// \file
/// \brief General serial-chain dynamics M(q) q'' + C(q, q') q' + G(q) = tau for a chain of
/// revolute and prismatic joints.
///
/// A ChainSpec, e.g. from load_urdf_chain, by recursive spatial-vector algorithms in the link
/// frames (Featherstone 2008):
///
///     M     composite-rigid-body algorithm, O(n^2);
///     G     Newton-Euler with the base accelerating against gravity, O(n);
///     C     the Christoffel form (so Property 1 holds), column k from a modified Newton-Euler pass
///           with v = e_k (below), O(n^2); mass_dot = C + C^T, which Property 1 implies;
///     W     the Slotine-Li regressor of M v' + C(q, q') v + G, O(n^2) (the size of W itself).
///
/// The modified Newton-Euler pass (Niemeyer and Slotine 1991, in the Christoffel-consistent form
/// of Echeandia and Wensing 2021) carries two velocities per link, V_i = J_i q' and U_i = J_i v,
/// and the acceleration A_i = J_i v' + Jdot_i v (plus the base's -g); link i then exerts
///
///     f_i = I_i (A_i + 1/2 V_i x U_i) + 1/2 (V_i x* I_i U_i + U_i x* I_i V_i),
///
/// which is linear in the link's ten parameters, so its regressor follows column by column.
///
/// Parameters. Standard: ten per link, link after link, in the order
///
///     [m, m c_x, m c_y, m c_z, I_xx, I_xy, I_xz, I_yy, I_yz, I_zz]
///
/// with c the centre of mass and I the inertia about the LINK FRAME ORIGIN, both in link-frame
/// axes: I_o = I_c + m (c^T c 1 - c c^T), I_c about the COM (ChainSpec's LinkSpec::inertia).
/// Base (the default): the identifiable combinations found numerically (base_parameters.hpp) on
/// regressor rows at 70 random states of a fixed seed (revolute positions over +-pi, prismatic
/// ones across their range). Columns
/// are tried from the base link to the tip; within a link whose joint turns about its frame's z
/// axis: Izz, Ixx, the products and the first moments x and y before Iyy and the first moment z
/// (the same pattern with the axes cycled for a joint about x or y); then the armatures; masses
/// last. So a link's mass, Iyy and first moment along its axis regroup into its parent's as in
/// the classical closed forms (Khalil and Dombre). A base parameter keeps the name of its kept
/// standard one, with R appended when others are regrouped into it (ZZ1R: "link1.IzzR").
/// W theta and every figure of the dynamics are the same in both sets; num_params, theta, W and
/// parameter_names follow the chosen one. Friction (JointSpec::damping, friction) is not part of
/// M, C, G or W. Armature (JointSpec::armature, the reflected rotor inertia) adds diag(Ia) to M;
/// when any joint has one (or ChainSpec::armature_parameters), the standard set gains one
/// parameter per joint, "<joint>.Ia", after the links' 10 n, with W column v'_j.
///
/// No allocation in the dynamics: work arrays are on the stack with a compile-time maximum of
/// kMaxDof joints (measured with -fstack-usage at -O3: regressor and dynamics about 24 KB,
/// regressor_partials about 104 KB; fine for glibc's 8 MB thread stacks, not for musl's 128 KB).
/// The object is immutable and safe to share between threads.
#pragma once

#include <array>
#include <vector>

#include "ilc/model/base_parameters.hpp"
#include "ilc/model/manipulator.hpp"
#include "ilc/model/urdf_chain.hpp"

namespace ilc {

/// \brief The ten standard parameters of one link (see above) from its mass, COM and COM inertia.
///
/// An entry below 1e-12 of the largest of its kind (first moments, inertias) is rounding: 0.
/// \param link the link
/// \return [m, m c_x, m c_y, m c_z, I_xx, I_xy, I_xz, I_yy, I_yz, I_zz], I about the link origin
Eigen::Matrix<double, 10, 1> standard_parameters(const LinkSpec& link);

/// \brief M(q) of the chain `spec` (armatures included), bit for bit as SerialChain::mass computes
/// it, without building a SerialChain.
///
/// Its constructor finds the base parameters numerically (2-4 ms for the PUMA 560), this takes
/// microseconds. For checks that need only M (validate()). Throws InputError when the spec has no
/// joint, more than kMaxDof, or links and joints that differ in number.
/// \param spec the chain
/// \param q joint positions, n
/// \param[out] M M(q), resized to n x n
void chain_mass_matrix(const ChainSpec& spec, const Vec& q, Mat& M);

/// \brief A serial chain of revolute and prismatic joints (a ChainSpec) as a Manipulator.
class SerialChain final : public Manipulator {
 public:
  static constexpr int kMaxDof = 16;  ///< the most joints a chain may have
  static constexpr int kParamsPerLink = 10;  ///< standard parameters per link

  /// \brief The parameter set of theta and W.
  enum class Parameters {
    kBase,     ///< the identifiable (base) combinations, the default
    kStandard  ///< ten per link (and the armatures)
  };

  /// \brief The chain's model. Throws InputError when the spec has no joint, more than kMaxDof
  /// joints, sizes that differ between joints and links, a zero axis, or a link with an impossible
  /// mass or inertia.
  /// \param spec the chain
  /// \param name the model's name
  /// \param parameters the parameter set of theta and W
  explicit SerialChain(ChainSpec spec, std::string name = "serial_chain",
                       Parameters parameters = Parameters::kBase);

  std::string name() const override { return name_; }
  std::vector<std::string> joint_names() const override;
  int dof() const override { return n_; }
  int num_params() const override { return static_cast<int>(theta_.size()); }
  /// \brief The true parameters. \return base or standard, as constructed
  Vec theta() const override { return theta_; }
  std::vector<std::string> parameter_names() const override;

  void mass(const Vec& q, Mat& M) const override;
  void mass_dot(const Vec& q, const Vec& dq, Mat& Mdot) const override;
  void coriolis(const Vec& q, const Vec& dq, Mat& C) const override;
  void gravity(const Vec& q, Vec& G) const override;
  void regressor(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv,
                 Mat& W) const override;
  void dynamics(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv, Mat& M, Vec& cdq,
                Vec& G, Mat& W) const override;
  /// \copydoc Manipulator::regressor_partials
  ///
  /// Exact: Ydv = M(q) and Yv = C(q, q'), Ydq = C(q, v) (C is bilinear and symmetric in its two
  /// velocity slots), Yq by forward automatic differentiation of the Newton-Euler pass; all with
  /// the inertias of `theta` (in the chain's parameter set).
  void regressor_partials(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv,
                          const Vec& theta, Mat& Yq, Mat& Ydq, Mat& Yv, Mat& Ydv) const override;

  /// \brief Whether friction() is simulated: ChainSpec::simulate_friction and some joint has it.
  /// \return true when it is
  bool has_friction() const override { return friction_; }
  /// \brief With ChainSpec::simulate_friction: tau_f,j = damping_j q'_j + friction_j tanh(q'_j / v_s).
  ///
  /// URDF `<dynamics damping friction>`; v_s = ChainSpec::friction_smoothing, so the plant stays
  /// smooth for the integrator.
  /// \param dq joint velocities q', n
  /// \param[out] tau_f the friction torques, n
  void friction(const Vec& dq, Vec& tau_f) const override;

  /// \brief The chosen parameter set. \return base or standard, as constructed
  Parameters parameters() const { return parameters_; }
  /// \brief The standard set's values (10 n, plus n armatures), whatever the chosen set.
  /// \return the standard parameters
  Vec standard_theta() const { return theta_s_; }
  /// \brief The standard set's names, whatever the chosen set. \return "<link>.<m|mcx|..|Izz>" ...
  std::vector<std::string> standard_names() const;
  /// \brief The base set's names, whatever the chosen set. \return the names, with R when regrouping
  std::vector<std::string> base_names() const;
  /// \brief The standard set's regressor, whatever the chosen set.
  /// \param q joint positions, n
  /// \param dq joint velocities q', n
  /// \param v the velocity argument, n
  /// \param dv the acceleration argument v', n
  /// \param[out] W the standard regressor, n x (10 n, plus n armatures)
  void standard_regressor(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv,
                          Mat& W) const;
  /// \brief The reduction of the standard set to the base set. \return it
  const BaseParameters& base() const { return base_; }

  /// \brief The pose of link i's frame in the base frame at q.
  /// \param q joint positions, n
  /// \param i the link, 0-based
  /// \param[out] R its rotation (3x3)
  /// \param[out] p its origin (3)
  void link_pose(const Vec& q, int i, Eigen::Matrix3d& R, Eigen::Vector3d& p) const;

  /// \brief The chain. \return the spec the model was built from
  const ChainSpec& spec() const { return spec_; }

  /// \brief Internal per-joint constants, public only for the templated algorithms in the .cpp file.
  struct Joint {
    Eigen::Matrix3d origin_R;  ///< rotation from the previous link's frame
    Eigen::Vector3d origin_p;  ///< translation from the previous link's frame
    Eigen::Vector3d axis;      ///< unit axis, joint frame
    bool revolute;             ///< revolute; false: prismatic
  };
  /// \brief One link's standard parameters as a spatial inertia about its origin (internal).
  struct LinkParams {
    double m = 0.0;  ///< mass
    Eigen::Vector3d h = Eigen::Vector3d::Zero();  ///< m c
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();  ///< about the link origin
  };

 private:
  ChainSpec spec_;
  std::string name_;
  int n_;
  std::array<Joint, kMaxDof> joints_;
  Parameters parameters_;
  std::array<LinkParams, kMaxDof> inertia_;        // the true links, for M, C and G
  bool armature_ = false;                          // any joint with armature > 0
  bool friction_ = false;                          // simulated, and some joint has it
  std::array<double, kMaxDof> Ia_{};               // per joint
  Vec theta_s_;                                    // standard parameters, 10 n (+ n)
  BaseParameters base_;
  Vec theta_;                                      // in the chosen set
};

}  // namespace ilc
