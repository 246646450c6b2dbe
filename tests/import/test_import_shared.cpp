// The importers on the whole shared recordings (../shared/datasets), when they are present.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "import_test_util.h"
#include "spinpdr/config/ini.h"
#include "spinpdr/io/text_files.h"

namespace spinpdr::io {
namespace {

namespace fs = std::filesystem;

std::string datasets_or_skip_message() {
  return "SKIPPED: the shared recordings are not at ../shared/datasets beside " +
         std::string(SPINPDR_SOURCE_DIR);
}

std::vector<std::string> files(const std::string& folder, const std::string& ext) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().extension() == ext) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

#define SHARED_FOLDER_OR_SKIP(var, name)                               \
  const std::string shared_dir_ = test::shared_datasets_dir();         \
  if (shared_dir_.empty()) GTEST_SKIP() << datasets_or_skip_message(); \
  const std::string var = shared_dir_ + "/" + (name);                  \
  ASSERT_TRUE(fs::is_directory(var)) << "missing " << var;

TEST(SharedIpin, EveryTrialImportsWithItsWaypointsAndRates) {
  SHARED_FOLDER_OR_SKIP(folder, "ipin2023-t3");
  const auto trials = files(folder, ".txt");
  ASSERT_EQ(trials.size(), 6u);
  for (const auto& trial : trials) {
    SCOPED_TRACE(trial);
    std::size_t gyro = 0, acce = 0, posi = 0;
    bool s7 = false;
    for (const auto& line : test::read_lines(trial)) {
      gyro += line.rfind("GYRO;", 0) == 0;
      acce += line.rfind("ACCE;", 0) == 0;
      posi += line.rfind("POSI;", 0) == 0;
      s7 = s7 || line.find("SM-G930F") != std::string::npos;
    }
    test::TempDir dir;
    const auto r = test::import_into(dir, ImportFormat::kIpin, trial);
    // The GYRO timeline minus the few samples before or after the other streams.
    EXPECT_LE(r.samples, gyro);
    EXPECT_GE(r.samples, gyro - 4);
    // Acc and mag on every sample: their dropouts (40 ms at most) are within max_gap_s.
    EXPECT_EQ(r.acc, r.samples);
    EXPECT_EQ(r.mag, r.samples);
    EXPECT_EQ(r.malformed.count + r.non_finite.count + r.non_increasing.count, 0u);
    // The S7 logs everything at 50 Hz; the A5's gyro runs at 100 Hz (99.3-99.4 measured).
    const double rate = *r.mean_rate_hz();
    if (s7) {
      EXPECT_NEAR(rate, 50.0, 0.5);
      EXPECT_EQ(gyro, acce);
    } else {
      EXPECT_NEAR(rate, 99.5, 1.0);
      EXPECT_NEAR(static_cast<double>(gyro) / static_cast<double>(acce), 2.0, 0.01);
    }
    EXPECT_EQ(r.skipped_records.count("POSI"), 0u);
    EXPECT_GT(r.skipped_records.at("WIFI"), 0u);
    const auto w = read_waypoints(dir.file("out_waypoints.txt"));
    ASSERT_EQ(w.size(), posi);
    ASSERT_GE(w.size(), 10u);
    // Closed loops: the first and last POSI are the same surveyed point.
    EXPECT_LT(std::hypot(w.back().x_m - w.front().x_m, w.back().y_m - w.front().y_m), 0.03);
    // Waypoints lie on the samples' clock, inside the recording (June 2023, UNIX seconds).
    EXPECT_GT(w.front().t_s, *r.t_first_s);
    EXPECT_LT(w.back().t_s, *r.t_last_s);
    EXPECT_GT(*r.t_first_s, 1685577600.0);  // 2023-06-01
    EXPECT_LT(*r.t_first_s, 1688169600.0);  // 2023-07-01
    // Legs between surveyed points are metres, not degrees or kilometres.
    for (std::size_t i = 1; i < w.size(); ++i) {
      const double leg = std::hypot(w[i].x_m - w[i - 1].x_m, w[i].y_m - w[i - 1].y_m);
      EXPECT_LT(leg, 60.0) << "waypoint " << i;
    }
  }
}

TEST(SharedOxford, TrueStepCountsEqualTheLastGroundTruthValue) {
  SHARED_FOLDER_OR_SKIP(folder, "oxford-steps");
  const auto walks = files(folder, ".csv");
  ASSERT_EQ(walks.size(), 6u);
  for (const auto& walk : walks) {
    SCOPED_TRACE(walk);
    const auto lines = test::read_lines(walk);
    std::size_t repeated = 0;  // lines whose timestamp equals the previous line's
    for (std::size_t i = 1; i < lines.size(); ++i)
      repeated +=
          lines[i].substr(0, lines[i].find(',')) == lines[i - 1].substr(0, lines[i - 1].find(','));
    std::stringstream last(lines.back());
    std::string cell;
    for (int i = 0; i < 6; ++i) std::getline(last, cell, ',');
    const auto truth = std::stoul(cell);
    test::TempDir dir;
    const auto r = test::import_into(dir, ImportFormat::kOxford, walk);
    EXPECT_EQ(read_steps(dir.file("out_steps.txt")).size(), truth);
    EXPECT_EQ(r.true_steps, truth);
    EXPECT_EQ(r.samples, lines.size() - repeated);
    EXPECT_EQ(r.non_increasing.count, repeated);
    EXPECT_NEAR(*r.mean_rate_hz(), 100.0, 1.0);
    EXPECT_EQ(r.gyr + r.mag, 0u);
  }
}

TEST(SharedXsens, EveryWalkImportsAt100Hz) {
  SHARED_FOLDER_OR_SKIP(folder, "xsens-chest");
  const auto walks = files(folder, ".txt");
  ASSERT_EQ(walks.size(), 7u);
  for (const auto& walk : walks) {
    SCOPED_TRACE(walk);
    test::TempDir dir;
    const auto r = test::import_into(dir, ImportFormat::kXsens, walk);
    EXPECT_EQ(r.samples, test::read_lines(walk).size() - 1);
    EXPECT_NEAR(*r.mean_rate_hz(), 100.0, 1e-6);
    EXPECT_NEAR(r.max_step_s, 0.01, 1e-9);  // no lost packets
    EXPECT_TRUE(r.warnings.empty());
  }
}

TEST(SharedXsens, ImportReproducesTheCommittedDemoRawlogSampleForSample) {
  SHARED_FOLDER_OR_SKIP(folder, "xsens-chest");
  test::TempDir dir;
  test::import_into(dir, ImportFormat::kXsens, folder + "/k_calibration_test1.txt");
  std::string label, demo_label;
  const auto made = test::read_rawlog(dir.file("out.rawlog"), &label);
  const auto demo = test::read_rawlog(
      std::string(SPINPDR_SOURCE_DIR) + "/rawlogs/xsens_k_calibration_test1.rawlog", &demo_label);
  EXPECT_EQ(label, demo_label);
  ASSERT_EQ(made.size(), demo.size());
  for (std::size_t i = 0; i < made.size(); ++i) {
    EXPECT_EQ(made[i].t_s, demo[i].t_s) << "sample " << i;
    EXPECT_EQ(made[i].acc_mps2, demo[i].acc_mps2) << "sample " << i;
    EXPECT_EQ(made[i].gyr_radps, demo[i].gyr_radps) << "sample " << i;
    EXPECT_EQ(made[i].mag_uT, demo[i].mag_uT) << "sample " << i;
  }
}

TEST(SharedFusion, ExampleConfigImportsTheWholeRecording) {
  SHARED_FOLDER_OR_SKIP(folder, "fusion-ahrs");
  const auto options = load_import_options(config::Ini::load(
      std::string(SPINPDR_SOURCE_DIR) + "/config_ini/import/fusion_ahrs_csv.ini"));
  test::TempDir dir;
  const auto r = test::import_into(dir, ImportFormat::kCsv, folder + "/sensor_data.csv", options);
  EXPECT_EQ(r.samples, test::read_lines(folder + "/sensor_data.csv").size() - 1);
  EXPECT_EQ(r.acc, r.samples);
  EXPECT_EQ(r.gyr, r.samples);
  EXPECT_EQ(r.mag, r.samples);
  EXPECT_NEAR(*r.mean_rate_hz(), 100.0, 0.5);
  // A calibrated sensor held by hand: |acc| near 1 g, |mag| a few tens of uT at the start.
  const auto s = test::read_rawlog(dir.file("out.rawlog"));
  EXPECT_NEAR(s.front().acc_mps2.norm(), 9.81, 0.2);
  EXPECT_GT(s.front().mag_uT.norm(), 25.0);
  EXPECT_LT(s.front().mag_uT.norm(), 65.0);
}

}  // namespace
}  // namespace spinpdr::io
