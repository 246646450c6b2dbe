#include "spinpdr/io/rawlog_info.h"

#include <gtest/gtest.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <limits>

#include "spinpdr/io/rawlog_writer.h"
#include "test_support.h"

namespace spinpdr::io {
namespace {

// 1000 samples at 100 Hz with a 10 s gap after sample 500, sample 700 stamped before sample
// 699 and sample 800 stamped as sample 799; 20 laser scans without IMU fields.
std::string write_irregular(const test::TempDir& dir) {
  auto samples = test::make_samples(1000, 21);
  for (std::size_t i = 501; i < samples.size(); ++i) samples[i].t_s += 10.0;
  samples[700].t_s = samples[699].t_s - 0.005;
  samples[800].t_s = samples[799].t_s;
  for (std::size_t i = 0; i < samples.size(); i += 2) samples[i].has_mag = false;
  samples[900].acc_mps2.y() = std::numeric_limits<double>::quiet_NaN();
  samples[901].gyr_radps.z() = std::numeric_limits<double>::infinity();
  const auto path = dir.file("irregular.rawlog");
  RawlogWriter w(path);
  for (const auto& s : samples) w.write(s);
  for (int k = 0; k < 20; ++k) {
    mrpt::obs::CObservation2DRangeScan scan;
    scan.sensorLabel = "LASER";
    scan.timestamp = mrpt::Clock::fromDouble(1700000000.0 + 0.5 * k);
    w.write(scan);
  }
  w.commit();
  return path;
}

TEST(RawlogInfo, CountsSpanRateGapsAndNonIncreasingTimestamps) {
  test::TempDir dir;
  const auto summary = summarize_rawlog(write_irregular(dir));
  ASSERT_EQ(summary.streams.size(), 2u);
  EXPECT_EQ(summary.objects, 1020u);
  EXPECT_EQ(summary.imu_observations(), 1000u);
  EXPECT_EQ(summary.layout, RawlogLayout::kObservations);
  EXPECT_TRUE(summary.compressed);
  const auto& imu = summary.streams[0];
  EXPECT_EQ(imu.class_name, "CObservationIMU");
  EXPECT_EQ(imu.label, "IMU");
  EXPECT_EQ(imu.count, 1000u);
  EXPECT_NEAR(imu.span_s(), 19.99, 1e-6);  // 999 steps of 0.01 s plus the 10 s gap
  ASSERT_TRUE(imu.mean_rate_hz());
  EXPECT_NEAR(*imu.mean_rate_hz(), 999.0 / 19.99, 1e-6);
  EXPECT_EQ(imu.gaps, 1u);
  ASSERT_EQ(imu.listed_gaps.size(), 1u);
  EXPECT_EQ(imu.listed_gaps[0].index, 501u);
  EXPECT_NEAR(imu.listed_gaps[0].dt_s, 10.01, 1e-6);
  EXPECT_EQ(imu.non_increasing, 2u);
  ASSERT_EQ(imu.listed_non_increasing.size(), 2u);
  EXPECT_EQ(imu.listed_non_increasing[0].index, 700u);
  EXPECT_LT(imu.listed_non_increasing[0].dt_s, 0.0);
  EXPECT_EQ(imu.listed_non_increasing[1].index, 800u);
  const std::vector<std::pair<std::string, std::uint64_t>> fields = {
      {"acc", 1000}, {"gyr", 1000}, {"mag", 500}};
  EXPECT_EQ(imu.imu_fields, fields);
  EXPECT_EQ(imu.non_finite, 2u);
  EXPECT_EQ(summary.streams[1].class_name, "CObservation2DRangeScan");
  EXPECT_EQ(summary.streams[1].gaps, 1u * 19);  // 0.5 s apart: every step is a gap
}

TEST(RawlogInfo, TextAndJsonReportTheSameFigures) {
  test::TempDir dir;
  const auto path = write_irregular(dir);
  const auto summary = summarize_rawlog(path);
  const auto text = format_summary(summary);
  EXPECT_NE(text.find("CObservationIMU"), std::string::npos) << text;
  EXPECT_NE(text.find("IMU fields of 'IMU': acc 1000 gyr 1000 mag 500"), std::string::npos) << text;
  EXPECT_NE(text.find("gap of 10.010 s"), std::string::npos) << text;
  EXPECT_NE(text.find("non-increasing timestamp in CObservationIMU 'IMU' at entry 700"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("no IMU observations"), std::string::npos) << text;
  EXPECT_NE(text.find("2 observations of CObservationIMU 'IMU' hold NaN or Inf"), std::string::npos)
      << text;

  const auto j = summary_to_json(summary);
  EXPECT_EQ(j["file"], path);
  EXPECT_EQ(j["imu_observations"], 1000);
  EXPECT_EQ(j["streams"][0]["gaps"], 1);
  EXPECT_EQ(j["streams"][0]["non_increasing"], 2);
  EXPECT_EQ(j["streams"][0]["imu_fields"]["mag"], 500);
  EXPECT_EQ(j["streams"][0]["non_finite"], 2);
  EXPECT_TRUE(j["damage"].is_null());
}

TEST(RawlogInfo, SaysWhenThereIsNoImu) {
  test::TempDir dir;
  const auto path = dir.file("laser.rawlog");
  {
    RawlogWriter w(path);
    mrpt::obs::CObservation2DRangeScan scan;
    scan.sensorLabel = "LASER";
    scan.timestamp = mrpt::Clock::fromDouble(1.0);
    w.write(scan);
    w.commit();
  }
  const auto text = format_summary(summarize_rawlog(path));
  EXPECT_NE(text.find("no IMU observations"), std::string::npos) << text;
  EXPECT_NE(text.find("CObservation2DRangeScan"), std::string::npos) << text;
}

}  // namespace
}  // namespace spinpdr::io

namespace spinpdr::io {
namespace {

// Found by fuzz_rawlog: a sensor label that is not UTF-8 made summary_to_json(...).dump()
// (spinpdr info --json) throw nlohmann's type_error 316.
TEST(RawlogInfo, JsonOfALabelThatIsNotUtf8) {
  test::TempDir dir;
  const auto path = dir.file("latin1.rawlog");
  RawlogWriter w(path, {true, 1, "Sensor\xe9\x9a"});
  for (const auto& s : test::make_samples(3, 4)) w.write(s);
  w.commit();
  const auto j = summary_to_json(summarize_rawlog(path));
  std::string dumped;
  ASSERT_NO_THROW(dumped = j.dump());
  const std::string label = j["streams"][0]["label"];
  EXPECT_EQ(label.rfind("Sensor\xef\xbf\xbd", 0), 0u) << label;  // U+FFFD for the bad bytes
}

}  // namespace
}  // namespace spinpdr::io
