// config_ini/real/*.ini: every INI resolves (a typo fails here, without the data), its runs
// point into ../shared/datasets, and oxford_steps.ini meets the step-count goal.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "spinpdr/batch/batch_run.h"
#include "spinpdr/pipeline/run_config.h"
#include "test_support.h"

namespace spinpdr::batch {
namespace {

namespace fs = std::filesystem;

std::string real_ini(const std::string& name) {
  return std::string(SPINPDR_SOURCE_DIR) + "/config_ini/real/" + name;
}

// The folder the INIs point at, spelled as they resolve it (no symlinks followed).
fs::path datasets_as_resolved() {
  return (fs::path(SPINPDR_SOURCE_DIR) / ".." / "shared" / "datasets").lexically_normal();
}

struct Expected {
  std::string ini;
  std::string folder;     ///< under ../shared/datasets
  std::string importer;   ///< [input] importer of every run
  std::string extension;  ///< of every recording in `folder` the INI must run
  std::size_t runs;
};

const std::vector<Expected>& expected() {
  static const std::vector<Expected> e = {
      {"ipin2023.ini", "ipin2023-t3", "ipin", ".txt", 6},
      {"xsens_chest.ini", "xsens-chest", "xsens", ".txt", 7},
      {"oxford_steps.ini", "oxford-steps", "oxford", ".csv", 6}};
  return e;
}

TEST(RealConfigs, EachResolvesIntoRunsOfTheSharedRecordings) {
  for (const auto& e : expected()) {
    SCOPED_TRACE(e.ini);
    const auto spec = load_batch(real_ini(e.ini));  // every run's RunConfig is loaded here
    EXPECT_TRUE(spec.skip_missing) << "the INI must skip cleanly where the data is absent";
    ASSERT_EQ(spec.runs.size(), e.runs);
    std::set<std::string> names;
    for (const auto& run : spec.runs) {
      const auto cfg = run.config;
      names.insert(cfg.name);
      EXPECT_EQ(cfg.input.importer ? io::to_string(*cfg.input.importer) : std::string(), e.importer)
          << run.name;
      EXPECT_EQ(fs::path(cfg.input.source).lexically_normal().parent_path(),
                datasets_as_resolved() / e.folder)
          << run.name << ": " << cfg.input.source;
    }
    EXPECT_EQ(names.size(), e.runs);
  }
}

TEST(RealConfigs, IpinRunsUseThePhoneAxesAndAFittedStepLength) {
  const auto spec = load_batch(real_ini("ipin2023.ini"));
  for (const auto& run : spec.runs) {
    const auto cfg = run.config;
    EXPECT_EQ(cfg.sensor.up_axis, "+z");
    EXPECT_EQ(cfg.sensor.forward_axis, "+y");
    // Fitted on these trials (bench/ipin_loo: 0.17-0.22 per trial), far above the paper's 0.052
    // for a chest sensor: a value near 0.052 would mean the fitted line was lost.
    EXPECT_GT(cfg.step_length.k, 0.15) << run.name;
    EXPECT_LT(cfg.step_length.k, 0.25) << run.name;
    // Every method but the truth yardstick (these trials have none).
    EXPECT_EQ(cfg.heading.algorithms.size(), pipeline::algorithm_table().size() - 1);
    // The waypoints are in true north: WMM2020's declination at the place and date (4.0 deg E).
    EXPECT_EQ(cfg.sensor.declination_deg, 4.0) << run.name;
  }
}

// With the data present: each INI runs every recording of its folder, no more, no fewer.
TEST(RealConfigs, EachRunsEveryRecordingOfItsFolder) {
  const std::string data = spinpdr::test::shared_datasets_dir();
  if (data.empty()) GTEST_SKIP() << datasets_as_resolved().string() << ": absent";
  for (const auto& e : expected()) {
    SCOPED_TRACE(e.ini);
    std::set<std::string> on_disk, in_ini;
    for (const auto& f : fs::directory_iterator(fs::path(data) / e.folder))
      if (f.path().extension() == e.extension) on_disk.insert(f.path().filename().string());
    for (const auto& run : load_batch(real_ini(e.ini)).runs) {
      const auto cfg = run.config;
      EXPECT_EQ(missing_input(cfg), "");
      in_ini.insert(fs::path(cfg.input.source).filename().string());
    }
    EXPECT_EQ(in_ini, on_disk);
  }
}

TEST(RealConfigs, OxfordStepCountsMeetTheGoalPerPlacement) {
  const std::string data = spinpdr::test::shared_datasets_dir();
  if (data.empty()) GTEST_SKIP() << datasets_as_resolved().string() << ": absent";
  spinpdr::test::TempDir out;
  BatchOptions o;
  o.jobs = 2;
  const auto r = run_batch(load_batch(real_ini("oxford_steps.ini")), out.path().string(), o);
  ASSERT_EQ(r.results.size(), 6u);
  // The goal: at most 2 % for these placements; bag and front pocket are reported only.
  const std::set<std::string> goal = {"hand", "armband", "neckpouch", "backpocket"};
  for (const auto& run : r.results) {
    ASSERT_TRUE(run.ok) << run.name << ": " << run.error;
    const auto steps = eval::to_json(run.metrics)["steps"];
    ASSERT_TRUE(steps["true"].is_number()) << run.name << ": no true step count";
    const double truth = steps["true"].get<double>();
    const double error_pct = 100.0 * (steps["detected"].get<double>() - truth) / truth;
    std::cout << run.name << ": " << steps["detected"] << " steps of " << steps["true"] << " ("
              << error_pct << " %)\n";
    RecordProperty(run.name + "_error_pct", std::to_string(error_pct));
    if (goal.count(run.name)) {
      EXPECT_LE(std::abs(error_pct), 2.0) << run.name;
    }
  }
}

}  // namespace
}  // namespace spinpdr::batch
