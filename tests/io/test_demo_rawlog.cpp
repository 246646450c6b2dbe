// The committed demo rawlog (rawlogs/README.md) is the Xsens recording it claims to be.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "spinpdr/io/imu_reader.h"
#include "test_support.h"

namespace spinpdr::io {
namespace {

const std::string kDemo =
    std::string(SPINPDR_SOURCE_DIR) + "/rawlogs/xsens_k_calibration_test1.rawlog";

TEST(DemoRawlog, HoldsTheXsensWalkAt100Hz) {
  ASSERT_TRUE(std::filesystem::exists(kDemo)) << "missing committed rawlog " << kDemo;
  ImuReader r(kDemo);
  core::ImuSample s, first;
  std::size_t n = 0;
  double t_last = 0;
  while (r.next(s)) {
    if (n == 0) first = s;
    ASSERT_TRUE(s.has_acc && s.has_gyr && s.has_mag);
    t_last = s.t_s;
    ++n;
  }
  EXPECT_FALSE(r.damage());
  EXPECT_EQ(n, 1821u);
  EXPECT_EQ(r.sensor_label(), "XSENS");
  EXPECT_NEAR(t_last / static_cast<double>(n - 1), 0.01, 1e-4);
  // Standing still at the start, x axis up: gravity on +x.
  EXPECT_NEAR(first.acc_mps2.norm(), 9.81, 0.3);
  EXPECT_GT(first.acc_mps2.x(), 9.0);
}

TEST(DemoRawlog, MatchesTheSharedRecordingSampleForSample) {
  const auto dir = test::shared_datasets_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/datasets not found beside the source tree";
  const auto csv = dir + "/xsens-chest/k_calibration_test1.txt";
  std::ifstream in(csv);
  ASSERT_TRUE(in) << "cannot open " << csv;
  std::string line;
  std::getline(in, line);
  ImuReader r(kDemo);
  core::ImuSample s;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ASSERT_TRUE(r.next(s)) << "rawlog ends at sample " << n;
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 14u);
    EXPECT_EQ(s.acc_mps2, Eigen::Vector3d(v[2], v[3], v[4])) << "sample " << n;
    EXPECT_EQ(s.gyr_radps, Eigen::Vector3d(v[5], v[6], v[7])) << "sample " << n;
    EXPECT_NEAR(s.mag_uT.x(), v[8] * 50.0, 1e-9) << "sample " << n;
    ++n;
  }
  EXPECT_FALSE(r.next(s));
}

}  // namespace
}  // namespace spinpdr::io
