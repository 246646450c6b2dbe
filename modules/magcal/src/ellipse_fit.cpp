#include "spinpdr/magcal/ellipse_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "fit_detail.h"
#include "spinpdr/core/angles.h"

namespace spinpdr::magcal {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Below this ratio of the smaller to the larger principal spread the points are taken as lying
// on a line: the scatter matrix of [x y 1] is then singular to working precision.
constexpr double kCollinearRatio = 1e-7;

/// A x^2 + B xy + C y^2 + D x + E y + F = 0 in normalised coordinates.
using ConicVector = Eigen::Matrix<double, 6, 1>;

EllipseFitResult failure(std::string why) {
  return {std::nullopt, std::move(why)};
}

/// Halir & Flusser (1998): reduces Fitzgibbon's 6x6 generalised eigenproblem to a 3x3 ordinary
/// one, avoiding the singular constraint matrix. Returns nothing when no eigenvector satisfies
/// the ellipse constraint 4AC - B^2 > 0 or when [x y 1] is rank deficient.
std::optional<ConicVector> halir_flusser(const std::vector<Eigen::Vector2d>& u) {
  const auto n = static_cast<Eigen::Index>(u.size());
  Eigen::MatrixXd d1(n, 3), d2(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double x = u[i].x(), y = u[i].y();
    d1.row(i) << x * x, x * y, y * y;
    d2.row(i) << x, y, 1.0;
  }
  const Eigen::Matrix3d s1 = d1.transpose() * d1;
  const Eigen::Matrix3d s2 = d1.transpose() * d2;
  const Eigen::Matrix3d s3 = d2.transpose() * d2;
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(s3);
  if (lu.rank() < 3) return std::nullopt;
  const Eigen::Matrix3d t = -lu.solve(s2.transpose());
  const Eigen::Matrix3d m = s1 + s2 * t;
  Eigen::Matrix3d reduced;  // C1^-1 M with C1 = [[0 0 2][0 -1 0][2 0 0]]
  reduced << m.row(2) / 2.0, -m.row(1), m.row(0) / 2.0;

  const Eigen::EigenSolver<Eigen::Matrix3d> es(reduced);
  if (es.info() != Eigen::Success) return std::nullopt;
  const double scale = es.eigenvalues().cwiseAbs().maxCoeff();
  std::optional<ConicVector> best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(es.eigenvalues()[k].imag()) > 1e-9 * scale) continue;
    Eigen::Vector3d a1 = es.eigenvectors().col(k).real();
    const double constraint = 4.0 * a1[0] * a1[2] - a1[1] * a1[1];
    if (!(constraint > 0.0)) continue;
    a1 /= std::sqrt(constraint);
    // The algebraic residual a^T S a of this candidate with its optimal linear part.
    const double cost = a1.dot(m * a1);
    if (cost < best_cost) {
      best_cost = cost;
      best = ConicVector();
      *best << a1, t * a1;
    }
  }
  return best;
}

/// Fills A, centre, conic and the shape figures from a normalised-coordinate conic, undoing
/// u = (p - mean) / scale. Returns false when the conic is no real ellipse.
bool ellipse_from_conic(const ConicVector& v, const Eigen::Vector2d& mean, double scale,
                        EllipseFit& fit) {
  Eigen::Matrix2d am;
  am << v[0], v[1] / 2.0, v[1] / 2.0, v[2];
  const Eigen::Vector2d bm(v[3] / 2.0, v[4] / 2.0);
  const Eigen::FullPivLU<Eigen::Matrix2d> lu(am);
  if (!lu.isInvertible()) return false;
  const Eigen::Vector2d cn = -lu.solve(bm);
  // (u - cn)^T Am (u - cn) = cn^T Am cn - F: divide by the right side to get eq. 14.
  const double rhs = cn.dot(am * cn) - v[5];
  if (!(std::abs(rhs) > 0.0) || !std::isfinite(rhs)) return false;
  const Eigen::Matrix2d a = am / (rhs * scale * scale);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(a);
  const Eigen::Vector2d lambda = es.eigenvalues();  // ascending: major axis first
  if (!(lambda[0] > 0.0) || !lambda.allFinite()) return false;

  fit.A_per_uT2 = a;
  fit.center_uT = mean + scale * cn;
  fit.A_sqrt_per_uT = detail::symmetric_sqrt<2>(a);
  fit.major_semi_axis_uT = 1.0 / std::sqrt(lambda[0]);
  fit.minor_semi_axis_uT = 1.0 / std::sqrt(lambda[1]);
  fit.axis_ratio = fit.major_semi_axis_uT / fit.minor_semi_axis_uT;
  fit.radius_uT = std::sqrt(fit.major_semi_axis_uT * fit.minor_semi_axis_uT);
  fit.soft_iron = fit.radius_uT * fit.A_sqrt_per_uT;
  const Eigen::Vector2d major_dir = es.eigenvectors().col(0);
  double angle = std::atan2(major_dir.y(), major_dir.x()) * core::kRadToDeg;
  if (angle <= -90.0) angle += 180.0;
  if (angle > 90.0) angle -= 180.0;
  fit.orientation_deg = angle;

  const Eigen::Vector2d lin = -a * fit.center_uT;
  fit.conic = {a(0, 0), a(1, 1), a(0, 1),
               lin.x(), lin.y(), fit.center_uT.dot(a * fit.center_uT) - 1.0};
  return true;
}

}  // namespace

