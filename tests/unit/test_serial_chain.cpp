// SerialChain and the URDF loader: the 2-link URDF against the hand-written Planar2Link,
// Property 1 and Property 2 at random states, mass_dot against a central difference, M, G and
// C q' against Orocos KDL built from the same URDF, the recursive algorithms against the older
// energy-based implementation (reference_chain.hpp), the base parameters (closed form, fresh
// states, a known stack), armature, the regressor partials, dynamics() against the separate
// calls, and every refused URDF naming its element.
#define BOOST_TEST_MODULE test_serial_chain
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include <Eigen/SVD>
#include <kdl/chaindynparam.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include "ilc/core/types.hpp"
#include "ilc/model/planar_2link.hpp"
#include "ilc/model/serial_chain.hpp"
#include "ilc/model/urdf_chain.hpp"
#include "reference_chain.hpp"
#include "test_support.hpp"

using ilc::ChainSpec;
using ilc::Mat;
using ilc::SerialChain;
using ilc::Vec;
using ilc_test::uniform;

namespace {

constexpr int kStates = 50;  // random states per check

const std::string kDir = ILC_URDF_DIR;

struct Arm {
  std::string file, base, tip;
  Eigen::Vector3d gravity;
};

const Arm kPlanar{kDir + "/planar_2link.urdf", "base_link", "link2", {0.0, -9.8, 0.0}};
const Arm kArm3{kDir + "/arm_3dof.urdf", "base_link", "tool", {0.0, 0.0, -9.81}};
const Arm kPuma{kDir + "/puma560.urdf", "base_link", "flange", {0.0, 0.0, -9.81}};

// A prismatic joint between two revolute ones, with tilted origins and axes (a string URDF).
const char* kPrismaticUrdf = R"(<robot name="rpr">
  <link name="b"/>
  <joint name="j1" type="revolute"><parent link="b"/><child link="l1"/>
    <origin xyz="0.1 0 0.2" rpy="0.2 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="1" effort="10"/></joint>
  <link name="l1"><inertial><origin xyz="0.1 0.02 0.05" rpy="0.3 0.1 0"/><mass value="1.2"/>
    <inertia ixx="0.01" ixy="0.001" ixz="0" iyy="0.012" iyz="0.0005" izz="0.008"/></inertial></link>
  <joint name="j2" type="prismatic"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.2 0 0.1" rpy="0 0.4 0"/><axis xyz="1 0.2 0"/>
    <limit lower="0" upper="0.5" velocity="0.5" effort="100"/></joint>
  <link name="l2"><inertial><origin xyz="0.05 0 -0.02"/><mass value="0.7"/>
    <inertia ixx="0.004" ixy="0" ixz="0.0003" iyy="0.005" iyz="0" izz="0.006"/></inertial></link>
  <joint name="j3" type="continuous"><parent link="l2"/><child link="l3"/>
    <origin xyz="0 0.1 0.3" rpy="0 0 0.5"/><axis xyz="0 1 1"/></joint>
  <link name="l3"><inertial><origin xyz="0.15 0.01 0" rpy="0 0 0.2"/><mass value="0.5"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/></inertial></link>
</robot>)";

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/ilc_test_serial_chain_" + name + ".urdf";
  std::ofstream(path) << text;
  return path;
}

ChainSpec load(const Arm& arm) {
  ChainSpec spec = ilc::load_urdf_chain(arm.file, arm.base, arm.tip);
  spec.gravity = arm.gravity;
  return spec;
}

SerialChain make_chain(const Arm& arm,
                       SerialChain::Parameters set = SerialChain::Parameters::kBase) {
  return SerialChain(load(arm), arm.file, set);
}

Vec random_vec(std::mt19937_64& gen, int n, double lo, double hi) {
  Vec v(n);
  for (int i = 0; i < n; ++i) v[i] = uniform(gen, lo, hi);
  return v;
}

Vec random_q(std::mt19937_64& gen, const SerialChain& arm) {
  Vec q = random_vec(gen, arm.dof(), -M_PI, M_PI);
  for (int i = 0; i < arm.dof(); ++i)
    if (arm.spec().joints[i].type == ilc::JointType::prismatic) q[i] = uniform(gen, 0.0, 0.5);
  return q;
}

double max_abs(const Mat& A) { return A.cwiseAbs().maxCoeff(); }

