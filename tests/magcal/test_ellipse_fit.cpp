#include "spinpdr/magcal/ellipse_fit.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <limits>

#include "synthetic.h"

namespace spinpdr::magcal {
namespace {

using test::deg;
using test::EllipseShape;
using test::rad;

// Hard iron of tens of uT against a horizontal field of 20-60 uT, as on phones; one shape far
// off the origin for the conditioning; axis ratios from a circle to 3.
const std::vector<EllipseShape> kShapes = {
    {{0.0, 0.0}, 40.0, 40.0, 0.0},      {{12.0, -30.0}, 45.0, 35.0, 30.0},
    {{-20.0, 15.0}, 50.0, 25.0, -60.0}, {{300.0, -200.0}, 30.0, 20.0, 90.0},
    {{5.0, 5.0}, 60.0, 20.0, 10.0},
};

double relative(const Eigen::MatrixXd& estimate, const Eigen::MatrixXd& truth) {
  return (estimate - truth).norm() / truth.norm();
}

void expect_error(const EllipseFitResult& r, const std::string& fragment) {
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.fit.has_value());
  EXPECT_NE(r.error.find(fragment), std::string::npos) << r.error;
  EXPECT_EQ(r.error.find('\n'), std::string::npos) << r.error;
}

TEST(FitEllipse, RecoversNoiseFreeEllipsesExactlyThroughTheNormalisation) {
  for (const auto& shape : kShapes) {
    SCOPED_TRACE("shape centred at " + std::to_string(shape.center_uT.x()));
    const auto points = test::ellipse_points(shape, 50, 0.0, 3);
    const auto r = fit_ellipse(points);
    ASSERT_TRUE(r.ok()) << r.error;
    const auto& f = *r.fit;
    // Only rounding remains: 1e-12 leaves three orders of magnitude above the 1e-15 measured.
    EXPECT_LT((f.center_uT - shape.center_uT).norm() / shape.major_uT, 1e-12);
    EXPECT_LT(relative(f.A_per_uT2, shape.A()), 1e-12);
    EXPECT_NEAR(f.major_semi_axis_uT, shape.major_uT, 1e-10);
    EXPECT_NEAR(f.minor_semi_axis_uT, shape.minor_uT, 1e-10);
    EXPECT_NEAR(f.axis_ratio, shape.major_uT / shape.minor_uT, 1e-12);
    EXPECT_NEAR(f.radius_uT, shape.mean_radius_uT(), 1e-10);
    EXPECT_LT(f.residual_rms_uT, 1e-10);
    EXPECT_EQ(f.num_points, 50);
    if (shape.major_uT != shape.minor_uT) {
      const double tilt = shape.tilt_deg > 90.0 - 1e-9 ? 90.0 : shape.tilt_deg;
      EXPECT_NEAR(f.orientation_deg, tilt, 1e-8);
    }
    // The conic is eq. 12 scaled so that eq. 14 holds with A's own entries.
    const auto& c = f.conic;
    EXPECT_DOUBLE_EQ(c.a_per_uT2, f.A_per_uT2(0, 0));
    EXPECT_DOUBLE_EQ(c.b_per_uT2, f.A_per_uT2(1, 1));
    EXPECT_DOUBLE_EQ(c.c_per_uT2, f.A_per_uT2(0, 1));
    const Eigen::Vector2d de(c.d_per_uT, c.e_per_uT);
    EXPECT_LT((-f.A_per_uT2.inverse() * de - f.center_uT).norm(), 1e-9);  // eq. 15
    for (const auto& p : points) {
      const double y = p.x(), z = p.y();
      EXPECT_NEAR(c.a_per_uT2 * y * y + c.b_per_uT2 * z * z + 2 * c.c_per_uT2 * y * z +
                      2 * c.d_per_uT * y + 2 * c.e_per_uT * z + c.f,
                  0.0, 1e-11);
    }
    EXPECT_LT((f.A_sqrt_per_uT * f.A_sqrt_per_uT - f.A_per_uT2).norm() / f.A_per_uT2.norm(), 1e-14);
    EXPECT_EQ(f.A_sqrt_per_uT, f.A_sqrt_per_uT.transpose());
    EXPECT_NEAR(f.soft_iron.determinant(), 1.0, 1e-12);
  }
}

TEST(FitEllipse, RecoversNoisyEllipsesToOnePerMille) {
  // Noise of 0.5% of the radius per component. With N points the first-order RMS of the
  // relative error of A is 2 (sigma/R) sqrt(5/N) for a circle (radius: sigma/sqrt(N); the two
  // ellipticity terms: sigma sqrt(2/N) each), i.e. 1e-3 at N = 500: a bound of 1e-3 on every fit
  // needs N = 10^4, where that RMS is 2.2e-4 (measured up to 3.3e-4 for ratio 2 over 100 seeds)
  // and the centre's is sigma sqrt(2/N) = 7e-5 of the radius. Ratio 3 stays in the exact test:
  // its A error has an RMS of 4.5e-4, too close to 1e-3 for a fixed bound.
  for (const auto& shape : kShapes) {
    if (shape.major_uT / shape.minor_uT > 2.0) continue;
    for (const std::uint64_t seed : {11u, 12u}) {
      SCOPED_TRACE("shape centred at " + std::to_string(shape.center_uT.x()) + ", seed " +
                   std::to_string(seed));
      const auto points = test::ellipse_points(shape, 10000, 0.005 * shape.mean_radius_uT(), seed);
      const auto r = fit_ellipse(points);
      ASSERT_TRUE(r.ok()) << r.error;
      EXPECT_LT((r.fit->center_uT - shape.center_uT).norm() / shape.mean_radius_uT(), 1e-3);
      EXPECT_LT(relative(r.fit->A_per_uT2, shape.A()), 1e-3);
      // The residual is the radial noise seen on the calibrated circle: sigma scaled by
      // radius / semi-axis, sigma sqrt((ratio + 1 / ratio) / 2) in RMS around the ellipse; 5%
      // covers the spread of an RMS over 10^4 points and the fit's share.
      const double ratio = shape.major_uT / shape.minor_uT;
      const double expected = 0.005 * shape.mean_radius_uT() * std::sqrt((ratio + 1 / ratio) / 2);
      EXPECT_NEAR(r.fit->residual_rms_uT, expected, 0.05 * expected);
    }
  }
}

TEST(FitEllipse, DoesNotDependOnTheFieldUnit) {
  // The same ellipse in tesla: the normalisation must make the fit scale-free.
  const auto& shape = kShapes[1];
  const auto points = test::ellipse_points(shape, 300, 0.2, 5);
  std::vector<Eigen::Vector2d> tesla;
  for (const auto& p : points) tesla.push_back(p * 1e-6);
  const auto in_uT = fit_ellipse(points);
  const auto in_T = fit_ellipse(tesla);
  ASSERT_TRUE(in_uT.ok() && in_T.ok()) << in_uT.error << in_T.error;
  EXPECT_LT((in_T.fit->center_uT * 1e6 - in_uT.fit->center_uT).norm(), 1e-9);
  EXPECT_LT(relative(in_T.fit->A_per_uT2 * 1e-12, in_uT.fit->A_per_uT2), 1e-9);
}

// Raw field = S h_true + b with a symmetric soft-iron S, as eq. 10 with K_m = S.
struct Distorted {
  std::vector<Eigen::Vector2d> raw_uT;
  std::vector<double> heading_rad;  ///< angle of h_true
};

Distorted distort(const Eigen::Matrix2d& k, const Eigen::Vector2d& b, double field_uT, int n,
                  double noise_uT, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_uT);
  Distorted d;
  for (int i = 0; i < n; ++i) {
    const double psi = 3.0 * 2.0 * test::kPi * i / n;  // three turns, as in a spin
    const Eigen::Vector2d h(field_uT * std::cos(psi), field_uT * std::sin(psi));
    d.raw_uT.push_back(k * h + b + Eigen::Vector2d(noise(rng), noise(rng)));
    d.heading_rad.push_back(test::wrap(psi));
  }
  return d;
}

