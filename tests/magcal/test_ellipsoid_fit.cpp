#include "spinpdr/magcal/ellipsoid_fit.h"

#include <gtest/gtest.h>

#include <limits>

#include "synthetic.h"

namespace spinpdr::magcal {
namespace {

// h_raw = c + S h_true with |h_true| = R: a symmetric soft iron of up to 15% and a hard iron of
// tens of uT, as on phones.
const Eigen::Matrix3d kSoftIron =
    (Eigen::Matrix3d() << 1.15, 0.08, -0.05, 0.08, 0.9, 0.03, -0.05, 0.03, 1.02).finished();
const Eigen::Vector3d kHardIron(20.0, -35.0, 12.0);
constexpr double kField_uT = 48.0;

// (h - c)^T M (h - c) = 1 for h = c + S R u: M = S^-2 / R^2; W = det(S)^(1/3) S^-1.
Eigen::Matrix3d true_M() {
  return (kSoftIron * kSoftIron).inverse() / (kField_uT * kField_uT);
}
Eigen::Matrix3d true_W() {
  return std::cbrt(kSoftIron.determinant()) * kSoftIron.inverse();
}

double relative(const Eigen::Matrix3d& estimate, const Eigen::Matrix3d& truth) {
  return (estimate - truth).norm() / truth.norm();
}

void expect_error(const EllipsoidFitResult& r, const std::string& fragment) {
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find(fragment), std::string::npos) << r.error;
  EXPECT_EQ(r.error.find('\n'), std::string::npos) << r.error;
}

TEST(FitEllipsoid, RecoversNoiseFreeCentreAndMatrixExactly) {
  const auto points = test::ellipsoid_points(kSoftIron, kHardIron, kField_uT, 50, 0.0, 1);
  const auto r = fit_ellipsoid(points);
  ASSERT_TRUE(r.ok()) << r.error;
  const auto& f = *r.fit;
  // Only rounding remains (measured 1e-15).
  EXPECT_LT((f.center_uT - kHardIron).norm() / kField_uT, 1e-12);
  EXPECT_LT(relative(f.M_per_uT2, true_M()), 1e-12);
  EXPECT_LT(relative(f.soft_iron, true_W()), 1e-12);
  EXPECT_LT((f.soft_iron - f.soft_iron.transpose()).norm(), 1e-12);
  EXPECT_NEAR(f.soft_iron.determinant(), 1.0, 1e-12);
  EXPECT_LT(relative(f.M_sqrt_per_uT * f.M_sqrt_per_uT, f.M_per_uT2), 1e-14);
  EXPECT_NEAR(f.radius_uT, kField_uT * std::cbrt(kSoftIron.determinant()), 1e-10);
  EXPECT_NEAR(f.semi_axes_uT.prod(), std::pow(f.radius_uT, 3), 1e-8);
  EXPECT_GE(f.semi_axes_uT[0], f.semi_axes_uT[1]);
  EXPECT_GE(f.semi_axes_uT[1], f.semi_axes_uT[2]);
  EXPECT_LT(f.residual_rms_uT, 1e-10);
  EXPECT_EQ(f.num_points, 50);
  for (const auto& p : points) EXPECT_NEAR(f.calibrate(p).norm(), f.radius_uT, 1e-10);
}

TEST(FitEllipsoid, RecoversNoisyCentreAndMatrix) {
  // 2000 points (20 s of tumbling at 100 Hz), noise 0.5% of the field per component. First
  // order: the centre has sigma sqrt(3/N) = 1.9e-4 R per coordinate (3.4e-4 R in norm, RMS) and
  // the relative error of M an RMS of about 6.6 (sigma/R)/sqrt(N) = 7.4e-4 (radius plus the
  // five ellipticity terms), half that for W = radius M^(1/2): 1e-3, 2.5e-3 and 1.25e-3 are
  // about 3 RMS (worst of 200 seeds: 7.2e-4, 1.8e-3, 8.4e-4).
  for (const std::uint64_t seed : {21u, 22u, 23u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const double sigma = 0.005 * kField_uT;
    const auto r =
        fit_ellipsoid(test::ellipsoid_points(kSoftIron, kHardIron, kField_uT, 2000, sigma, seed));
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_LT((r.fit->center_uT - kHardIron).norm() / kField_uT, 1e-3);
    EXPECT_LT(relative(r.fit->M_per_uT2, true_M()), 2.5e-3);
    EXPECT_LT(relative(r.fit->soft_iron, true_W()), 1.25e-3);
    // Radial residual = radial noise sigma (times the local scale of S, within 15%).
    EXPECT_NEAR(r.fit->residual_rms_uT, sigma, 0.15 * sigma);
    EXPECT_GT(r.fit->thickness_ratio, 0.5);
  }
}

TEST(FitEllipsoid, RecoversTheCentreFromATumbleThatMissesThePoles) {
  // Field directions within +-40 deg of the horizontal plane only, as when a phone is turned
  // and tipped but never pointed straight up or down.
  std::vector<Eigen::Vector3d> points;
  for (const auto& p : test::ellipsoid_points(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(),
                                              1.0, 6000, 0.0, 4))
    if (std::abs(p.z()) < std::sin(test::rad(40.0))) points.push_back(p);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.005 * kField_uT);
  for (auto& p : points)
    p = kHardIron + kSoftIron * (kField_uT * p) +
        Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  const auto r = fit_ellipsoid(points);
  ASSERT_TRUE(r.ok()) << r.error;
  // About 3900 points remain. Without the caps the vertical terms rest on fewer points; over
  // 100 seeds the worst errors were 5.6e-4 (centre) and 1.4e-3 (W): bounds at about 3x those.
  EXPECT_LT((r.fit->center_uT - kHardIron).norm() / kField_uT, 1.5e-3);
  EXPECT_LT(relative(r.fit->soft_iron, true_W()), 4e-3);
}

TEST(FitEllipsoidErrors, FewerThanTenPoints) {
  expect_error(fit_ellipsoid(test::ellipsoid_points(kSoftIron, kHardIron, kField_uT, 9, 0.0, 1)),
               "at least 10 points, got 9");
}

TEST(FitEllipsoidErrors, NonFinitePoint) {
  auto points = test::ellipsoid_points(kSoftIron, kHardIron, kField_uT, 30, 0.0, 1);
  points[4].z() = std::numeric_limits<double>::quiet_NaN();
  expect_error(fit_ellipsoid(points), "point 4 is not finite");
}

TEST(FitEllipsoidErrors, AllPointsEqual) {
  expect_error(fit_ellipsoid(std::vector<Eigen::Vector3d>(12, kHardIron)),
               "all 12 points are equal");
}

TEST(FitEllipsoidErrors, PlanarPoints) {
  // A flat spin: the field traces a circle in a tilted plane (with noise), whatever the dip.
  const Eigen::Matrix3d tilt =
      Eigen::AngleAxisd(test::rad(25.0), Eigen::Vector3d(1.0, 1.0, 0.0).normalized())
          .toRotationMatrix();
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, 0.25);
  std::vector<Eigen::Vector3d> ring;
  for (int i = 0; i < 500; ++i) {
    const double t = 2.0 * test::kPi * i / 500.0;
    ring.push_back(kHardIron + tilt * Eigen::Vector3d(30 * std::cos(t), 25 * std::sin(t), -20.0) +
                   Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  }
  expect_error(fit_ellipsoid(ring), "the points are planar (thickness 0.0");
  EllipsoidFitParams lenient;
  lenient.min_thickness_ratio = 0.0;  // then the fit runs, but on an undetermined problem
  const auto r = fit_ellipsoid(ring, lenient);
  EXPECT_TRUE(r.ok() ? r.fit->center_uT.allFinite() && r.fit->soft_iron.allFinite()
                     : !r.error.empty());
}

TEST(FitEllipsoidErrors, HyperboloidIsNotAnEllipsoid) {
  // x^2 + y^2 - z^2 = 30^2 (one sheet) and z^2 - x^2 - y^2 = 30^2 (two sheets): the constrained
  // fit returns its best ellipsoid, whose residual (a quarter of the radius) rejects it.
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> s(-1.2, 1.2), a(0.0, 2.0 * test::kPi);
  std::vector<Eigen::Vector3d> one, two;
  for (int i = 0; i < 1000; ++i) {
    const double u = s(rng), t = a(rng);
    one.emplace_back(30 * std::cosh(u) * std::cos(t), 30 * std::cosh(u) * std::sin(t),
                     30 * std::sinh(u));
    two.emplace_back(30 * std::sinh(u) * std::cos(t), 30 * std::sinh(u) * std::sin(t),
                     (i % 2 ? 30.0 : -30.0) * std::cosh(u));
  }
  expect_error(fit_ellipsoid(one), "do not follow an ellipsoid");
  expect_error(fit_ellipsoid(two), "do not follow an ellipsoid");
}

}  // namespace
}  // namespace spinpdr::magcal
