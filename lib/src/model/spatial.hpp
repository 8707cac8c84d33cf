// Spatial (6-D) vector algebra for the recursive chain algorithms, in Featherstone's notation
// ("Rigid Body Dynamics Algorithms", 2008, ch. 2): a motion vector is [angular; linear] velocity
// of the frame origin, a force vector [moment about the origin; force], both in one frame's
// coordinates. Templated on the scalar so the same code runs on doubles and on AutoDiff scalars.
// Internal to the library.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

namespace ilc::spatial {

template <class S>
using V3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using M3 = Eigen::Matrix<S, 3, 3>;
template <class S>
using V6 = Eigen::Matrix<S, 6, 1>;
template <class S>
using Y6 = Eigen::Matrix<S, 6, 10>;  // a link's force as a linear map of its 10 parameters

// The coordinate transform from a parent frame p to a child frame i: E rotates p-coordinates
// into i-coordinates (E = R_pi^T), r is the origin of i in p-coordinates.
template <class S>
struct Xform {
  M3<S> E;
  V3<S> r;
};

// X m: a motion vector from p- to i-coordinates, [E w; E (u - r x w)].
template <class S>
V6<S> motion(const Xform<S>& X, const V6<S>& m) {
  V6<S> out;
  const V3<S> w = m.template head<3>();
  const V3<S> u = m.template tail<3>() - X.r.cross(w);
  out.template head<3>() = X.E * w;
  out.template tail<3>() = X.E * u;
  return out;
}

// X^T f (= X*^{-1} f): a force vector from i- back to p-coordinates, [E^T n + r x E^T f; E^T f].
template <class S>
V6<S> force_to_parent(const Xform<S>& X, const V6<S>& f) {
  V6<S> out;
  const V3<S> fl = X.E.transpose() * f.template tail<3>();
  out.template head<3>() = X.E.transpose() * f.template head<3>() + X.r.cross(fl);
  out.template tail<3>() = fl;
  return out;
}

// v x m, the motion cross product: [w x mw; w x mu + u x mw].
template <class S>
V6<S> cross_motion(const V6<S>& v, const V6<S>& m) {
  const V3<S> w = v.template head<3>(), u = v.template tail<3>();
  const V3<S> mw = m.template head<3>(), mu = m.template tail<3>();
  V6<S> out;
  out.template head<3>() = w.cross(mw);
  out.template tail<3>() = w.cross(mu) + u.cross(mw);
  return out;
}

// v x* f, the force cross product: [w x n + u x f; w x f].
template <class S, class F>
V6<S> cross_force(const V6<S>& v, const F& f) {
  const V3<S> w = v.template head<3>(), u = v.template tail<3>();
  const V3<S> n = f.template head<3>(), fl = f.template tail<3>();
  V6<S> out;
  out.template head<3>() = w.cross(n) + u.cross(fl);
  out.template tail<3>() = w.cross(fl);
  return out;
}

// A link's spatial inertia `in` about its frame origin, from its standard parameters: members
// m (mass), h (first moment m c) and I (rotational inertia about the origin).
//
// I x = [I w + h x u; m u - h x w] for x = [w; u].
template <class S, class In>
V6<S> apply(const In& in, const V6<S>& x) {
  const V3<S> w = x.template head<3>(), u = x.template tail<3>();
  const V3<S> h = in.h.template cast<S>();
  V6<S> out;
  out.template head<3>() = in.I.template cast<S>() * w + h.cross(u);
  out.template tail<3>() = in.m * u - h.cross(w);
  return out;
}

// The same I x as a linear map of the parameters [m, hx, hy, hz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]:
// I x = Y(x) pi with Y(x) = [[0, -[u]x, L(w)], [u, [w]x, 0]].
template <class S>
Y6<S> inertia_regressor(const V6<S>& x) {
  const S w0 = x[0], w1 = x[1], w2 = x[2], u0 = x[3], u1 = x[4], u2 = x[5];
  const S z(0.0);
  Y6<S> Y;
  //     m    hx    hy    hz    Ixx  Ixy  Ixz  Iyy  Iyz  Izz
  Y << z,   z,    u2,   -u1,  w0,  w1,  w2,  z,   z,   z,
       z,   -u2,  z,    u0,   z,   w0,  z,   w1,  w2,  z,
       z,   u1,   -u0,  z,    z,   z,   w0,  z,   w1,  w2,
       u0,  z,    -w2,  w1,   z,   z,   z,   z,   z,   z,
       u1,  w2,   z,    -w0,  z,   z,   z,   z,   z,   z,
       u2,  -w1,  w0,   z,    z,   z,   z,   z,   z,   z;
  return Y;
}

// Composite inertia: body b, given in child coordinates, added to a in parent coordinates through
// X (the child's transform): h -> E^T h + m r, I -> E^T I E - [r]x[h']x - [h']x[r]x - m [r]x^2
// with h' = E^T h (the parallel-axis theorem for a first moment not at the new origin).
inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d K;
  K << 0.0, -a[2], a[1], a[2], 0.0, -a[0], -a[1], a[0], 0.0;
  return K;
}

template <class In>
void add_to_parent(const Xform<double>& X, const In& b, In& a) {
  const Eigen::Vector3d hp = X.E.transpose() * b.h;
  const Eigen::Matrix3d Rr = skew(X.r), Rh = skew(hp);
  a.m += b.m;
  a.h += hp + b.m * X.r;
  a.I += X.E.transpose() * b.I * X.E - Rr * Rh - Rh * Rr - b.m * Rr * Rr;
}

}  // namespace ilc::spatial