const Eigen::Matrix2d kSoftIron = (Eigen::Matrix2d() << 1.2, 0.15, 0.15, 0.85).finished();
const Eigen::Vector2d kHardIron(12.0, -30.0);

TEST(FitEllipse, CalibratedPointsLieOnACircleWithTheTrueHeading) {
  constexpr double kField_uT = 40.0;
  for (const double noise_uT : {0.0, 0.005 * kField_uT}) {
    SCOPED_TRACE("noise " + std::to_string(noise_uT));
    const auto d = distort(kSoftIron, kHardIron, kField_uT, 900, noise_uT, 7);
    const auto r = fit_ellipse(d.raw_uT);
    ASSERT_TRUE(r.ok()) << r.error;
    const auto& f = *r.fit;
    EXPECT_LT((f.center_uT - kHardIron).norm(), 1e-3 * kField_uT + 1e-12);
    // The circle keeps the ellipse's area: radius = field * sqrt(det S).
    EXPECT_NEAR(f.radius_uT, kField_uT * std::sqrt(kSoftIron.determinant()),
                noise_uT > 0 ? 2e-3 * kField_uT : 1e-10);
    double sum_sq = 0.0, worst = 0.0;
    for (std::size_t i = 0; i < d.raw_uT.size(); ++i) {
      const Eigen::Vector2d h = f.calibrate(d.raw_uT[i]);
      const double err = test::wrap(std::atan2(h.y(), h.x()) - d.heading_rad[i]);
      sum_sq += err * err;
      worst = std::max(worst, std::abs(err));
    }
    const double rms_deg = deg(std::sqrt(sum_sq / d.raw_uT.size()));
    if (noise_uT == 0.0) {
      // A symmetric S is recovered exactly (A^(1/2) is proportional to S^-1).
      EXPECT_LT(deg(worst), 1e-9);
      EXPECT_LT(f.residual_rms_uT, 1e-10);
    } else {
      // Per point the noise turns the heading by noise/|h| ~ 0.005 rad = 0.29 deg RMS (less
      // where S shrinks the field, more where it stretches it); the fit's own error adds about
      // 1e-3 rad. 0.45 deg RMS and 1.5 deg worst case (5 sigma over 900 points) bound both.
      EXPECT_LT(rms_deg, 0.45);
      EXPECT_LT(deg(worst), 1.5);
      EXPECT_NEAR(f.residual_rms_uT, noise_uT, 0.15 * noise_uT);
    }
    EXPECT_GT(f.coverage_deg, 358.0);  // 300 distinct angles per turn, 1.2 deg apart
  }
}

