// The particle filter on small synthetic plans: walls constrain a biased PDR track, the
// smoothed track never crosses a wall, all-dead clouds are re-seeded without NaN, uniform
// starts localise, and everything is deterministic for a seed.
#include "spinpdr/mapmatch/particle_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "spinpdr/mapmatch/pdr_errors.h"

namespace spinpdr::mapmatch {
namespace {

constexpr double kDeg = M_PI / 180.0;

// An L-shaped corridor 1.6 m wide (0.1 m cells): east along y in [0, 1.6] for x in [0, 20],
// then north along x in [18.4, 20] up to y = 20. Everything else is wall.
OccupancyBitmap l_corridor() {
  OccupancyBitmap m;
  m.width = m.height = 240;
  m.x_min_m = m.y_min_m = -2.0;
  m.resolution_m = 0.1;
  m.blocked.assign(240 * 240, 1);
  for (int cy = 0; cy < 240; ++cy)
    for (int cx = 0; cx < 240; ++cx) {
      const double x = -2.0 + (cx + 0.5) * 0.1, y = -2.0 + (cy + 0.5) * 0.1;
      const bool east = x > 0.0 && x < 20.0 && y > 0.0 && y < 1.6;
      const bool north = x > 18.4 && x < 20.0 && y > 0.0 && y < 20.0;
      if (east || north) m.blocked[static_cast<std::size_t>(cy * 240 + cx)] = 0;
    }
  return m;
}

struct Walk {
  std::vector<StepInput> steps;  ///< what PDR reports
  core::Track truth;             ///< where the walker was, start first
};

// The true walk along the corridor's centre line (0.7 m steps), reported by a PDR whose
// heading is off by `bias_deg` and whose steps are `scale` times too long.
Walk corridor_walk(double bias_deg, double scale) {
  Walk w;
  double x = 0.5, y = 0.8, t = 0.0;
  w.truth.push_back({t, {x, y, 0.0}});
  auto go = [&](double heading, int n) {
    for (int i = 0; i < n; ++i) {
      t += 0.6;
      x += 0.7 * std::cos(heading);
      y += 0.7 * std::sin(heading);
      w.truth.push_back({t, {x, y, heading}});
      w.steps.push_back({t, 0.7 * scale, heading + bias_deg * kDeg, std::nullopt});
    }
  };
  go(0.0, 27);         // to x = 19.4
  go(M_PI / 2.0, 25);  // to y = 18.3
  return w;
}

FilterParams params(int particles, int seed) {
  FilterParams p;
  p.enabled = true;
  p.particles = particles;
  p.seed = seed;
  p.bias_spread_deg = 8.0;
  p.scale_spread = 0.12;
  return p;
}

double distance(const Estimate& e, const core::TimedPose& p) {
  return std::hypot(e.x_m - p.pose.x(), e.y_m - p.pose.y());
}

TEST(ParticleFilter, KeepsABiasedTrackInTheCorridorAndLearnsTheErrors) {
  const auto map = l_corridor();
  // 6 degrees of bias and 8 % long steps: dead reckoning alone ends about 2.8 m off.
  const auto walk = corridor_walk(6.0, 1.08);
  ParticleFilter pf(params(1000, 3), map);
  pf.reset_at(0.0, 0.5, 0.8, walk.steps.front().heading_rad);
  for (const auto& s : walk.steps) pf.step(s);
  ASSERT_EQ(pf.steps(), walk.steps.size());
  const auto& est = pf.estimates();
  // Before the turn only the corridor's walls constrain the cloud: the cross-track error
  // stays within the half-width (0.8 m), the along-track one is the scale's to lose (8 % of
  // 19 m). The turn pins the along-track position and with it the scale: in the corner
  // square both coordinates are within the half-width (0.8 * sqrt 2 = 1.13 m), a few steps
  // up the north leg the estimate is within the half-width of the truth.
  for (std::size_t k = 0; k < est.size(); ++k) {
    if (k <= 27)
      EXPECT_LT(std::abs(est[k].y_m - walk.truth[k].pose.y()), 0.8) << k;
    else if (k <= 31)
      EXPECT_LT(distance(est[k], walk.truth[k]), 1.13) << k;
    else
      EXPECT_LT(distance(est[k], walk.truth[k]), 0.8) << k;
  }
  EXPECT_LT(distance(est.back(), walk.truth.back()), 0.6);
  // The filter learnt the errors: the bias within 3 degrees of -6, the scale within 5 % of
  // 1/1.08 (the heading noise and a 45 m walk leave about that much).
  EXPECT_NEAR(est.back().bias_rad / kDeg, -6.0, 3.0);
  EXPECT_NEAR(est.back().scale, 1.0 / 1.08, 0.05);
  EXPECT_TRUE(pf.reseeds().empty());
  // In [perturb]'s terms: the PDR's steps 8 % long, its heading 6 degrees off.
  const auto e = pdr_errors(est.back(), 0.0);
  EXPECT_NEAR(e.step_scale, 1.08, 0.06);
  EXPECT_NEAR(e.heading_bias_deg, 6.0, 3.0);
  // The cloud's spreads start at the priors' (1000 draws: within about 5 %) and narrow as the
  // walls rule hypotheses out.
  EXPECT_NEAR(est.front().scale_sd, 0.12, 0.01);
  EXPECT_NEAR(est.front().bias_sd_rad / kDeg, 8.0, 0.6);
  EXPECT_LT(est.back().scale_sd, 0.5 * est.front().scale_sd);
  EXPECT_LT(est.back().bias_sd_rad, 0.5 * est.front().bias_sd_rad);
  EXPECT_GT(e.step_scale_sd, 0.0);
  EXPECT_GT(e.heading_bias_sd_deg, 0.0);
}

// A map turned half round against the PDR's frame (heading_offset_deg = 180): the particles'
// biases lie on both sides of +-180 degrees, and their mean is still the one near 180.
TEST(ParticleFilter, LearnsTheBiasOfAMapTurnedHalfRound) {
  const auto map = l_corridor();
  auto walk = corridor_walk(6.0, 1.08);
  for (auto& s : walk.steps) s.heading_rad -= M_PI;  // the PDR frame, the map's minus 180 deg
  auto p = params(1000, 3);
  p.heading_offset_deg = 180.0;
  ParticleFilter pf(p, map);
  pf.reset_at(0.0, 0.5, 0.8, walk.steps.front().heading_rad);
  for (const auto& s : walk.steps) pf.step(s);
  const auto& est = pf.estimates();
  EXPECT_LT(distance(est.back(), walk.truth.back()), 0.6);
  EXPECT_NEAR(std::cos(est.front().bias_rad), -1.0, 0.01);
  EXPECT_NEAR(est.front().bias_sd_rad / kDeg, 8.0, 0.6);
  const auto e = pdr_errors(est.back(), 180.0);
  EXPECT_NEAR(e.heading_bias_deg, 6.0, 3.0);
  EXPECT_LT(e.heading_bias_sd_deg, 4.0);
  EXPECT_TRUE(pf.reseeds().empty());
}

TEST(ParticleFilter, TheSmoothedTrackNeverCrossesAWall) {
  const auto map = l_corridor();
  const auto walk = corridor_walk(6.0, 1.08);
  ParticleFilter pf(params(500, 5), map);
  pf.reset_at(0.0, 0.5, 0.8, walk.steps.front().heading_rad);
  for (const auto& s : walk.steps) pf.step(s);
  const auto smooth = pf.smoothed();
  ASSERT_EQ(smooth.size(), walk.truth.size());
  EXPECT_EQ(count_wall_crossings(map, smooth), 0u);
  for (std::size_t k = 0; k < smooth.size(); ++k) {
    EXPECT_NEAR(smooth[k].t_s, walk.truth[k].t_s, 1e-12);
    EXPECT_LT(std::hypot(smooth[k].pose.x() - walk.truth[k].pose.x(),
                         smooth[k].pose.y() - walk.truth[k].pose.y()),
              1.0)
        << k;
  }
  // The weighted mean, on the other hand, may cut the corner: the smoother is the one with
  // the guarantee. (No assertion on the mean's crossings.)
}

// After a resampling every weight is the same, so "the heaviest final particle" would be any
// one of them. The smoother picks the lineage closest to the smoothing mean instead: its end
// lies well inside the final cloud, not somewhere along the corridor's open length.
TEST(ParticleFilter, TheSmoothedTrackEndsInsideTheFinalCloud) {
  const auto map = l_corridor();
  const auto walk = corridor_walk(6.0, 1.08);
  for (int seed = 1; seed <= 8; ++seed) {
    // The process noise these figures were measured with (the defaults before issue 24): a
    // noisier cloud, whose lineages wander further from its mean.
    auto p = params(500, seed);
    p.heading_sigma_deg = 2.0;
    p.length_sigma = 0.05;
    p.bias_walk_deg = 0.2;
    p.scale_walk = 0.003;
    ParticleFilter pf(p, map);
    pf.reset_at(0.0, 0.5, 0.8, walk.steps.front().heading_rad);
    for (const auto& s : walk.steps) pf.step(s);
    const Estimate& end = pf.estimates().back();
    const auto smooth = pf.smoothed();  // by value: a reference into it must outlive it
    const auto& last = smooth.back().pose;
    // Half the cloud's RMS radius: a particle drawn at random is about one radius from the
    // mean (the first survivor of flat weights ended 0.68-2.3 radii away on these seeds; the
    // lineage closest to the smoothing mean ends 0.03-0.31 radii away).
    EXPECT_LT(std::hypot(last.x() - end.x_m, last.y() - end.y_m), 0.5 * end.spread_m)
        << "seed " << seed << ", cloud radius " << end.spread_m << " m";
  }
}

// A last step that kills much of the cloud (it ends 0.2 m short of the corridor's end wall)
// makes the filter resample after it: the particles are then copies, no longer in the order of
// the last ancestry layer, and the smoother must still end on a particle that survived.
TEST(ParticleFilter, TheSmoothedTrackSurvivesAResamplingAtTheLastStep) {
  const auto map = l_corridor();
  auto walk = corridor_walk(6.0, 1.08);
  walk.steps.resize(27);  // the east corridor only: the walker is at x = 19.4
  walk.steps.push_back({walk.steps.back().t_s + 0.6, 0.4 * 1.08, 6.0 * kDeg, std::nullopt});
  for (int seed = 1; seed <= 8; ++seed) {
    ParticleFilter pf(params(500, seed), map);
    pf.reset_at(0.0, 0.5, 0.8, walk.steps.front().heading_rad);
    for (const auto& s : walk.steps) pf.step(s);
    EXPECT_EQ(count_wall_crossings(map, pf.smoothed()), 0u) << "seed " << seed;
  }
}

TEST(ParticleFilter, IsDeterministicForASeed) {
  const auto map = l_corridor();
  const auto walk = corridor_walk(4.0, 1.05);
  auto run = [&](int seed) {
    ParticleFilter pf(params(300, seed), map);
    pf.reset_at(0.0, 0.5, 0.8, walk.steps.front().heading_rad);
    for (const auto& s : walk.steps) pf.step(s);
    return pf.estimates();
  };
  const auto a = run(11), b = run(11), c = run(12);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].x_m, b[k].x_m);
    EXPECT_EQ(a[k].y_m, b[k].y_m);
  }
  EXPECT_NE(a.back().x_m, c.back().x_m);
}

