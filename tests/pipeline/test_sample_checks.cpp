#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "spinpdr/pipeline/sample_checks.h"

namespace spinpdr::pipeline {
namespace {

core::ImuSample at(double t_s) {
  core::ImuSample s;
  s.t_s = t_s;
  s.has_acc = true;
  s.acc_mps2 = {0.0, 0.0, 9.81};
  return s;
}

std::string joined(const SampleChecks& c) {
  std::string all;
  for (const auto& w : c.warnings()) all += w + "\n";
  return all;
}

TEST(SampleChecks, SkipsNonFiniteAndNonIncreasingSamples) {
  SampleChecks c("walk.rawlog");
  EXPECT_TRUE(c.accept(at(0.00)));
  auto nan = at(0.01);
  nan.acc_mps2.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(c.accept(nan));
  EXPECT_TRUE(c.accept(at(0.02)));
  EXPECT_FALSE(c.accept(at(0.02)));  // duplicate
  EXPECT_FALSE(c.accept(at(0.01)));  // backwards
  EXPECT_EQ(c.non_finite(), 1u);
  EXPECT_EQ(c.non_increasing(), 2u);
  const auto w = joined(c);
  EXPECT_NE(w.find("walk.rawlog: 1 IMU samples with NaN or Inf skipped (the first is sample 1)"),
            std::string::npos)
      << w;
  EXPECT_NE(w.find("2 IMU samples whose time does not increase skipped (the first is sample 3)"),
            std::string::npos)
      << w;
}

TEST(SampleChecks, ReportsARateChangeWithItsPlace) {
  SampleChecks c("walk.rawlog");
  double t = 100.0;
  for (int i = 0; i < 300; ++i) c.accept(at(t += 0.01));  // 100 Hz: samples 0..299
  for (int i = 0; i < 300; ++i) c.accept(at(t += 0.02));  // then 50 Hz
  EXPECT_EQ(c.rate_changes(), 1u);
  EXPECT_EQ(c.gaps(), 0u);
  const auto w = joined(c);
  EXPECT_NE(w.find("walk.rawlog: the sample rate changes from 100 Hz to 50 Hz at sample 299 "
                   "(t = 103.00)"),
            std::string::npos)
      << w;
}

TEST(SampleChecks, JitterAndSingleDropoutsAreNoRateChange) {
  SampleChecks c("walk.rawlog");
  std::mt19937 rng(3);
  // +-20 % jitter around 10 ms (within the 25 % tolerance except by chance agreement), plus a
  // dropped sample every 100: neither is a new rate.
  std::uniform_real_distribution<double> jitter(-0.002, 0.002);
  double t = 0.0;
  for (int i = 0; i < 5000; ++i) {
    t += 0.01 + jitter(rng) + (i % 100 == 99 ? 0.01 : 0.0);
    c.accept(at(t));
  }
  EXPECT_EQ(c.rate_changes(), 0u) << joined(c);
}

TEST(SampleChecks, AGapIsAGapNotARateChange) {
  SampleChecks c("walk.rawlog");
  double t = 0.0;
  for (int i = 0; i < 200; ++i) c.accept(at(t += 0.01));
  c.accept(at(t += 10.0));
  for (int i = 0; i < 200; ++i) c.accept(at(t += 0.01));
  EXPECT_EQ(c.gaps(), 1u);
  EXPECT_EQ(c.rate_changes(), 0u);
}

}  // namespace
}  // namespace spinpdr::pipeline