TEST(FitEllipse, SoftIronWithARotationLeavesAConstantHeadingOffset) {
  // A^(1/2) is symmetric, so it cannot undo the rotation in K = P U (polar decomposition): the
  // calibrated heading is off by U's angle, the same for every sample. A constant offset is
  // harmless for closure but must be known; this pins it down.
  const Eigen::Matrix2d k = kSoftIron * test::rotation(rad(8.0));
  const auto d = distort(k, kHardIron, 40.0, 360, 0.0, 1);
  const auto r = fit_ellipse(d.raw_uT);
  ASSERT_TRUE(r.ok()) << r.error;
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(k, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix2d u = svd.matrixU() * svd.matrixV().transpose();
  const double offset = std::atan2(u(1, 0), u(0, 0));
  EXPECT_NEAR(deg(offset), 8.0, 1.0);  // mostly the rotation itself
  for (std::size_t i = 0; i < d.raw_uT.size(); ++i) {
    const Eigen::Vector2d h = r.fit->calibrate(d.raw_uT[i]);
    EXPECT_NEAR(test::wrap(std::atan2(h.y(), h.x()) - d.heading_rad[i] - offset), 0.0, 1e-9);
  }
}

TEST(FitEllipse, ReportsAFiniteFitForEveryAcceptedShape) {
  for (const auto& shape : kShapes) {
    const auto r = fit_ellipse(test::ellipse_points(shape, 200, 0.3, 9));
    ASSERT_TRUE(r.ok()) << r.error;
    const auto& f = *r.fit;
    EXPECT_TRUE(f.A_per_uT2.allFinite() && f.center_uT.allFinite() && f.soft_iron.allFinite());
    EXPECT_TRUE(std::isfinite(f.residual_rms_uT) && std::isfinite(f.coverage_deg) &&
                std::isfinite(f.orientation_deg) && std::isfinite(f.conic.f));
    EXPECT_GE(f.axis_ratio, 1.0);
    EXPECT_GT(f.orientation_deg, -90.0);
    EXPECT_LE(f.orientation_deg, 90.0);
  }
}

TEST(FitEllipseErrors, FewerThanSixPoints) {
  auto points = test::ellipse_points(kShapes[1], 5, 0.0, 1);
  expect_error(fit_ellipse(points), "at least 6 points, got 5");
  expect_error(fit_ellipse({}), "got 0");
}

TEST(FitEllipseErrors, NonFinitePoint) {
  auto points = test::ellipse_points(kShapes[1], 50, 0.0, 1);
  points[17].y() = std::numeric_limits<double>::quiet_NaN();
  expect_error(fit_ellipse(points), "point 17 is not finite");
  points[17].y() = std::numeric_limits<double>::infinity();
  expect_error(fit_ellipse(points), "point 17 is not finite");
}

TEST(FitEllipseErrors, AllPointsEqual) {
  expect_error(fit_ellipse(std::vector<Eigen::Vector2d>(40, Eigen::Vector2d(21.5, -3.25))),
               "all 40 points are equal");
  expect_error(fit_ellipse(std::vector<Eigen::Vector2d>(8, Eigen::Vector2d::Zero())),
               "all 8 points are equal");
}

TEST(FitEllipseErrors, CollinearPoints) {
  std::vector<Eigen::Vector2d> line;
  for (int i = 0; i < 100; ++i) line.emplace_back(-20.0 + 0.4 * i, 2.0 * (-20.0 + 0.4 * i) + 1.0);
  expect_error(fit_ellipse(line), "collinear");
  // A noisy line passes the rank test, but no ellipse follows it.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (auto& p : line) p += Eigen::Vector2d(noise(rng), noise(rng));
  expect_error(fit_ellipse(line), "do not follow an ellipse");
}

TEST(FitEllipseErrors, HyperbolaIsNotAnEllipse) {
  // Both branches of y^2/30^2 - z^2/20^2 = 1: the ellipse-specific fit returns its best ellipse,
  // whose radial residual (about half the radius) rejects it.
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 200; ++i) {
    const double t = -2.0 + 4.0 * i / 199.0;
    points.emplace_back((i % 2 ? 30.0 : -30.0) * std::cosh(t), 20.0 * std::sinh(t));
  }
  expect_error(fit_ellipse(points), "do not follow an ellipse");
}

