// The paper's experiment, simulated: 10 seeds of config_ini/scenarios/paper_loop150.ini run
// with config_ini/paper_chest.ini, and the indoor loop with steel anomalies
// (indoor_disturbed.ini). bench/sim_study prints the same figures for docs/accuracy.md.
#include "spinpdr/study/sim_study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <string>
#include <utility>

#include "test_support.h"

namespace spinpdr::study {
namespace {

constexpr eval::Figure kClosure = &eval::AlgorithmMetrics::closure_pct;
constexpr eval::Figure kAte = &eval::AlgorithmMetrics::ate_rmse_m;

// Seeds 1-10 of a committed scenario, each run with a committed run INI (paths relative to
// the source tree).
std::vector<SeedRun> ten_seeds(const test::TempDir& dir, const std::string& scenario,
                               const std::string& run_ini) {
  std::vector<std::uint64_t> seeds(10);
  std::iota(seeds.begin(), seeds.end(), 1);
  const std::string src = SPINPDR_SOURCE_DIR;
  return simulate_and_run(src + "/" + scenario, src + "/" + run_ini, seeds, dir.path().string());
}

TEST(SimStudy, PaperLoop150MeetsTheGoalsOverTenSeeds) {
  test::TempDir dir;
  const auto runs =
      ten_seeds(dir, "config_ini/scenarios/paper_loop150.ini", "config_ini/paper_chest.ini");
  ASSERT_EQ(runs.size(), 10u);
  const double spincal = median_over_seeds(runs, "spincal", kClosure);
  const double magnetic = median_over_seeds(runs, "magnetic", kClosure);
  // The goals: spincal's median closure at most 0.5 % (the paper reports 0.95-1.28 %
  // on real data), the raw magnetic heading at least 5 times worse, every step count within 1.
  EXPECT_LE(spincal, 0.5);
  EXPECT_GE(magnetic, 5.0 * spincal);
  EXPECT_LE(worst_step_error(runs), 1);
  // And the paper's claim: its method has the best closure of the six.
  for (const char* other : {"magnetic", "rotvec", "heuristic", "madgwick", "mahony"})
    EXPECT_LT(spincal, median_over_seeds(runs, other, kClosure)) << other;
}

// The goal for the methods beyond the paper: where anomalies beside the corridors turn
// the field, fused (gated magnetometer and gyro) closes the loop in at most half of spincal's
// closure and within 1 %. Measured 0.51 % against 1.38 % (docs/accuracy.md, "Accuracy on simulated
// walks").
TEST(SimStudy, IndoorDisturbedFusedHalvesTheClosureOfSpincal) {
  test::TempDir dir;
  const auto runs = ten_seeds(dir, "config_ini/scenarios/indoor_disturbed.ini",
                              "config_ini/sim/indoor_disturbed.ini");
  ASSERT_EQ(runs.size(), 10u);
  const double spincal = median_over_seeds(runs, "spincal", kClosure);
  const double fused = median_over_seeds(runs, "fused", kClosure);
  const double truth = median_over_seeds(runs, "truth", kClosure);
  EXPECT_LE(fused, 0.5 * spincal);
  EXPECT_LE(fused, 1.0);
  // Not met trivially: the anomalies do break the paper's method here (measured 1.38 % against
  // the true heading's 0.45 %).
  EXPECT_GE(spincal, 2.0 * truth);
}

// Beyond the goal: smoothed (fused's gyro and one offset line fitted to the field of
// the whole walk) on the same steel walk. Each anomaly pulls on the line for the few metres
// it lasts instead of steering the heading there, so the line should do no worse than fused's
// gates: measured closure 0.33 % against 0.51 %, ATE 0.14 m against 0.23 m (docs/accuracy.md).
TEST(SimStudy, IndoorDisturbedSmoothedDoesNoWorseThanFused) {
  test::TempDir dir;
  const auto runs = ten_seeds(dir, "config_ini/scenarios/indoor_disturbed.ini",
                              "config_ini/sim/indoor_disturbed.ini");
  ASSERT_EQ(runs.size(), 10u);
  EXPECT_LE(median_over_seeds(runs, "smoothed", kClosure),
            median_over_seeds(runs, "fused", kClosure));
  EXPECT_LE(median_over_seeds(runs, "smoothed", kAte), median_over_seeds(runs, "fused", kAte));
}

// Issue 26's goal for the causal heading on the simulated walks: live's median closure no
// worse than fused's by more than 10 %, on the paper's loop and on the steel walk. Measured
// 0.13 % against 0.26 % and 0.53 % against 0.51 % (docs/accuracy.md); before the gyro bias
// was the mean of the still samples, the steel walk's was 0.83 % against 0.54 %.
TEST(SimStudy, LiveClosesWithinTenPercentOfFusedOnBothSimulatedWalks) {
  for (const auto& [scenario, run_ini] :
       {std::pair<std::string, std::string>{"config_ini/scenarios/paper_loop150.ini",
                                            "config_ini/paper_chest.ini"},
        {"config_ini/scenarios/indoor_disturbed.ini", "config_ini/sim/indoor_disturbed.ini"}}) {
    test::TempDir dir;
    const auto runs = ten_seeds(dir, scenario, run_ini);
    ASSERT_EQ(runs.size(), 10u);
    EXPECT_LE(median_over_seeds(runs, "live", kClosure),
              1.1 * median_over_seeds(runs, "fused", kClosure))
        << scenario;
  }
}

// The simulator turns the Earth's field by its [magnetic] declination_deg and the estimators
// turn their heading back by [sensor] declination_deg, each with its own code (sim/magnetic.cpp;
// pdr/heading.cpp, marg.cpp): a sign slip in either shows here as twice the declination. The
// real IPIN trials rely on it, their waypoints being in a true-north frame (4 deg E).
TEST(SimStudy, EveryMagneticHeadingTurnsBackTheDeclinationItIsGiven) {
  test::TempDir dir;
  const std::string src = SPINPDR_SOURCE_DIR;
  const std::string run_ini = src + "/config_ini/paper_chest.ini";
  auto scenario = sim::load_scenario_file(src + "/config_ini/scenarios/paper_loop150.ini");
  ASSERT_EQ(scenario.magnetic.declination_deg, 0.0);
  const auto plain = simulate_and_run(scenario, run_ini, {1}, dir.file("plain"));
  scenario.magnetic.declination_deg = 12.0;
  const auto untold = simulate_and_run(scenario, run_ini, {1}, dir.file("untold"));
  std::string ini = test::read_bytes(run_ini);
  const std::string zero = "declination_deg = 0\n";
  ASSERT_NE(ini.find(zero), std::string::npos) << run_ini << " no longer sets declination 0";
  ini.replace(ini.find(zero), zero.size(), "declination_deg = 12\n");
  test::write_bytes(dir.file("told.ini"), ini);
  const auto told = simulate_and_run(scenario, dir.file("told.ini"), {1}, dir.file("told"));
  ASSERT_EQ(plain.size(), 1u);
  ASSERT_EQ(untold.size(), 1u);
  ASSERT_EQ(told.size(), 1u);
  const auto rmse_deg = [](const std::vector<SeedRun>& runs, const char* algo) {
    const auto* m = eval::find(runs[0].metrics.algorithms, algo);
    return m && m->heading_rmse_rad ? *m->heading_rmse_rad * 180.0 / M_PI : std::nan("");
  };
  // Told, the methods on the spin-calibrated field head as on the walk without declination
  // (measured within 0.02 deg); untold, their RMSE takes the 12 deg bias (measured 15.3-15.5
  // against 4.1-4.7 deg). Madgwick and Mahony converge otherwise when the field turns
  // (measured 5.8 and 5.2 told against 9.2 and 7.7 plain), so they are held to the gap alone.
  // magnetic reads the uncalibrated field, whose hard iron errs by 30 deg: it is left out.
  for (const char* algo : {"spincal", "spincal3d", "fused", "smoothed"}) {
    EXPECT_NEAR(rmse_deg(told, algo), rmse_deg(plain, algo), 0.25) << algo;
    EXPECT_GE(rmse_deg(untold, algo), rmse_deg(plain, algo) + 6.0) << algo;
  }
  for (const char* algo : {"madgwick", "mahony"})
    EXPECT_GE(rmse_deg(untold, algo), rmse_deg(told, algo) + 6.0) << algo;
}

}  // namespace
}  // namespace spinpdr::study
