#pragma once
#include <Eigen/Core>

#include <vector>

namespace spinpdr::sim {

/// A point of a path at arc length s: position, heading (CCW from east) and curvature.
struct PathPoint {
  Eigen::Vector2d p_m = Eigen::Vector2d::Zero();
  double psi_rad = 0.0;      ///< direction of travel
  double kappa_1pm = 0.0;    ///< d psi / d s
  double dkappa_1pm2 = 0.0;  ///< d kappa / d s
};

/// A walking path: a polyline whose interior corners are replaced by curves along which the
/// heading follows a smootherstep, so that curvature rises and falls continuously (a circular
/// arc would make the centripetal acceleration and the yaw rate jump where it meets a straight
/// line). A corner of radius r turning by Delta is r max(|Delta|, 30 deg) long (mean curvature
/// 1/r, less for slight turns) and is symmetric about the vertex's bisector. The path starts at the
/// first vertex and ends exactly at the last, so a closed polyline gives a closed path.
class SmoothPath {
 public:
  SmoothPath() = default;
  /// `corner_radius_m` has one entry per interior vertex (vertices.size() - 2). Throws
  /// std::invalid_argument for fewer than two vertices, a zero-length segment, a turn sharper
  /// than 175 degrees, or corners that do not fit on their segments (the message names the
  /// vertex by index).
  SmoothPath(const std::vector<Eigen::Vector2d>& vertices,
             const std::vector<double>& corner_radius_m);

  double length_m() const { return length_m_; }
  /// The point at arc length s, clamped to [0, length_m()]. The heading is continuous
  /// (unwrapped) along the path.
  PathPoint at(double s_m) const;
  const std::vector<Eigen::Vector2d>& vertices() const { return vertices_; }
  /// The largest |curvature| between arc lengths s0 and s1 (clamped to the path) [1/m].
  double max_curvature_1pm(double s0_m, double s1_m) const;

 private:
  struct Piece {
    double s0_m = 0.0;
    double length_m = 0.0;
    Eigen::Vector2d p0_m = Eigen::Vector2d::Zero();
    double psi0_rad = 0.0;                           ///< unwrapped along the path
    double turn_rad = 0.0;                           ///< 0 for a straight piece
    Eigen::Vector2d dir = Eigen::Vector2d::UnitX();  ///< of a straight piece, exactly
  };
  const Piece& piece_at(double s_m) const;  // s_m within [0, length_m()]

  std::vector<Eigen::Vector2d> vertices_;
  std::vector<Piece> pieces_;
  double length_m_ = 0.0;
};

/// Signed turn from direction a to direction b, in (-pi, pi].
double turn_angle(const Eigen::Vector2d& a, const Eigen::Vector2d& b);
/// Distance from the vertex, along each segment, at which a corner of radius 1 m turning by
/// `turn_rad` begins and ends (it scales linearly with the radius).
double corner_setback_per_radius(double turn_rad);
/// Per interior vertex, the largest radius for which neighbouring corners do not overlap: a
/// corner may use half of each adjacent segment, all of the first or last one.
std::vector<double> max_corner_radii(const std::vector<Eigen::Vector2d>& vertices);

}  // namespace spinpdr::sim
