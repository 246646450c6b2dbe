#include "spinpdr/io/rawlog_writer.h"

#include <gtest/gtest.h>
#include <mrpt/obs/CObservationIMU.h>

#include <filesystem>

#include "spinpdr/core/errors.h"
#include "spinpdr/io/imu_reader.h"
#include "spinpdr/io/rawlog_reader.h"
#include "test_support.h"

namespace spinpdr::io {
namespace {

void expect_bitwise_equal(const core::ImuSample& want, const core::ImuSample& got, std::size_t i) {
  // EXPECT_EQ on doubles compares exactly: the format stores IEEE doubles as they are.
  ASSERT_EQ(want.t_s, got.t_s) << "sample " << i;
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(want.acc_mps2[k], got.acc_mps2[k]) << "sample " << i;
    ASSERT_EQ(want.gyr_radps[k], got.gyr_radps[k]) << "sample " << i;
    ASSERT_EQ(want.mag_uT[k], got.mag_uT[k]) << "sample " << i;
  }
  ASSERT_EQ(want.has_acc, got.has_acc);
  ASSERT_EQ(want.has_gyr, got.has_gyr);
  ASSERT_EQ(want.has_mag, got.has_mag);
}

void round_trip(bool compress) {
  test::TempDir dir;
  const auto path = dir.file(compress ? "walk_gz.rawlog" : "walk_plain.rawlog");
  const auto samples = test::make_samples(100000, 7);
  {
    RawlogWriter w(path, {compress, 1, "IMU"});
    for (const auto& s : samples) w.write(s);
    w.commit();
    EXPECT_EQ(w.objects_written(), samples.size());
  }
  ImuReader r(path);
  EXPECT_EQ(r.rawlog().compressed(), compress);
  core::ImuSample got;
  std::size_t i = 0;
  while (r.next(got)) {
    ASSERT_LT(i, samples.size());
    expect_bitwise_equal(test::as_stored(samples[i]), got, i);
    ++i;
  }
  EXPECT_EQ(i, samples.size());
  EXPECT_FALSE(r.damage()) << *r.damage();
  EXPECT_EQ(r.sensor_label(), "IMU");
  EXPECT_EQ(r.rawlog().layout(), RawlogLayout::kObservations);
}

TEST(RawlogWriter, RoundTrips100kSamplesBitForBitGzip) {
  round_trip(true);
}
TEST(RawlogWriter, RoundTrips100kSamplesBitForBitPlain) {
  round_trip(false);
}

TEST(RawlogWriter, StoresTheObservationFieldsExactly) {
  // Below the ImuSample level: the CObservationIMU read back equals the one written, including
  // the gauss values, the tick timestamp and the presence flags.
  test::TempDir dir;
  const auto path = dir.file("one.rawlog");
  auto s = test::make_samples(1, 3)[0];
  s.has_gyr = false;
  mrpt::obs::CObservationIMU want;
  fill_observation(s, want);
  want.sensorLabel = "XS";
  {
    RawlogWriter w(path, {true, 6, "XS"});
    w.write(s);
    w.commit();
  }
  RawlogReader r(path);
  auto obj = r.next();
  ASSERT_TRUE(obj);
  const auto& got = dynamic_cast<const mrpt::obs::CObservationIMU&>(*obj);
  EXPECT_EQ(got.timestamp, want.timestamp);
  EXPECT_EQ(got.sensorLabel, "XS");
  EXPECT_EQ(got.dataIsPresent, want.dataIsPresent);
  EXPECT_EQ(got.rawMeasurements, want.rawMeasurements);
  EXPECT_FALSE(got.has(mrpt::obs::IMU_WX));
  EXPECT_EQ(r.next(), nullptr);
}

TEST(RawlogWriter, AbandonedWriteLeavesNoFile) {
  test::TempDir dir;
  const auto path = dir.file("abandoned.rawlog");
  {
    RawlogWriter w(path);
    for (const auto& s : test::make_samples(100, 1)) w.write(s);
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(RawlogWriter, ReplacesAnOldOutputOnlyOnCommit) {
  test::TempDir dir;
  const auto path = dir.file("out.rawlog");
  test::write_bytes(path, "old contents");
  RawlogWriter w(path);
  w.write(test::make_samples(1, 1)[0]);
  EXPECT_EQ(test::read_bytes(path), "old contents");
  w.commit();
  ImuReader r(path);
  core::ImuSample s;
  EXPECT_TRUE(r.next(s));
}

TEST(RawlogWriter, UnwritableFolderIsAnErrorNamingThePath) {
  const std::string path = "/nonexistent-spinpdr-dir/out.rawlog";
  try {
    RawlogWriter w(path);
    FAIL() << "no error for an unwritable path";
  } catch (const core::IoError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(std::string(e.what()).find(path + ": cannot be written"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace spinpdr::io