// Property 1 and Property 2 at random states; returns the worst residuals for the log.
void check_properties(const SerialChain& arm, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  const int n = arm.dof();
  Mat M(n, n), Md(n, n), C(n, n), W(n, arm.num_params());
  Vec G(n);
  const Vec theta = arm.theta();
  double worst1 = 0.0, worst2 = 0.0;
  for (int s = 0; s < kStates; ++s) {
    const Vec q = random_q(gen, arm), dq = random_vec(gen, n, -2, 2);
    const Vec v = random_vec(gen, n, -2, 2), dv = random_vec(gen, n, -5, 5);
    const Vec x = random_vec(gen, n, -1, 1);
    arm.mass(q, M);
    arm.mass_dot(q, dq, Md);
    arm.coriolis(q, dq, C);
    arm.gravity(q, G);
    arm.regressor(q, dq, v, dv, W);
    // Property 1, relative to |x|^2 |M| |q'|: rounding of O(n^2) products of size 1.
    const double r1 = std::abs(x.dot((Md - 2.0 * C) * x)) /
                      (x.squaredNorm() * max_abs(M) * dq.norm());
    // Property 2, relative to the size of the terms it sums.
    const Vec y = M * dv + C * v + G;
    const double scale = (M * dv).norm() + (C * v).norm() + G.norm();
    const double r2 = (W * theta - y).norm() / scale;
    worst1 = std::max(worst1, r1);
    worst2 = std::max(worst2, r2);
    // 1e-10: both are identities in exact arithmetic; rounding gives about 1e-15.
    BOOST_CHECK_MESSAGE(r1 <= 1e-10, arm.name() << " state " << s << ": Property 1 residual "
                                                << r1);
    BOOST_CHECK_MESSAGE(r2 <= 1e-10, arm.name() << " state " << s << ": Property 2 residual "
                                                << r2);
    BOOST_CHECK_MESSAGE(max_abs(M - M.transpose()) <= 1e-15 * max_abs(M),
                        arm.name() << " state " << s << ": M is not symmetric");
  }
  BOOST_TEST_MESSAGE(arm.name() << ": worst Property 1 residual " << worst1
                                << ", worst Property 2 residual " << worst2);
}

// M, G and C q' against KDL::ChainDynParam on the chain kdl_parser builds from the same URDF.
void check_against_kdl(const SerialChain& arm, const KDL::Tree& tree, const std::string& base,
                       const std::string& tip, std::uint64_t seed) {
  KDL::Chain chain;
  BOOST_REQUIRE(tree.getChain(base, tip, chain));
  const int n = arm.dof();
  BOOST_REQUIRE_EQUAL(static_cast<int>(chain.getNrOfJoints()), n);
  const Eigen::Vector3d g = arm.spec().gravity;
  KDL::ChainDynParam dyn(chain, KDL::Vector(g[0], g[1], g[2]));
  std::mt19937_64 gen(seed);
  Mat M(n, n), C(n, n);
  Vec G(n);
  KDL::JntArray kq(n), kdq(n), kG(n), kC(n);
  KDL::JntSpaceInertiaMatrix kM(n);
  double worstM = 0.0, worstG = 0.0, worstC = 0.0;
  for (int s = 0; s < kStates; ++s) {
    const Vec q = random_q(gen, arm), dq = random_vec(gen, n, -2, 2);
    kq.data = q;
    kdq.data = dq;
    BOOST_REQUIRE_EQUAL(dyn.JntToMass(kq, kM), 0);
    BOOST_REQUIRE_EQUAL(dyn.JntToGravity(kq, kG), 0);
    BOOST_REQUIRE_EQUAL(dyn.JntToCoriolis(kq, kdq, kC), 0);
    arm.mass(q, M);
    arm.gravity(q, G);
    arm.coriolis(q, dq, C);
    const double eM = max_abs(M - kM.data) / max_abs(kM.data);
    const double eG = (G - kG.data).cwiseAbs().maxCoeff() / kG.data.cwiseAbs().maxCoeff();
    const Vec Cdq = C * dq;
    const double eC = (Cdq - kC.data).cwiseAbs().maxCoeff() /
                      std::max(kC.data.cwiseAbs().maxCoeff(), max_abs(M) * dq.squaredNorm() * 1e-3);
    worstM = std::max(worstM, eM);
    worstG = std::max(worstG, eG);
    worstC = std::max(worstC, eC);
    // 1e-9 relative (the issue's figure): two exact methods differ by rounding only.
    BOOST_CHECK_MESSAGE(eM <= 1e-9, arm.name() << " state " << s << ": M vs KDL " << eM);
    BOOST_CHECK_MESSAGE(eG <= 1e-9, arm.name() << " state " << s << ": G vs KDL " << eG);
    BOOST_CHECK_MESSAGE(eC <= 1e-9, arm.name() << " state " << s << ": C q' vs KDL " << eC);
  }
  BOOST_TEST_MESSAGE(arm.name() << " vs KDL: worst relative M " << worstM << ", G " << worstG
                                << ", C q' " << worstC);
}

// Expects load_urdf_chain_from_string to throw InputError whose message contains `needle`.
void check_refused(const std::string& urdf, const std::string& base, const std::string& tip,
                   const std::string& needle) {
  bool thrown = false;
  try {
    ilc::load_urdf_chain_from_string(urdf, base, tip, "test");
  } catch (const ilc::InputError& e) {
    thrown = true;
    const std::string msg = e.what();
    BOOST_CHECK_MESSAGE(msg.find(needle) != std::string::npos,
                        "message '" << msg << "' does not name '" << needle << "'");
  }
  BOOST_CHECK_MESSAGE(thrown, "no InputError for the case naming '" << needle << "'");
}

// A 1-joint robot whose child link has the given <inertial> body and joint type.
std::string one_joint(const std::string& type, const std::string& inertial) {
  return R"(<robot name="r"><link name="b"/>
    <joint name="j" type=")" + type + R"("><parent link="b"/><child link="c"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
    <link name="c">)" + inertial + "</link></robot>";
}

