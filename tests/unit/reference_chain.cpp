#include "reference_chain.hpp"

#include <array>
#include <cmath>

#include <Eigen/Geometry>
#include <unsupported/Eigen/AutoDiff>

namespace ilc_test {

using ilc::Mat;
using ilc::Vec;

struct RefJoint {
  Eigen::Matrix3d origin_R;
  Eigen::Vector3d origin_p;
  Eigen::Vector3d axis;
  bool revolute;
};
struct RefLink {
  double m;
  Eigen::Vector3d h;
  Eigen::Matrix3d I;
};

namespace {

constexpr int N = 16;
// Forward derivatives with respect to q: up to N directions, on the stack.
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, N, 1>>;
template <class S>
using V3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using M3 = Eigen::Matrix<S, 3, 3>;
template <class S>
using MatN = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, 0, N, N>;
template <class S>
using J3 = Eigen::Matrix<S, 3, Eigen::Dynamic, 0, 3, N>;

// d x / d q_k; a constant carries no derivative vector at all.
double deriv(const AD& x, int k) {
  return x.derivatives().size() > 0 ? x.derivatives()[k] : 0.0;
}

template <class S>
struct Kinematics {
  std::array<M3<S>, N> R;  // link i frame orientation in the base frame
  std::array<V3<S>, N> p;  // link i frame origin in the base frame (on joint i's axis)
  std::array<V3<S>, N> z;  // joint i axis in the base frame
};

template <class S>
M3<S> skew(const V3<S>& a) {
  M3<S> K;
  K << S(0.0), -a[2], a[1], a[2], S(0.0), -a[0], -a[1], a[0], S(0.0);
  return K;
}

// Rodrigues: Rot(a, q) = 1 + sin q [a]x + (1 - cos q) [a]x^2, a a unit vector.
template <class S>
M3<S> axis_rotation(const Eigen::Vector3d& a, const S& q) {
  using std::cos;
  using std::sin;
  const M3<S> K = skew<S>(a.cast<S>());
  return M3<S>::Identity() + sin(q) * K + (S(1.0) - cos(q)) * (K * K);
}

// Forward kinematics: T_i = T_(i-1) T_origin,i Motion_i(q_i), Motion = Rot(axis, q) or
// Trans(axis q); joint i's axis in the base frame z_i = R_(i-1) R_origin,i axis_i.
template <class S>
void forward_kinematics(const std::array<RefJoint, N>& joints, int n, const S* q,
                        Kinematics<S>& k) {
  M3<S> R_prev = M3<S>::Identity();
  V3<S> p_prev = V3<S>::Zero();
  for (int i = 0; i < n; ++i) {
    const RefJoint& j = joints[i];
    const M3<S> R_o = R_prev * j.origin_R.cast<S>();
    const V3<S> p_o = R_prev * j.origin_p.cast<S>() + p_prev;
    k.z[i] = R_o * j.axis.cast<S>();
    if (j.revolute) {
      k.R[i] = R_o * axis_rotation(j.axis, q[i]);
      k.p[i] = p_o;
    } else {
      k.R[i] = R_o;
      k.p[i] = p_o + k.z[i] * q[i];
    }
    R_prev = k.R[i];
    p_prev = k.p[i];
  }
}

// Link l's Jacobians in link-frame axes: origin velocity v = Jv q', angular velocity w = Jw q'.
// Column j <= l: revolute  Jv_j = R_l^T (z_j x (p_l - p_j)), Jw_j = R_l^T z_j;
//                prismatic Jv_j = R_l^T z_j,                 Jw_j = 0.
template <class S>
void link_jacobians(const std::array<RefJoint, N>& joints, const Kinematics<S>& k, int n,
                    int l, J3<S>& Jv, J3<S>& Jw) {
  Jv.setZero(3, n);
  Jw.setZero(3, n);
  const M3<S> Rt = k.R[l].transpose();
  for (int j = 0; j <= l; ++j) {
    if (joints[j].revolute) {
      const V3<S> d = k.p[l] - k.p[j];
      Jv.col(j) = Rt * V3<S>(k.z[j].cross(d));
      Jw.col(j) = Rt * k.z[j];
    } else {
      Jv.col(j) = Rt * k.z[j];
    }
  }
}

// Link l's share of M (its kinetic energy T = 1/2 q'^T M_l q') in the standard parameters:
//   T = 1/2 m v.v + v.(w x h) + 1/2 w^T I_o w  with v = Jv q', w = Jw q'  gives
//   M_l = m Jv^T Jv + Jw^T [h]x Jv - Jv^T [h]x Jw + Jw^T I_o Jw,  entry by entry
//   M_l(i,j) = m Jv_i.Jv_j + Jw_i.(h x Jv_j) - Jv_i.(h x Jw_j) + Jw_i.(I_o Jw_j).
template <class S>
void add_link_mass(const J3<S>& Jv, const J3<S>& Jw, int n, double m, const Eigen::Vector3d& h,
                   const Eigen::Matrix3d& I, MatN<S>& M) {
  const V3<S> hs = h.cast<S>();
  const M3<S> Is = I.cast<S>();
  for (int i = 0; i < n; ++i) {
    const V3<S> vi = Jv.col(i), wi = Jw.col(i);
    for (int j = 0; j <= i; ++j) {
      const V3<S> vj = Jv.col(j), wj = Jw.col(j);
      const S e = m * vi.dot(vj) + wi.dot(hs.cross(vj)) - vi.dot(hs.cross(wj)) +
                  wi.dot(Is * wj);
      M(i, j) += e;
      if (j != i) M(j, i) += e;
    }
  }
}

// Link l's share of G = dU/dq, U = -g.(m p_l + R_l h) (potential energy in gravity g):
//   G_k = -m g_l.Jv_k - h.(g_l x Jw_k),  g_l = R_l^T g in link-frame axes.
template <class S>
void add_link_gravity(const J3<S>& Jv, const J3<S>& Jw, const M3<S>& R, int n,
                      const Eigen::Vector3d& g, double m, const Eigen::Vector3d& h, S* G) {
  const V3<S> gl = R.transpose() * g.cast<S>();
  const V3<S> hs = h.cast<S>();
  for (int k = 0; k < n; ++k) {
    const V3<S> vk = Jv.col(k), wk = Jw.col(k);
    G[k] -= m * gl.dot(vk) + hs.dot(gl.cross(wk));
  }
}

// M(q) = sum over links of M_l.
template <class S>
void mass_matrix(const std::array<RefJoint, N>& joints,
                 const std::array<RefLink, N>& params, int n,
                 const Kinematics<S>& k, MatN<S>& M) {
  M.setZero(n, n);
  J3<S> Jv, Jw;
  for (int l = 0; l < n; ++l) {
    link_jacobians(joints, k, n, l, Jv, Jw);
    add_link_mass(Jv, Jw, n, params[l].m, params[l].h, params[l].I, M);
  }
}

// M with its derivatives dM_ij/dq_k (forward automatic differentiation, n directions).
void mass_with_derivatives(const std::array<RefJoint, N>& joints,
                           const std::array<RefLink, N>& params, int n,
                           const Vec& q, MatN<AD>& M) {
  AD qa[N];
  for (int i = 0; i < n; ++i) qa[i] = AD(q[i], n, i);
  Kinematics<AD> k;
  forward_kinematics(joints, n, qa, k);
  mass_matrix(joints, params, n, k, M);
}

// Christoffel symbols of the first kind, Gamma_ijk = (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) / 2,
// and C_ij = sum_k Gamma_ijk q'_k: Mdot - 2C is skew (Property 1).
double christoffel(const MatN<AD>& M, int i, int j, int k) {
  return 0.5 * (deriv(M(i, j), k) + deriv(M(i, k), j) - deriv(M(j, k), i));
}

void coriolis_from(const MatN<AD>& M, int n, const Vec& dq, Mat& C) {
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double c = 0.0;
      for (int k = 0; k < n; ++k) c += christoffel(M, i, j, k) * dq[k];
      C(i, j) = c;
    }
}

// (C(q, q') v)_i = sum_jk Gamma_ijk q'_k v_j.
double coriolis_times(const MatN<AD>& M, int n, int i, const Vec& dq, const Vec& v) {
  double y = 0.0;
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k) y += christoffel(M, i, j, k) * dq[k] * v[j];
  return y;
}

