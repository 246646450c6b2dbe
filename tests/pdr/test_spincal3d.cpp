// Tilt compensation on exact synthetic physics: a sensor at a known attitude in a known field
// and gravity, its readings computed here, the heading recovered.
#include "spinpdr/pdr/spincal3d.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "spinpdr/config/ini.h"
#include "spinpdr/core/angles.h"

namespace spinpdr::pdr {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kG = 9.81;

// The Earth's field in ENU for a horizontal strength, dip (downwards positive) and declination
// (east of north positive) [uT].
Eigen::Vector3d earth_field(double horizontal_uT, double dip_rad, double declination_rad) {
  return {horizontal_uT * std::sin(declination_rad), horizontal_uT * std::cos(declination_rad),
          -horizontal_uT * std::tan(dip_rad)};
}

// Body (x forward, y left, z up) to ENU: heading psi about up, then pitch about the body's left
// axis, then roll about its forward axis.
Eigen::Matrix3d world_from_body(double psi, double pitch, double roll) {
  return (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TEST(TiltCompensation, RecoversTheHeadingOfATiltedSensor) {
  const double declination = 3.5 * kDeg;
  const Eigen::Vector3d field = earth_field(20.0, 64.0 * kDeg, declination);
  double worst_flat_error = 0.0;
  for (double psi_deg = -170.0; psi_deg < 180.0; psi_deg += 20.0)
    for (double pitch_deg : {-40.0, -15.0, 0.0, 25.0, 50.0})
      for (double roll_deg : {-30.0, 0.0, 20.0}) {
        const Eigen::Matrix3d r =
            world_from_body(psi_deg * kDeg, pitch_deg * kDeg, roll_deg * kDeg);
        const Eigen::Vector3d h = r.transpose() * field;
        const Eigen::Vector3d up = r.transpose() * Eigen::Vector3d(0, 0, kG);  // at rest
        const auto psi = tilt_compensated_heading_rad(h, up, declination);
        ASSERT_TRUE(psi);
        // Exact geometry: only rounding separates the two.
        EXPECT_NEAR(core::wrap_pi(*psi - psi_deg * kDeg), 0.0, 1e-9)
            << psi_deg << " " << pitch_deg << " " << roll_deg;
        const double flat = heading_from_field_rad(h.x(), h.y(), declination);
        worst_flat_error =
            std::max(worst_flat_error, std::abs(core::wrap_pi(flat - psi_deg * kDeg)));
      }
  // Without compensation a 50 deg pitch under a 64 deg dip is tens of degrees wrong: the test
  // would notice a compensation that did nothing.
  EXPECT_GT(worst_flat_error, 30.0 * kDeg);
}

TEST(TiltCompensation, DipAngleOfTheField) {
  const Eigen::Vector3d field = earth_field(20.0, 64.0 * kDeg, 0.0);
  const Eigen::Matrix3d r = world_from_body(1.0, 0.4, -0.3);
  EXPECT_NEAR(dip_angle_rad(r.transpose() * field, r.transpose() * Eigen::Vector3d::UnitZ()),
              64.0 * kDeg, 1e-12);
  EXPECT_EQ(dip_angle_rad(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()), 0.0);
}

TEST(TiltCompensation, VerticalForwardAxisHasNoHeading) {
  EXPECT_FALSE(tilt_compensated_heading_rad({10, 0, -20}, Eigen::Vector3d::UnitX(), 0.0));
}

TEST(GravityFilter, FollowsTheMeanOfAnOscillation) {
  GravityFilter g(1.0);
  EXPECT_FALSE(g.up());
  // Gravity along body z plus a 2 Hz, 3 m/s^2 forward swing: after 10 time constants the
  // first-order low-pass leaves an amplitude of 3 / sqrt(1 + (2 pi 2 tau)^2) = 0.24 m/s^2,
  // an angle of at most atan(0.24 / 9.81) = 1.4 deg.
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * 0.01;
    g.update(t, {3.0 * std::sin(2 * M_PI * 2.0 * t), 0.0, kG});
  }
  ASSERT_TRUE(g.up());
  EXPECT_LT(std::acos(g.up()->z()), 1.5 * kDeg);
  EXPECT_NEAR(lowpass_weight(1.0, 1.0), 1.0 - std::exp(-1.0), 1e-15);
  EXPECT_EQ(lowpass_weight(0.0, 1.0), 0.0);
}

TEST(TiltCompensatedHeading, CalibratesAndCompensatesAStillTiltedSensor) {
  // Soft and hard iron: raw = K h + b; the calibration W = K^-1, c = b undoes it exactly.
  Eigen::Matrix3d k;
  k << 1.1, 0.05, 0.0, 0.05, 0.9, 0.02, 0.0, 0.02, 1.0;
  const Eigen::Vector3d b(12.0, -7.0, 30.0);
  const FieldCalibration cal{k.inverse(), b};
  const Eigen::Vector3d field = earth_field(20.0, 60.0 * kDeg, 0.0);
  const Eigen::Matrix3d r = world_from_body(2.0, 0.5, -0.2);
  TiltCompensatedHeading est(Spincal3dParams{}, cal, 0.0);
  EXPECT_FALSE(est.heading_rad());
  BodySample s;
  s.has_acc = s.has_mag = true;
  s.acc_mps2 = r.transpose() * Eigen::Vector3d(0, 0, kG);
  s.mag_uT = k * (r.transpose() * field) + b;
  for (int i = 0; i < 10; ++i) {
    s.t_s = 0.01 * i;
    est.update(s);
  }
  ASSERT_TRUE(est.heading_rad());
  EXPECT_NEAR(core::wrap_pi(*est.heading_rad() - 2.0), 0.0, 1e-9);
  // Without the calibration the same readings are far off.
  TiltCompensatedHeading raw(Spincal3dParams{}, FieldCalibration{}, 0.0);
  raw.update(s);
  EXPECT_GT(std::abs(core::wrap_pi(*raw.heading_rad() - 2.0)), 5.0 * kDeg);
  est.reset();
  EXPECT_FALSE(est.heading_rad());
}

TEST(Spincal3dParams, LoadsAndRejects) {
  auto load = [](const std::string& body) {
    return Spincal3dParams::load(config::Ini::parse(body, "t.ini", "."));
  };
  const auto p = load("[spincal3d]\nwindow = motion\ngravity_tau_s = 2\njump_uT = 15\n");
  EXPECT_EQ(p.window, FieldWindow::motion);
  EXPECT_EQ(p.gravity_tau_s, 2.0);
  EXPECT_EQ(p.jump_uT, 15.0);
  EXPECT_EQ(load("").motion_rate_dps, 60.0);
  EXPECT_THROW(load("[spincal3d]\nwindow = tumble\n"), config::ConfigError);
  EXPECT_THROW(load("[spincal3d]\ngravity_tau_s = 0\n"), config::ConfigError);
  EXPECT_THROW(load("[spincal3d]\njump_ut = 15\n"), config::ConfigError);  // unknown key
}

}  // namespace
}  // namespace spinpdr::pdr
