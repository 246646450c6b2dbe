#include "spinpdr/pipeline/step_fit.h"

#include <gtest/gtest.h>

#include <cmath>

namespace spinpdr::pipeline {
namespace {

RunOutcome outcome(const std::string& name, double distance, std::vector<double> ranges) {
  RunOutcome r;
  r.metrics = {
      {"run", name}, {"walked_distance_m", distance}, {"walked_distance_source", "ground_truth"}};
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

TEST(StepFit, UnknownDistanceOrNoStepsSayWhy) {
  std::string why;
  auto r = outcome("c", 10.0, {});
  EXPECT_FALSE(fit_step_length(r, why));
  EXPECT_NE(why.find("no steps"), std::string::npos);
  r = outcome("d", 10.0, {6.0});
  r.metrics["walked_distance_m"] = nullptr;
  EXPECT_FALSE(fit_step_length(r, why));
  EXPECT_NE(why.find("distance walked is unknown"), std::string::npos);
}

}  // namespace
}  // namespace spinpdr::pipeline