TEST(ParticleFilter, AllDeadIsReseededWithGrowingSpreadAndNeverNaN) {
  const auto map = l_corridor();
  // PDR claims the walker went on east through the end wall at x = 20 for 10 steps.
  std::vector<StepInput> steps;
  for (int i = 1; i <= 40; ++i) steps.push_back({0.6 * i, 0.7, 0.0, std::nullopt});
  auto p = params(200, 1);
  p.bias_spread_deg = 1.0;
  p.scale_spread = 0.01;
  ParticleFilter pf(p, map);
  pf.reset_at(0.0, 0.5, 0.8, 0.0);
  for (const auto& s : steps) pf.step(s);
  const auto& r = pf.reseeds();
  ASSERT_GE(r.size(), 2u);
  // Back to back re-seeds widen the cloud.
  EXPECT_GT(r[1].spread_m, r[0].spread_m);
  EXPECT_LE(r.back().spread_m, p.reseed_max_spread_m);
  EXPECT_GE(r.front().step, 28u);  // the wall is 19.5 m = about 28 steps away
  for (const auto& e : pf.estimates())
    ASSERT_TRUE(std::isfinite(e.x_m) && std::isfinite(e.y_m) && std::isfinite(e.phi_rad));
  for (const auto& q : pf.smoothed()) ASSERT_TRUE(std::isfinite(q.pose.x()));
}

