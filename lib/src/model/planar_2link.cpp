#include "ilc/model/planar_2link.hpp"

#include <cmath>

#include <unsupported/Eigen/AutoDiff>

namespace ilc {

Planar2Link::Planar2Link(const Planar2LinkParams& p)
    : p_(p),
      th1_((p.m1 + p.m2) * p.r1 * p.r1),
      th2_(p.m2 * p.r2 * p.r2),
      th3_(p.m2 * p.r1 * p.r2) {}

Vec Planar2Link::theta() const { return Vec{{th1_, th2_, th3_}}; }

Planar2Link::Trig Planar2Link::trig(const Vec& q) {
  Trig t;
  t.c1 = std::cos(q[0]);
  t.c2 = std::cos(q[1]);
  t.s2 = std::sin(q[1]);
  t.c12 = std::cos(q[0] + q[1]);
  return t;
}

// (44), corrected: M11 = (m1+m2) r1^2 + m2 r2^2 + 2 m2 r1 r2 cos q2 (paper: "2 m1 m2 cos q2").
void Planar2Link::mass(const Trig& tr, Mat& M) const {
  M(0, 0) = th1_ + th2_ + 2.0 * th3_ * tr.c2;
  M(0, 1) = M(1, 0) = th2_ + th3_ * tr.c2;
  M(1, 1) = th2_;
}

// (43)-(44): C = C12 [[-q2', -(q1'+q2')], [q1', 0]], C12 = m2 r1 r2 sin q2 (Christoffel form).
void Planar2Link::coriolis(const Trig& tr, const Vec& dq, Mat& C) const {
  const double h = th3_ * tr.s2;
  C(0, 0) = -h * dq[1];
  C(0, 1) = -h * (dq[0] + dq[1]);
  C(1, 0) = h * dq[0];
  C(1, 1) = 0.0;
}

// (44) times g, corrected: G1 = (m1+m2) r1 g cos q1 + ... (paper: "cos q2" in the first term).
void Planar2Link::gravity(const Trig& tr, Vec& G) const {
  G[0] = (p_.m1 + p_.m2) * p_.r1 * p_.g * tr.c1 + p_.m2 * p_.r2 * p_.g * tr.c12;
  G[1] = p_.m2 * p_.r2 * p_.g * tr.c12;
}

namespace {

// (48), corrected: w_z1 = v1' + (g/r1) cos q1 (paper: "cos q2"). One template for the double
// regressor and its automatic derivatives; gr = g / r1.
template <class S>
void regressor48(const S& c1, const S& c2, const S& s2, const S& c12, const S* dq, const S* v,
                 const S* dv, double gr, S (&W)[2][3]) {
  const S g12 = gr * c12;
  W[0][0] = dv[0] + gr * c1;
  W[0][1] = dv[0] + dv[1];
  W[0][2] = 2.0 * dv[0] * c2 + dv[1] * c2 - dq[1] * v[0] * s2 - (dq[0] + dq[1]) * v[1] * s2 + g12;
  W[1][0] = S(0.0);
  W[1][1] = W[0][1];
  W[1][2] = dq[0] * v[0] * s2 + dv[0] * c2 + g12;
}

}  // namespace

void Planar2Link::regressor(const Trig& tr, const Vec& dq, const Vec& v, const Vec& dv,
                            Mat& W) const {
  const double dqa[2] = {dq[0], dq[1]}, va[2] = {v[0], v[1]}, dva[2] = {dv[0], dv[1]};
  double w[2][3];
  regressor48(tr.c1, tr.c2, tr.s2, tr.c12, dqa, va, dva, p_.g / p_.r1, w);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j) W(i, j) = w[i][j];
}

void Planar2Link::regressor_partials(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv,
                                     const Vec& theta, Mat& Yq, Mat& Ydq, Mat& Yv,
                                     Mat& Ydv) const {
  // Seeds: derivative k of input k, in the order q1 q2 q1' q2' v1 v2 v1' v2'.
  using D = Eigen::AutoDiffScalar<Eigen::Matrix<double, 8, 1>>;
  D in[8];
  const double val[8] = {q[0], q[1], dq[0], dq[1], v[0], v[1], dv[0], dv[1]};
  for (int k = 0; k < 8; ++k) in[k] = D(val[k], 8, k);
  using std::cos;
  using std::sin;
  const D c1 = cos(in[0]), c2 = cos(in[1]), s2 = sin(in[1]), c12 = cos(in[0] + in[1]);
  D w[2][3];
  regressor48(c1, c2, s2, c12, in + 2, in + 4, in + 6, p_.g / p_.r1, w);
  for (int i = 0; i < 2; ++i) {
    Eigen::Matrix<double, 8, 1> dy = Eigen::Matrix<double, 8, 1>::Zero();
    for (int j = 0; j < 3; ++j) dy += theta[j] * w[i][j].derivatives();
    for (int c = 0; c < 2; ++c) {
      Yq(i, c) = dy[c];
      Ydq(i, c) = dy[2 + c];
      Yv(i, c) = dy[4 + c];
      Ydv(i, c) = dy[6 + c];
    }
  }
}

void Planar2Link::mass(const Vec& q, Mat& M) const { mass(trig(q), M); }

// d/dt of (44): only q2 enters M.
void Planar2Link::mass_dot(const Vec& q, const Vec& dq, Mat& Mdot) const {
  const double a = -th3_ * std::sin(q[1]) * dq[1];
  Mdot(0, 0) = 2.0 * a;
  Mdot(0, 1) = Mdot(1, 0) = a;
  Mdot(1, 1) = 0.0;
}

void Planar2Link::coriolis(const Vec& q, const Vec& dq, Mat& C) const {
  coriolis(trig(q), dq, C);
}

void Planar2Link::gravity(const Vec& q, Vec& G) const { gravity(trig(q), G); }

void Planar2Link::regressor(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv,
                            Mat& W) const {
  regressor(trig(q), dq, v, dv, W);
}

std::vector<std::string> Planar2Link::parameter_names() const {
  return {"(m1+m2) r1^2", "m2 r2^2", "m2 r1 r2"};
}

void Planar2Link::dynamics(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv, Mat& M,
                           Vec& cdq, Vec& G, Mat& W) const {
  const Trig tr = trig(q);
  mass(tr, M);
  // C q' with C of (43)-(44), in the order of the matrix product.
  const double h = th3_ * tr.s2;
  cdq[0] = (-h * dq[1]) * dq[0] + (-h * (dq[0] + dq[1])) * dq[1];
  cdq[1] = (h * dq[0]) * dq[0];
  gravity(tr, G);
  regressor(tr, dq, v, dv, W);
}

}  // namespace ilc
