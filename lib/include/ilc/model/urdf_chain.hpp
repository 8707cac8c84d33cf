/// \file
/// \brief A serial chain read from a URDF file (urdfdom): the plain data a SerialChain is built from.
///
/// Conventions are URDF's: the joint frame is the child link's frame; a joint's `<origin>` is the
/// fixed transform from the parent link frame to the joint frame at q = 0; the joint moves about
/// (revolute) or along (prismatic) its unit `<axis>`, given in the joint frame.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace ilc {

/// \brief A moving joint's kind.
enum class JointType {
  revolute,  ///< turns about its axis; continuous is revolute without position limits
  prismatic  ///< slides along its axis
};

/// \brief One moving joint of the chain.
///
/// `origin_*` is the transform from the frame of the previous moving link (the base link for the
/// first joint) to this joint's frame, with every fixed joint between them composed in.
struct JointSpec {
  std::string name;  ///< the URDF joint's name
  JointType type = JointType::revolute;  ///< revolute (or continuous) or prismatic
  Eigen::Matrix3d origin_rotation = Eigen::Matrix3d::Identity();  ///< URDF `<origin rpy>`
  Eigen::Vector3d origin_translation = Eigen::Vector3d::Zero();   ///< URDF `<origin xyz>`, m
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();                ///< unit vector, joint frame
  /// Lower position limit, rad or m. Limits are NaN when absent: a continuous joint, an empty
  /// range (lower >= upper, which is what urdfdom makes of omitted attributes) and a velocity or
  /// effort <= 0 count as absent.
  double lower = kAbsent();
  double upper = kAbsent();     ///< upper position limit, rad or m; NaN when absent
  double velocity = kAbsent();  ///< |q'| limit, rad/s or m/s; NaN when absent
  double effort = kAbsent();    ///< |tau| limit, N m or N; NaN when absent
  double damping = 0.0;         ///< viscous friction, N m s/rad (URDF `<dynamics damping>`)
  double friction = 0.0;        ///< Coulomb friction, N m (URDF `<dynamics friction>`)
  /// Reflected rotor inertia on the joint side (kg m^2, or kg for a prismatic joint): adds to
  /// M(i, i). URDF has no element for it; a scenario's arm.armature sets it.
  double armature = 0.0;

  /// \brief The value of an absent limit. \return quiet NaN
  static double kAbsent();
};

/// \brief The rigid body moved by one joint.
///
/// Its child link with every link hanging from it by fixed joints along the chain merged in
/// (parallel-axis theorem and rotation to the link frame).
struct LinkSpec {
  std::string name;                                      ///< the moving joint's child link
  std::vector<std::string> merged;                       ///< names of links merged into it
  double mass = 0.0;                                     ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();         ///< centre of mass, link frame, m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();     ///< about the COM, link-frame axes, kg m^2
};

/// \brief A serial chain: joints[i] moves links[i]; both have dof() entries.
///
/// Links that hang off the base-to-tip path (side branches, links beyond the tip) are not part
/// of the chain, as in KDL::Tree::getChain.
struct ChainSpec {
  std::string base_link;  ///< the URDF link the chain starts at (fixed)
  std::string tip_link;   ///< the URDF link it ends at
  std::vector<JointSpec> joints;  ///< the moving joints, base to tip
  std::vector<LinkSpec> links;    ///< the bodies they move
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< gravity acceleration in the base frame, m/s^2
  /// The standard parameters include the n armatures even where they are 0 (to identify or
  /// learn rotor inertias not known beforehand); otherwise only when some joint has one.
  bool armature_parameters = false;
  /// Simulate the joints' `<dynamics>` friction in the plant (SerialChain::friction), with the
  /// Coulomb term smoothed as friction tanh(q' / friction_smoothing).
  bool simulate_friction = false;
  double friction_smoothing = 0.01;  ///< rad/s or m/s

  /// \brief The number of moving joints. \return n
  int dof() const { return static_cast<int>(joints.size()); }
};

/// \brief Reads the chain from `base_link` to `tip_link` of the URDF file at `path`.
///
/// Throws InputError naming the element when: the file cannot be read or does not parse; the base
/// or tip link is missing; the tip is not a descendant of the base; a joint on the chain is not
/// revolute, continuous, prismatic or fixed, or has a zero axis; a link has a negative mass, an
/// inertia that is not positive semi-definite, or principal moments that break the triangle
/// inequality (I1 + I2 >= I3; a point mass with zero inertia is valid); the chain has no moving
/// joint, or more than SerialChain::kMaxDof. Before urdfdom reads the text, the XML itself is
/// checked (lib/src/model/urdf_check.hpp): every number the toolkit reads a finite plain decimal,
/// no part urdfdom would drop or default silently (a missing `<mass>`, a repeated or misspelt
/// element or attribute), and the links and joints one tree (no link with two parents, cycle,
/// self-loop, joint naming no `<link>`).
/// \param path the URDF file
/// \param base_link the link the chain starts at
/// \param tip_link the link it ends at
/// \return the chain
ChainSpec load_urdf_chain(const std::string& path, const std::string& base_link,
                          const std::string& tip_link);

/// \brief The same as load_urdf_chain() from the URDF text itself.
/// \param urdf_xml the URDF text
/// \param base_link the link the chain starts at
/// \param tip_link the link it ends at
/// \param source names the text in messages
/// \return the chain
ChainSpec load_urdf_chain_from_string(const std::string& urdf_xml, const std::string& base_link,
                                      const std::string& tip_link,
                                      const std::string& source = "<string>");

/// \brief Combines two bodies given in one frame.
///
/// Masses add, the COM is the mass-weighted mean, and each inertia moves to the common COM by the
/// parallel-axis theorem I += m (d^T d 1 - d d^T).
/// \param a one body
/// \param b the other, in the same frame
/// \return the combined body (a's name)
LinkSpec merge_bodies(const LinkSpec& a, const LinkSpec& b);

/// \brief Checks one link's mass and inertia (about its COM); throws InputError naming `where`.
/// \param where names the link in the message
/// \param mass kg
/// \param inertia about the COM, kg m^2
void check_inertia(const std::string& where, double mass, const Eigen::Matrix3d& inertia);

}  // namespace ilc
