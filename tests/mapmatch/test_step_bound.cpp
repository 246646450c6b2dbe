// max_step_m: a PDR step no walker makes (the step-length model failing, as on
// building_walk.ini's sharp turns while the simulated walker took them at full speed, where
// acceleration spikes gave 5-18 m steps) must not throw the whole cloud through a wall;
// without the bound it does (issue 24, item 2).
#include <gtest/gtest.h>

#include <cmath>

#include "spinpdr/mapmatch/grid.h"
#include "spinpdr/mapmatch/particle_filter.h"

namespace spinpdr::mapmatch {
namespace {

// A dead-end corridor 1.6 m wide (0.1 m cells): free for x in [0, 10], y in [0, 1.6], inside
// a 14 m x 6 m grid; everything else is wall.
OccupancyBitmap dead_end() {
  OccupancyBitmap m;
  m.width = 140;
  m.height = 60;
  m.x_min_m = m.y_min_m = -2.0;
  m.resolution_m = 0.1;
  m.blocked.assign(static_cast<std::size_t>(m.width * m.height), 1);
  for (int cy = 0; cy < m.height; ++cy)
    for (int cx = 0; cx < m.width; ++cx) {
      const double x = -2.0 + (cx + 0.5) * 0.1, y = -2.0 + (cy + 0.5) * 0.1;
      if (x > 0.0 && x < 10.0 && y > 0.0 && y < 1.6)
        m.blocked[static_cast<std::size_t>(cy * m.width + cx)] = 0;
    }
  return m;
}

struct Walk {
  std::vector<StepInput> steps;
  double end_x_m = 0.0;  ///< where the walker really ends, on y = 0.8
};

// 12 steps of 0.7 m east to x = 8.9, a turn-around step of 0.4 m that PDR reports as
// `turn_step_m` long (east), and 12 steps back west to x = 0.9.
Walk turn_in_dead_end(double turn_step_m) {
  Walk w;
  double t = 0.0;
  for (int i = 0; i < 12; ++i) w.steps.push_back({t += 0.6, 0.7, 0.0, std::nullopt});
  w.steps.push_back({t += 0.6, turn_step_m, 0.0, std::nullopt});
  for (int i = 0; i < 12; ++i) w.steps.push_back({t += 0.6, 0.7, M_PI, std::nullopt});
  w.end_x_m = 0.5 + 12 * 0.7 + 0.4 - 12 * 0.7;
  return w;
}

FilterParams params() {
  FilterParams p;
  p.enabled = true;
  p.particles = 1000;
  p.seed = 3;
  return p;
}

ParticleFilter run(const FilterParams& p, const OccupancyBitmap& map, const Walk& w) {
  ParticleFilter pf(p, map);
  pf.reset_at(0.0, 0.5, 0.8, 0.0);
  for (const auto& s : w.steps) pf.step(s);
  return pf;
}

TEST(StepBound, AStepNoWalkerMakesDoesNotKillTheCloud) {
  const auto map = dead_end();
  const auto w = turn_in_dead_end(9.0);  // 9 m east from x = 8.9: through the end wall
  const auto pf = run(params(), map, w);
  EXPECT_TRUE(pf.reseeds().empty());
  const auto& e = pf.estimates().back();
  EXPECT_LT(std::hypot(e.x_m - w.end_x_m, e.y_m - 0.8), 0.6);
  EXPECT_EQ(count_wall_crossings(map, pf.smoothed()), 0u);
}

TEST(StepBound, ZeroIsTheOldUnboundedModelThatReseeds) {
  const auto map = dead_end();
  auto p = params();
  p.max_step_m = 0.0;
  EXPECT_FALSE(run(p, map, turn_in_dead_end(9.0)).reseeds().empty());
}

TEST(StepBound, OrdinaryStepsGiveTheSameFilterWithAndWithoutTheBound) {
  // No step over the bound: the same draws, the same estimates (the bound costs nothing).
  const auto map = dead_end();
  const auto w = turn_in_dead_end(0.4);
  auto p = params();
  const auto bounded = run(p, map, w);
  p.max_step_m = 0.0;
  const auto unbounded = run(p, map, w);
  ASSERT_EQ(bounded.estimates().size(), unbounded.estimates().size());
  for (std::size_t k = 0; k < bounded.estimates().size(); ++k) {
    EXPECT_EQ(bounded.estimates()[k].x_m, unbounded.estimates()[k].x_m);
    EXPECT_EQ(bounded.estimates()[k].y_m, unbounded.estimates()[k].y_m);
  }
}

}  // namespace
}  // namespace spinpdr::mapmatch
