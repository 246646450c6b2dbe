// A walker turns sharply in short steps: a gait bounded so that the torso turns no faster than
// a person's, and the building walk's turn-backs without the acceleration spikes that a
// full-speed pivot on a tight corner gives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim_test_util.h"
#include "spinpdr/sim/gait.h"
#include "spinpdr/sim/path.h"
#include "spinpdr/sim/walker.h"

namespace spinpdr::sim {
namespace {

using V = Eigen::Vector2d;

// Out 10 m, a half turn on two corners of 0.1 m radius 0.3 m apart, and back: as in a bay of
// the building walk.
SmoothPath turn_back() {
  return SmoothPath({V(0, 0), V(10, 0), V(10, 0.3), V(0, 0.3)}, {0.1, 0.1});
}

// How many steps go through some of a corner.
int steps_in_corners(const SmoothPath& path, const std::vector<GaitStep>& steps) {
  double s = 0.0;
  int n = 0;
  for (const auto& st : steps) {
    n += path.max_curvature_1pm(s, s + st.length_m) > 0.0;
    s += st.length_m;
  }
  return n;
}

// The largest step length x sharpest curvature within it.
double largest_sweep(const SmoothPath& path, const std::vector<GaitStep>& steps) {
  double s = 0.0, most = 0.0;
  for (const auto& st : steps) {
    most = std::max(most, st.length_m * path.max_curvature_1pm(s, s + st.length_m));
    s += st.length_m;
  }
  return most;
}

// What the Walker gives its bouts.
StepBound sweep_bound(const SmoothPath& path, double budget) {
  return [&path, budget](double s) { return longest_step_m(path, s, budget); };
}

TEST(TurnBound, ATightHalfTurnIsWalkedInShortStepsThatStillCoverThePath) {
  const SmoothPath path = turn_back();
  const WalkerParams w;
  const double budget = M_PI * w.step_period_s;  // 180 deg/s
  Rng free_rng(5, RandomStream::kGait), bound_rng(5, RandomStream::kGait);
  const Gait free(w, 0.0, path.length_m(), free_rng);
  const Gait bounded(w, 0.0, path.length_m(), bound_rng, sweep_bound(path, budget));
  // Unbounded, two full steps go through the corners, at about 7 times the rate.
  EXPECT_GT(largest_sweep(path, free.steps()), 5.0 * budget);
  EXPECT_LE(steps_in_corners(path, free.steps()), 2);
  EXPECT_LE(largest_sweep(path, bounded.steps()), budget * (1 + 1e-6));
  EXPECT_GE(steps_in_corners(path, bounded.steps()), 4);
  double sum = 0.0, shortest = 1e9;
  for (const auto& st : bounded.steps())
    sum += st.length_m, shortest = std::min(shortest, st.length_m);
  EXPECT_NEAR(sum, path.length_m(), 1e-6);
  EXPECT_GT(shortest, 0.0);
  // The steps on the straights keep the walker's length: added steps make up for the cut ones.
  double straight = 0.0;
  for (std::size_t k = 1; k <= 8; ++k) straight += bounded.steps()[k].length_m;
  EXPECT_NEAR(straight / 8, w.step_length_m, 0.05);
  // And the walker never goes backwards along the path.
  double last = -1.0;
  for (double t = bounded.start_s(); t < bounded.end_s(); t += 0.005) {
    const double s = bounded.at(t).s_m.v;
    EXPECT_GE(s, last - 1e-9) << t;
    last = s;
  }
}

TEST(TurnBound, AGentleRouteIsWalkedExactlyAsWithoutTheBound) {
  // Corners of 1.5 m: a 0.7 m step sweeps at most 0.9 rad, far inside the budget, and the
  // gait (its random draws too) is the unbounded one.
  const SmoothPath path({V(0, 0), V(20, 0), V(20, 20), V(0, 20)}, {1.5, 1.5});
  Rng a(9, RandomStream::kGait), b(9, RandomStream::kGait);
  const Gait free(WalkerParams{}, 0.0, path.length_m(), a);
  const Gait bounded(WalkerParams{}, 0.0, path.length_m(), b, sweep_bound(path, M_PI * 0.58));
  ASSERT_EQ(free.steps().size(), bounded.steps().size());
  for (std::size_t k = 0; k < free.steps().size(); ++k) {
    EXPECT_EQ(free.steps()[k].length_m, bounded.steps()[k].length_m);
    EXPECT_EQ(free.steps()[k].t_s, bounded.steps()[k].t_s);
  }
}

TEST(TurnBound, ARouteTooSharpToWalkIsAnErrorNotAWalkThatStopsShort) {
  // A bound of a tenth of a millimetre a step would need 100000 steps for 10 m.
  Rng rng(1, RandomStream::kGait);
  try {
    const Gait g(WalkerParams{}, 0.0, 10.0, rng, [](double) { return 1e-4; });
    FAIL() << "walked " << g.steps().size() << " steps";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("max_turn_rate_dps"), std::string::npos) << e.what();
  }
}

// The largest |specific force| while walking.
double peak_force(const Scenario& sc) {
  const World world = build_world(sc);
  ImuErrorModel errors = make_error_model(sc);
  double peak = 0.0;
  const double t0 = world.walker->walk_start_s(), t1 = world.walker->walk_end_s();
  generate_samples(sc, world, errors, [&](const SimSample& s) {
    if (s.imu.t_s > t0 && s.imu.t_s < t1) peak = std::max(peak, s.imu.acc_mps2.norm());
  });
  return peak;
}

TEST(TurnBound, TheBuildingWalkTurnsBackWithoutAccelerationSpikes) {
  // Its bays end in turn-backs on corners the planner shrinks to fit, some to centimetres.
  // Walked at full speed those gave |a| peaks of over 100 m/s^2 (the torso's yaw rate on the
  // sensor's lever arm); the steps elsewhere peak under 25. 30 m/s^2 leaves room for noise.
  const Scenario bounded = test::load("building_walk");
  EXPECT_LT(peak_force(bounded), 30.0);
  const Scenario free = test::load("building_walk", {"walker.max_turn_rate_dps=0"});
  EXPECT_GT(peak_force(free), 60.0) << "the unbounded walk no longer spikes: this checks nothing";
}

}  // namespace
}  // namespace spinpdr::sim