// The unit parameter p (0..9, the standard order) of one link as (m, h, I_o).
void unit_parameter(int p, double& m, Eigen::Vector3d& h, Eigen::Matrix3d& I) {
  m = 0.0;
  h.setZero();
  I.setZero();
  if (p == 0) {
    m = 1.0;
  } else if (p <= 3) {
    h[p - 1] = 1.0;
  } else {
    static constexpr int rc[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
    const int r = rc[p - 4][0], c = rc[p - 4][1];
    I(r, c) = I(c, r) = 1.0;
  }
}

}  // namespace

namespace {

std::array<RefJoint, N> joints_of(const ilc::ChainSpec& s) {
  std::array<RefJoint, N> j;
  for (int i = 0; i < s.dof(); ++i)
    j[i] = RefJoint{s.joints[i].origin_rotation, s.joints[i].origin_translation,
                    s.joints[i].axis.normalized(), s.joints[i].type == ilc::JointType::revolute};
  return j;
}

std::array<RefLink, N> links_of(const ilc::ChainSpec& s) {
  std::array<RefLink, N> l;
  for (int i = 0; i < s.dof(); ++i) {
    const ilc::LinkSpec& k = s.links[i];
    const Eigen::Vector3d& c = k.com;
    l[i].m = k.mass;
    l[i].h = k.mass * c;
    l[i].I = k.inertia + k.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
  return l;
}

}  // namespace

ReferenceChain::ReferenceChain(const ilc::ChainSpec& spec) : spec_(spec), n_(spec.dof()) {}

void ReferenceChain::mass(const Vec& q, Mat& M) const {
  const auto joints = joints_of(spec_);
  Kinematics<double> k;
  forward_kinematics(joints, n_, q.data(), k);
  MatN<double> Ms;
  mass_matrix(joints, links_of(spec_), n_, k, Ms);
  M = Ms;
}

void ReferenceChain::coriolis(const Vec& q, const Vec& dq, Mat& C) const {
  MatN<AD> M;
  mass_with_derivatives(joints_of(spec_), links_of(spec_), n_, q, M);
  coriolis_from(M, n_, dq, C);
}

void ReferenceChain::gravity(const Vec& q, Vec& G) const {
  const auto joints = joints_of(spec_);
  const auto params = links_of(spec_);
  Kinematics<double> k;
  forward_kinematics(joints, n_, q.data(), k);
  double g[N] = {};
  J3<double> Jv, Jw;
  for (int l = 0; l < n_; ++l) {
    link_jacobians(joints, k, n_, l, Jv, Jw);
    add_link_gravity(Jv, Jw, k.R[l], n_, spec_.gravity, params[l].m, params[l].h, g);
  }
  for (int i = 0; i < n_; ++i) G[i] = g[i];
}

void ReferenceChain::regressor(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv,
                               Mat& W) const {
  const auto joints = joints_of(spec_);
  AD qa[N];
  for (int i = 0; i < n_; ++i) qa[i] = AD(q[i], n_, i);
  Kinematics<AD> k;
  forward_kinematics(joints, n_, qa, k);
  J3<AD> Jv, Jw;
  MatN<AD> E;
  for (int l = 0; l < n_; ++l) {
    link_jacobians(joints, k, n_, l, Jv, Jw);
    for (int p = 0; p < 10; ++p) {
      double m;
      Eigen::Vector3d h;
      Eigen::Matrix3d I;
      unit_parameter(p, m, h, I);
      E.setZero(n_, n_);
      add_link_mass(Jv, Jw, n_, m, h, I, E);
      AD g[N];
      for (int i = 0; i < n_; ++i) g[i] = AD(0.0);
      add_link_gravity(Jv, Jw, k.R[l], n_, spec_.gravity, m, h, g);
      const int col = 10 * l + p;
      for (int i = 0; i < n_; ++i) {
        double y = g[i].value() + coriolis_times(E, n_, i, dq, v);
        for (int j = 0; j < n_; ++j) y += E(i, j).value() * dv[j];
        W(i, col) = y;
      }
    }
  }
}

}  // namespace ilc_test
