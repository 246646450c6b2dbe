#pragma once
#include <Eigen/Core>

#include <cmath>

namespace spinpdr::sim {

/// A quantity with its first and second derivatives with respect to time (or to whatever
/// variable it was built from). The simulator builds every motion from smooth functions in
/// jets, so that the accelerometer reads the exact second derivative of the position history
/// and the gyroscope the exact rate of the attitude history, with no numerical differentiation.
template <class T>
struct Jet {
  T v;   ///< value
  T d;   ///< first derivative
  T dd;  ///< second derivative
};
using ScalarJet = Jet<double>;
using VectorJet = Jet<Eigen::Vector3d>;
using MatrixJet = Jet<Eigen::Matrix3d>;

inline ScalarJet constant_jet(double c) {
  return {c, 0.0, 0.0};
}
/// The variable itself: t with dt/dt = 1.
inline ScalarJet variable_jet(double t) {
  return {t, 1.0, 0.0};
}

inline ScalarJet operator+(const ScalarJet& a, const ScalarJet& b) {
  return {a.v + b.v, a.d + b.d, a.dd + b.dd};
}
inline ScalarJet operator-(const ScalarJet& a, const ScalarJet& b) {
  return {a.v - b.v, a.d - b.d, a.dd - b.dd};
}
inline ScalarJet operator*(double k, const ScalarJet& a) {
  return {k * a.v, k * a.d, k * a.dd};
}
inline ScalarJet operator*(const ScalarJet& a, const ScalarJet& b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2.0 * a.d * b.d + a.v * b.dd};
}

/// f(u(t)) from f, f' and f'' evaluated at u.v (the chain rule to second order).
inline ScalarJet compose(const ScalarJet& f_at_u, const ScalarJet& u) {
  return {f_at_u.v, f_at_u.d * u.d, f_at_u.dd * u.d * u.d + f_at_u.d * u.dd};
}
inline ScalarJet sin(const ScalarJet& a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return compose({s, c, -s}, a);
}
inline ScalarJet cos(const ScalarJet& a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return compose({c, -s, -c}, a);
}

inline VectorJet operator+(const VectorJet& a, const VectorJet& b) {
  return {a.v + b.v, a.d + b.d, a.dd + b.dd};
}
inline VectorJet operator*(const ScalarJet& k, const Eigen::Vector3d& e) {
  return {k.v * e, k.d * e, k.dd * e};
}
inline VectorJet operator*(const ScalarJet& k, const VectorJet& a) {
  return {k.v * a.v, k.d * a.v + k.v * a.d, k.dd * a.v + 2.0 * k.d * a.d + k.v * a.dd};
}
inline MatrixJet operator*(const MatrixJet& a, const MatrixJet& b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2.0 * a.d * b.d + a.v * b.dd};
}
inline MatrixJet operator*(const MatrixJet& a, const Eigen::Matrix3d& constant) {
  return {a.v * constant, a.d * constant, a.dd * constant};
}
inline VectorJet operator*(const MatrixJet& a, const VectorJet& b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2.0 * a.d * b.d + a.v * b.dd};
}
inline VectorJet operator*(const MatrixJet& a, const Eigen::Vector3d& constant) {
  return {a.v * constant, a.d * constant, a.dd * constant};
}

/// Rotation by `angle` about the unit `axis` (Rodrigues), with its time derivatives.
MatrixJet rotation_jet(const Eigen::Vector3d& axis, const ScalarJet& angle);

/// The body angular rate of an attitude history R(t) (body to world): the vee of R^T dR/dt,
/// in body axes.
Eigen::Vector3d body_rate(const MatrixJet& R);

/// smootherstep 6u^5 - 15u^4 + 10u^3 on [0, 1] (0 below, 1 above) with its derivatives in u:
/// its first and second derivatives vanish at both ends, so a motion switched on or off with
/// it keeps a continuous acceleration.
ScalarJet smootherstep(double u);

}  // namespace spinpdr::sim
