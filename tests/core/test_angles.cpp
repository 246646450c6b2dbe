#include "spinpdr/core/angles.h"

#include <gtest/gtest.h>

#include <cmath>

namespace spinpdr::core {
namespace {

TEST(Angles, WrapPi) {
  EXPECT_NEAR(wrap_pi(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrap_pi(-M_PI), M_PI, 1e-12);
}

}  // namespace
}  // namespace spinpdr::core
