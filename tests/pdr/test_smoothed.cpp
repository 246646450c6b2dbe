// The offline heading: the offset line's fit on exact angle differences, and SmoothedHeading
// on a level sensor written here, whose gyro drifts after standing and whose field is turned
// at the start of walking.
#include "spinpdr/pdr/smoothed.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <vector>

#include "spinpdr/config/ini.h"
#include "spinpdr/core/angles.h"

namespace spinpdr::pdr {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kT0 = 1.7e9;  // a UNIX clock: the fit must not lose the drift to rounding

std::vector<OffsetSample> line_samples(double offset, double drift, double seconds) {
  std::vector<OffsetSample> v;
  for (double dt = 0.0; dt <= seconds; dt += 0.1)
    v.push_back({kT0 + dt, core::wrap_pi(offset + drift * dt)});
  return v;
}

TEST(FitOffsetLine, RecoversAnExactLine) {
  const auto line = fit_offset_line(line_samples(0.3, 0.002, 100.0), 10.0 * kDeg, true);
  ASSERT_TRUE(line);
  EXPECT_NEAR(line->drift_radps, 0.002, 1e-9);
  EXPECT_NEAR(line->at(kT0), 0.3, 1e-9);
  EXPECT_NEAR(line->at(kT0 + 100.0), 0.5, 1e-9);
}

TEST(FitOffsetLine, OffsetsAcrossPlusMinusPiAreOneLine) {
  // From 179.4 deg to 182.3 deg: the samples jump from +pi to -pi halfway.
  const auto line = fit_offset_line(line_samples(M_PI - 0.01, 0.0005, 100.0), 10.0 * kDeg, true);
  ASSERT_TRUE(line);
  EXPECT_NEAR(line->drift_radps, 0.0005, 1e-9);
  EXPECT_NEAR(core::wrap_pi(line->at(kT0 + 100.0) - (M_PI + 0.04)), 0.0, 1e-9);
}

TEST(FitOffsetLine, HuberWeightsHoldOffADisturbedShare) {
  // 30 % of the fields are 1.5 rad off (a disturbed stretch, interleaved so that it does not
  // tilt the line), the rest +-0.02 rad about 0.2 rad.
  std::vector<OffsetSample> v;
  for (int k = 0; k < 1000; ++k)
    v.push_back({kT0 + 0.1 * k, k % 10 < 3 ? 1.7 : (k % 2 ? 0.22 : 0.18)});
  const double inliers = (4 * 0.22 + 3 * 0.18) / 7.0;  // k % 10 = 3..9
  const auto robust = fit_offset_line(v, 10.0 * kDeg, false);
  const auto plain = fit_offset_line(v, M_PI, false);  // no sample beyond: least squares
  ASSERT_TRUE(robust && plain);
  // Huber's equilibrium: every outlier lies beyond huber_rad and pulls with exactly that,
  // against the inliers' unit weights: 0.7 (inliers - a) + 0.3 huber_rad = 0.
  EXPECT_NEAR(robust->offset_rad, inliers + 0.3 / 0.7 * 10.0 * kDeg, 1e-9);  // 4.3 deg off
  EXPECT_NEAR(plain->offset_rad, 0.7 * inliers + 0.3 * 1.7, 1e-9);  // the mean: 25.8 deg off
  EXPECT_EQ(robust->drift_radps, 0.0);
}

TEST(FitOffsetLine, NoSamplesNoDriftOneTime) {
  EXPECT_FALSE(fit_offset_line({}, 0.1, true));
  const auto constant = fit_offset_line(line_samples(0.3, 0.002, 100.0), 10.0 * kDeg, false);
  ASSERT_TRUE(constant);
  EXPECT_EQ(constant->drift_radps, 0.0);
  EXPECT_NEAR(constant->offset_rad, 0.3 + 0.002 * 50.0, 1e-9);  // the mean, at the mean time
  const auto one_time = fit_offset_line({{kT0, 0.1}, {kT0, 0.3}}, 1.0, true);
  ASSERT_TRUE(one_time);
  EXPECT_EQ(one_time->drift_radps, 0.0);
  EXPECT_NEAR(one_time->offset_rad, 0.2, 1e-12);
}

// ENU field of 20 uT horizontal, 60 deg dip: norm 40 uT.
const Eigen::Vector3d kField(0.0, 20.0, -20.0 * std::tan(60.0 * kDeg));

struct WalkErrors {
  double provisional_rad = 0.0;  ///< worst while walking, before finish()
  double corrected_rad = 0.0;    ///< worst while walking, after it
  double kept = 0.0;             ///< magnetic headings kept for the fit
};

// A level sensor at 100 Hz: still for 20 s with a 0.5 deg/s gyro bias (learnt to within
// 1e-4 of it), then walking (|a| swings) and turning for 115 s with a gyro bias of
// `walking_bias_dps`. The first 10 s of walking the field is turned by `turned_deg` (its norm
// and dip unchanged). From 60 s to 80 s the walker stands (|a| steady), turning at
// `stand_turn_dps`: slowly enough to pass for still.
WalkErrors level_walk(const SmoothedParams& params, double walking_bias_dps, double turned_deg,
                      double stand_turn_dps = 0.0) {
  const double dt = 0.01, walk_start = 20.0;
  SmoothedHeading smoothed(params, FusedParams{}, FieldCalibration{},
                           FieldReference{kField.norm(), 60.0 * kDeg}, 0.0, kT0 + walk_start);
  double psi = 0.4;
  std::vector<std::array<double, 3>> walked;  // t, provisional, truth
  for (int i = 0; i <= 13500; ++i) {
    const double since = i * dt;
    const bool walking = since >= walk_start;
    const bool standing = since >= 60.0 && since < 80.0;
    const double rate = standing  ? stand_turn_dps * kDeg
                        : walking ? 0.3 * std::sin(0.2 * since)
                                  : 0.0;
    const double turn = since >= 20.0 && since < 30.0 ? turned_deg * kDeg : 0.0;
    const Eigen::AngleAxisd body_to_world(psi, Eigen::Vector3d::UnitZ());
    BodySample s;
    s.t_s = kT0 + since;
    s.has_acc = s.has_gyr = s.has_mag = true;
    const double swing = walking && !standing ? 1.5 * std::sin(2.0 * M_PI * 2.0 * since) : 0.0;
    s.acc_mps2 = {0.0, 0.0, 9.81 + swing};
    s.gyr_radps = {0.0, 0.0, rate + (walking ? walking_bias_dps : 0.5) * kDeg};
    s.mag_uT =
        body_to_world.inverse() * (Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * kField);
    smoothed.update(s);
    if (walking && smoothed.heading_rad()) walked.push_back({s.t_s, *smoothed.heading_rad(), psi});
    psi = core::wrap_pi(psi + rate * dt);
  }
  smoothed.finish(kT0 + walk_start);
  WalkErrors e;
  for (const auto& [t, p, truth] : walked) {
    e.provisional_rad = std::max(e.provisional_rad, std::abs(core::wrap_pi(p - truth)));
    e.corrected_rad =
        std::max(e.corrected_rad, std::abs(core::wrap_pi(p + smoothed.correction_rad(t) - truth)));
  }
  e.kept = smoothed.diagnostics()[0].second;
  return e;
}

TEST(FieldOffsets, FitsTheWalksFieldOrBeforeItTheStandingSpots) {
  FieldOffsets f(FusedHeading(FusedParams{}, FieldCalibration{}, FieldReference{40.0, 1.0}, 0.0),
                 HUGE_VAL);
  f.offsets = line_samples(0.0, 0.0, 9.95);  // kT0 .. kT0 + 9.9, 10 a second
  const OffsetSample* all = f.offsets.data();
  EXPECT_EQ(f.first_fitted(kT0 + 2.95), all + 30);  // walking: the walk's field only
  EXPECT_EQ(f.first_fitted(kT0 + 2.95, kT0 + 4.95), all + 30);
  // Not yet walking: the standing spot's, from the calibration's end; all of them without one,
  // or when none comes after it.
  EXPECT_EQ(f.first_fitted(kT0 + 20.0, kT0 + 4.95), all + 50);
  EXPECT_EQ(f.first_fitted(kT0 + 20.0), all);
  EXPECT_EQ(f.first_fitted(kT0 + 20.0, kT0 + 15.0), all);
}

TEST(SmoothedHeading, FitsTheGyroDriftLeftAfterStanding) {
  // Walking, the bias is 0.65 deg/s, not the 0.5 learnt: the gyro heading drifts by 17 deg
  // over the 115 s. The line takes all of it: the gyro is otherwise exact here, and so is
  // the field.
  const auto e = level_walk(SmoothedParams{}, 0.65, 0.0);
  EXPECT_GT(e.provisional_rad, 10.0 * kDeg);
  EXPECT_LT(e.corrected_rad, 0.3 * kDeg);
  EXPECT_EQ(e.kept, 1351.0);  // 10 Hz of the 100 Hz magnetometer
  SmoothedParams no_drift;
  no_drift.drift = false;  // an offset alone leaves half the drift at both ends
  EXPECT_GT(level_walk(no_drift, 0.65, 0.0).corrected_rad, 5.0 * kDeg);
}

TEST(SmoothedHeading, AStandWhileWalkingTeachesTheGyroNoNewBias) {
  // 20 s standing mid-walk, turning at 0.8 deg/s (16 deg): still by fused's criteria. Held
  // (the default), the bias learnt before walking stays and the gyro is integrated through
  // the stand: exact here, as the gyro otherwise is.
  EXPECT_LT(level_walk(SmoothedParams{}, 0.5, 0.0, 0.8).corrected_rad, 0.3 * kDeg);
  // Learnt again, the turn is taken for bias (1.3 deg/s) and the stand's zero-rate update
  // loses it: 16 deg at once, then 0.8 deg/s the other way for the 55 s left, which the
  // line, one slope, cannot follow.
  SmoothedParams relearn;
  relearn.learn_bias_while_walking = true;
  EXPECT_GT(level_walk(relearn, 0.5, 0.0, 0.8).corrected_rad, 10.0 * kDeg);
}

TEST(SmoothedHeading, ADisturbedStartMovesTheOffsetByHubersBoundOnly) {
  // The field is 40 deg off for the first 10 s of the 115 s walk (8.7 %), and the gyro keeps
  // its learnt bias. The offset fitted moves by at most 0.087 / 0.913 x huber_deg = 0.95 deg,
  // where the magnetometer alone is 40 deg off there.
  SmoothedParams p;
  p.drift = false;
  const auto e = level_walk(p, 0.5, 40.0);
  // Plus one sample of turn at the highest rate (0.3 rad/s x 10 ms = 0.17 deg): the walk
  // here takes its heading before the sample's turn, the gyro after.
  EXPECT_LT(e.corrected_rad, (0.95 + 0.17 + 0.05) * kDeg);
  // With the drift free too, the stretch at the walk's end tilts the line (4.5 deg there on
  // this walk): the price of fitting the drift, which the IPIN walks need.
  EXPECT_LT(level_walk(SmoothedParams{}, 0.5, 40.0).corrected_rad, 5.0 * kDeg);
}

TEST(SmoothedParams, LoadsAndRejects) {
  const auto p = SmoothedParams::load(config::Ini::parse(
      "[smoothed]\nhuber_deg = 5\ndrift = false\nlearn_bias_while_walking = true\n", "t.ini", "."));
  EXPECT_EQ(p.huber_deg, 5.0);
  EXPECT_FALSE(p.drift);
  EXPECT_TRUE(p.learn_bias_while_walking);
  EXPECT_THROW(SmoothedParams::load(config::Ini::parse("[smoothed]\nhuber = 5\n", "t.ini", ".")),
               config::ConfigError);
  EXPECT_THROW(
      SmoothedParams::load(config::Ini::parse("[smoothed]\nhuber_deg = 0\n", "t.ini", ".")),
      config::ConfigError);
}

}  // namespace
}  // namespace spinpdr::pdr
