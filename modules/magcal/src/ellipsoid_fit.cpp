#include "spinpdr/magcal/ellipsoid_fit.h"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "fit_detail.h"

namespace spinpdr::magcal {
namespace {

/// [a b c f g h p q r d] of a x^2 + b y^2 + c z^2 + 2f yz + 2g xz + 2h xy + 2p x + 2q y + 2r z + d.
using QuadricVector = Eigen::Matrix<double, 10, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

EllipsoidFitResult failure(std::string why) {
  return {std::nullopt, std::move(why), std::nullopt};
}

/// Li & Griffiths (2004) with k = 4: minimise |D v|^2 subject to v1^T C1 v1 = 4J - I^2 = 1,
/// reduced to the quadratic part v1 = [a b c f g h] by eliminating the linear part.
std::optional<QuadricVector> li_griffiths(const std::vector<Eigen::Vector3d>& u) {
  const auto n = static_cast<Eigen::Index>(u.size());
  Eigen::MatrixXd d(n, 10);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double x = u[i].x(), y = u[i].y(), z = u[i].z();
    d.row(i) << x * x, y * y, z * z, 2 * y * z, 2 * x * z, 2 * x * y, 2 * x, 2 * y, 2 * z, 1.0;
  }
  const Eigen::Matrix<double, 10, 10> s = d.transpose() * d;
  const Matrix6d s11 = s.topLeftCorner<6, 6>();
  const Eigen::Matrix<double, 6, 4> s12 = s.topRightCorner<6, 4>();
  const Eigen::Matrix4d s22 = s.bottomRightCorner<4, 4>();
  const Eigen::FullPivLU<Eigen::Matrix4d> lu(s22);
  if (lu.rank() < 4) return std::nullopt;
  const Eigen::Matrix<double, 4, 6> t = -lu.solve(s12.transpose());
  const Matrix6d m = s11 + s12 * t;
  Matrix6d c1 = Matrix6d::Zero();
  c1.topLeftCorner<3, 3>() << -1, 1, 1, 1, -1, 1, 1, 1, -1;
  c1.bottomRightCorner<3, 3>() = -4.0 * Eigen::Matrix3d::Identity();

  const Eigen::EigenSolver<Matrix6d> es(c1.inverse() * m);
  if (es.info() != Eigen::Success) return std::nullopt;
  const double scale = es.eigenvalues().cwiseAbs().maxCoeff();
  std::optional<QuadricVector> best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 6; ++k) {
    if (std::abs(es.eigenvalues()[k].imag()) > 1e-9 * scale) continue;
    Eigen::Matrix<double, 6, 1> v1 = es.eigenvectors().col(k).real();
    const double constraint = v1.dot(c1 * v1);
    if (!(constraint > 0.0)) continue;
    v1 /= std::sqrt(constraint);
    const double cost = v1.dot(m * v1);  // |D v|^2 with the optimal linear part
    if (cost < best_cost) {
      best_cost = cost;
      best = QuadricVector();
      *best << v1, t * v1;
    }
  }
  return best;
}

/// Fills centre, M and the derived figures from a normalised-coordinate quadric, undoing
/// u = (p - mean) / scale. Returns false when the quadric is no real ellipsoid.
bool ellipsoid_from_quadric(const QuadricVector& v, const Eigen::Vector3d& mean, double scale,
                            EllipsoidFit& fit) {
  Eigen::Matrix3d qm;
  qm << v[0], v[5], v[4], v[5], v[1], v[3], v[4], v[3], v[2];
  const Eigen::Vector3d lin(v[6], v[7], v[8]);
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(qm);
  if (!lu.isInvertible()) return false;
  const Eigen::Vector3d cn = -lu.solve(lin);
  const double rhs = cn.dot(qm * cn) - v[9];
  if (!(std::abs(rhs) > 0.0) || !std::isfinite(rhs)) return false;
  const Eigen::Matrix3d m = qm / (rhs * scale * scale);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(m);
  const Eigen::Vector3d lambda = es.eigenvalues();  // ascending: longest axis first
  if (!(lambda[0] > 0.0) || !lambda.allFinite()) return false;

  fit.center_uT = mean + scale * cn;
  fit.M_per_uT2 = m;
  fit.M_sqrt_per_uT = detail::symmetric_sqrt<3>(m);
  fit.semi_axes_uT = lambda.cwiseSqrt().cwiseInverse();
  fit.radius_uT = std::cbrt(fit.semi_axes_uT.prod());
  fit.soft_iron = fit.radius_uT * fit.M_sqrt_per_uT;
  return true;
}

}  // namespace

EllipsoidFitResult fit_ellipsoid(const std::vector<Eigen::Vector3d>& points_uT,
                                 const EllipsoidFitParams& params) {
  const std::size_t n = points_uT.size();
  if (n < 10) return failure("ellipsoid fit needs at least 10 points, got " + std::to_string(n));
  if (const long bad = detail::first_non_finite<3>(points_uT); bad >= 0)
    return failure("ellipsoid fit: point " + std::to_string(bad) + " is not finite");
  const auto spread = detail::point_spread<3>(points_uT);
  if (!(spread.rms_radius > 1e-12 * spread.mean.norm()))
    return failure("ellipsoid fit: all " + std::to_string(n) + " points are equal");
  const double thickness = spread.principal_std[0] / spread.principal_std[2];
  if (!(thickness >= params.min_thickness_ratio))
    return failure("ellipsoid fit: the points are planar (thickness " +
                   detail::less_than(thickness, params.min_thickness_ratio, 3, "") + ")");

  std::vector<Eigen::Vector3d> u(n);
  for (std::size_t i = 0; i < n; ++i) u[i] = (points_uT[i] - spread.mean) / spread.rms_radius;
  const auto quadric = li_griffiths(u);
  if (!quadric) return failure("ellipsoid fit: the points fit no ellipsoid");
  EllipsoidFit fit;
  if (!ellipsoid_from_quadric(*quadric, spread.mean, spread.rms_radius, fit))
    return failure("ellipsoid fit: the best-fitting quadric is not a real ellipsoid");
  fit.num_points = static_cast<int>(n);
  fit.thickness_ratio = thickness;

  std::vector<Eigen::Vector3d> calibrated(n);
  for (std::size_t i = 0; i < n; ++i) calibrated[i] = fit.calibrate(points_uT[i]);
  fit.residual_rms_uT = detail::radial_rms<3>(calibrated, fit.radius_uT);
  const double residual_pct = 100.0 * fit.residual_rms_uT / fit.radius_uT;
  if (!(residual_pct <= params.max_residual_pct)) {
    auto r = failure("ellipsoid fit: the points do not follow an ellipsoid (residual " +
                     detail::fixed(residual_pct, 1) + "% of the radius > " +
                     detail::fixed(params.max_residual_pct, 1) + "%)");
    r.rejected = fit;
    return r;
  }
  return {fit, {}, std::nullopt};
}

}  // namespace spinpdr::magcal
