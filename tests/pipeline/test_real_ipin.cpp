// spincal3d and fused on the IPIN 2023 Track 3 training trials (../shared/datasets): issue 5's
// goal, and what the first pass finds on them.
#include <gtest/gtest.h>

#include "spinpdr/study/study.h"
#include "test_support.h"

namespace spinpdr::study {
namespace {

TEST(RealIpin, Spincal3dOrFusedHasTheBestClosureOnAtLeastFourOfSixTrials) {
  const auto data = test::shared_datasets_dir();
  if (data.empty()) GTEST_SKIP() << "../shared/datasets not found beside the source tree";
  const auto files = files_in(data + "/ipin2023-t3", ".txt");
  ASSERT_EQ(files.size(), 6u) << data + "/ipin2023-t3";
  test::TempDir dir;
  std::vector<RecordingRun> runs;
  for (const auto& f : files)
    runs.push_back(import_and_run(
        io::ImportFormat::kIpin, f,
        shared_run_sections(std::string(SPINPDR_SOURCE_DIR) + "/config_ini/real/ipin2023.ini"),
        dir.file("w")));
  // Among the eight algorithms of the issue (smoothed came later and is left out) ...
  const auto eight = closure_table(runs, {"smoothed"});
  EXPECT_GE(eight.best_count({"spincal3d", "fused"}), 4) << to_markdown(eight);
  // ... and among all, with smoothed one of the methods beyond the paper.
  const auto all = closure_table(runs);
  EXPECT_GE(all.best_count({"spincal3d", "fused", "smoothed"}), 4) << to_markdown(all);
  for (const auto& r : runs) {
    const auto& c = r.metrics["calibration_3d"];
    // Every trial starts with the phone tumbled in the hand: the 3-D fit uses that motion.
    EXPECT_EQ(c["source"], "motion") << r.name;
    // Walking starts after the tumble and the standing that follows (the first waypoint is
    // passed 60-62 s into every trial).
    const double walk_s = r.metrics["walk_start_s"].get<double>() - r.metrics["t0_s"].get<double>();
    EXPECT_GT(walk_s, 55.0) << r.name;
    EXPECT_LT(walk_s, 64.0) << r.name;
    EXPECT_EQ(r.metrics["algorithms"]["fused"]["status"], "ok") << r.name;
  }
  // Trial 01/1 re-calibrates its magnetometer 7 s in (|h| drops from 50 to 20 uT): the fit
  // starts after it.
  const auto& first = runs.front().metrics["calibration_3d"];
  ASSERT_TRUE(first["jump_s"].is_number());
  EXPECT_NEAR(first["jump_s"].get<double>(), 7.0, 0.5);
  EXPECT_GT(first["window_s"][0].get<double>(), first["jump_s"].get<double>());
}

}  // namespace
}  // namespace spinpdr::study