double angular_coverage_deg(const std::vector<Eigen::Vector2d>& points,
                            const Eigen::Vector2d& center) {
  std::vector<double> angles;
  angles.reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector2d d = p - center;
    if (d.x() != 0.0 || d.y() != 0.0) angles.push_back(std::atan2(d.y(), d.x()));
  }
  if (angles.empty()) return 0.0;
  std::sort(angles.begin(), angles.end());
  double largest_gap = angles.front() + 2.0 * kPi - angles.back();
  for (std::size_t i = 1; i < angles.size(); ++i)
    largest_gap = std::max(largest_gap, angles[i] - angles[i - 1]);
  return 360.0 - largest_gap * core::kRadToDeg;
}

EllipseFitResult fit_ellipse(const std::vector<Eigen::Vector2d>& points_uT,
                             const EllipseFitParams& params) {
  const std::size_t n = points_uT.size();
  if (n < 6) return failure("ellipse fit needs at least 6 points, got " + std::to_string(n));
  if (const long bad = detail::first_non_finite<2>(points_uT); bad >= 0)
    return failure("ellipse fit: point " + std::to_string(bad) + " is not finite");
  const auto spread = detail::point_spread<2>(points_uT);
  if (!(spread.rms_radius > 1e-12 * spread.mean.norm()))
    return failure("ellipse fit: all " + std::to_string(n) + " points are equal");
  if (spread.principal_std[0] <= kCollinearRatio * spread.principal_std[1])
    return failure("ellipse fit: the " + std::to_string(n) + " points are collinear");

  std::vector<Eigen::Vector2d> u(n);
  for (std::size_t i = 0; i < n; ++i) u[i] = (points_uT[i] - spread.mean) / spread.rms_radius;
  const auto conic = halir_flusser(u);
  if (!conic) return failure("ellipse fit: the points are collinear or fit no ellipse");
  EllipseFit fit;
  if (!ellipse_from_conic(*conic, spread.mean, spread.rms_radius, fit))
    return failure("ellipse fit: the best-fitting conic is not a real ellipse");
  fit.num_points = static_cast<int>(n);

  std::vector<Eigen::Vector2d> calibrated(n);
  for (std::size_t i = 0; i < n; ++i) calibrated[i] = fit.calibrate(points_uT[i]);
  fit.residual_rms_uT = detail::radial_rms<2>(calibrated, fit.radius_uT);
  fit.coverage_deg = angular_coverage_deg(calibrated, Eigen::Vector2d::Zero());
  const double residual_pct = 100.0 * fit.residual_rms_uT / fit.radius_uT;
  if (!(residual_pct <= params.max_residual_pct))
    return failure("ellipse fit: the points do not follow an ellipse (residual " +
                   detail::fixed(residual_pct, 1) + "% of the radius > " +
                   detail::fixed(params.max_residual_pct, 1) + "%)");
  if (!(fit.coverage_deg >= params.min_coverage_deg))
    return failure("coverage " +
                   detail::less_than(fit.coverage_deg, params.min_coverage_deg, 0, " deg"));
  return {fit, {}};
}

}  // namespace spinpdr::magcal
