// Snapping a finished walk's straight steps to the building's grid: the grid's orientation
// from the walk, which steps are straight and snapped, and the correction between knots. The
// walks are written here step by step, with known heading errors.
#include "spinpdr/pdr/grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "spinpdr/config/ini.h"
#include "spinpdr/core/angles.h"

namespace spinpdr::pdr {
namespace {

constexpr double kDeg = M_PI / 180.0;

// `count` steps of 0.7 m, 0.5 s apart, heading `psi_deg`, appended after the last.
void walk(std::vector<StepHeading>& steps, int count, double psi_deg) {
  for (int i = 0; i < count; ++i) {
    const double t = steps.empty() ? 100.0 : steps.back().t_s + 0.5;
    steps.push_back({t, core::wrap_pi(psi_deg * kDeg), 0.7});
  }
}

TEST(StraightSteps, AStepIsStraightWhenItsNeighboursHeadWithinTheLimit) {
  std::vector<StepHeading> steps;
  walk(steps, 6, 20.0);
  walk(steps, 6, 110.0);  // a 90 deg corner between steps 5 and 6
  const auto straight = straight_steps(steps, GridParams{});  // 2 steps either side, 10 deg
  const std::vector<bool> expected = {true,  true,  true, true, false, false,
                                      false, false, true, true, true,  true};
  EXPECT_EQ(straight, expected);
  // One step alone has no neighbour to agree with.
  EXPECT_EQ(straight_steps({{0.0, 0.0, 0.7}}, GridParams{}), std::vector<bool>{false});
  EXPECT_TRUE(straight_steps({}, GridParams{}).empty());
}

TEST(SnapToGrid, FindsTheGridFromTheWalkAndPutsEachStraightStretchOnIt) {
  // A loop on a grid at 20 deg, each leg with its own heading error (as a magnetometer's
  // deviation would give), and one leg 30 deg off the grid that must stay off it.
  std::vector<StepHeading> steps;
  const double legs_deg[][2] = {{20.0, 4.0},
                                {110.0, -3.0},
                                {200.0, 2.0},
                                {260.0, 0.0},
                                {290.0, -4.0}};  // {heading without error, error}
  for (const auto& leg : legs_deg) walk(steps, 12, leg[0] + leg[1]);
  const auto straight = straight_steps(steps, GridParams{});
  const auto snap = snap_to_grid(steps, GridParams{});
  ASSERT_TRUE(snap.grid_rad);
  // Each end leg keeps 10 straight steps, each middle one 8 (2 lost either side of a corner).
  EXPECT_EQ(snap.straight_steps, 44u);
  // Over the on-grid legs' straight steps the errors average to 20 - 19.775 deg: the mean of
  // 4 x psi weighted 10, 8, 8, 10, worked out by hand. The off-grid leg would pull it to
  // 16.6 deg if it voted.
  EXPECT_NEAR(*snap.grid_rad / kDeg, 19.775, 0.001);
  EXPECT_EQ(snap.t_s.size(), 36u);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (!straight[i] || i / 12 == 3) continue;
    const double corrected = core::wrap_pi(steps[i].psi_rad + snap.at(steps[i].t_s));
    EXPECT_NEAR(std::remainder(corrected - *snap.grid_rad, M_PI / 2.0), 0.0, 1e-12) << i;
  }
  // The off-grid leg takes the correction between the knots either side of it (the last
  // straight step before it, 33, and the first after, 50: -2.2 and +3.8 deg), so it keeps its
  // heading relative to theirs.
  const double before = snap.at(steps[33].t_s), after = snap.at(steps[50].t_s);
  EXPECT_NEAR(before, -(2.0 + 0.225) * kDeg, 0.001 * kDeg);
  EXPECT_NEAR(after, (4.0 - 0.225) * kDeg, 0.001 * kDeg);
  for (std::size_t i = 34; i < 50; ++i) {
    EXPECT_GT(snap.at(steps[i].t_s), before) << i;
    EXPECT_LT(snap.at(steps[i].t_s), after) << i;
  }
}

TEST(SnapToGrid, EightDirectionsSnapTheDiagonalToo) {
  std::vector<StepHeading> steps;
  for (const double psi : {20.0 + 3.0, 65.0 - 2.0, 110.0 + 1.0}) walk(steps, 10, psi);
  GridParams p;
  p.directions = 8;
  const auto snap = snap_to_grid(steps, p);
  ASSERT_TRUE(snap.grid_rad);
  // The errors weighted by the legs' 8, 6 and 8 straight steps: 20.909 deg; the circular
  // mean of 8 x errors of up to 24 deg is 0.011 deg from that arithmetic one.
  EXPECT_NEAR(*snap.grid_rad / kDeg, 20.0 + (8 * 3.0 - 6 * 2.0 + 8 * 1.0) / 22.0, 0.02);
  EXPECT_EQ(snap.t_s.size(), snap.straight_steps);  // every straight step is near a direction
  p.directions = 4;
  EXPECT_LT(snap_to_grid(steps, p).t_s.size(), snap.straight_steps);  // 4: the diagonal is not
}

TEST(SnapToGrid, NoStraightStepMeansNoGridAndNoCorrection) {
  std::vector<StepHeading> steps;
  for (int i = 0; i < 20; ++i) walk(steps, 1, 15.0 * i);  // turning all the way
  const auto snap = snap_to_grid(steps, GridParams{});
  EXPECT_FALSE(snap.grid_rad);
  EXPECT_TRUE(snap.t_s.empty());
  EXPECT_EQ(snap.at(110.0), 0.0);
  EXPECT_FALSE(snap_to_grid({}, GridParams{}).grid_rad);
}

TEST(GridSnap, InterpolatesBetweenKnotsAndHoldsBeyondThem) {
  GridSnap s;
  s.t_s = {10.0, 20.0};
  s.correction_rad = {0.1, -0.1};
  EXPECT_DOUBLE_EQ(s.at(5.0), 0.1);
  EXPECT_DOUBLE_EQ(s.at(15.0), 0.0);
  EXPECT_DOUBLE_EQ(s.at(17.5), -0.05);
  EXPECT_DOUBLE_EQ(s.at(25.0), -0.1);
}

TEST(GridParams, LoadsTheSectionAndRejectsWhatItCannotUse) {
  const auto p = GridParams::load(config::Ini::parse(
      "[gridded]\ndirections = 8\nstraight_steps = 3\nstraight_deg = 6\nmax_error_deg = 12\n",
      "t.ini", "."));
  EXPECT_EQ(p.directions, 8);
  EXPECT_EQ(p.straight_steps, 3);
  EXPECT_DOUBLE_EQ(p.straight_deg, 6.0);
  EXPECT_DOUBLE_EQ(p.max_error_deg, 12.0);
  for (const char* bad : {"directions = 6", "straight_steps = 0", "max_error_deg = 50",
                          "max_error = 10", "straight_deg = 5x"})
    EXPECT_THROW(
        GridParams::load(config::Ini::parse(std::string("[gridded]\n") + bad + "\n", "t.ini", ".")),
        config::ConfigError)
        << bad;
}

}  // namespace
}  // namespace spinpdr::pdr
