#pragma once
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace spinpdr::magcal {

/// A fitted hard- and soft-iron ellipsoid of the 3-axis field.
struct EllipsoidFit {
  Eigen::Vector3d center_uT = Eigen::Vector3d::Zero();          ///< c, hard iron
  Eigen::Matrix3d M_per_uT2 = Eigen::Matrix3d::Identity();      ///< (h - c)^T M (h - c) = 1
  Eigen::Matrix3d M_sqrt_per_uT = Eigen::Matrix3d::Identity();  ///< symmetric M^(1/2)
  /// Radius of the calibrated sphere [uT]: the geometric mean of the semi-axes, det(M)^(-1/6),
  /// so that soft_iron has determinant 1 (the ellipsoid's volume is kept).
  double radius_uT = 0.0;
  /// W = radius_uT * M^(1/2), symmetric [-]: calibrate(h) = W (h - c).
  Eigen::Matrix3d soft_iron = Eigen::Matrix3d::Identity();
  Eigen::Vector3d semi_axes_uT = Eigen::Vector3d::Zero();  ///< descending
  /// RMS over the fitted points of |calibrate(h)| - radius_uT [uT].
  double residual_rms_uT = 0.0;
  /// Smallest over largest principal standard deviation of the points [-]: about 0.6 for a
  /// tumble through all orientations, near 0 for a flat spin.
  double thickness_ratio = 0.0;
  int num_points = 0;

  /// W (h_raw - c): on a sphere of radius_uT [uT] for points on the ellipsoid.
  Eigen::Vector3d calibrate(const Eigen::Vector3d& h_raw_uT) const {
    return soft_iron * (h_raw_uT - center_uT);
  }
};

struct EllipsoidFitParams {
  /// Points flatter than this (smallest over largest principal standard deviation) are
  /// rejected as planar: a flat spin traces a circle, through which infinitely many ellipsoids
  /// pass, and a thin band pins the third axis only through a curvature comparable to noise [-].
  double min_thickness_ratio = 0.1;
  /// A radial residual above this share of the radius means the points follow no ellipsoid [%].
  double max_residual_pct = 20.0;
};

/// The fit on success; otherwise no fit and a one-line reason.
struct EllipsoidFitResult {
  std::optional<EllipsoidFit> fit;
  std::string error;  ///< empty on success
  /// An ellipsoid that was found but failed the residual test: not a calibration to trust,
  /// but a candidate for a caller that has nothing better (it compares it with others).
  std::optional<EllipsoidFit> rejected;
  bool ok() const { return fit.has_value(); }
};

/// Ellipsoid-specific least squares of Li & Griffiths (2004): the general quadric under the
/// constraint 4J - I^2 = 1, which admits every ellipsoid whose axis ratio is below 2 (ample for
/// magnetometers, whose soft iron is a few percent). Points are centred and scaled to unit RMS
/// radius, the scaling undone exactly. Errors (never NaN): fewer than 10 points, non-finite
/// points, all points equal, planar points, no real ellipsoid, residual above max_residual_pct.
EllipsoidFitResult fit_ellipsoid(const std::vector<Eigen::Vector3d>& points_uT,
                                 const EllipsoidFitParams& params = {});

}  // namespace spinpdr::magcal
