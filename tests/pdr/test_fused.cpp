// The fused heading on exact synthetic physics written here: a sensor turning at known rates
// in a known field, a magnetic anomaly, a still sensor with a 5 deg/s gyro bias. Also the
// walk start and the configuration of both.
#include "spinpdr/pdr/fused.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <deque>
#include <random>

#include "spinpdr/config/ini.h"
#include "spinpdr/core/angles.h"
#include "spinpdr/pdr/walk_start.h"

namespace spinpdr::pdr {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kG = 9.81;
constexpr double kDt = 0.01;  // 100 Hz

// ENU field of 20 uT horizontal, 60 deg dip, no declination: norm 40 uT.
const Eigen::Vector3d kField(0.0, 20.0, -20.0 * std::tan(60.0 * kDeg));
const FieldReference kReference{kField.norm(), 60.0 * kDeg};

Eigen::Matrix3d world_from_body(double psi, double pitch, double roll) {
  return (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// A sensor at a fixed tilt turning about the vertical at rate(t): readings of a rigid body,
// gyro in the body frame (the vertical rate seen from the tilted axes) plus a bias.
struct Turning {
  double pitch = 0.3, roll = -0.2;
  Eigen::Vector3d bias_radps = Eigen::Vector3d::Zero();
  double psi = 0.5;
  BodySample sample(double t, double rate, const Eigen::Vector3d& field) const {
    const Eigen::Matrix3d r = world_from_body(psi, pitch, roll);
    BodySample s;
    s.t_s = t;
    s.has_acc = s.has_gyr = s.has_mag = true;
    s.acc_mps2 = r.transpose() * Eigen::Vector3d(0, 0, kG);
    s.gyr_radps = r.transpose() * Eigen::Vector3d(0, 0, rate) + bias_radps;
    s.mag_uT = r.transpose() * field;
    return s;
  }
};

TEST(FieldGate, RejectsANormOrDipOffItsCalibration) {
  const FusedParams p;  // 10 % and 10 deg
  EXPECT_TRUE(field_undisturbed(40.0, 60.0 * kDeg, kReference, p));
  EXPECT_TRUE(field_undisturbed(43.0, 52.0 * kDeg, kReference, p));
  EXPECT_FALSE(field_undisturbed(46.0, 60.0 * kDeg, kReference, p));  // +15 %
  EXPECT_FALSE(field_undisturbed(40.0, 45.0 * kDeg, kReference, p));  // -15 deg
  EXPECT_FALSE(field_undisturbed(40.0, 60.0 * kDeg, FieldReference{}, p));
}

TEST(HeadingFilter, PredictsCorrectsAndGates) {
  HeadingFilterState s{3.0, 0.01};
  predict_heading(s, 0.5, 1.0, 0.02);
  EXPECT_NEAR(s.psi_rad, core::wrap_pi(3.5), 1e-12);  // wraps
  EXPECT_NEAR(s.variance_rad2, 0.03, 1e-12);
  // Equal variances: halfway, across the wrap.
  HeadingFilterState c{M_PI - 0.1, 0.01};
  ASSERT_TRUE(correct_heading(c, -M_PI + 0.1, 0.01, 3.0));
  EXPECT_NEAR(std::abs(c.psi_rad), M_PI, 1e-12);
  EXPECT_NEAR(c.variance_rad2, 0.005, 1e-12);
  // 1 rad off with sigma sqrt(0.02) = 0.14 rad: outside 3 sigma, untouched.
  HeadingFilterState g{0.0, 0.01};
  EXPECT_FALSE(correct_heading(g, 1.0, 0.01, 3.0));
  EXPECT_EQ(g.psi_rad, 0.0);
  EXPECT_TRUE(correct_heading(g, 1.0, 0.01, 0.0));  // no gate
}

TEST(FusedHeading, GateRejectsAnAnomalyAndTheGyroCarriesTheHeading) {
  FusedParams p;
  FusedHeading fused(p, FieldCalibration{}, kReference, 0.0);
  TiltCompensatedHeading magnetic(Spincal3dParams{}, FieldCalibration{}, 0.0);
  Turning body;
  // 0-10 s still-free settling at a slow turn, 10-40 s turning at 0.3 rad/s, with a steel
  // anomaly from 20 to 30 s: an extra 25 uT field pointing east and down, which turns the
  // horizontal field by 51 deg and raises the norm by 23 %.
  const Eigen::Vector3d anomaly(25.0, 0.0, -10.0);
  int inside = 0, rejected_inside = 0;
  double worst_inside = 0.0, worst_magnetic = 0.0;
  for (int i = 0; i <= 4000; ++i) {
    const double t = i * kDt;
    const double rate = t < 10.0 ? 0.5 : 0.3;
    const bool in_anomaly = t >= 20.0 && t < 30.0;
    const auto s = body.sample(t, rate, in_anomaly ? Eigen::Vector3d(kField + anomaly) : kField);
    fused.update(s);
    magnetic.update(s);
    if (in_anomaly) {
      ++inside;
      rejected_inside += !fused.last_field_undisturbed();
      worst_inside =
          std::max(worst_inside, std::abs(core::wrap_pi(*fused.heading_rad() - body.psi)));
      worst_magnetic =
          std::max(worst_magnetic, std::abs(core::wrap_pi(*magnetic.heading_rad() - body.psi)));
    }
    body.psi = core::wrap_pi(body.psi + rate * kDt);  // the rate holds until the next sample
  }
  EXPECT_EQ(rejected_inside, inside);  // every anomalous sample gated off
  // ... and the diagnostics count them: the anomaly holds 1000 of the 4001 samples.
  const auto d = fused.diagnostics();
  ASSERT_EQ(d.size(), 6u);
  EXPECT_EQ(d[0].first, "mag_samples");
  EXPECT_EQ(d[0].second, 4001.0);
  EXPECT_EQ(d[1].first, "mag_undisturbed_pct");
  EXPECT_NEAR(d[1].second, 100.0 * 3001.0 / 4001.0, 1e-9);
  EXPECT_EQ(d[2].first, "mag_turn_ok_pct");
  EXPECT_EQ(d[3].first, "mag_used_pct");
  EXPECT_LE(d[3].second, d[1].second);     // used <= undisturbed
  EXPECT_GT(worst_magnetic, 30.0 * kDeg);  // the magnetometer alone follows the anomaly
  // The gyro is exact here (rectangle rule on a constant rate): only the filter's small
  // corrections before the anomaly remain.
  EXPECT_LT(worst_inside, 0.5 * kDeg);
  EXPECT_LT(std::abs(core::wrap_pi(*fused.heading_rad() - body.psi)), 0.5 * kDeg);
}

TEST(FusedHeading, DipOnlyAnomalyIsRejectedToo) {
  FusedHeading fused(FusedParams{}, FieldCalibration{}, kReference, 0.0);
  Turning body;
  // The same norm, the field turned 20 deg about the east axis: dip 80 or 40 deg.
  const Eigen::Vector3d tilted = Eigen::AngleAxisd(20.0 * kDeg, Eigen::Vector3d::UnitX()) * kField;
  ASSERT_NEAR(tilted.norm(), kField.norm(), 1e-9);
  fused.update(body.sample(0.0, 0.0, kField));
  EXPECT_TRUE(fused.last_field_undisturbed());
  fused.update(body.sample(kDt, 0.0, tilted));
  EXPECT_FALSE(fused.last_field_undisturbed());
}

// `last` + 1 samples of `body` standing still from t = 0, with 0.2 deg/s gyro and 0.02 m/s^2
// accelerometer white noise from `seed`.
void stand_still(FusedHeading& fused, const Turning& body, int last, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gyro_noise(0.0, 0.2 * kDeg), acc_noise(0.0, 0.02);
  for (int i = 0; i <= last; ++i) {
    auto s = body.sample(i * kDt, 0.0, kField);
    for (int k = 0; k < 3; ++k) {
      s.gyr_radps[k] += gyro_noise(rng);
      s.acc_mps2[k] += acc_noise(rng);
    }
    fused.update(s);
  }
}

TEST(FusedHeading, BiasConvergesOnAStillSensorWithA5DegPerSecondBias) {
  FusedParams p;
  FusedHeading fused(p, FieldCalibration{}, kReference, 0.0);
  Turning body;
  body.bias_radps = Eigen::Vector3d(1.0, -2.0, 5.0) * kDeg;  // |b| 5.5 deg/s, 5 about z
  stand_still(fused, body, 3000, 7);                         // 30 s
  // Averaging 0.2 deg/s white noise over tau = 2 s at 100 Hz leaves about
  // 0.2 / sqrt(2 * 2 * 100) = 0.01 deg/s; the window start (1 s) costs nothing after 29 s.
  EXPECT_LT((fused.gyro_bias_radps() - body.bias_radps).norm(), 0.05 * kDeg);
  EXPECT_LT(std::abs(core::wrap_pi(*fused.heading_rad() - body.psi)), 0.5 * kDeg);
  // Then the magnetometer goes away and the sensor turns at 0.5 rad/s for 20 s: with the
  // bias left in, the heading would be 100 deg off (5 deg/s x 20 s); with it removed, exact.
  for (int i = 1; i <= 2000; ++i) {
    body.psi = core::wrap_pi(body.psi + 0.5 * kDt);
    auto s = body.sample(30.0 + i * kDt, 0.5, kField);
    s.has_mag = false;
    fused.update(s);
  }
  EXPECT_LT(std::abs(core::wrap_pi(*fused.heading_rad() - body.psi)), 1.0 * kDeg);
}

// A phone stands only a few seconds before a walk. After 4 s still (3 s of them judged still:
// the first window takes 1 s), the bias learnt is the mean of those samples: 0.2 deg/s white
// noise over 300 samples leaves 0.2 / sqrt(300) = 0.012 deg/s on an axis. A low-pass with
// tau 2 s started from zero would still hold exp(-3 / 2) = 22 % of the 5.5 deg/s, 1.2 deg/s.
TEST(FusedHeading, AShortStandLearnsTheWholeBias) {
  FusedParams p;
  FusedHeading fused(p, FieldCalibration{}, kReference, 0.0);
  Turning body;
  body.bias_radps = Eigen::Vector3d(1.0, -2.0, 5.0) * kDeg;
  stand_still(fused, body, 400, 11);
  // 0.1 deg/s: four times the noise's 0.021 deg/s over three axes, a tenth of the old error.
  EXPECT_LT((fused.gyro_bias_radps() - body.bias_radps).norm(), 0.1 * kDeg);
}

// A turn in place that starts smoothly from rest, as people and the simulator's spin do
// (smootherstep ramp to 200 deg/s in 1 s, the rate 2000 t^3 deg/s at first), then slows down
// to rest the same way. Its first 0.17 s stay within the detector's 9 deg/s (3 allowed
// deviations) of the window's mean, so the window ending there is still: a bias learnt from
// the newest sample would take in about 0.4 deg of turn over tau 2 s, 0.2 deg/s, on the
// axis of the turn. Learnt from the window's middle it is the gyro bias to the noise.
TEST(FusedHeading, ATurnStartingAndEndingSmoothlyLeavesNoBias) {
  FusedParams p;
  FusedHeading fused(p, FieldCalibration{}, kReference, 0.0);
  Turning body;
  body.bias_radps = Eigen::Vector3d(0.3, -0.2, 0.5) * kDeg;
  std::mt19937 rng(3);
  std::normal_distribution<double> gyro_noise(0.0, 0.2 * kDeg), acc_noise(0.0, 0.02);
  const double sustained = 200.0 * kDeg;
  const auto smootherstep = [](double u) {
    u = std::clamp(u, 0.0, 1.0);
    return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
  };
  // Still 10 s, up 1 s, 2 s at the rate, down 1 s, still 5 s, then up again.
  const auto rate_at = [&](double t) {
    if (t < 15.0) return sustained * smootherstep(t - 10.0) * (1.0 - smootherstep(t - 13.0));
    return sustained * smootherstep(t - 19.0);
  };
  double worst_radps = 0.0;
  for (int i = 0; i <= 2000; ++i) {
    const double t = i * kDt, rate = rate_at(t);
    body.psi = core::wrap_pi(body.psi + rate * kDt);
    auto s = body.sample(t, rate, kField);
    for (int k = 0; k < 3; ++k) {
      s.gyr_radps[k] += gyro_noise(rng);
      s.acc_mps2[k] += acc_noise(rng);
    }
    fused.update(s);
    if (t >= 10.0)
      worst_radps = std::max(worst_radps, (fused.gyro_bias_radps() - body.bias_radps).norm());
  }
  // From t = 10 s on, after 9 s of averaging from zero over tau 2 s (e^-4.5 of the 0.6 deg/s
  // left, 0.007 deg/s) with 0.2 deg/s noise averaged to about 0.01 deg/s
  // (0.2 / sqrt(2 tau 100 Hz)) on each axis: 0.05 deg/s is 3 deviations of the norm and a
  // quarter of what either start of the turn would add.
  EXPECT_LT(worst_radps, 0.05 * kDeg);
}

// The reading half a window back, whatever the sample times: here the gyro's x reads the
// time, so the answer is the first sample at or after t - window/2.
TEST(StillnessDetector, CentreIsHalfAWindowBack) {
  StillnessDetector d(1.0, 0.15, 3.0 * kDeg, 10.0 * kDeg);
  for (int i = 0; i <= 300; ++i) {
    const double t = i * 0.013;  // not a divisor of the half window
    d.update(t, {0, 0, kG}, {t, 0, 0});
    if (t < 0.5) continue;
    const double expected = std::ceil((t - 0.5) / 0.013 - 1e-9) * 0.013;
    ASSERT_NEAR(d.centre_gyr_radps().x(), expected, 1e-9) << i;
  }
}

TEST(FusedHeading, ASteadyTurnIsNotStillness) {
  StillnessDetector d(1.0, 0.15, 3.0 * kDeg, 10.0 * kDeg);
  bool still = false;
  for (int i = 0; i <= 200; ++i)
    still = d.update(i * kDt, {0, 0, kG}, {0, 0, 20.0 * kDeg});  // no spread at all
  EXPECT_FALSE(still);
  d.reset();
  for (int i = 0; i <= 200; ++i) still = d.update(i * kDt, {0, 0, kG}, {0, 0, 5.0 * kDeg});
  EXPECT_TRUE(still);
}

TEST(SlidingExtremes, MatchesAScanOfTheWindow) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::uniform_int_distribution<int> window(1, 40);
  SlidingExtremes e;
  std::vector<double> all;
  std::uint64_t first = 0;
  for (int i = 0; i < 5000; ++i) {
    // Repeated values too: ties must keep the window's extremes.
    const double v = i % 7 == 0 && !all.empty() ? all.back() : value(rng);
    all.push_back(v);
    e.push(v);
    const auto keep = static_cast<std::size_t>(window(rng));
    if (all.size() > keep) first = std::max<std::uint64_t>(first, all.size() - keep);
    e.drop_before(first);
    const auto begin = all.begin() + static_cast<std::ptrdiff_t>(first);
    ASSERT_EQ(e.max(), *std::max_element(begin, all.end())) << i;
    ASSERT_EQ(e.min(), *std::min_element(begin, all.end())) << i;
  }
  // keep_last(n): the window of the newest n values.
  for (const double v : {0.9, -0.25, 0.125, 0.75}) {  // 0.9 must go
    all.push_back(v);
    e.push(v);
  }
  e.keep_last(3);
  EXPECT_EQ(e.max(), *std::max_element(all.end() - 3, all.end()));
  EXPECT_EQ(e.min(), *std::min_element(all.end() - 3, all.end()));
}

// The detector's range pre-check may only skip windows the exact test rejects: its answers
// must be those of the two passes alone (written out here), sample for sample, on a signal
// that hovers around every threshold.
TEST(StillnessDetector, RangeCheckChangesNoAnswer) {
  const double acc_std = 0.15, gyr_std = 3.0 * kDeg, max_rate = 10.0 * kDeg, window = 1.0;
  StillnessDetector d(window, acc_std, gyr_std, max_rate);
  std::deque<std::pair<double, Eigen::Matrix<double, 4, 1>>> w;  // t, (|a|, gyro)
  auto exact = [&](double t) {
    if (w.size() < 3 || t - w.front().first < 0.9 * window) return false;
    Eigen::Matrix<double, 4, 1> mean = Eigen::Matrix<double, 4, 1>::Zero();
    for (const auto& s : w) mean += s.second;
    mean /= static_cast<double>(w.size());
    Eigen::Matrix<double, 4, 1> var = Eigen::Matrix<double, 4, 1>::Zero(), dev = var;
    for (const auto& s : w) {
      var += (s.second - mean).cwiseAbs2();
      dev = dev.cwiseMax((s.second - mean).cwiseAbs());
    }
    var /= static_cast<double>(w.size());
    return var[0] <= acc_std * acc_std && var.tail<3>().maxCoeff() <= gyr_std * gyr_std &&
           dev[0] <= 3.0 * acc_std && dev.tail<3>().maxCoeff() <= 3.0 * gyr_std &&
           mean.tail<3>().norm() <= max_rate;
  };
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  int still = 0, moving = 0;
  for (int i = 0; i < 20000; ++i) {
    const double t = i * kDt;
    // The noise level drifts slowly across the thresholds; now and then a single outlier.
    const double level = 0.6 + 0.5 * std::sin(t / 7.0);
    const double outlier = i % 173 == 0 ? 4.0 : 1.0;
    const Eigen::Vector3d acc(0.0, 0.0, kG + level * outlier * acc_std * noise(rng));
    const Eigen::Vector3d gyr =
        Eigen::Vector3d(noise(rng), noise(rng), noise(rng)) * level * gyr_std;
    w.push_back({t, Eigen::Matrix<double, 4, 1>(acc.norm(), gyr.x(), gyr.y(), gyr.z())});
    while (w.front().first < t - window) w.pop_front();
    const bool expected = exact(t);
    ASSERT_EQ(d.update(t, acc, gyr), expected) << "sample " << i;
    (expected ? still : moving) += 1;
  }
  // Both answers occur often, so that the comparison means something.
  EXPECT_GT(still, 1000);
  EXPECT_GT(moving, 1000);
}

TEST(FusedHeading, ReacquiresAfterTheGyroWentWrong) {
  FusedParams p;
  FusedHeading fused(p, FieldCalibration{}, kReference, 0.0);
  Turning body;
  for (int i = 0; i <= 500; ++i) fused.update(body.sample(i * kDt, 0.0, kField));
  // A gyro spike the sensor never made: 90 deg in 0.1 s (the tumble the filter cannot follow
  // when gravity is wrong), then the magnetometer disagrees by 90 deg.
  for (int i = 1; i <= 10; ++i) {
    auto s = body.sample(5.0 + i * kDt, 0.0, kField);
    s.gyr_radps += s.acc_mps2.normalized() * (M_PI / 2 / 0.1);
    s.has_mag = false;
    fused.update(s);
  }
  EXPECT_GT(std::abs(core::wrap_pi(*fused.heading_rad() - body.psi)), 80.0 * kDeg);
  for (int i = 1; i <= 700; ++i) fused.update(body.sample(5.1 + i * kDt, 0.0, kField));
  EXPECT_LT(std::abs(core::wrap_pi(*fused.heading_rad() - body.psi)), 1.0 * kDeg);
}

TEST(FusedParams, LoadsAndRejects) {
  auto load = [](const std::string& body) {
    return FusedParams::load(config::Ini::parse(body, "t.ini", "."));
  };
  const auto d = load("");
  EXPECT_EQ(d.mag_noise_deg, 20.0);
  EXPECT_EQ(d.turn_window_s, 2.0);
  EXPECT_EQ(d.max_turn_mismatch_deg, 6.0);
  EXPECT_EQ(d.turn_smoothing_s, 0.25);
  EXPECT_EQ(d.turn_holdoff_s, 1.0);
  const auto p = load(
      "[fused]\nmax_norm_deviation_pct = 15\nmax_dip_deviation_deg = 8\nbias_tau_s = 4\n"
      "turn_window_s = 0\nmax_turn_mismatch_deg = 9\nturn_smoothing_s = 0.5\n"
      "turn_holdoff_s = 2\n");
  EXPECT_EQ(p.max_norm_deviation_pct, 15.0);
  EXPECT_EQ(p.max_dip_deviation_deg, 8.0);
  EXPECT_EQ(p.bias_tau_s, 4.0);
  EXPECT_EQ(p.turn_window_s, 0.0);
  EXPECT_EQ(p.max_turn_mismatch_deg, 9.0);
  EXPECT_EQ(p.turn_smoothing_s, 0.5);
  EXPECT_EQ(p.turn_holdoff_s, 2.0);
  for (const char* bad : {"mag_noise_deg = 0", "max_norm_deviation = 15", "bias_tau_s = abc",
                          "turn_window_s = -1", "max_turn_mismatch_deg = 200", "turn_holdof_s = 1"})
    EXPECT_THROW(load(std::string("[fused]\n") + bad + "\n"), config::ConfigError) << bad;
}

TEST(WalkStart, FirstLongBoutOfSteps) {
  WalkStartParams p;  // 20 steps, 2 s gaps, 0.5 s lead
  std::vector<double> t;
  for (int i = 0; i < 12; ++i) t.push_back(5.0 + 0.6 * i);   // a short shuffle
  for (int i = 0; i < 30; ++i) t.push_back(40.0 + 0.6 * i);  // the walk
  EXPECT_NEAR(*walking_bout_start_s(t, 0.0, p), 39.5, 1e-12);
  // A missed step (a 1.2 s gap) does not break a bout; a 3 s pause does.
  t.erase(t.begin() + 20);
  EXPECT_NEAR(*walking_bout_start_s(t, 0.0, p), 39.5, 1e-12);
  EXPECT_NEAR(*walking_bout_start_s(t, 39.8, p), 39.8, 1e-12);  // never before after_s
  p.min_steps = 40;
  EXPECT_FALSE(walking_bout_start_s(t, 0.0, p));
  EXPECT_THROW(
      WalkStartParams::load(config::Ini::parse("[walk_start]\nmin_steps = 0\n", "t.ini", ".")),
      config::ConfigError);
}

}  // namespace
}  // namespace spinpdr::pdr
