#include "spinpdr/eval/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace spinpdr::eval {
namespace {

core::Track square(double side_m, int per_side, double t0 = 0.0) {
  core::Track t;
  double x = 0, y = 0, time = t0;
  t.push_back({time, {x, y, 0.0}});
  for (int s = 0; s < 4; ++s) {
    const double psi = s * M_PI / 2;
    for (int k = 0; k < per_side; ++k) {
      x += side_m / per_side * std::cos(psi);
      y += side_m / per_side * std::sin(psi);
      t.push_back({time += 1.0, {x, y, psi}});
    }
  }
  return t;
}

TEST(Metrics, PathLengthAndClosure) {
  const auto t = square(10.0, 5);
  EXPECT_NEAR(path_length_m(t), 40.0, 1e-9);
  EXPECT_NEAR(closure_error_m(t), 0.0, 1e-9);
  core::Track open = {{0, {0, 0, 0}}, {1, {3, 4, 0}}};
  EXPECT_DOUBLE_EQ(closure_error_m(open), 5.0);
}

TEST(Metrics, InterpolatesPositionAndHeadingAlongTheShortArc) {
  core::Track t = {{0.0, {0, 0, M_PI - 0.1}}, {2.0, {2, 4, -M_PI + 0.1}}};
  const auto p = interpolate(t, 1.0);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 1.0, 1e-12);
  EXPECT_NEAR(p->y(), 2.0, 1e-12);
  EXPECT_NEAR(std::abs(p->phi()), M_PI, 1e-12);
  EXPECT_FALSE(interpolate(t, 2.5));
}

TEST(Metrics, AteIsZeroForARigidlyMovedCopyAndFinalErrorSeesTheRotation) {
  const auto truth = square(10.0, 5);
  core::Track est;
  const double rot = 0.3;
  for (const auto& p : truth) {
    const double x = std::cos(rot) * p.pose.x() - std::sin(rot) * p.pose.y() + 7.0;
    const double y = std::sin(rot) * p.pose.x() + std::cos(rot) * p.pose.y() - 2.0;
    est.push_back({p.t_s, {x, y, p.pose.phi() + rot}});
  }
  const auto e = compare_to_ground_truth(est, truth);
  EXPECT_EQ(e.matched, truth.size());
  ASSERT_TRUE(e.ate_rmse_m);
  // The alignment's squared error comes from running sums (the track is not kept): it is a
  // difference of sums of about 1e3 m^2, so an exact zero comes out near sqrt(1e-16 * 1e3 / n)
  // ~ 1e-7 m, far below any ATE worth reporting.
  EXPECT_NEAR(*e.ate_rmse_m, 0.0, 1e-6);
  ASSERT_TRUE(e.final_error_m);
  EXPECT_NEAR(*e.final_error_m, 0.0, 1e-9);  // a closed loop ends where it started anyway
}

TEST(Metrics, AteOfAScaledTrackIsTheKnownRms) {
  // A 10% scale error on a square of side 10 cannot be aligned away: the RMS over the matched
  // points is computed independently below.
  const auto truth = square(10.0, 5);
  core::Track est;
  for (const auto& p : truth) est.push_back({p.t_s, {1.1 * p.pose.x(), 1.1 * p.pose.y(), 0.0}});
  const auto e = compare_to_ground_truth(est, truth);
  ASSERT_TRUE(e.ate_rmse_m);
  // The optimal rigid fit of a copy scaled about the origin keeps the rotation and shifts the
  // centroids together: residuals are 0.1 (p - centroid).
  double cx = 0.0, cy = 0.0;
  for (const auto& p : truth) cx += p.pose.x() / truth.size(), cy += p.pose.y() / truth.size();
  double sum = 0.0;
  for (const auto& p : truth)
    sum += 0.01 * (std::pow(p.pose.x() - cx, 2) + std::pow(p.pose.y() - cy, 2));
  EXPECT_NEAR(*e.ate_rmse_m, std::sqrt(sum / truth.size()), 1e-9);
}

TEST(Metrics, NoOverlapInTimeGivesNoFigures) {
  const auto e = compare_to_ground_truth(square(10.0, 5, 100.0), square(10.0, 5, 0.0));
  EXPECT_EQ(e.matched, 0u);
  EXPECT_FALSE(e.ate_rmse_m);
  EXPECT_FALSE(e.final_error_m);
}

TEST(Metrics, WaypointErrorsStartAtTheFirstWaypointAndAlign) {
  // The truth walks east along y = 0 past waypoints every 10 s; the estimate is the same walk
  // rotated by 10 deg about its own start, which starts at the origin instead of (100, 50).
  std::vector<core::Waypoint> wps;
  core::Track est;
  const double rot = 10.0 * M_PI / 180.0;
  for (int k = 0; k <= 10; ++k) {
    const double t = 10.0 * k, x = 10.0 * k;
    wps.push_back({t, 100.0 + x, 50.0, 0});
    est.push_back({t, {x * std::cos(rot), x * std::sin(rot), rot}});
  }
  const auto w = waypoint_errors(est, wps);
  EXPECT_EQ(w.matched, 11u);
  // After the start shift, the error at distance d from the start is 2 d sin(rot / 2).
  const double chord = 2.0 * std::sin(rot / 2.0);
  EXPECT_NEAR(*w.max_m, 100.0 * chord, 1e-9);
  EXPECT_NEAR(*w.mean_m, 50.0 * chord, 1e-9);
  EXPECT_NEAR(*w.p75_m, 75.0 * chord, 1e-9);
  EXPECT_NEAR(*w.aligned_max_m, 0.0, 1e-9);  // a rotated copy aligns exactly
  EXPECT_EQ(waypoint_errors(est, {{500.0, 0, 0, 0}}).matched, 0u);
}