TEST(ParticleFilter, UniformStartFindsTheWalkerAfterTheTurn) {
  const auto map = l_corridor();
  const auto walk = corridor_walk(0.0, 1.0);
  auto p = params(4000, 2);
  p.init = FilterStart::uniform;
  p.bias_spread_deg = 3.0;
  // A known step scale: with an unknown one, a start further east with shorter steps would
  // reach the turn just as well, and no map of this shape could tell the two apart.
  p.scale_spread = 0.01;
  ParticleFilter pf(p, map);
  pf.reset_uniform(0.0, walk.steps.front().heading_rad);
  for (const auto& s : walk.steps) pf.step(s);
  // Before the turn the east corridor is ambiguous along its length; 10 steps after the
  // turn only one place fits (the north leg is 20 m long, the walker is 7 m up it).
  const auto& est = pf.estimates();
  for (std::size_t k = 40; k < est.size(); ++k)
    EXPECT_LT(distance(est[k], walk.truth[k]), 1.0) << k;
}

TEST(ParticleFilter, MagnetometerEvidenceCorrectsTheBias) {
  const auto map = l_corridor();
  auto walk = corridor_walk(6.0, 1.0);
  // A magnetometer heading that is right on average.
  for (std::size_t k = 0; k < walk.steps.size(); ++k)
    walk.steps[k].mag_heading_rad = walk.truth[k + 1].pose.phi();
  auto p = params(500, 4);
  p.mag_sigma_deg = 5.0;
  ParticleFilter pf(p, map);
  pf.reset_at(0.0, 0.5, 0.8, walk.steps.front().heading_rad);
  for (int k = 0; k < 10; ++k) pf.step(walk.steps[static_cast<std::size_t>(k)]);
  // Ten steps are too few for the walls to tell a 6 degree bias; the compass is not.
  EXPECT_NEAR(pf.estimates().back().bias_rad / kDeg, -6.0, 2.0);
}

