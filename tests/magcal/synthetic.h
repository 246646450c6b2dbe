#pragma once
// Parametric synthetic magnetometer data for the magcal tests (fixed seeds, no simulator).
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace spinpdr::magcal::test {

constexpr double kPi = 3.14159265358979323846;
inline double deg(double rad) {
  return rad * 180.0 / kPi;
}
inline double rad(double deg) {
  return deg * kPi / 180.0;
}

/// Angle wrapped to (-pi, pi] [rad].
inline double wrap(double a) {
  return std::remainder(a, 2.0 * kPi);
}

inline Eigen::Matrix2d rotation(double angle_rad) {
  return Eigen::Rotation2Dd(angle_rad).toRotationMatrix();
}

/// An ellipse given by its centre, semi-axes and the tilt of its major axis.
struct EllipseShape {
  Eigen::Vector2d center_uT;
  double major_uT;
  double minor_uT;
  double tilt_deg;

  /// (X - centre)^T A (X - centre) = 1.
  Eigen::Matrix2d A() const {
    const Eigen::Matrix2d r = rotation(rad(tilt_deg));
    return r *
           Eigen::Vector2d(1.0 / (major_uT * major_uT), 1.0 / (minor_uT * minor_uT)).asDiagonal() *
           r.transpose();
  }
  double mean_radius_uT() const { return std::sqrt(major_uT * minor_uT); }
  Eigen::Vector2d at(double t_rad) const {
    return center_uT + rotation(rad(tilt_deg)) *
                           Eigen::Vector2d(major_uT * std::cos(t_rad), minor_uT * std::sin(t_rad));
  }
};

/// n points at uniformly random parameters in [from_deg, to_deg], plus isotropic Gaussian noise
/// of noise_uT per component.
inline std::vector<Eigen::Vector2d> ellipse_points(const EllipseShape& e, int n, double noise_uT,
                                                   std::uint64_t seed, double from_deg = 0.0,
                                                   double to_deg = 360.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> param(rad(from_deg), rad(to_deg));
  std::normal_distribution<double> noise(0.0, noise_uT);
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < n; ++i)
    out.push_back(e.at(param(rng)) + Eigen::Vector2d(noise(rng), noise(rng)));
  return out;
}

/// n points uniformly over a sphere of radius r, mapped by `shape` and shifted by `center`,
/// plus isotropic Gaussian noise of noise_uT per component.
inline std::vector<Eigen::Vector3d> ellipsoid_points(const Eigen::Matrix3d& shape,
                                                     const Eigen::Vector3d& center, double r, int n,
                                                     double noise_uT, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d dir = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
    out.push_back(center + shape * (r * dir) +
                  noise_uT * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)));
  }
  return out;
}

/// A piece of a yaw-rate profile: linear from from_dps to to_dps over duration_s, plus a
/// sinusoidal sway of sway_dps amplitude at sway_hz (the body's yaw oscillation when walking).
struct RateSegment {
  double duration_s;
  double from_dps;
  double to_dps;
  double sway_dps = 0.0;
  double sway_hz = 1.0;
};

/// A sampled profile: times from a UNIX-like epoch, measured rate (truth + bias + white noise)
/// and the true heading (the integral of the true rate).
struct RateSeries {
  std::vector<double> t_s;
  std::vector<double> rate_radps;
  std::vector<double> heading_rad;
};

inline RateSeries rate_series(const std::vector<RateSegment>& segments, double rate_hz,
                              double noise_radps, double bias_radps, std::uint64_t seed,
                              double t0_s = 1.7e9) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_radps);
  RateSeries out;
  double seg_start = 0.0, heading = 0.0, prev_rate = 0.0;
  std::size_t k = 0;
  for (long i = 0;; ++i) {
    const double tau = static_cast<double>(i) / rate_hz;
    while (k < segments.size() && tau > seg_start + segments[k].duration_s)
      seg_start += segments[k++].duration_s;
    if (k == segments.size()) break;
    const auto& g = segments[k];
    const double f = (tau - seg_start) / g.duration_s;
    const double truth_dps = g.from_dps + (g.to_dps - g.from_dps) * f +
                             g.sway_dps * std::sin(2 * kPi * g.sway_hz * (tau - seg_start));
    const double truth = rad(truth_dps);
    if (i > 0) heading += 0.5 * (truth + prev_rate) / rate_hz;
    prev_rate = truth;
    out.t_s.push_back(t0_s + tau);
    out.rate_radps.push_back(truth + bias_radps + noise(rng));
    out.heading_rad.push_back(heading);
  }
  return out;
}

/// The brief's calibration profile: stand 5 s, ramp in 0.5 s to peak_dps, hold, ramp down in
/// 0.5 s, so that the spin has `turns` turns over [5, 5 + spin_s]; stand 3 s; walk 20 s swaying
/// +-30 deg/s. Negative peak_dps spins clockwise.
inline std::vector<RateSegment> spin_then_walk(double turns = 3.0, double peak_dps = 120.0) {
  const double hold_s = turns * 360.0 / std::abs(peak_dps) - 0.5;  // the ramps add 0.5 s worth
  return {{5.0, 0.0, 0.0},      {0.5, 0.0, peak_dps}, {hold_s, peak_dps, peak_dps},
          {0.5, peak_dps, 0.0}, {3.0, 0.0, 0.0},      {20.0, 0.0, 0.0, 30.0, 0.9}};
}
inline double spin_duration_s(double turns = 3.0, double peak_dps = 120.0) {
  return turns * 360.0 / std::abs(peak_dps) + 0.5;
}

}  // namespace spinpdr::magcal::test