TEST(Metrics, RunningSumAteEqualsTheUmeyamaAlignmentOnANoisyKilometreTrack) {
  // Far from the origin (UTM-like 4e5 m offsets) and with noise, so that a closed form that
  // lost digits to large coordinates, or picked the wrong rotation, would show.
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::vector<Eigen::Vector2d> est, ref;
  TrackErrorAccumulator acc;
  const double rot = 0.7;
  for (int k = 0; k < 5000; ++k) {
    const Eigen::Vector2d q(4e5 + 0.5 * k + 30.0 * std::sin(k / 300.0),
                            5e6 + 20.0 * std::cos(k / 200.0));
    const Eigen::Vector2d p(std::cos(rot) * q.x() - std::sin(rot) * q.y() + noise(rng) - 1e3,
                            std::sin(rot) * q.x() + std::cos(rot) * q.y() + noise(rng) + 2e3);
    est.push_back(p);
    ref.push_back(q);
    acc.add(p, q);
  }
  const auto a = align_se2(est, ref);
  ASSERT_TRUE(a);
  double sum = 0.0;
  for (std::size_t i = 0; i < est.size(); ++i) sum += (a->apply(est[i]) - ref[i]).squaredNorm();
  const double umeyama_rmse = std::sqrt(sum / static_cast<double>(est.size()));
  const auto e = acc.result();
  EXPECT_EQ(e.matched, est.size());
  // Noise of 0.3 m per axis: the aligned RMSE is about 0.3 sqrt(2).
  EXPECT_NEAR(umeyama_rmse, 0.3 * std::sqrt(2.0), 0.02);
  // Both are the same optimum; 1e-6 m allows for rounding in sums of 5000 terms of 1e6 m^2.
  EXPECT_NEAR(*e.ate_rmse_m, umeyama_rmse, 1e-6);
  EXPECT_NEAR(*e.final_error_m, (est.back() - est.front() + ref.front() - ref.back()).norm(), 1e-9);
}

TEST(Metrics, RunningSumAteOfOneRepeatedPointIsUndefined) {
  TrackErrorAccumulator acc;
  for (int k = 0; k < 3; ++k) acc.add({1.0, 2.0}, {k * 1.0, 0.0});
  const auto e = acc.result();
  EXPECT_EQ(e.matched, 3u);
  EXPECT_FALSE(e.ate_rmse_m);
  EXPECT_NEAR(*e.final_error_m, 2.0, 1e-12);
}

TEST(Metrics, WaypointAccumulatorTakesWaypointsInTimeOrderAndInterpolates) {
  // Waypoints listed out of order; the track passes (0,0) at t=0 and (10,0) at t=10.
  WaypointAccumulator acc({{7.5, 7.5, 1.0, 0}, {2.5, 2.5, 1.0, 0}, {20.0, 0.0, 0.0, 0}});
  acc.add({0.0, {0.0, 0.0, 0.0}});
  acc.add({10.0, {10.0, 0.0, 0.0}});
  const auto w = acc.result();
  EXPECT_EQ(w.matched, 2u);  // t = 20 is after the track
  // Shifted onto the first waypoint in time (t = 2.5): both errors 0.
  EXPECT_NEAR(*w.max_m, 0.0, 1e-12);
}

TEST(Metrics, PlaceTrackMovesTheStartAndTurnsAboutIt) {
  // Two metres east from (1, 1), placed on (5, 5) and turned a quarter left: two metres north.
  const core::Track t = {{0.0, {1.0, 1.0, 0.0}}, {1.0, {2.0, 1.0, 0.0}}, {2.0, {3.0, 1.0, 0.1}}};
  const auto p = place_track(t, 5.0, 5.0, M_PI / 2);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[0].pose.x(), 5.0, 1e-12);
  EXPECT_NEAR(p[0].pose.y(), 5.0, 1e-12);
  EXPECT_NEAR(p[2].pose.x(), 5.0, 1e-12);
  EXPECT_NEAR(p[2].pose.y(), 7.0, 1e-12);
  EXPECT_NEAR(p[2].pose.phi(), M_PI / 2 + 0.1, 1e-12);
  EXPECT_EQ(p[1].t_s, 1.0);
  EXPECT_NEAR(path_length_m(p), path_length_m(t), 1e-12);
  EXPECT_TRUE(place_track({}, 1.0, 2.0, 0.3).empty());
}

TEST(Metrics, IsMapFilteredKnowsTheParticleFiltersTrackNames) {
  EXPECT_TRUE(is_map_filtered("spincal_pf"));
  EXPECT_TRUE(is_map_filtered("fused_pf_smooth"));
  EXPECT_FALSE(is_map_filtered("spincal"));
  EXPECT_FALSE(is_map_filtered("_pf"));  // a suffix with no algorithm before it
  EXPECT_FALSE(is_map_filtered("spincal_pf_smoothed"));
}

}  // namespace
}  // namespace spinpdr::eval