FilterParams kld_params(int seed) {
  auto p = params(0, seed);
  p.kld = true;
  p.min_particles = 100;
  p.max_particles = 20000;
  return p;
}

// An open room 40 m square (0.5 m cells), walls only round its edge.
OccupancyBitmap open_room() {
  OccupancyBitmap m;
  m.width = m.height = 84;
  m.x_min_m = m.y_min_m = -1.0;
  m.resolution_m = 0.5;
  m.blocked.assign(84 * 84, 0);
  for (int c = 0; c < 84; ++c)
    for (const int e : {0, 83}) {
      m.blocked[static_cast<std::size_t>(e * 84 + c)] = 1;
      m.blocked[static_cast<std::size_t>(c * 84 + e)] = 1;
    }
  return m;
}

// The priors say how wrong PDR may be (scale_spread 0.1, bias_spread_deg 5 by default): within
// twice that a converged cloud is the walk's calibration; beyond, the cloud does not call itself
// converged (and the run says why).
TEST(PriorConflict, OnlyBeyondTwiceThePriorsSpread) {
  FilterParams p;
  Estimate e;
  e.scale = 1.0 / 1.08;  // 8 % long steps, -3 deg: well within the priors
  e.bias_rad = -3.0 * kDeg;
  EXPECT_FALSE(prior_conflict(e, p, 0));
  EXPECT_TRUE(within_priors(e, p, 0));
  e.scale = 0.74;  // the PDR's steps 35 % too long
  const auto scale = prior_conflict(e, p, 0);
  ASSERT_TRUE(scale);
  EXPECT_FALSE(within_priors(e, p, 0));
  EXPECT_NE(scale->find("PDR's steps 35.1 % too long (pdr_step_scale 1.351), beyond twice the "
                        "prior's deviation after 0 steps (scale_spread, scale_walk: 0.100)"),
            std::string::npos)
      << *scale;
  EXPECT_EQ(scale->find("PDR's heading"), std::string::npos) << *scale;
  e.scale = 1.25;  // 20 % too short: beyond 2 x 0.1 from 1 on the filter's side
  ASSERT_TRUE(prior_conflict(e, p, 0));
  EXPECT_NE(prior_conflict(e, p, 0)->find("20.0 % too short"), std::string::npos);
  // The heading against the map's offset: 90 deg turned, 15 deg more in the cloud.
  e.scale = 1.0;
  p.heading_offset_deg = 90.0;
  e.bias_rad = 105.0 * kDeg;
  const auto heading = prior_conflict(e, p, 0);
  ASSERT_TRUE(heading);
  EXPECT_NE(heading->find("PDR's heading -15.0 deg off"), std::string::npos) << *heading;
  EXPECT_FALSE(within_priors(e, p, 0));
  e.bias_rad = 99.0 * kDeg;
  EXPECT_FALSE(prior_conflict(e, p, 0));
  EXPECT_TRUE(within_priors(e, p, 0));
  p.bias_spread_deg = 4.0;  // the bound is the prior's: 2 x 4 < 9
  EXPECT_TRUE(prior_conflict(e, p, 0));
  EXPECT_FALSE(within_priors(e, p, 0));
  // The random walk widens the prior step by step: with 0.3 deg a step, sqrt(4^2 + 100 x 0.09)
  // = 5 deg after 100 steps and 7.2 after 400, so 11 deg is beyond twice the first, within the
  // second.
  p.bias_walk_deg = 0.3;
  e.bias_rad = 101.0 * kDeg;
  EXPECT_FALSE(within_priors(e, p, 100));
  EXPECT_TRUE(within_priors(e, p, 400));
  // Priors of nothing (no spread, no walk): a cloud at their centre is within them.
  FilterParams none;
  none.bias_spread_deg = none.bias_walk_deg = none.scale_spread = none.scale_walk = 0.0;
  EXPECT_TRUE(within_priors(Estimate{}, none, 400));
}

