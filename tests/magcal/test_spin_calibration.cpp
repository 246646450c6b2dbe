#include "spinpdr/magcal/spin_calibration.h"

#include <gtest/gtest.h>

#include "synthetic.h"

namespace spinpdr::magcal {
namespace {

using test::deg;

// Horizontal field of 25 uT pointing 20 deg from the body's first axis at heading 0, seen
// through a symmetric soft iron and a hard iron of tens of uT, with 0.5% noise per component.
constexpr double kField_uT = 25.0;
constexpr double kNoise_uT = 0.005 * kField_uT;
const Eigen::Matrix2d kSoftIron = (Eigen::Matrix2d() << 1.1, -0.08, -0.08, 0.92).finished();
const Eigen::Vector2d kHardIron(-18.0, 31.0);

struct Recording {
  test::RateSeries rate;
  std::vector<Eigen::Vector2d> field_uT;
  std::vector<double> field_angle_rad;  ///< of the true body-frame field
};

Recording record(const std::vector<test::RateSegment>& segments, std::uint64_t seed) {
  Recording r{test::rate_series(segments, 100.0, 0.01, 0.005, seed), {}, {}};
  std::mt19937_64 rng(seed + 1000);
  std::normal_distribution<double> noise(0.0, kNoise_uT);
  for (const double psi : r.rate.heading_rad) {
    // Turning the body counter-clockwise turns the field in the body frame clockwise.
    const double angle = test::rad(20.0) - psi;
    const Eigen::Vector2d h = kField_uT * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    r.field_uT.push_back(kSoftIron * h + kHardIron + Eigen::Vector2d(noise(rng), noise(rng)));
    r.field_angle_rad.push_back(angle);
  }
  return r;
}

TEST(CalibrateSpin, FitsTheSpinAndGivesTheTrueHeadingWhileWalking) {
  const auto rec = record(test::spin_then_walk(), 3);
  const auto r = calibrate_spin(rec.rate.t_s, rec.rate.rate_radps, rec.field_uT, {});
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_TRUE(r.spin.has_value());
  EXPECT_NEAR(r.spin->turns, 3.0, 0.05);
  const auto& f = *r.fit;
  // About 950 points: the centre's RMS error is sigma sqrt(2/N) = 0.046 sigma = 2.3e-4 R per
  // coordinate; 1e-3 R is over 3 of them in norm.
  EXPECT_LT((f.center_uT - kHardIron).norm() / kField_uT, 1e-3);
  EXPECT_GT(f.coverage_deg, 358.0);    // 1.2 deg between samples at 120 deg/s
  EXPECT_NEAR(f.num_points, 951, 40);  // 9.5 s at 100 Hz, give or take the edges
  // The walk after the spin (never seen by the fit): heading error from noise alone is
  // sigma / |h| = 0.005 rad = 0.29 deg RMS per sample; the fit adds ~0.06 deg.
  double sum_sq = 0.0;
  int n = 0;
  const double walk_from_s = rec.rate.t_s.front() + 18.0;
  for (std::size_t i = 0; i < rec.field_uT.size(); ++i) {
    if (rec.rate.t_s[i] < walk_from_s) continue;
    const Eigen::Vector2d h = f.calibrate(rec.field_uT[i]);
    const double err = test::wrap(std::atan2(h.y(), h.x()) - rec.field_angle_rad[i]);
    sum_sq += err * err;
    ++n;
  }
  ASSERT_GT(n, 1000);
  EXPECT_LT(deg(std::sqrt(sum_sq / n)), 0.45);
}

TEST(CalibrateSpin, ReportsTheWindowWhenCoverageIsTooLow) {
  const auto rec = record(test::spin_then_walk(), 4);
  SpinDetectionParams half_turn;  // 1.5 s at 120 deg/s
  half_turn.start_s = 7.0;
  half_turn.end_s = 8.5;
  const auto r = calibrate_spin(rec.rate.t_s, rec.rate.rate_radps, rec.field_uT, half_turn);
  EXPECT_FALSE(r.ok());
  ASSERT_TRUE(r.spin.has_value());
  EXPECT_NEAR(r.spin->turns, 0.5, 0.01);
  // 1.5 s at 120 deg/s is 180 deg; the bias adds 0.45 deg and the noise moves each end by
  // ~0.3 deg (field) and the fit's centre by ~0.1 deg: within 2 deg.
  const std::string prefix = "spin window 7.00-8.50 s: coverage ";
  ASSERT_EQ(r.error.rfind(prefix, 0), 0u) << r.error;
  EXPECT_NEAR(std::stod(r.error.substr(prefix.size())), 180.0, 2.0) << r.error;
  EXPECT_EQ(r.error.substr(r.error.size() - 14), " deg < 270 deg") << r.error;

  half_turn.min_coverage_deg = 170.0;
  const auto lenient = calibrate_spin(rec.rate.t_s, rec.rate.rate_radps, rec.field_uT, half_turn);
  EXPECT_TRUE(lenient.ok()) << lenient.error;
}

TEST(CalibrateSpin, NoSpinNoFit) {
  const auto rec = record({{30.0, 0.0, 0.0, 30.0, 0.9}}, 5);
  const auto r = calibrate_spin(rec.rate.t_s, rec.rate.rate_radps, rec.field_uT, {});
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.spin.has_value());
  EXPECT_EQ(r.error.rfind("no spin found", 0), 0u) << r.error;
}

TEST(CalibrateSpin, RejectsMismatchedSeries) {
  const auto rec = record(test::spin_then_walk(), 6);
  auto field = rec.field_uT;
  field.pop_back();
  const auto r = calibrate_spin(rec.rate.t_s, rec.rate.rate_radps, field, {});
  EXPECT_NE(r.error.find("3751 times but 3750 field samples"), std::string::npos) << r.error;
}

TEST(FitSpinWindow, SelectsFieldSamplesByTimeOnTheirOwnClock) {
  // A magnetometer at 50 Hz beside a 100 Hz gyro: every other sample, same clock.
  const auto rec = record(test::spin_then_walk(), 7);
  const auto spin = detect_spin(rec.rate.t_s, rec.rate.rate_radps, {});
  ASSERT_TRUE(spin.ok()) << spin.error;
  std::vector<double> t;
  std::vector<Eigen::Vector2d> field;
  for (std::size_t i = 0; i < rec.field_uT.size(); i += 2) {
    t.push_back(rec.rate.t_s[i]);
    field.push_back(rec.field_uT[i]);
  }
  const auto r = fit_spin_window(*spin.spin, t, field);
  ASSERT_TRUE(r.ok()) << r.error;
  std::size_t inside = 0;
  for (std::size_t i = spin.spin->first_index; i < spin.spin->end_index; ++i) inside += i % 2 == 0;
  EXPECT_EQ(static_cast<std::size_t>(r.fit->num_points), inside);
  EXPECT_LT((r.fit->center_uT - kHardIron).norm() / kField_uT, 2e-3);  // half the points
}

TEST(FitSpinWindow, TooFewFieldSamplesInTheWindow) {
  SpinWindow w;
  w.origin_s = 100.0;
  w.start_s = 1.0;
  w.end_s = 1.03;
  const std::vector<double> t = {100.99, 101.0, 101.01, 101.02, 101.03, 101.04};
  const std::vector<Eigen::Vector2d> field(6, Eigen::Vector2d(1.0, 2.0));
  const auto r = fit_spin_window(w, t, field);
  EXPECT_EQ(r.error, "spin window 1.00-1.03 s: ellipse fit needs at least 6 points, got 4");
}

}  // namespace
}  // namespace spinpdr::magcal
