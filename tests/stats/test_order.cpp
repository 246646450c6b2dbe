#include "spinpdr/stats/order.h"

#include <gtest/gtest.h>

namespace spinpdr::stats {
namespace {

TEST(Order, QuantileInterpolatesBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(*quantile({4, 1, 3, 2}, 0.75), 3.25);  // position 2.25 of 0..3
  EXPECT_DOUBLE_EQ(*quantile({5}, 0.75), 5.0);
  EXPECT_FALSE(quantile({}, 0.5));
}

TEST(Order, MedianOfAnEvenCountIsTheMeanOfTheMiddleTwo) {
  EXPECT_DOUBLE_EQ(*median({7, 1, 3}), 3.0);
  EXPECT_DOUBLE_EQ(*median({4, 1, 10, 2}), 3.0);
  EXPECT_FALSE(median({}));
}

}  // namespace
}  // namespace spinpdr::stats
