// The simulator's small numerical pieces against known values and brute force.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

#include "spinpdr/sim/floorplan.h"
#include "spinpdr/sim/jet.h"
#include "spinpdr/sim/random.h"
#include "spinpdr/sim/spline.h"

namespace spinpdr::sim {
namespace {

// Central differences with h = 1e-4 on functions of order 1: truncation ~1e-8, rounding
// ~1e-16 / 1e-8 = 1e-8 for second derivatives; 1e-6 is a safe bound.
constexpr double kH = 1e-4, kTol = 1e-6;

TEST(Jet, ProductAndChainRuleMatchFiniteDifferences) {
  const auto f = [](double t) {
    const ScalarJet x = variable_jet(t);
    return sin(x * x) * cos(3.0 * x) + x;
  };
  for (double t : {-1.3, 0.2, 0.9, 2.5}) {
    const ScalarJet j = f(t);
    EXPECT_NEAR(j.d, (f(t + kH).v - f(t - kH).v) / (2 * kH), kTol);
    EXPECT_NEAR(j.dd, (f(t + kH).v - 2 * j.v + f(t - kH).v) / (kH * kH), 1e-4);
  }
}

TEST(Jet, RotationJetDerivativesAndBodyRate) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const auto R = [&](double t) {
    return rotation_jet(axis, {0.7 * t * t + t, 1.4 * t + 1.0, 1.4});
  };
  for (double t : {-0.5, 0.3, 1.7}) {
    const MatrixJet r = R(t);
    EXPECT_LT((r.d - (R(t + kH).v - R(t - kH).v) / (2 * kH)).norm(), kTol);
    EXPECT_LT((r.dd - (R(t + kH).v - 2 * r.v + R(t - kH).v) / (kH * kH)).norm(), 1e-4);
    // A rotation about one fixed axis has the body rate angle' * axis.
    EXPECT_LT((body_rate(r) - (1.4 * t + 1.0) * axis).norm(), 1e-12);
    EXPECT_LT((r.v - Eigen::AngleAxisd(0.7 * t * t + t, axis).toRotationMatrix()).norm(), 1e-12);
  }
}

TEST(Jet, SmootherstepIsFlatAtBothEnds) {
  for (double u : {0.0, 1.0}) {
    EXPECT_EQ(smootherstep(u).d, 0.0);
    EXPECT_EQ(smootherstep(u).dd, 0.0);
  }
  EXPECT_DOUBLE_EQ(smootherstep(0.5).v, 0.5);
  EXPECT_DOUBLE_EQ(smootherstep(0.5).d, 1.875);
  EXPECT_NEAR(smootherstep(0.3).d, (smootherstep(0.3 + kH).v - smootherstep(0.3 - kH).v) / (2 * kH),
              kTol);
}

TEST(QuinticSpline, ReproducesAQuinticPolynomialExactly) {
  // Quintic Hermite interpolation is exact for polynomials up to degree 5.
  const auto p = [](double x) {
    return SplineKnot{x, 2 * std::pow(x, 5) - x * x * x + 0.5 * x - 1,
                      10 * std::pow(x, 4) - 3 * x * x + 0.5, 40 * x * x * x - 6 * x};
  };
  const QuinticSpline s({p(-1.0), p(-0.2), p(0.5), p(1.3)});
  for (double x = -0.99; x < 1.3; x += 0.0371) {
    EXPECT_NEAR(s.at(x).v, p(x).y, 1e-12);
    EXPECT_NEAR(s.at(x).d, p(x).dy, 1e-10);
    EXPECT_NEAR(s.at(x).dd, p(x).ddy, 1e-9);
  }
  // Outside the knots: the end value, at rest.
  EXPECT_NEAR(s.at(5.0).v, p(1.3).y, 1e-12);
  EXPECT_EQ(s.at(5.0).d, 0.0);
  EXPECT_THROW(QuinticSpline({p(0.0), p(0.0)}), std::invalid_argument);
}

TEST(QuinticSpline, StaircaseHoldsValuesAtCentres) {
  const QuinticSpline s = staircase({0.5, 1.5, 2.5}, {0.7, 0.6, 0.8});
  EXPECT_DOUBLE_EQ(s.at(0.5).v, 0.7);
  EXPECT_DOUBLE_EQ(s.at(1.5).v, 0.6);
  EXPECT_DOUBLE_EQ(s.at(1.0).v, 0.65);
  EXPECT_EQ(s.at(1.5).d, 0.0);
  EXPECT_DOUBLE_EQ(s.at(9.0).v, 0.8);
}

TEST(Rng, SameSeedSameNumbersAndStreamsDiffer) {
  Rng a(7, RandomStream::kGait), b(7, RandomStream::kGait), c(7, RandomStream::kSensor);
  for (int i = 0; i < 100; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    EXPECT_NE(x, c.normal());
  }
}

TEST(Rng, NormalHasZeroMeanUnitVarianceAndUniformStaysInRange) {
  Rng r(11, RandomStream::kSensor);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x, sum2 += x * x;
    const double u = r.uniform();
    ASSERT_GT(u, 0.0);
    ASSERT_LE(u, 1.0);
  }
  // Standard errors: mean 1/sqrt(n) = 0.0022, variance sqrt(2/n) = 0.0032; 5 of them.
  EXPECT_NEAR(sum / n, 0.0, 0.011);
  EXPECT_NEAR(sum2 / n, 1.0, 0.016);
}

TEST(DistanceTransform, MatchesBruteForce) {
  Rng r(3, RandomStream::kGait);
  std::vector<double> f(60, 1e20), d;
  for (int k = 0; k < 60; ++k)
    if (r.uniform() < 0.1) f[k] = 0.0;
  f[17] = 0.0;
  distance_transform_1d(f, d);
  for (int q = 0; q < 60; ++q) {
    double best = std::numeric_limits<double>::infinity();
    for (int p = 0; p < 60; ++p)
      if (f[p] == 0.0) best = std::min(best, double(q - p) * (q - p));
    EXPECT_DOUBLE_EQ(d[q], best) << q;
  }
}

}  // namespace
}  // namespace spinpdr::sim
