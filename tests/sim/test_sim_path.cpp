// Rounded polyline paths: closure, length, smoothness and the errors for routes that do not fit.
#include <gtest/gtest.h>

#include <cmath>

#include "spinpdr/sim/path.h"

namespace spinpdr::sim {
namespace {

using V = Eigen::Vector2d;

SmoothPath square(double side, double radius) {
  return SmoothPath({V(0, 0), V(side, 0), V(side, side), V(0, side), V(0, 0)},
                    {radius, radius, radius});
}

TEST(SmoothPath, ClosedSquareEndsAtItsStartWithTheRoundedLength) {
  const SmoothPath p = square(20.0, 2.0);
  EXPECT_LT((p.at(p.length_m()).p_m - p.at(0.0).p_m).norm(), 1e-9);
  // Each of the three corners replaces 2 x setback of polyline by a curve r |Delta| long.
  const double setback = 2.0 * corner_setback_per_radius(M_PI / 2);
  EXPECT_NEAR(p.length_m(), 80.0 - 3.0 * (2.0 * setback - 2.0 * M_PI / 2), 1e-9);
  EXPECT_NEAR(p.at(p.length_m()).psi_rad, 3 * M_PI / 2, 1e-12);  // southwards, unwrapped
}

TEST(SmoothPath, CornerSetbackMatchesABruteForceIntegral) {
  // A corner of radius 1 turning by Delta is max(|Delta|, 30 deg) long with heading
  // Delta * smootherstep(s / length); integrate its chord with a fine midpoint rule.
  for (double turn : {0.1, M_PI / 2, -2.5}) {
    const double len = std::max(std::abs(turn), M_PI / 6);
    const int n = 200000;
    V chord(0, 0);
    for (int i = 0; i < n; ++i) {
      const double u = (i + 0.5) / n;
      const double psi = turn * u * u * u * (10 - 15 * u + 6 * u * u);
      chord += V(std::cos(psi), std::sin(psi)) * (len / n);
    }
    // chord = setback * (u_in + u_out), |u_in + u_out| = 2 cos(Delta / 2).
    EXPECT_NEAR(corner_setback_per_radius(turn), chord.norm() / (2 * std::cos(turn / 2)), 1e-9)
        << turn;
  }
  EXPECT_EQ(corner_setback_per_radius(0.0), 0.0);
}

TEST(SmoothPath, PositionHeadingAndCurvatureAreConsistentEverywhere) {
  const SmoothPath p({V(0, 0), V(12, 0), V(15, 9), V(4, 14)}, {3.0, 2.5});
  const double h = 1e-4;
  for (double s = h; s < p.length_m() - h; s += 0.05) {
    const auto a = p.at(s - h), b = p.at(s), c = p.at(s + h);
    const V tangent = (c.p_m - a.p_m) / (2 * h);
    ASSERT_NEAR(tangent.norm(), 1.0, 1e-6) << s;  // arc-length parametrised
    ASSERT_NEAR(tangent.x(), std::cos(b.psi_rad), 1e-6) << s;
    ASSERT_NEAR(tangent.y(), std::sin(b.psi_rad), 1e-6) << s;
    ASSERT_NEAR((c.psi_rad - a.psi_rad) / (2 * h), b.kappa_1pm, 1e-6) << s;
    ASSERT_NEAR((c.kappa_1pm - a.kappa_1pm) / (2 * h), b.dkappa_1pm2, 1e-5) << s;
  }
  EXPECT_EQ(p.at(-1.0).p_m, p.at(0.0).p_m);  // clamped
  EXPECT_LT((p.at(p.length_m()).p_m - V(4, 14)).norm(), 1e-12);
}

TEST(SmoothPath, CurvatureIsContinuousAcrossCornerEnds) {
  const SmoothPath p = square(10.0, 1.5);
  double last = 0.0, max_jump = 0.0;
  for (double s = 0.0; s < p.length_m(); s += 0.001) {
    const double k = p.at(s).kappa_1pm;
    max_jump = std::max(max_jump, std::abs(k - last));
    last = k;
  }
  // Peak curvature 1.875 / 1.5 = 1.25 /m over 2.36 m: per mm it changes by well under 0.01.
  EXPECT_LT(max_jump, 0.01);
}

TEST(SmoothPath, RejectsRoutesThatDoNotFit) {
  EXPECT_THROW(SmoothPath({V(0, 0)}, {}), std::invalid_argument);
  EXPECT_THROW(SmoothPath({V(0, 0), V(0, 0), V(1, 0)}, {1.0}), std::invalid_argument);
  EXPECT_THROW(SmoothPath({V(0, 0), V(10, 0), V(0, 0.1)}, {0.1}), std::invalid_argument);
  try {
    square(4.0, 3.0);
    FAIL() << "overlapping corners accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos) << e.what();
  }
}

TEST(SmoothPath, MaxCornerRadiiFitAndLargerOnesDoNot) {
  const std::vector<V> v{V(0, 0), V(6, 0), V(6, 4), V(1, 6)};
  const auto r = max_corner_radii(v);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NO_THROW(SmoothPath(v, r));
  EXPECT_THROW(SmoothPath(v, {1.5 * r[0], 1.5 * r[1]}), std::invalid_argument);
}

TEST(SmoothPath, MaxCurvatureIsTheCornersPeakOrItsSlopeAtTheIntervalsEnds) {
  // A quarter turn of radius 2: curvature (pi / 2) w'(u) / pi with w' = 30 u^2 (1 - u)^2,
  // peaking at 1.875 / 2 mid-corner.
  const SmoothPath p({V(0, 0), V(10, 0), V(10, 10)}, {2.0});
  const double start = 10.0 - 2.0 * corner_setback_per_radius(M_PI / 2), len = M_PI;
  EXPECT_NEAR(p.max_curvature_1pm(0.0, p.length_m()), 1.875 / 2.0, 1e-12);
  EXPECT_EQ(p.max_curvature_1pm(0.0, start), 0.0);
  for (double u : {0.1, 0.3, 0.45}) {
    const double k = 30.0 * u * u * (1 - u) * (1 - u) / 2.0;
    EXPECT_NEAR(p.max_curvature_1pm(1.0, start + u * len), k, 1e-12) << u;
    EXPECT_NEAR(p.max_curvature_1pm(start + (1.0 - u) * len, p.length_m()), k, 1e-12) << u;
    // Against the curvature at() gives, sampled finely.
    double sampled = std::abs(p.at(start + u * len).kappa_1pm);
    for (double s = start; s < start + u * len; s += 1e-4)
      sampled = std::max(sampled, std::abs(p.at(s).kappa_1pm));
    EXPECT_NEAR(p.max_curvature_1pm(start, start + u * len), sampled, 1e-6) << u;
  }
}

}  // namespace
}  // namespace spinpdr::sim
