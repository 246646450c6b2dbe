// The issue-8 study on the real Malaga campus map (config_ini/scenarios/office_floorplan.ini),
// with 5 degrees of heading bias and 8 % long steps injected. A smaller version of
// bench/pf_study (which prints the 10-seed table in docs/particle-filter.md): 3 seeds, fewer
// particles.
#include <gtest/gtest.h>

#include <filesystem>

#include "office_study.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/mapmatch/grid.h"
#include "spinpdr/mapmatch/map_file.h"
#include "test_support.h"

namespace spinpdr::mapmatch {
namespace {

const std::string kMap = "/usr/share/mrpt/datasets/2006-MalagaCampus.gridmap.gz";

// The goals for the known start, held on seeds 1-3 (measured 0.25-0.29 m with 5000
// particles; the 10-seed table in docs/particle-filter.md has 0.23-0.43 m): smoothed ATE at
// most 0.5 m and at most a quarter of the unconstrained track's, no smoothed wall crossing.
// The global-localisation goal (converged within 60 steps) is not met and not asserted:
// the walk's first 54 steps are one straight line east, which fits many places on this map,
// and even the known-start weighted mean only settles within 2 m after the turn at the bottom
// (step 213-214, pose_settled_step). What is asserted is what the uniform start reaches: one
// seed of three localised by the end (for the last 20 steps at least), never before the
// known-start mean settled.
TEST(OfficeFloorplan, TheFilterFollowsTheCorridorsOfTheRealMap) {
  if (!std::filesystem::exists(kMap)) GTEST_SKIP() << kMap << " missing (Debian mrpt-common)";
  test::TempDir dir;
  OfficeStudyOptions o;
  o.seeds = {1, 2, 3};
  o.particles_pose = 5000;
  o.particles_uniform = 20000;
  const auto runs = run_office_study(o, dir.path().string());
  ASSERT_EQ(runs.size(), o.seeds.size());
  std::cout << office_table(runs);
  const auto map = make_bitmap(load_map(kMap), 0.5);
  int converged = 0;
  for (const auto& r : runs) {
    const double pdr = r.ate(), smooth = r.ate("_pf_smooth");
    EXPECT_LE(smooth, 0.25 * pdr) << "seed " << r.seed;  // the goals
    EXPECT_LE(smooth, 0.5) << "seed " << r.seed;
    // Checked here against the map, independently of the metric the pipeline reports.
    ASSERT_GT(r.pose_smooth.size(), 100u);
    EXPECT_EQ(count_wall_crossings(map, r.pose_smooth), 0u) << "seed " << r.seed;
    EXPECT_EQ(r.wall_crossings("_pf_smooth"), 0) << "seed " << r.seed;
    // The unconstrained track does walk through walls: the goal is not met trivially.
    EXPECT_GT(r.wall_crossings(), 0) << "seed " << r.seed;
    EXPECT_GE(r.pose_settled_step, 0) << "seed " << r.seed;
    // The converged known-start cloud learnt the PDR's errors: its step scale (the truth's
    // 1.077, of which 1.08 injected) and heading bias (2.2 deg: 5 injected, less spincal's own)
    // within two of its own standard deviations, which are small enough to tell (a scale of 1,
    // nothing learnt, would be 4 of them off).
    const auto& pf = r.pose_run["algorithms"]["spincal_pf"];
    ASSERT_TRUE(pf["pdr_step_scale"].is_number()) << "seed " << r.seed;
    EXPECT_NEAR(pf["pdr_step_scale"].get<double>(), r.truth_step_scale,
                2.0 * pf["pdr_step_scale_sd"].get<double>())
        << "seed " << r.seed;
    EXPECT_LT(pf["pdr_step_scale_sd"].get<double>(), 0.03) << "seed " << r.seed;
    EXPECT_NEAR(pf["pdr_heading_bias_deg"].get<double>(), r.truth_heading_bias_deg,
                2.0 * pf["pdr_heading_bias_sd_deg"].get<double>())
        << "seed " << r.seed;
    EXPECT_LT(pf["pdr_heading_bias_sd_deg"].get<double>(), 2.0) << "seed " << r.seed;
    if (r.converged_step >= 0) {
      ++converged;
      EXPECT_GE(r.converged_step, r.pose_settled_step) << "seed " << r.seed;
    }
  }
  EXPECT_GE(converged, 1);
}

// The same study on the other real building, share/maps/malaga-cs-fac-building.yaml (built
// from MRPT's laser simplemap): three laps around its courtyard (building_floorplan.ini). Its
// free space is wide (a hall around the courtyard, rays through doors and windows), so the
// walls hold the track less tightly than the campus corridors do: on 10 seeds the smoothed ATE
// is 0.40-0.75 of the unconstrained one (docs/particle-filter.md). Seed 2 (0.53) is held to
// beating the unconstrained track at all, with no wall crossed, and the uniform start, which
// localises on it at step 70, to localising by the end.
TEST(BuildingFloorplan, TheFilterKeepsAWalkOnTheLaserBuiltMapOffItsWalls) {
  const std::string building = "/usr/share/mrpt/datasets/malaga-cs-fac-building.simplemap.gz";
  if (!std::filesystem::exists(building))
    GTEST_SKIP() << building << " missing (Debian mrpt-common)";
  test::TempDir dir;
  OfficeStudyOptions o;
  o.scenario = std::string(SPINPDR_SOURCE_DIR) + "/config_ini/scenarios/building_floorplan.ini";
  o.seeds = {2};
  o.particles_pose = 5000;
  o.particles_uniform = 20000;
  const auto runs = run_office_study(o, dir.path().string());
  ASSERT_EQ(runs.size(), 1u);
  std::cout << office_table(runs);
  const auto& r = runs.front();
  const auto map = make_bitmap(
      load_map(std::string(SPINPDR_SOURCE_DIR) + "/share/maps/malaga-cs-fac-building.yaml"), 0.5);
  EXPECT_LT(r.ate("_pf_smooth"), r.ate());
  ASSERT_GT(r.pose_smooth.size(), 300u);
  EXPECT_EQ(count_wall_crossings(map, r.pose_smooth), 0u);
  EXPECT_GT(r.wall_crossings(), 0);
  EXPECT_GE(r.converged_step, 0);
}

// building_walk's route through the same building with steel beside the path
// (building_walk_steel.ini), on its own seed 3, with the filter's defaults. The raw field's
// heading (spincal, the paper's) drifts the PDR metres there, which is what the scenario is
// for; fed smoothed's heading, which the steel turns far less, the filter keeps the walk off
// the walls with a known start and finds it from a uniform start without ever calling itself
// converged while more than 5 m off (the 10-seed tables, spincal's among them, are in
// docs/particle-filter.md, "A building with steel").
TEST(BuildingWalkSteel, TheFilterOnSmoothedsHeadingFindsTheWalkWithoutFalseConvergence) {
  const std::string building = "/usr/share/mrpt/datasets/malaga-cs-fac-building.simplemap.gz";
  if (!std::filesystem::exists(building))
    GTEST_SKIP() << building << " missing (Debian mrpt-common)";
  test::TempDir dir;
  OfficeStudyOptions o;
  o.scenario = std::string(SPINPDR_SOURCE_DIR) + "/config_ini/scenarios/building_walk_steel.ini";
  o.seeds = {3};
  o.study_noise = false;
  o.algorithm = "spincal";
  const auto raw = run_office_study(o, (dir.path() / "spincal").string());
  o.algorithm = "smoothed";
  const auto runs = run_office_study(o, (dir.path() / "smoothed").string());
  ASSERT_EQ(raw.size(), 1u);
  ASSERT_EQ(runs.size(), 1u);
  std::cout << office_table(raw) << office_table(runs);
  EXPECT_GT(raw.front().ate(), 2.0);  // metres of drift, where building_walk.ini has 1.4 m
  const auto& r = runs.front();
  EXPECT_LT(r.ate("_pf_smooth"), r.ate());
  EXPECT_EQ(r.wall_crossings("_pf_smooth"), 0);
  EXPECT_GT(r.wall_crossings(), 0);
  EXPECT_GE(r.converged_step, 0);
  EXPECT_EQ(r.uniform_own.false_steps, 0);
}

}  // namespace
}  // namespace spinpdr::mapmatch