std::string inertial(const std::string& mass, const std::string& moments) {
  return R"(<inertial><mass value=")" + mass + R"("/><inertia )" + moments + "/></inertial>";
}

}  // namespace

BOOST_AUTO_TEST_CASE(planar_urdf_equals_planar_2link) {
  const SerialChain arm = make_chain(kPlanar, SerialChain::Parameters::kStandard);
  const ilc::Planar2Link ref(ilc::Planar2LinkParams{});
  BOOST_REQUIRE_EQUAL(arm.dof(), 2);
  BOOST_REQUIRE_EQUAL(arm.num_params(), 20);
  std::mt19937_64 gen(20261214);
  Mat M(2, 2), Mr(2, 2), C(2, 2), Cr(2, 2), W(2, 20), Wr(2, 3);
  Vec G(2), Gr(2);
  const Vec theta = arm.theta(), theta_r = ref.theta();
  for (int s = 0; s < kStates; ++s) {
    const Vec q = random_vec(gen, 2, -M_PI, M_PI), dq = random_vec(gen, 2, -2, 2);
    const Vec v = random_vec(gen, 2, -2, 2), dv = random_vec(gen, 2, -5, 5);
    arm.mass(q, M);
    ref.mass(q, Mr);
    arm.coriolis(q, dq, C);
    ref.coriolis(q, dq, Cr);
    arm.gravity(q, G);
    ref.gravity(q, Gr);
    arm.regressor(q, dq, v, dv, W);
    ref.regressor(q, dq, v, dv, Wr);
    const Vec y = W * theta, yr = Wr * theta_r;
    // 1e-12 mixed: the same formulas by another route, rounding only (entries up to about 10).
    for (int i = 0; i < 2; ++i) {
      ILC_CHECK_MIXED("state " << s << " G(" << i << ")", G[i], Gr[i], 1e-12);
      ILC_CHECK_MIXED("state " << s << " W theta(" << i << ")", y[i], yr[i], 1e-12);
      for (int j = 0; j < 2; ++j) {
        ILC_CHECK_MIXED("state " << s << " M(" << i << "," << j << ")", M(i, j), Mr(i, j), 1e-12);
        ILC_CHECK_MIXED("state " << s << " C(" << i << "," << j << ")", C(i, j), Cr(i, j), 1e-12);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(standard_parameters_of_point_masses) {
  const SerialChain arm = make_chain(kPlanar);
  const Vec th = arm.standard_theta();
  // Link 2: m = 0.5 at (0.8, 0, 0): m c_x = 0.4, I_o = m diag(0, r^2, r^2) = (0, 0.32, 0.32).
  constexpr double kTol = 1e-15;  // exact decimal arithmetic on a few operands
  ILC_CHECK_ABS("m2", th[10], 0.5, kTol);
  ILC_CHECK_ABS("m2 c_x", th[11], 0.4, kTol);
  ILC_CHECK_ABS("I_xx", th[14], 0.0, kTol);
  ILC_CHECK_ABS("I_yy", th[17], 0.32, kTol);
  ILC_CHECK_ABS("I_zz", th[19], 0.32, kTol);
}

BOOST_AUTO_TEST_CASE(properties_hold_for_every_arm) {
  for (const auto set : {SerialChain::Parameters::kBase, SerialChain::Parameters::kStandard}) {
    check_properties(make_chain(kPlanar, set), 1);
    check_properties(make_chain(kArm3, set), 2);
    check_properties(make_chain(kPuma, set), 4);
    check_properties(SerialChain(ilc::load_urdf_chain_from_string(kPrismaticUrdf, "b", "l3"),
                                 "rpr", set), 3);
  }
}

// The recursive algorithms against the energy-based reference (reference_chain.hpp), which
// shares no code with them: M, the whole Christoffel matrix C (not only C times q'), G and
// every column of the standard regressor.
BOOST_AUTO_TEST_CASE(recursive_algorithms_equal_the_energy_based_reference) {
  const ChainSpec prismatic = ilc::load_urdf_chain_from_string(kPrismaticUrdf, "b", "l3");
  for (const ChainSpec& spec : {load(kPlanar), load(kArm3), load(kPuma), prismatic}) {
    const SerialChain arm(spec, spec.tip_link, SerialChain::Parameters::kStandard);
    const ilc_test::ReferenceChain ref(spec);
    const int n = arm.dof(), m = arm.num_params();
    std::mt19937_64 gen(99);
    Mat M(n, n), Mr(n, n), C(n, n), Cr(n, n), W(n, m), Wr(n, m);
    Vec G(n), Gr(n);
    double worst = 0.0;
    for (int s = 0; s < kStates; ++s) {
      const Vec q = random_q(gen, arm), dq = random_vec(gen, n, -2, 2);
      const Vec v = random_vec(gen, n, -2, 2), dv = random_vec(gen, n, -5, 5);
      arm.mass(q, M);
      ref.mass(q, Mr);
      arm.coriolis(q, dq, C);
      ref.coriolis(q, dq, Cr);
      arm.gravity(q, G);
      ref.gravity(q, Gr);
      arm.regressor(q, dq, v, dv, W);
      ref.regressor(q, dq, v, dv, Wr);
      // Relative to each quantity's largest entry: two exact methods, rounding of O(n) sums.
      const double eG = (G - Gr).cwiseAbs().maxCoeff() / std::max(Gr.cwiseAbs().maxCoeff(), 1e-300);
      const double e = std::max({max_abs(M - Mr) / max_abs(Mr), max_abs(C - Cr) / max_abs(Cr),
                                 eG, max_abs(W - Wr) / max_abs(Wr)});
      worst = std::max(worst, e);
      BOOST_CHECK_MESSAGE(e <= 1e-12, spec.tip_link << " state " << s << ": " << e);
    }
    BOOST_TEST_MESSAGE(spec.tip_link << ": recursive vs energy-based, worst relative " << worst);
  }
}

// Base parameters: W_b theta_b = W_s theta_s at states the reduction never saw, for a random
// standard vector (not only the arm's own); W_b of full column rank on those states; and the
// planar arm's set equal to its closed form (Khalil and Dombre, planar 2R in a vertical plane:
// ZZ1R = ZZ1 + m2 l1^2, MX1R = MX1 + m2 l1, MY1, ZZ2, MX2, MY2).
// A PUMA with Corke's rotor inertias as armature (kg m^2), and the prismatic test chain.
SerialChain puma_with_armature() {
  ChainSpec spec = load(kPuma);
  const double Ia[6] = {0.784, 2.325, 0.577, 0.191, 0.171, 0.194};
  for (int i = 0; i < 6; ++i) spec.joints[i].armature = Ia[i];
  return SerialChain(spec, "puma_armature");
}

SerialChain prismatic_chain(SerialChain::Parameters set = SerialChain::Parameters::kBase) {
  return SerialChain(ilc::load_urdf_chain_from_string(kPrismaticUrdf, "b", "l3"), "rpr", set);
}

BOOST_AUTO_TEST_CASE(base_parameters_reproduce_the_standard_regressor) {
  for (const SerialChain& arm : {make_chain(kPlanar), make_chain(kArm3), make_chain(kPuma),
                                 puma_with_armature(), prismatic_chain()}) {
    const int n = arm.dof(), m = arm.num_params(), ms = static_cast<int>(arm.standard_theta().size());
    const ilc::BaseParameters& b = arm.base();
    BOOST_REQUIRE_EQUAL(b.size(), m);
    std::mt19937_64 gen(5);
    const Vec theta_s = random_vec(gen, ms, -1, 1), theta_b = b.to_base(theta_s);
    const int states = 200;
    Mat Wb(n, m), Ws(n, ms), stack(states * n, m);
    double worst = 0.0;
    for (int s = 0; s < states; ++s) {
      const Vec q = random_q(gen, arm), dq = random_vec(gen, n, -2, 2);
      const Vec v = random_vec(gen, n, -2, 2), dv = random_vec(gen, n, -5, 5);
      arm.regressor(q, dq, v, dv, Wb);
      arm.standard_regressor(q, dq, v, dv, Ws);
      const Vec ys = Ws * theta_s;
      const double e = (Wb * theta_b - ys).norm() / (Ws.cwiseAbs() * theta_s.cwiseAbs()).norm();
      worst = std::max(worst, e);
      // 1e-10: an identity up to the rounding of K (a least-squares solve, about 1e-14).
      BOOST_CHECK_MESSAGE(e <= 1e-10, arm.name() << " state " << s << ": base vs standard " << e);
      stack.middleRows(s * n, n) = Wb;
    }
    // A base set has no direction the data cannot see. Unscaled: scaling each column to unit
    // norm would make a column of pure rounding noise look independent (a bug this caught).
    const Eigen::JacobiSVD<Mat> svd(stack);
    const double cond = svd.singularValues()[0] / svd.singularValues()[m - 1];
    BOOST_CHECK_MESSAGE(cond < 1e6, arm.name() << ": base regressor condition " << cond);
    BOOST_TEST_MESSAGE(arm.name() << ": " << m << " base of " << ms << " standard parameters; worst "
                               << "relative mismatch " << worst << "; condition " << cond
                               << "; greedy residuals: smallest kept " << b.smallest_kept_residual
                               << ", largest dropped " << b.largest_dropped_residual);
  }
  // The planar arm's closed form, with point masses m1 = m2 = 0.5 at r1 = 1, r2 = 0.8.
  const SerialChain arm = make_chain(kPlanar);
  const std::vector<std::string> names = arm.parameter_names();
  const Vec th = arm.theta();
  auto value = [&](const std::string& name) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return th[static_cast<Eigen::Index>(i)];
    BOOST_ERROR("no base parameter " << name);
    return 1e300;
  };
  BOOST_REQUIRE_EQUAL(arm.num_params(), 6);
  constexpr double kTol = 1e-12;  // K from a least-squares solve: rounding only
  ILC_CHECK_ABS("ZZ1R", value("link1.IzzR"), (0.5 + 0.5) * 1.0, kTol);  // (48)'s theta1
  ILC_CHECK_ABS("MX1R", value("link1.mcxR"), (0.5 + 0.5) * 1.0, kTol);
  ILC_CHECK_ABS("MY1", value("link1.mcy"), 0.0, kTol);
  ILC_CHECK_ABS("ZZ2", value("link2.Izz"), 0.5 * 0.8 * 0.8, kTol);     // (48)'s theta2
  ILC_CHECK_ABS("MX2", value("link2.mcx"), 0.5 * 0.8, kTol);           // (48)'s theta3 / r1
  ILC_CHECK_ABS("MY2", value("link2.mcy"), 0.0, kTol);
}

// The regressor partials against central differences of y = W(q, dq, v, dv) theta.
BOOST_AUTO_TEST_CASE(regressor_partials_match_finite_differences) {
  for (const SerialChain& arm : {make_chain(kArm3), make_chain(kPuma), puma_with_armature(),
                                 make_chain(kPuma, SerialChain::Parameters::kStandard), prismatic_chain(),
                                 prismatic_chain(SerialChain::Parameters::kStandard)}) {
    const int n = arm.dof(), m = arm.num_params();
    std::mt19937_64 gen(17);
    Mat Yq(n, n), Ydq(n, n), Yv(n, n), Ydv(n, n), W(n, m);
    const double h = 1e-6;
    for (int s = 0; s < 10; ++s) {
      const Vec th = arm.theta() + 0.1 * random_vec(gen, m, -1, 1);
      const Vec x[4] = {random_q(gen, arm), random_vec(gen, n, -2, 2), random_vec(gen, n, -2, 2),
                        random_vec(gen, n, -5, 5)};
      arm.regressor_partials(x[0], x[1], x[2], x[3], th, Yq, Ydq, Yv, Ydv);
      const Mat* got[4] = {&Yq, &Ydq, &Yv, &Ydv};
      for (int g = 0; g < 4; ++g)
        for (int k = 0; k < n; ++k) {
          Vec xp[4] = {x[0], x[1], x[2], x[3]}, xm[4] = {x[0], x[1], x[2], x[3]};
          xp[g][k] += h;
          xm[g][k] -= h;
          arm.regressor(xp[0], xp[1], xp[2], xp[3], W);
          const Vec yp = W * th;
          arm.regressor(xm[0], xm[1], xm[2], xm[3], W);
          const Vec fd = (yp - W * th) / (2.0 * h);
          // Central difference at h = 1e-6: truncation ~1e-12 |y'''|, rounding ~1e-10 |y|.
          for (int i = 0; i < n; ++i)
            ILC_CHECK_MIXED(arm.name() << " state " << s << " block " << g << " (" << i << "," << k
                                    << ")", (*got[g])(i, k), fd[i], 1e-6);
        }
    }
  }
}


BOOST_AUTO_TEST_CASE(mass_dot_is_the_derivative_of_M_along_dq) {
  for (const Arm* a : {&kPlanar, &kArm3, &kPuma}) {
    const SerialChain arm = make_chain(*a);
    const int n = arm.dof();
    std::mt19937_64 gen(7);
    Mat Md(n, n), Mp(n, n), Mm(n, n);
    const double h = 1e-5;
    for (int s = 0; s < kStates; ++s) {
      const Vec q = random_q(gen, arm), dq = random_vec(gen, n, -2, 2);
      arm.mass_dot(q, dq, Md);
      arm.mass(q + h * dq, Mp);
      arm.mass(q - h * dq, Mm);
      const Mat fd = (Mp - Mm) / (2.0 * h);
      // Central difference: truncation h^2 |M'''| ~ 1e-10, rounding eps |M| / h ~ 1e-11.
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          ILC_CHECK_MIXED(arm.name() << " state " << s << " Mdot(" << i << "," << j << ")",
                          Md(i, j), fd(i, j), 1e-8);
    }
  }
}

BOOST_AUTO_TEST_CASE(agrees_with_orocos_kdl) {
  for (const Arm* a : {&kPlanar, &kArm3, &kPuma}) {
    KDL::Tree tree;
    BOOST_REQUIRE(kdl_parser::treeFromFile(a->file, tree));
    check_against_kdl(make_chain(*a), tree, a->base, a->tip, 11);
  }
  KDL::Tree tree;
  BOOST_REQUIRE(kdl_parser::treeFromString(kPrismaticUrdf, tree));
  check_against_kdl(SerialChain(ilc::load_urdf_chain_from_string(kPrismaticUrdf, "b", "l3"), "rpr"),
                    tree, "b", "l3", 12);
}

BOOST_AUTO_TEST_CASE(loader_reads_limits_friction_and_merges_fixed_links) {
  const ChainSpec spec = ilc::load_urdf_chain(kArm3.file, kArm3.base, kArm3.tip);
  BOOST_REQUIRE_EQUAL(spec.dof(), 3);
  BOOST_CHECK_EQUAL(spec.joints[0].name, "yaw");
  BOOST_CHECK_EQUAL(spec.joints[1].upper, 1.9);
  BOOST_CHECK_EQUAL(spec.joints[2].effort, 40.0);
  BOOST_CHECK_EQUAL(spec.joints[1].damping, 1.2);
  BOOST_CHECK_EQUAL(spec.joints[0].friction, 0.3);
  BOOST_REQUIRE_EQUAL(spec.links[2].merged.size(), 1u);
  BOOST_CHECK_EQUAL(spec.links[2].merged[0], "tool");
  constexpr double kTol = 1e-15;  // two additions
  ILC_CHECK_ABS("merged mass", spec.links[2].mass, 1.1 + 0.35, kTol);
  // The mounting plate is fixed to the base: its z offset is in the yaw joint's origin.
  ILC_CHECK_ABS("yaw origin z", spec.joints[0].origin_translation[2], 0.12, kTol);
  const ChainSpec planar = ilc::load_urdf_chain(kPlanar.file, kPlanar.base, kPlanar.tip);
  BOOST_CHECK(std::isnan(planar.joints[0].lower));  // continuous: no position limits
  BOOST_CHECK_EQUAL(planar.joints[0].damping, 0.0);
}

BOOST_AUTO_TEST_CASE(merge_bodies_uses_the_parallel_axis_theorem) {
  // Two 1 kg point masses at x = -1 and x = +1: COM 0, I = diag(0, 2, 2).
  ilc::LinkSpec a, b;
  a.mass = b.mass = 1.0;
  a.com = Eigen::Vector3d(-1, 0, 0);
  b.com = Eigen::Vector3d(1, 0, 0);
  const ilc::LinkSpec m = ilc::merge_bodies(a, b);
  constexpr double kTol = 1e-15;  // exact small integers
  ILC_CHECK_ABS("com", m.com.norm(), 0.0, kTol);
  ILC_CHECK_ABS("Ixx", m.inertia(0, 0), 0.0, kTol);
  ILC_CHECK_ABS("Iyy", m.inertia(1, 1), 2.0, kTol);
  ILC_CHECK_ABS("Izz", m.inertia(2, 2), 2.0, kTol);
}

BOOST_AUTO_TEST_CASE(bad_urdfs_are_refused_naming_the_element) {
  const std::string ok_moments = R"(ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1")";
  // Sanity: the template itself loads.
  BOOST_CHECK_EQUAL(ilc::load_urdf_chain_from_string(
                        one_joint("revolute", inertial("1", ok_moments)), "b", "c").dof(), 1);
  check_refused("<robot name='r'><link name='b'>", "b", "c", "does not parse");
  check_refused("this is not xml", "b", "c", "does not parse");
  check_refused(one_joint("revolute", ""), "nope", "c", "base link 'nope'");
  check_refused(one_joint("revolute", ""), "b", "nope", "tip link 'nope'");
  check_refused(one_joint("revolute", ""), "c", "b", "branch");
  check_refused(one_joint("floating", ""), "b", "c", "joint 'j' has type 'floating'");
  check_refused(one_joint("planar", ""), "b", "c", "joint 'j' has type 'planar'");
  check_refused(one_joint("revolute", inertial("-1", ok_moments)), "b", "c", "link 'c'");
  check_refused(one_joint("revolute", inertial("-1", ok_moments)), "b", "c", "mass -1");
  check_refused(one_joint("revolute",
                          inertial("1", R"(ixx="1" ixy="0" ixz="0" iyy="-1" iyz="0" izz="1")")),
                "b", "c", "not positive semi-definite");
  check_refused(one_joint("revolute",
                          inertial("1", R"(ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="3")")),
                "b", "c", "triangle inequality");
  check_refused(one_joint("fixed", inertial("1", ok_moments)), "b", "c", "no moving joint");
  check_refused(one_joint("revolute", ""), "b", "b", "no moving joint");
  // A point mass with zero inertia is valid.
  BOOST_CHECK_NO_THROW(ilc::load_urdf_chain_from_string(
      one_joint("revolute",
                inertial("1", R"(ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0")")), "b", "c"));
  // The same through the file loader, and a file that cannot be read.
  const std::string path = write_temp("negative_mass",
                                      one_joint("prismatic", inertial("-2", ok_moments)));
  bool thrown = false;
  try {
    ilc::load_urdf_chain(path, "b", "c");
  } catch (const ilc::InputError& e) {
    thrown = std::string(e.what()).find("link 'c'") != std::string::npos &&
             std::string(e.what()).find(path) != std::string::npos;
  }
  BOOST_CHECK_MESSAGE(thrown, "file loader: negative mass not refused naming link and file");
  std::remove(path.c_str());
  BOOST_CHECK_THROW(ilc::load_urdf_chain("/nonexistent/arm.urdf", "b", "c"), ilc::InputError);
}

BOOST_AUTO_TEST_CASE(branch_between_base_and_tip_is_refused) {
  // Two sibling links under b: the tip l2 is not a descendant of l1.
  const std::string urdf = R"(<robot name="r"><link name="b"/><link name="l1"/><link name="l2"/>
    <joint name="j1" type="continuous"><parent link="b"/><child link="l1"/><axis xyz="0 0 1"/></joint>
    <joint name="j2" type="continuous"><parent link="b"/><child link="l2"/><axis xyz="0 0 1"/></joint>
    </robot>)";
  check_refused(urdf, "l1", "l2", "b -> l2");
}

// Armature: M gains diag(Ia) and nothing else changes; the standard set gains one parameter per
// joint (W column v'_j); Property 2 holds in both sets; the base set regroups the armatures of
// joints 1 and 2 into link 1's and link 2's Izz: their columns are the same, v'_j e_j (link 1
// turns only about the base's fixed axis; z1 is perpendicular to z0, so link 2's spin about z1
// does not depend on q1'), the classical regrouping of Ia1 and Ia2 into ZZ1R and ZZ2R.
BOOST_AUTO_TEST_CASE(armature_adds_to_the_diagonal_of_M) {
  ChainSpec spec = load(kPuma);
  const SerialChain bare(spec, "bare");
  const double Ia[6] = {0.784, 2.325, 0.577, 0.191, 0.171, 0.194};  // Corke's Jm G^2, kg m^2
  for (int i = 0; i < 6; ++i) spec.joints[i].armature = Ia[i];
  const SerialChain arm(spec, "armature"), arm_s(spec, "armature", SerialChain::Parameters::kStandard);
  BOOST_REQUIRE_EQUAL(arm_s.num_params(), 66);
  BOOST_CHECK_EQUAL(arm_s.standard_names()[61], "joint2.Ia");
  BOOST_CHECK_EQUAL(arm.num_params(), bare.num_params() + 4);
  std::mt19937_64 gen(3);
  Mat M(6, 6), Mb(6, 6), C(6, 6), Cb(6, 6);
  Vec G(6), Gb(6);
  for (int s = 0; s < 20; ++s) {
    const Vec q = random_q(gen, arm), dq = random_vec(gen, 6, -2, 2);
    arm.mass(q, M);
    bare.mass(q, Mb);
    arm.coriolis(q, dq, C);
    bare.coriolis(q, dq, Cb);
    arm.gravity(q, G);
    bare.gravity(q, Gb);
    Mat D = M - Mb;
    for (int i = 0; i < 6; ++i) {
      ILC_CHECK_ABS("M - M_bare diagonal " << i, D(i, i), Ia[i], 1e-14);  // one addition
      D(i, i) = 0.0;
    }
    BOOST_CHECK_EQUAL(max_abs(D), 0.0);  // off the diagonal: the same operations, bit for bit
    BOOST_CHECK_EQUAL(max_abs(C - Cb), 0.0);
    BOOST_CHECK_EQUAL((G - Gb).cwiseAbs().maxCoeff(), 0.0);
  }
  check_properties(arm, 8);
  check_properties(arm_s, 9);
  const std::vector<std::string> names = arm.parameter_names();
  const std::vector<std::string> all = arm.standard_names();
  for (int j : {1, 2}) {
    const std::string ia = "joint" + std::to_string(j) + ".Ia", zz = "link" + std::to_string(j) + "_rot.IzzR";
    BOOST_CHECK(std::find(names.begin(), names.end(), ia) == names.end());
    const auto kept = std::find(names.begin(), names.end(), zz) - names.begin();
    BOOST_REQUIRE(arm.base().kept[kept] == std::find(all.begin(), all.end(), zz.substr(0, zz.size() - 1)) - all.begin());
    const auto& dep = arm.base().dependent;
    const auto d = std::find(dep.begin(), dep.end(), std::find(all.begin(), all.end(), ia) - all.begin()) - dep.begin();
    BOOST_REQUIRE(kept < arm.num_params() && d < static_cast<long>(dep.size()));
    ILC_CHECK_ABS(ia << " into " << zz, arm.base().K(kept, d), 1.0, 1e-12);  // a least-squares solve
  }
  for (int j : {3, 4, 5, 6})
    BOOST_CHECK(std::find(names.begin(), names.end(), "joint" + std::to_string(j) + ".Ia") != names.end());
  spec.joints[3].armature = -0.1;
  BOOST_CHECK_EXCEPTION(SerialChain(spec, "neg"), ilc::InputError, [](const ilc::InputError& e) {
    return std::string(e.what()).find("joint4' armature") != std::string::npos;
  });
}

// dynamics(), the integrator's one call, gives what the separate calls give: M, C q', G, W.
BOOST_AUTO_TEST_CASE(dynamics_equals_the_separate_calls) {
  const ilc::Planar2Link planar(ilc::Planar2LinkParams{});
  const SerialChain chains[] = {make_chain(kArm3), puma_with_armature(),
                                make_chain(kPuma, SerialChain::Parameters::kStandard)};
  std::vector<const ilc::Manipulator*> arms{&planar};
  for (const SerialChain& c : chains) arms.push_back(&c);
  for (const ilc::Manipulator* arm : arms) {
    const int n = arm->dof(), m = arm->num_params();
    std::mt19937_64 gen(21);
    Mat M(n, n), M1(n, n), C(n, n), W(n, m), W1(n, m);
    Vec cdq(n), G(n), G1(n);
    for (int s = 0; s < 20; ++s) {
      const Vec q = random_vec(gen, n, -M_PI, M_PI), dq = random_vec(gen, n, -2, 2);
      const Vec v = random_vec(gen, n, -2, 2), dv = random_vec(gen, n, -5, 5);
      arm->dynamics(q, dq, v, dv, M, cdq, G, W);
      arm->mass(q, M1);
      arm->coriolis(q, dq, C);
      arm->gravity(q, G1);
      arm->regressor(q, dq, v, dv, W1);
      // M, G, W: the same operations, bit for bit; C q' by another route (the Newton-Euler pass
      // with v = q' against the matrix times q'): rounding of O(n) sums.
      BOOST_CHECK_EQUAL(max_abs(M - M1), 0.0);
      BOOST_CHECK_EQUAL((G - G1).cwiseAbs().maxCoeff(), 0.0);
      BOOST_CHECK_EQUAL(max_abs(W - W1), 0.0);
      const Vec Cdq = C * dq;
      BOOST_CHECK_MESSAGE((cdq - Cdq).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + Cdq.cwiseAbs().maxCoeff()),
                          arm->name() << " state " << s << ": C q' " << (cdq - Cdq).cwiseAbs().maxCoeff());
    }
  }
}

// The reduction itself on a stack whose answer is known: columns a, b, a + 2b, a column that is
// zero but for rounding noise, and an exactly zero one.
BOOST_AUTO_TEST_CASE(base_parameters_of_a_known_stack) {
  std::mt19937_64 gen(4);
  Mat Y(30, 5);
  Y.col(0) = random_vec(gen, 30, -1, 1);
  Y.col(1) = random_vec(gen, 30, -1, 1);
  Y.col(2) = Y.col(0) + 2.0 * Y.col(1);
  Y.col(3) = 1e-17 * random_vec(gen, 30, -1, 1);
  Y.col(4).setZero();
  const ilc::BaseParameters b = ilc::base_parameters(Y, {0, 1, 2, 3, 4});
  BOOST_REQUIRE_EQUAL(b.size(), 2);
  BOOST_CHECK((b.kept == std::vector<int>{0, 1}));
  BOOST_CHECK((b.dependent == std::vector<int>{2, 3, 4}));
  constexpr double kTol = 1e-14;  // a least-squares solve on well-conditioned columns
  ILC_CHECK_ABS("K(a, a + 2b)", b.K(0, 0), 1.0, kTol);
  ILC_CHECK_ABS("K(b, a + 2b)", b.K(1, 0), 2.0, kTol);
  BOOST_CHECK_EQUAL(b.K(0, 1), 0.0);  // the noise column regroups into nothing (below 1e-10)
  BOOST_CHECK_EQUAL(b.K(1, 2), 0.0);
  const Vec th = (Vec(5) << 1.0, 2.0, 3.0, 4.0, 5.0).finished();
  const Vec tb = b.to_base(th);
  ILC_CHECK_ABS("theta_b(a)", tb[0], 1.0 + 3.0, kTol);
  ILC_CHECK_ABS("theta_b(b)", tb[1], 2.0 + 2.0 * 3.0, kTol);
  // preferring a + 2b first keeps it and a, and regroups b = (a + 2b - a) / 2 into them
  const ilc::BaseParameters c = ilc::base_parameters(Y, {2, 0, 1, 3, 4});
  BOOST_CHECK((c.kept == std::vector<int>{2, 0}));
  BOOST_CHECK_EQUAL(ilc::base_parameters(Mat::Zero(10, 3), {0, 1, 2}).size(), 0);
  Mat bad = Y;
  bad(3, 1) = std::nan("");
  BOOST_CHECK_THROW(ilc::base_parameters(bad, {0, 1, 2, 3, 4}), ilc::InputError);
  BOOST_CHECK_THROW(ilc::base_parameters(Y, {0, 1, 2, 3}), ilc::InputError);
  BOOST_CHECK_THROW(ilc::base_parameters(Y, {0, 1, 2, 3, 3}), ilc::InputError);
  BOOST_CHECK_THROW(ilc::base_parameters(Y, {0, 1, 2, 3, 4}, 0.0), ilc::InputError);
}

// A URDF whose <limit> gives no range (urdfdom reads omitted lower/upper as 0) is unlimited, not
// locked: the base set is then the same as with a range (it samples revolute joints over +-pi).
BOOST_AUTO_TEST_CASE(an_empty_limit_range_is_no_limit) {
  std::string urdf = kPrismaticUrdf;
  const std::string from = R"(<limit lower="-3" upper="3" velocity="1" effort="10"/>)";
  urdf.replace(urdf.find(from), from.size(), R"(<limit effort="10" velocity="1"/>)");
  const ChainSpec spec = ilc::load_urdf_chain_from_string(urdf, "b", "l3");
  BOOST_CHECK(std::isnan(spec.joints[0].lower) && std::isnan(spec.joints[0].upper));
  const SerialChain a(spec, "no-range"), b = prismatic_chain();
  BOOST_CHECK((a.base().kept == b.base().kept));
}
