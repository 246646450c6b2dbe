#include "spinpdr/sim/jet.h"

#include <Eigen/Geometry>

namespace spinpdr::sim {

MatrixJet rotation_jet(const Eigen::Vector3d& axis, const ScalarJet& angle) {
  Eigen::Matrix3d K;
  K << 0.0, -axis.z(), axis.y(), axis.z(), 0.0, -axis.x(), -axis.y(), axis.x(), 0.0;
  const Eigen::Matrix3d K2 = K * K;
  const double s = std::sin(angle.v), c = std::cos(angle.v);
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() + s * K + (1.0 - c) * K2;
  const Eigen::Matrix3d dR_da = c * K + s * K2;
  const Eigen::Matrix3d d2R_da2 = -s * K + c * K2;
  return {R, dR_da * angle.d, d2R_da2 * angle.d * angle.d + dR_da * angle.dd};
}

Eigen::Vector3d body_rate(const MatrixJet& R) {
  const Eigen::Matrix3d W = R.v.transpose() * R.d;
  // W is skew-symmetric up to rounding; averaging the two halves keeps what rounding adds out.
  return {0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)), 0.5 * (W(1, 0) - W(0, 1))};
}

ScalarJet smootherstep(double u) {
  if (u <= 0.0) return {0.0, 0.0, 0.0};
  if (u >= 1.0) return {1.0, 0.0, 0.0};
  const double u2 = u * u, u3 = u2 * u;
  return {u3 * (10.0 + u * (-15.0 + 6.0 * u)), 30.0 * u2 * (1.0 - u) * (1.0 - u),
          60.0 * u * (1.0 - u) * (1.0 - 2.0 * u)};
}

}  // namespace spinpdr::sim
