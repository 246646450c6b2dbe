// The causal heading: straightness looking back only, and LiveHeading on a level sensor walked
// here round a square building twice, whose gyro keeps a bias it did not learn standing.
#include "spinpdr/pdr/live.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "spinpdr/config/ini.h"
#include "spinpdr/core/angles.h"

namespace spinpdr::pdr {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kT0 = 1.7e9;

std::deque<StepHeading> steps_heading(const std::vector<double>& psi_deg) {
  std::deque<StepHeading> d;
  for (std::size_t i = 0; i < psi_deg.size(); ++i)
    d.push_back({kT0 + 0.5 * static_cast<double>(i), psi_deg[i] * kDeg, 0.7});
  return d;
}

TEST(StraightSoFar, NeedsStraightStepsBehindTheNewestWithinTheSpread) {
  GridParams p;  // two steps behind, 10 deg
  EXPECT_FALSE(straight_so_far(steps_heading({}), p));
  EXPECT_FALSE(straight_so_far(steps_heading({30, 31}), p));  // only one behind
  EXPECT_TRUE(straight_so_far(steps_heading({30, 31, 29}), p));
  EXPECT_FALSE(straight_so_far(steps_heading({45, 31, 29}), p));     // 16 deg off
  EXPECT_TRUE(straight_so_far(steps_heading({90, 31, 38, 29}), p));  // only the last three count
  // Across +-180 deg the steps are 4 deg apart, not 356.
  EXPECT_TRUE(straight_so_far(steps_heading({178, -178, 179}), p));
  p.straight_steps = 3;
  EXPECT_FALSE(straight_so_far(steps_heading({90, 31, 38, 29}), p));
}

// ENU field of 20 uT horizontal, 60 deg dip: norm 40 uT.
const Eigen::Vector3d kField(0.0, 20.0, -20.0 * std::tan(60.0 * kDeg));

struct LoopWalk {
  std::vector<double> t_s, truth_rad, heading_rad;
  std::vector<bool> settled;  ///< walking straight, 2 s past a turn, in the second round
};

// A level sensor at 100 Hz: still for 20 s (gyro bias 0.5 deg/s, learnt), then eight corridors
// on a grid at 20 deg: 20 s straight, 2 s turning 90 deg, twice to the left, twice to the
// right, and again, with a step every 0.5 s. The gyro reads turns 5 % large (a phone's scale
// error): its heading is 0, 4.5, 9 and 4.5 deg off along the four corridors of each round,
// an error no line in time can fit. The field along each corridor is turned by that
// corridor's `side_error_deg` (the building's iron).
LoopWalk loop_walk(const LiveParams& params, const std::vector<double>& side_error_deg) {
  const double dt = 0.01, walk_start = 20.0, side_s = 22.0;
  LiveHeading live(params, SmoothedParams{}, FusedParams{}, FieldCalibration{},
                   FieldReference{kField.norm(), 60.0 * kDeg}, 0.0, kT0 + walk_start, kT0,
                   GridParams{});
  LoopWalk w;
  double psi = 20.0 * kDeg, next_step = walk_start + 0.5;
  for (int i = 0; i <= static_cast<int>((walk_start + 8 * side_s) / dt); ++i) {
    const double since = i * dt;
    const bool walking = since >= walk_start;
    const double into = since - walk_start;
    const int side = walking ? static_cast<int>(into / side_s) : 0;
    const double in_side = walking ? into - side * side_s : 0.0;
    const bool turning = walking && in_side >= side_s - 2.0;
    const double rate = turning ? (side % 4 < 2 ? 45.0 : -45.0) * kDeg : 0.0;
    const double error = walking ? side_error_deg[side % side_error_deg.size()] * kDeg : 0.0;
    BodySample s;
    s.t_s = kT0 + since;
    s.has_acc = s.has_gyr = s.has_mag = true;
    s.acc_mps2 = {0.0, 0.0, 9.81 + (walking ? 1.5 * std::sin(2.0 * M_PI * 2.0 * since) : 0.0)};
    s.gyr_radps = {0.0, 0.0, 1.05 * rate + 0.5 * kDeg};
    s.mag_uT = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).inverse() *
               (Eigen::AngleAxisd(error, Eigen::Vector3d::UnitZ()) * kField);
    live.update(s);
    if (const auto h = live.heading_rad(); h && walking) {
      w.t_s.push_back(s.t_s);
      w.truth_rad.push_back(psi);
      w.heading_rad.push_back(*h);
      w.settled.push_back(side >= 4 && !turning && in_side > 2.0);
    }
    if (walking && since >= next_step) {
      live.on_step(s.t_s, 0.7);
      next_step += 0.5;
    }
    psi = core::wrap_pi(psi + rate * dt);
  }
  return w;
}

double worst_settled_error_rad(const LoopWalk& w) {
  double worst = 0.0;
  for (std::size_t i = 0; i < w.t_s.size(); ++i)
    if (w.settled[i])
      worst = std::max(worst, std::abs(core::wrap_pi(w.heading_rad[i] - w.truth_rad[i])));
  return worst;
}

