// Prefetch: what the consumer sees must not depend on the producer's thread or its timing.
#include "spinpdr/pipeline/prefetch.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace spinpdr::pipeline {
namespace {

TEST(Prefetch, HandsOverEveryValueInOrder) {
  // Batches of 7, at most 2 ahead: the producer blocks many times on the way.
  Prefetch<int> p(
      [](const Prefetch<int>::Emit& emit) {
        for (int i = 0; i < 10000; ++i)
          if (!emit(int(i))) return;
      },
      7, 2);
  std::vector<int> got;
  for (int v; p.next(v);) got.push_back(v);
  ASSERT_EQ(got.size(), 10000u);
  for (int i = 0; i < 10000; ++i) ASSERT_EQ(got[static_cast<std::size_t>(i)], i);
  int v = -1;
  EXPECT_FALSE(p.next(v));  // and stays at its end
}

TEST(Prefetch, RethrowsTheProducersErrorAfterItsValues) {
  Prefetch<int> p(
      [](const Prefetch<int>::Emit& emit) {
        for (int i = 0; i < 25; ++i) emit(int(i));
        throw std::runtime_error("line 26 is malformed");
      },
      10, 1);
  int n = 0;
  try {
    for (int v; p.next(v); ++n) ASSERT_EQ(v, n);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "line 26 is malformed");
  }
  EXPECT_EQ(n, 25);
}

TEST(Prefetch, AConsumerThatLeavesEarlyStopsTheProducer) {
  std::atomic<int> made{0};
  {
    Prefetch<int> p(
        [&](const Prefetch<int>::Emit& emit) {
          for (int i = 0; i < 1000000; ++i) {
            ++made;
            if (!emit(int(i))) return;
          }
        },
        16, 2);
    int v = 0;
    ASSERT_TRUE(p.next(v));
    EXPECT_EQ(v, 0);
  }  // the destructor returns only once the producer has stopped
  // At most the batches it may run ahead and the one it was filling, and one more value.
  EXPECT_LE(made.load(), 16 * 4 + 1);
}

}  // namespace
}  // namespace spinpdr::pipeline