// A uniform start fills the map's histogram: all max_particles stay while the walk is
// ambiguous; after the turn has settled it, the count falls to a small share.
TEST(KldSampling, TheCountFallsOnceTheCloudHasConverged) {
  const auto map = l_corridor();
  const auto walk = corridor_walk(0.0, 1.0);
  auto p = kld_params(2);
  p.init = FilterStart::uniform;
  p.bias_spread_deg = 3.0;
  p.scale_spread = 0.01;
  ParticleFilter pf(p, map);
  pf.reset_uniform(0.0, walk.steps.front().heading_rad);
  for (const auto& s : walk.steps) pf.step(s);
  const auto& est = pf.estimates();
  EXPECT_EQ(est[1].particles, 20000u);
  // About 30 bins of 0.5 m and 10 degrees ask for some 2000 particles.
  EXPECT_LT(est.back().particles, 20000u / 5) << "the bound did not shrink the cloud";
  EXPECT_GE(est.back().particles, 100u);
  for (std::size_t k = 40; k < est.size(); ++k)
    EXPECT_LT(distance(est[k], walk.truth[k]), 1.0) << k;
  // The ancestry layers differ in size; the smoother follows them through no wall.
  EXPECT_EQ(count_wall_crossings(map, pf.smoothed()), 0u);
}

