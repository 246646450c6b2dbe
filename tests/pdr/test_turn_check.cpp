// The turn gate of fused: the field's turn against the gyro's (TurnConsistency), alone and in
// the filter, on a field that an anomaly turns without changing its norm or dip.
#include "spinpdr/pdr/turn_check.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "spinpdr/core/angles.h"
#include "spinpdr/pdr/fused.h"

namespace spinpdr::pdr {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kDt = 0.01;  // 100 Hz

TEST(TurnConsistency, AFieldThatTurnsWithTheGyroHasNoMismatch) {
  TurnConsistency check(2.0, 0.25);
  // 0.5 rad/s for 20 s: the magnetic heading wraps at +-pi every 12.6 s, the gyro's does not.
  // The offset between them is 1 rad throughout.
  double worst = 0.0;
  for (int i = 0; i <= 2000; ++i) {
    const double gyro = 0.5 * i * kDt;
    worst = std::max(worst, check.update(i * kDt, core::wrap_pi(gyro + 1.0), gyro));
  }
  EXPECT_LT(worst, 1e-9);  // rounding only
}

TEST(TurnConsistency, AFieldThatTurnsWhileTheGyroDoesNotIsAMismatchUntilItStops) {
  TurnConsistency check(2.0, 0.25);
  // The gyro holds still; the field stays for 3 s, turns by 20 deg in 1 s, then stays.
  auto field = [](double t) { return std::clamp(t - 3.0, 0.0, 1.0) * 20.0 * kDeg; };
  double at_ramp_end = 0.0, settled = 1.0;
  for (int i = 0; i <= 800; ++i) {
    const double t = i * kDt;
    const double m = check.update(t, field(t), 0.0);
    if (i <= 300) {
      EXPECT_LT(m, 1e-12) << t;  // before the turn
    }
    if (i == 400) at_ramp_end = m;
    if (i == 800) settled = m;
  }
  // At the ramp's end the low-pass (0.25 s) still lags the field by about 0.25 s x 20 deg/s
  // = 5 deg, and started 1 s before: the window has seen a range of about 15 deg, well past
  // fused's default 6 deg.
  EXPECT_GT(at_ramp_end, 12.0 * kDeg);
  EXPECT_LT(at_ramp_end, 20.0 * kDeg);
  // 4 s after it the window (2 s) holds only the low-pass's tail: 5 deg x exp(-8) at most.
  EXPECT_LT(settled, 0.01 * kDeg);
}

// A level sensor walking in a known field: the anomaly a person passes beside a steel beam
// turns the horizontal field by 30 deg and back over 3 s (sin^2 shape) about the vertical, so
// that neither its norm nor its dip changes and only the turn gate can see it.
struct Bump {
  double start_s = 20.0, length_s = 3.0, peak_rad = 30.0 * kDeg;
  double at(double t) const {
    if (t < start_s || t > start_s + length_s) return 0.0;
    const double s = std::sin(M_PI * (t - start_s) / length_s);
    return peak_rad * s * s;
  }
};

struct Walk {
  double worst_in_bump_rad = 0.0, worst_rad = 0.0;
  int samples = 0, undisturbed = 0, used_before_bump = 0, before_bump = 0;
};

Walk walk_through_the_bump(const FusedParams& p) {
  const Eigen::Vector3d field(0.0, 20.0, -20.0 * std::tan(60.0 * kDeg));  // 60 deg dip
  FusedHeading fused(p, FieldCalibration{}, FieldReference{field.norm(), 60.0 * kDeg}, 0.0);
  const Bump bump;
  Walk w;
  double psi = 0.3;
  for (int i = 0; i <= 4000; ++i) {
    const double t = i * kDt;
    const double rate = t >= 5.0 && t < 15.0 ? 0.3 : 0.0;  // a turn, then straight on
    const Eigen::Matrix3d r = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d turned = Eigen::AngleAxisd(bump.at(t), Eigen::Vector3d::UnitZ()) * field;
    BodySample s;
    s.t_s = t;
    s.has_acc = s.has_gyr = s.has_mag = true;
    s.acc_mps2 = Eigen::Vector3d(0, 0, 9.81);
    s.gyr_radps = Eigen::Vector3d(0, 0, rate);
    s.mag_uT = r.transpose() * turned;
    fused.update(s);
    ++w.samples;
    w.undisturbed += fused.last_field_undisturbed();
    if (t > 2.0 && t < 19.0) {
      ++w.before_bump;
      w.used_before_bump += fused.last_field_used();
    }
    const double err = std::abs(core::wrap_pi(*fused.heading_rad() - psi));
    w.worst_rad = std::max(w.worst_rad, err);
    if (t >= bump.start_s && t <= bump.start_s + 8.0)
      w.worst_in_bump_rad = std::max(w.worst_in_bump_rad, err);
    psi = core::wrap_pi(psi + rate * kDt);  // the rate holds until the next sample
  }
  return w;
}

TEST(FusedHeading, TurnGateRejectsAnAnomalyThatKeepsTheNormAndDip) {
  const auto gated = walk_through_the_bump(FusedParams{});
  EXPECT_EQ(gated.undisturbed, gated.samples);  // the norm and dip gate sees nothing
  // Before the bump, turning or not, the field turns with the gyro and corrects the heading
  // (all but the first turn_holdoff_s, which waits for its "after").
  EXPECT_GT(gated.used_before_bump, 0.9 * gated.before_bump);
  // The gyro is exact here but for the rectangle rule at the turn's ends (one sample of
  // 0.3 rad/s, 0.17 deg), which the field then corrects: the heading holds through the bump.
  EXPECT_LT(gated.worst_in_bump_rad, 0.2 * kDeg);
  EXPECT_LT(gated.worst_rad, 0.3 * kDeg);
  // Without the turn gate the filter follows the bump (by 6 deg): the gate's work.
  FusedParams off;
  off.turn_window_s = 0.0;
  off.turn_holdoff_s = 0.0;
  const auto ungated = walk_through_the_bump(off);
  EXPECT_GT(ungated.worst_in_bump_rad, 2.0 * kDeg);
}

}  // namespace
}  // namespace spinpdr::pdr
