#include "spinpdr/pipeline/step_fit.h"

#include <gtest/gtest.h>

#include <cmath>

namespace spinpdr::pipeline {
namespace {

RunOutcome outcome(const std::string& name, double distance, std::vector<double> ranges) {
  RunOutcome r;
  r.metrics.run = name;
  r.metrics.walked_distance_m = distance;
  r.metrics.walked_distance_source = "ground_truth";
  for (double x : ranges) r.steps.push_back({0.0, 9.81 + x / 2, 9.81 - x / 2});
  return r;
}

TEST(StepFit, ConstantsMakeTheStepsAddUpToTheDistance) {
  std::string why;
  const auto f = fit_step_length(outcome("a", 14.0, {6.0, 8.0, 6.0}), why);
  ASSERT_TRUE(f) << why;
  EXPECT_DOUBLE_EQ(f->k, 14.0 / 20.0);
  EXPECT_NEAR(f->weinberg_k, 14.0 / (2 * std::pow(6.0, 0.25) + std::pow(8.0, 0.25)), 1e-12);
  // Pooling weighs runs by their steps, not by one k per run.
  const auto g = fit_step_length(outcome("b", 10.0, {5.0, 5.0}), why);
  const auto p = pool({*f, *g});
  EXPECT_DOUBLE_EQ(p.k, 24.0 / 30.0);
  EXPECT_EQ(p.steps, 5u);
}

TEST(StepFit, OnTheWaypointPathMeansBetweenTwoPointsAtDifferentPlaces) {
  // Out 10 m, a stand from t = 20 to 40 s, back; steps before, at the stand, at a waypoint's
  // own time and after the end.
  const std::vector<core::Waypoint> w = {
      {40.0, 10.0, 0.0, 0}, {0.0, 0.0, 0.0, 0}, {20.0, 10.0, 0.0, 0}, {60.0, 0.0, 0.0, 0}};
  std::vector<pdr::StepEvent> steps;
  for (double t : {-1.0, 0.0, 10.0, 20.0, 30.0, 39.9, 40.0, 59.9, 60.0, 70.0})
    steps.push_back({t, 11.0, 9.0});
  const std::vector<bool> expected = {false, true, true, false, false,
                                      false, true, true, false, false};
  EXPECT_EQ(on_waypoint_path(steps, w), expected);  // the points in any order
  EXPECT_EQ(on_waypoint_path(steps, {}), std::vector<bool>(steps.size(), false));
}

TEST(StepFit, AWaypointDistanceIsFittedOnlyByTheStepsOnItsPath) {
  RunOutcome r = outcome("w", 20.0, {4.0, 4.0, 9.0, 9.0, 4.0, 4.0});
  r.metrics.walked_distance_source = "waypoints";
  r.waypoints = {
      {0.0, 0.0, 0.0, 0}, {20.0, 10.0, 0.0, 0}, {40.0, 10.0, 0.0, 0}, {60.0, 0.0, 0.0, 0}};
  // Two steps out, two at the stand (range 9 m/s^2), two back.
  const double times[] = {5.0, 15.0, 25.0, 35.0, 45.0, 55.0};
  for (std::size_t i = 0; i < r.steps.size(); ++i) r.steps[i].t_s = times[i];
  std::string why;
  const auto f = fit_step_length(r, why);
  ASSERT_TRUE(f) << why;
  EXPECT_EQ(f->steps, 4u);
  EXPECT_EQ(f->steps_off_path, 2u);
  EXPECT_DOUBLE_EQ(f->k, 20.0 / 16.0);
  EXPECT_EQ(pool({*f, *f}).steps_off_path, 4u);
  // The same lengths as ground truth: every step counts.
  r.metrics.walked_distance_source = "ground_truth";
  EXPECT_DOUBLE_EQ(fit_step_length(r, why)->k, 20.0 / 34.0);
  // No step on the path: says so rather than "no steps".
  r.metrics.walked_distance_source = "waypoints";
  r.waypoints = {{100.0, 0.0, 0.0, 0}, {200.0, 5.0, 0.0, 0}};
  EXPECT_FALSE(fit_step_length(r, why));
  EXPECT_NE(why.find("none of its 6 steps"), std::string::npos) << why;
}

TEST(StepFit, UnknownDistanceOrNoStepsSayWhy) {
  std::string why;
  auto r = outcome("c", 10.0, {});
  EXPECT_FALSE(fit_step_length(r, why));
  EXPECT_NE(why.find("no steps"), std::string::npos);
  r = outcome("d", 10.0, {6.0});
  r.metrics.walked_distance_m = std::nullopt;
  EXPECT_FALSE(fit_step_length(r, why));
  EXPECT_NE(why.find("distance walked is unknown"), std::string::npos);
}

}  // namespace
}  // namespace spinpdr::pipeline
