#include "spinpdr/core/angles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace spinpdr::core {
namespace {

TEST(Angles, WrapPi) {
  EXPECT_NEAR(wrap_pi(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrap_pi(-M_PI), M_PI, 1e-12);
}

TEST(Angles, WrapPiKeepsBothEndsOfTheIntervalApart) {
  // (-pi, pi]: pi stays, -pi becomes pi, and the doubles just inside either end stay.
  EXPECT_EQ(wrap_pi(M_PI), M_PI);
  EXPECT_EQ(wrap_pi(-M_PI), M_PI);
  const double above_minus_pi = std::nextafter(-M_PI, 0.0);
  EXPECT_EQ(wrap_pi(above_minus_pi), above_minus_pi);
  const double below_pi = std::nextafter(M_PI, 0.0);
  EXPECT_EQ(wrap_pi(below_pi), below_pi);
  EXPECT_EQ(wrap_pi(0.0), 0.0);
  // Just outside either end: into the interval, next to the other end.
  const double wrapped_above = wrap_pi(std::nextafter(M_PI, 4.0));
  EXPECT_GT(wrapped_above, -M_PI);
  EXPECT_NEAR(wrapped_above, -M_PI, 1e-15);
  const double wrapped_below = wrap_pi(std::nextafter(-M_PI, -4.0));
  EXPECT_LE(wrapped_below, M_PI);
  EXPECT_NEAR(wrapped_below, M_PI, 1e-15);
}

TEST(Angles, WrapPiOfLargeMultiples) {
  for (const double turns : {1.0, 2.0, 10.0, 1e3, 1e6}) {
    const double full = turns * 2.0 * M_PI;
    // Up to a few roundings of the argument itself.
    const double tolerance = 4.0 * std::numeric_limits<double>::epsilon() * (full + 1.0);
    EXPECT_NEAR(wrap_pi(full), 0.0, tolerance) << turns;
    EXPECT_NEAR(wrap_pi(full + 0.5), 0.5, tolerance) << turns;
    EXPECT_NEAR(wrap_pi(-full - 0.5), -0.5, tolerance) << turns;
  }
  // Odd multiples of pi land at one end, inside the interval.
  for (const double k : {3.0, -3.0, 101.0, -101.0}) {
    const double w = wrap_pi(k * M_PI);
    EXPECT_GT(w, -M_PI) << k;
    EXPECT_NEAR(std::abs(w), M_PI, 1e-12) << k;
  }
  for (double a = -1e7; a <= 1e7; a += 12345.678) {
    const double w = wrap_pi(a);
    EXPECT_GT(w, -M_PI) << a;
    EXPECT_LE(w, M_PI) << a;
    EXPECT_NEAR(std::remainder(w - a, 2.0 * M_PI), 0.0, 1e-8) << a;
  }
}

TEST(Angles, WrapPiPassesNanOn) {
  // A heading difference without a heading is NaN, and stays NaN through the wrap.
  EXPECT_TRUE(std::isnan(wrap_pi(NAN)));
}

TEST(Angles, DegreeConstantsAreInverses) {
  EXPECT_DOUBLE_EQ(180.0 * kDegToRad, M_PI);
  EXPECT_DOUBLE_EQ(M_PI * kRadToDeg, 180.0);
  EXPECT_DOUBLE_EQ(kDegToRad * kRadToDeg, 1.0);
}

}  // namespace
}  // namespace spinpdr::core
