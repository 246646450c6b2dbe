#pragma once
// Helpers shared by the ellipse and ellipsoid fits (not part of the public API).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace spinpdr::magcal::detail {

template <int N>
using Vec = Eigen::Matrix<double, N, 1>;
template <int N>
using Mat = Eigen::Matrix<double, N, N>;

/// Where the points are and how far they spread, for normalisation and degeneracy checks.
template <int N>
struct PointSpread {
  Vec<N> mean = Vec<N>::Zero();
  double rms_radius = 0.0;                     ///< sqrt(mean |p - mean|^2)
  Vec<N> principal_std = Vec<N>::Zero();       ///< ascending
  Mat<N> principal_axes = Mat<N>::Identity();  ///< columns, matching principal_std
};

template <int N>
PointSpread<N> point_spread(const std::vector<Vec<N>>& points) {
  PointSpread<N> s;
  for (const auto& p : points) s.mean += p;
  s.mean /= static_cast<double>(points.size());
  Mat<N> cov = Mat<N>::Zero();
  for (const auto& p : points) cov += (p - s.mean) * (p - s.mean).transpose();
  cov /= static_cast<double>(points.size());
  s.rms_radius = std::sqrt(cov.trace());
  Eigen::SelfAdjointEigenSolver<Mat<N>> es(cov);
  s.principal_std = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  s.principal_axes = es.eigenvectors();
  return s;
}

/// Index of the first point with a NaN or infinite component, or -1.
template <int N>
long first_non_finite(const std::vector<Vec<N>>& points) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite()) return static_cast<long>(i);
  return -1;
}

/// The symmetric square root of a symmetric positive-definite matrix, symmetric to the bit.
template <int N>
Mat<N> symmetric_sqrt(const Mat<N>& m) {
  Eigen::SelfAdjointEigenSolver<Mat<N>> es(m);
  const Mat<N> root =
      es.eigenvectors() * es.eigenvalues().cwiseSqrt().asDiagonal() * es.eigenvectors().transpose();
  return 0.5 * (root + root.transpose());
}

/// RMS of |p| - radius over calibrated points [uT].
template <int N>
double radial_rms(const std::vector<Vec<N>>& calibrated, double radius) {
  double sum = 0.0;
  for (const auto& p : calibrated) {
    const double r = p.norm() - radius;
    sum += r * r;
  }
  return std::sqrt(sum / static_cast<double>(calibrated.size()));
}

inline std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

/// "a < b" for a message, with one more decimal when rounding would print equal numbers.
inline std::string less_than(double a, double b, int decimals, const std::string& unit) {
  if (fixed(a, decimals) == fixed(b, decimals)) ++decimals;
  return fixed(a, decimals) + unit + " < " + fixed(b, decimals) + unit;
}

}  // namespace spinpdr::magcal::detail
