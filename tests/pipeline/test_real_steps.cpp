// The paper's step detector on real walks recorded by others (../shared/datasets).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <optional>

#include "spinpdr/study/study.h"
#include "test_support.h"

namespace spinpdr::study {
namespace {

TEST(StudyTables, FusedGateTableShowsTheSharesAndDashesWhereFusedDidNotRun) {
  const auto run_with = [](const std::string& name, const std::optional<bool>& fused_ok) {
    RecordingRun r;
    r.name = name;
    if (fused_ok) {
      eval::AlgorithmMetrics fused;
      fused.ok = *fused_ok;
      if (fused.ok)
        fused.diagnostics = {{"mag_samples", 10.0},
                             {"mag_undisturbed_pct", 49.14},
                             {"mag_turn_ok_pct", 3.38},
                             {"mag_used_pct", 0.0}};
      r.metrics.algorithms.emplace_back("fused", fused);
    }
    return r;
  };
  const auto ran = run_with("walk", true), failed = run_with("flat", false),
             absent = run_with("none", std::nullopt);
  const std::string t = fused_gate_table({ran, failed, absent});
  EXPECT_NE(t.find("| walk | 49.1 | 3.4 | 0.0 |\n"), std::string::npos) << t;
  EXPECT_NE(t.find("| flat | - | - | - |\n"), std::string::npos) << t;
  EXPECT_NE(t.find("| none | - | - | - |\n"), std::string::npos) << t;
}

TEST(RealSteps, OxfordPlacementsWithin2PercentOfTheTruth) {
  const auto data = test::shared_datasets_dir();
  if (data.empty()) GTEST_SKIP() << "../shared/datasets not found beside the source tree";
  test::TempDir dir;
  // The goals: hand and neck pouch with the paper's parameters (armband and back
  // pocket meet the same bound; bag and front pocket are only reported, by bench/step_counts).
  for (const char* placement : {"hand", "neckpouch", "armband", "backpocket"}) {
    const auto files = files_in(data + "/oxford-steps", ".csv");
    std::string file;
    for (const auto& f : files)
      if (f.find(std::string("user1_") + placement + "_") != std::string::npos) file = f;
    ASSERT_FALSE(file.empty()) << "no Oxford walk for " << placement << " in " << data;
    const auto r = import_and_run(io::ImportFormat::kOxford, file, "[heading]\nalgorithms =\n",
                                  dir.file(placement));
    ASSERT_TRUE(r.metrics.steps.true_steps) << placement << ": the importer's true steps";
    const double truth = static_cast<double>(*r.metrics.steps.true_steps);
    const double detected = static_cast<double>(r.metrics.steps.detected);
    EXPECT_LE(std::abs(detected - truth), 0.02 * truth) << placement;
  }
}

TEST(RealSteps, XsensChestWalksOf28Steps) {
  const auto data = test::shared_datasets_dir();
  if (data.empty()) GTEST_SKIP() << "../shared/datasets not found beside the source tree";
  test::TempDir dir;
  const auto files = files_in(data + "/xsens-chest", ".txt");
  int walks = 0;
  for (const auto& f : files) {
    if (f.find("k_calibration_test") == std::string::npos) continue;
    const auto r = import_and_run(io::ImportFormat::kXsens, f,
                                  "[sensor]\nup_axis = +x\nforward_axis = +z\n"
                                  "[heading]\nalgorithms =\n",
                                  dir.file("x" + std::to_string(walks)));
    // The data set says 28 steps; test2 counts 30 (its first and last shuffles pass 11 m/s^2).
    EXPECT_LE(std::abs(static_cast<int>(r.metrics.steps.detected) - 28), 2) << f;
    ++walks;
  }
  EXPECT_EQ(walks, 5);
}

}  // namespace
}  // namespace spinpdr::study
