#pragma once
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace spinpdr::magcal {

/// The paper's conic (eq. 12) a y^2 + b z^2 + 2c yz + 2d y + 2e z + f = 0 in the two horizontal
/// field components (y, z) [uT]. Scaled so that eq. 14 holds with A = [[a c][c b]] itself,
/// i.e. f = X0^T A X0 - 1.
struct Conic {
  double a_per_uT2 = 0.0;
  double b_per_uT2 = 0.0;
  double c_per_uT2 = 0.0;
  double d_per_uT = 0.0;
  double e_per_uT = 0.0;
  double f = 0.0;  ///< dimensionless
};

/// A fitted hard- and soft-iron ellipse of the horizontal field.
struct EllipseFit {
  Conic conic;
  Eigen::Matrix2d A_per_uT2 = Eigen::Matrix2d::Identity();      ///< (X - X0)^T A (X - X0) = 1
  Eigen::Vector2d center_uT = Eigen::Vector2d::Zero();          ///< X0 = -A^-1 [d e]^T, hard iron
  Eigen::Matrix2d A_sqrt_per_uT = Eigen::Matrix2d::Identity();  ///< symmetric A^(1/2)
  /// Radius of the calibrated circle [uT]: the geometric mean of the semi-axes,
  /// sqrt(major * minor) = det(A)^(-1/4). This keeps the ellipse's area, so that
  /// soft_iron = radius_uT * A^(1/2) has determinant 1 and calibrated values stay in uT.
  double radius_uT = 0.0;
  Eigen::Matrix2d soft_iron = Eigen::Matrix2d::Identity();  ///< radius_uT * A^(1/2) [-]
  double major_semi_axis_uT = 0.0;
  double minor_semi_axis_uT = 0.0;
  double axis_ratio = 1.0;  ///< major / minor, >= 1
  /// Direction of the major axis from the first component's axis towards the second's,
  /// in (-90, 90] [deg].
  double orientation_deg = 0.0;
  /// RMS over the fitted points of |calibrate(h)| - radius_uT [uT]: the radial residual on the
  /// calibrated circle. It equals the geometric distance to the ellipse for a circle and, for an
  /// ellipse, is that distance measured in the corrected (circular) frame.
  double residual_rms_uT = 0.0;
  /// 360 minus the largest angular gap between the calibrated points seen from the centre [deg].
  double coverage_deg = 0.0;
  int num_points = 0;

  /// soft_iron (h_raw - X0): on a circle of radius_uT [uT] for points on the ellipse.
  Eigen::Vector2d calibrate(const Eigen::Vector2d& h_raw_uT) const {
    return soft_iron * (h_raw_uT - center_uT);
  }
};

struct EllipseFitParams {
  double min_coverage_deg = 270.0;  ///< fewer degrees around the centre is an error
  /// A radial residual above this share of the radius means the points do not follow an
  /// ellipse (a hyperbola, a disturbed spin) [%].
  double max_residual_pct = 20.0;
};

/// The fit on success; otherwise no fit and a one-line reason.
struct EllipseFitResult {
  std::optional<EllipseFit> fit;
  std::string error;  ///< empty on success
  bool ok() const { return fit.has_value(); }
};

/// Direct ellipse-specific least squares (Fitzgibbon, Pilu & Fisher 1999) in the numerically
/// stable form of Halir & Flusser (1998), on points centred and scaled to unit RMS radius, with
/// the scaling undone exactly. Errors (never NaN): fewer than 6 points, non-finite points, all
/// points equal, collinear points, no real ellipse, residual above max_residual_pct, coverage
/// below min_coverage_deg.
EllipseFitResult fit_ellipse(const std::vector<Eigen::Vector2d>& points_uT,
                             const EllipseFitParams& params = {});

/// 360 minus the largest angular gap between the points seen from `center` [deg]; 0 for no
/// points. Points at the centre itself are ignored.
double angular_coverage_deg(const std::vector<Eigen::Vector2d>& points,
                            const Eigen::Vector2d& center);

}  // namespace spinpdr::magcal