TEST(FitEllipseErrors, CoverageBelowTheThreshold) {
  // Half a turn, noise-free: the calibrated angles span exactly 180 deg.
  std::vector<Eigen::Vector2d> arc;
  for (int i = 0; i <= 90; ++i) arc.push_back(kShapes[2].at(rad(2.0 * i)));
  expect_error(fit_ellipse(arc), "coverage 180 deg < 270 deg");
  EllipseFitParams lenient;
  lenient.min_coverage_deg = 170.0;
  const auto r = fit_ellipse(arc, lenient);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_NEAR(r.fit->coverage_deg, 180.0, 1e-9);
}

TEST(FitEllipseErrors, ResidualThresholdIsAParameter) {
  const auto& shape = kShapes[1];
  const auto points = test::ellipse_points(shape, 300, 0.05 * shape.mean_radius_uT(), 2);
  EllipseFitParams strict;
  strict.max_residual_pct = 2.0;
  expect_error(fit_ellipse(points, strict), "% of the radius > 2.0%");
  EXPECT_TRUE(fit_ellipse(points).ok());
}

TEST(AngularCoverage, IsThreeSixtyMinusTheLargestGap) {
  const Eigen::Vector2d c(3.0, -1.0);
  std::vector<Eigen::Vector2d> quarters;
  for (int k = 0; k < 4; ++k)
    quarters.push_back(
        c + 5.0 * Eigen::Vector2d(std::cos(k * test::kPi / 2), std::sin(k * test::kPi / 2)));
  EXPECT_NEAR(angular_coverage_deg(quarters, c), 270.0, 1e-9);
  std::vector<Eigen::Vector2d> degrees;
  for (int k = 0; k < 360; ++k)
    degrees.push_back(c + Eigen::Vector2d(std::cos(rad(k)), std::sin(rad(k))));
  EXPECT_NEAR(angular_coverage_deg(degrees, c), 359.0, 1e-9);
  // The gap that wraps through +-180 deg counts like any other.
  std::vector<Eigen::Vector2d> west_gap = {c + Eigen::Vector2d(1, 0), c + Eigen::Vector2d(0, 1),
                                           c + Eigen::Vector2d(0, -1)};
  EXPECT_NEAR(angular_coverage_deg(west_gap, c), 180.0, 1e-9);
  EXPECT_EQ(angular_coverage_deg({}, c), 0.0);
  EXPECT_EQ(angular_coverage_deg({c}, c), 0.0);  // a point at the centre has no angle
  EXPECT_EQ(angular_coverage_deg({c + Eigen::Vector2d(1, 1)}, c), 0.0);
}

}  // namespace
}  // namespace spinpdr::magcal