const std::vector<double> kSideErrors = {8.0, -7.0, 9.0, -10.0};  // their mean: 0

TEST(LiveHeading, SnapsStraightCorridorsOntoTheGridItLearnt) {
  // The line takes the mean of the gyro's errors and the fields' (4.5 deg; the fields' mean
  // is 0), so the corridors are left -4.5 to +4.5 deg off, more where their field pulls. The grid,
  // voted from corridors whose errors cancel, is about right, and the snap turns each straight
  // corridor onto it.
  const double plain = worst_settled_error_rad(loop_walk(LiveParams{}, kSideErrors));
  LiveParams snap;
  snap.snap = true;
  const double snapped = worst_settled_error_rad(loop_walk(snap, kSideErrors));
  // Measured: 8.4 and 2.0 deg. The grid's votes cancel only roughly: from 120 s on the line's
  // drift, fitted to the gyro's staircase, tilts the corridors' errors.
  EXPECT_GT(plain, 6.0 * kDeg);
  EXPECT_LT(snapped, 2.5 * kDeg);
}

TEST(LiveHeading, WhatItGaveIsFinal) {
  // Two walks alike up to the middle of the fifth side, the second one's field turned by 90 deg
  // from there on: up to that time both gave the same headings, sample for sample.
  LiveParams snap;  // with its grid too, which the second half moves
  snap.snap = true;
  const auto a = loop_walk(snap, kSideErrors);
  const auto b = loop_walk(snap, {8.0, -7.0, 9.0, -10.0, 98.0, 83.0, 99.0, 80.0});
  ASSERT_EQ(a.t_s.size(), b.t_s.size());
  const double split_s = kT0 + 20.0 + 4 * 22.0;
  std::size_t same = 0, differ = 0;
  for (std::size_t i = 0; i < a.t_s.size(); ++i) {
    if (a.t_s[i] < split_s) {
      EXPECT_EQ(a.heading_rad[i], b.heading_rad[i]) << a.t_s[i] - kT0;
      ++same;
    } else {
      differ += a.heading_rad[i] != b.heading_rad[i];
    }
  }
  EXPECT_GT(same, 8000u);
  EXPECT_GT(differ, 0u);  // the continuation was seen
}

// A level sensor standing at 20 deg for 30 s before walking. During the first 10 s, the
// calibration motion, its field reads 60-120 deg off (a tumble defeats the tilt compensation,
// and its errors do not cancel); after it, right. The heading's error 2 s after the motion,
// with the motion ending at calibration_end_s [deg].
double error_after_calibration_deg(double calibration_end_s) {
  LiveHeading live(LiveParams{}, SmoothedParams{}, FusedParams{}, FieldCalibration{},
                   FieldReference{kField.norm(), 60.0 * kDeg}, 0.0, kT0 + 30.0, calibration_end_s);
  const double psi = 20.0 * kDeg;
  for (int i = 0; i <= 1200; ++i) {
    const double since = i * 0.01;
    const double error = since < 10.0 ? (90.0 + 30.0 * std::sin(since)) * kDeg : 0.0;
    BodySample s;
    s.t_s = kT0 + since;
    s.has_acc = s.has_gyr = s.has_mag = true;
    s.acc_mps2 = {0.0, 0.0, 9.81};
    s.gyr_radps = Eigen::Vector3d::Zero();
    s.mag_uT = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).inverse() *
               (Eigen::AngleAxisd(error, Eigen::Vector3d::UnitZ()) * kField);
    live.update(s);
  }
  const auto h = live.heading_rad();
  return h ? std::abs(core::wrap_pi(*h - psi)) / kDeg : 180.0;
}

TEST(LiveHeading, BeforeWalkingItTakesTheFieldAfterTheCalibrationMotion) {
  EXPECT_LT(error_after_calibration_deg(kT0 + 10.0), 1.0);
  // Told that the calibration ended at the first sample, its line takes the motion's fields
  // too (100 of them against 20, at the fit's 10 a second) and is far off. Measured: 0 and 91.
  EXPECT_GT(error_after_calibration_deg(kT0), 30.0);
}

TEST(LiveParams, LoadsAndRejects) {
  const auto p = LiveParams::load(
      config::Ini::parse("[live]\nsnap = true\nrefit_s = 2\ndrift_after_s = 30\n", "t.ini", "."));
  EXPECT_TRUE(p.snap);
  EXPECT_EQ(p.refit_s, 2.0);
  EXPECT_EQ(p.drift_after_s, 30.0);
  EXPECT_THROW(LiveParams::load(config::Ini::parse("[live]\nrefit = 2\n", "t.ini", ".")),
               config::ConfigError);
  EXPECT_THROW(LiveParams::load(config::Ini::parse("[live]\nrefit_s = 0\n", "t.ini", ".")),
               config::ConfigError);
}

}  // namespace
}  // namespace spinpdr::pdr
