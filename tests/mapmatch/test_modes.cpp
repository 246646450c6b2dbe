// The filter's own confidence: modes of a cloud, and when it calls itself converged.
#include "spinpdr/mapmatch/modes.h"

#include <gtest/gtest.h>

namespace spinpdr::mapmatch {
namespace {

// Two rooms 10 m high, 0.25 m cells: x in [0, 10] and x in [20, 40] (twice the area), walls
// everywhere else.
OccupancyBitmap two_rooms() {
  OccupancyBitmap m;
  m.width = 168;
  m.height = 48;
  m.x_min_m = m.y_min_m = -1.0;
  m.resolution_m = 0.25;
  m.blocked.assign(static_cast<std::size_t>(m.width * m.height), 1);
  for (int cy = 0; cy < m.height; ++cy)
    for (int cx = 0; cx < m.width; ++cx) {
      const double x = -1.0 + (cx + 0.5) * 0.25, y = -1.0 + (cy + 0.5) * 0.25;
      const bool room = y > 0.0 && y < 10.0 && ((x > 0.0 && x < 10.0) || (x > 20.0 && x < 40.0));
      if (room) m.blocked[static_cast<std::size_t>(cy * m.width + cx)] = 0;
    }
  return m;
}

FilterParams params() {
  FilterParams p;
  p.particles = 6000;
  p.seed = 7;
  return p;
}

TEST(ModeFinder, AUniformCloudHasOneModePerRoomInProportionToItsArea) {
  const auto map = two_rooms();
  ParticleFilter pf(params(), map);
  pf.reset_uniform(0.0, 0.0);
  ModeFinder finder(map, params());
  const auto c = finder.find(pf);
  EXPECT_EQ(c.modes, 2u);
  EXPECT_NEAR(c.main.weight, 2.0 / 3.0, 0.03);
  EXPECT_NEAR(c.main.x_m, 30.0, 0.5);
  EXPECT_NEAR(c.main.y_m, 5.0, 0.5);
  // Uniform over 20 m x 10 m: RMS distance from the centre sqrt((20^2 + 10^2) / 12).
  EXPECT_NEAR(c.main.spread_m, std::sqrt(500.0 / 12.0), 0.2);
  ASSERT_TRUE(c.second);
  EXPECT_NEAR(c.second->weight, 1.0 / 3.0, 0.03);
  EXPECT_NEAR(c.second->x_m, 5.0, 0.5);
  EXPECT_FALSE(c.converged);
  EXPECT_EQ(c.particles, 6000u);
}

TEST(ModeFinder, ATightCloudIsOneConvergedMode) {
  const auto map = two_rooms();
  auto p = params();
  p.start_spread_m = 0.3;
  ParticleFilter pf(p, map);
  pf.reset_at(0.0, 5.0, 5.0, 0.0);
  ModeFinder finder(map, p);
  const auto c = finder.find(pf);
  EXPECT_EQ(c.modes, 1u);
  EXPECT_NEAR(c.main.weight, 1.0, 1e-9);
  EXPECT_LT(c.main.spread_m, 0.6);
  EXPECT_FALSE(c.second);
  EXPECT_TRUE(c.converged);
  // The same cloud with a stricter spread limit is not converged: the limit is used.
  p.converged_spread_m = 0.1;
  EXPECT_FALSE(ModeFinder(map, p).find(pf).converged);
  // A finder is reused step after step: the second call sees the same cloud.
  EXPECT_EQ(finder.find(pf).modes, 1u);
  // Errors its priors make unlikely: settled, but not converged. The finder's priors put the
  // map 30 deg from where the cloud's biases are (0 +- 5 deg), beyond twice bias_spread_deg;
  // with priors wide enough for it (30 < 2 x 16) it is converged again.
  EXPECT_TRUE(c.settled);
  EXPECT_TRUE(c.plausible);
  p.converged_spread_m = params().converged_spread_m;
  p.heading_offset_deg = 30.0;
  const auto implausible = ModeFinder(map, p).find(pf);
  EXPECT_TRUE(implausible.settled);
  EXPECT_FALSE(implausible.plausible);
  EXPECT_FALSE(implausible.converged);
  p.bias_spread_deg = 16.0;
  EXPECT_TRUE(ModeFinder(map, p).find(pf).converged);
}

TEST(ConvergedStep, IsTheFirstStepThatStaysConvergedLongEnough) {
  std::vector<Confidence> v(40);
  for (std::size_t k = 0; k < v.size(); ++k) {
    v[k].step = k;
    v[k].converged = k >= 5 && k != 9;
  }
  EXPECT_EQ(converged_step(v, 20), 10u);
  EXPECT_FALSE(converged_step(v, 30));  // 30 steps left from step 10: not more than 30
  v.back().converged = false;
  EXPECT_FALSE(converged_step(v, 0));
}

}  // namespace
}  // namespace spinpdr::mapmatch