// A tight start needs few particles; walking through an open room with a poor heading
// spreads the cloud, and the bound asks for more again.
TEST(KldSampling, TheCountGrowsBackWhenTheCloudSpreads) {
  const auto map = open_room();
  auto p = kld_params(3);
  p.start_spread_m = 0.05;
  p.bias_spread_deg = 0.5;
  p.scale_spread = 0.01;
  p.heading_sigma_deg = 15.0;
  p.length_sigma = 0.3;
  ParticleFilter pf(p, map);
  pf.reset_at(0.0, 5.0, 20.0, 0.0);
  for (int k = 1; k <= 40; ++k) pf.step({0.6 * k, 0.7, 0.0, std::nullopt});
  const auto& est = pf.estimates();
  EXPECT_LT(est[2].particles, 5000u);
  EXPECT_GT(est.back().particles, 3 * est[2].particles);
  EXPECT_GT(est.back().spread_m, 4.0 * est[2].spread_m);
}

TEST(KldSampling, OffKeepsTheFixedCountAndOnIsDeterministic) {
  const auto map = l_corridor();
  const auto walk = corridor_walk(4.0, 1.05);
  ParticleFilter fixed(params(300, 11), map);
  fixed.reset_at(0.0, 0.5, 0.8, walk.steps.front().heading_rad);
  for (const auto& s : walk.steps) fixed.step(s);
  for (const auto& e : fixed.estimates()) EXPECT_EQ(e.particles, 300u);
  auto run = [&]() {
    ParticleFilter pf(kld_params(11), map);
    pf.reset_at(0.0, 0.5, 0.8, walk.steps.front().heading_rad);
    for (const auto& s : walk.steps) pf.step(s);
    return pf.estimates();
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].x_m, b[k].x_m);
    EXPECT_EQ(a[k].particles, b[k].particles);
  }
}

TEST(SystematicResample, CopiesInProportionToTheWeights) {
  const std::vector<double> w = {0.5, 0.0, 0.25, 0.125, 0.125};
  std::vector<std::uint32_t> out(8);
  systematic_resample(w, 0.5 / 8.0, out);
  // Systematic resampling gives each particle floor or ceil of N w copies; here exactly N w.
  std::vector<int> count(5, 0);
  for (const auto i : out) ++count[i];
  EXPECT_EQ(count, (std::vector<int>{4, 0, 2, 1, 1}));
  EXPECT_TRUE(std::is_sorted(out.begin(), out.end()));
}

TEST(EffectiveSampleSize, IsNForFlatAndOneForDegenerateWeights) {
  EXPECT_DOUBLE_EQ(effective_sample_size(std::vector<double>(10, 0.1)), 10.0);
  EXPECT_DOUBLE_EQ(effective_sample_size({0.0, 1.0, 0.0}), 1.0);
}

TEST(Rng, NormalHasZeroMeanAndUnitVariance) {
  ParticleFilter::Rng rng(9);
  double sum = 0.0, sq = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double v = rng.normal();
    sum += v;
    sq += v * v;
  }
  // Standard errors: 1/sqrt(n) = 0.0022 for the mean, sqrt(2/n) = 0.0032 for the variance.
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sq / n, 1.0, 0.015);
}

TEST(Rng, TabulatedNormalsAreNormal) {
  ParticleFilter::Rng rng(10);
  double sum = 0.0, sq = 0.0, z[4];
  int beyond_2 = 0, beyond_3 = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    rng.normal4(z);
    for (const double v : z) {
      sum += v;
      sq += v * v;
      beyond_2 += std::abs(v) > 2.0;
      beyond_3 += std::abs(v) > 3.0;
    }
  }
  const double m = 4.0 * n;
  // As above for 4e5 values; the tails: P(|z| > 2) = 0.0455, P(|z| > 3) = 0.0027, each
  // within about 4 standard errors of a binomial count.
  EXPECT_NEAR(sum / m, 0.0, 0.006);
  EXPECT_NEAR(sq / m, 1.0, 0.01);
  EXPECT_NEAR(beyond_2 / m, 0.0455, 0.0015);
  EXPECT_NEAR(beyond_3 / m, 0.0027, 0.0004);
}

}  // namespace
}  // namespace spinpdr::mapmatch
