#include "spinpdr/io/rawlog_reader.h"

#include <gtest/gtest.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <zlib.h>

#include <random>

#include "spinpdr/core/errors.h"
#include "spinpdr/io/imu_reader.h"
#include "spinpdr/io/rawlog_writer.h"
#include "test_support.h"

namespace spinpdr::io {
namespace {

std::string write_walk(const test::TempDir& dir, const std::string& name, bool compress,
                       std::size_t n) {
  const auto path = dir.file(name);
  RawlogWriter w(path, {compress, 6, "IMU"});
  for (const auto& s : test::make_samples(n, 11)) w.write(s);
  w.commit();
  return path;
}

std::string expect_io_error(const std::string& path) {
  try {
    ImuReader r(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const core::IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "not one line: " << e.what();
    return e.what();
  }
  return {};
}

// Reads a file cut at half its size: every sample before the cut, and a warning that names
// the file and the last good object.
void truncated_at_half(bool compress) {
  test::TempDir dir;
  // Odd, so that half the bytes of the plain file, whose objects all have one size, end inside
  // an object: a plain file cut between two objects is indistinguishable from a shorter one.
  const std::size_t n = 20001;
  const auto full = write_walk(dir, "full.rawlog", compress, n);
  const auto bytes = test::read_bytes(full);
  const auto cut = dir.file("cut.rawlog");
  test::write_bytes(cut, bytes.substr(0, bytes.size() / 2));

  const auto want = test::make_samples(n, 11);
  ImuReader r(cut);
  core::ImuSample s;
  std::size_t i = 0;
  while (r.next(s)) {
    ASSERT_EQ(s.acc_mps2, want[i].acc_mps2) << "sample " << i;
    ++i;
  }
  // Plain: exactly the whole objects in the first half. Gzip: the same data compresses
  // evenly, so half the compressed bytes hold about half the samples.
  EXPECT_GT(i, n * 45 / 100);
  EXPECT_LT(i, n * 55 / 100);
  ASSERT_TRUE(r.damage());
  const std::string& msg = *r.damage();
  EXPECT_EQ(msg.rfind(cut + ": truncated or damaged after object " + std::to_string(i), 0), 0u)
      << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(RawlogReader, TruncatedPlainFileYieldsSamplesBeforeTheCut) {
  truncated_at_half(false);
}
TEST(RawlogReader, TruncatedGzipFileYieldsSamplesBeforeTheCut) {
  truncated_at_half(true);
}

TEST(RawlogReader, GzipCutOnAnObjectBoundaryIsStillReportedTruncated) {
  // Cut the gzip stream right after a flush point, so that the compressed data ends with whole
  // objects: only the missing gzip trailer shows that the file is incomplete.
  test::TempDir dir;
  const auto path = dir.file("flushed.rawlog");
  const auto samples = test::make_samples(10, 5);
  mrpt::obs::CObservationIMU obs;
  gzFile f = gzopen(path.c_str(), "wb6");
  ASSERT_NE(f, nullptr);
  {
    RawlogWriter probe(dir.file("probe.rawlog"), {false, 1, "IMU"});
    probe.write(samples[0]);
    probe.commit();
  }
  const auto one_plain = test::read_bytes(dir.file("probe.rawlog"));
  for (int k = 0; k < 5; ++k) gzwrite(f, one_plain.data(), static_cast<unsigned>(one_plain.size()));
  gzflush(f, Z_SYNC_FLUSH);
  gzclose(f);
  auto bytes = test::read_bytes(path);
  bytes.resize(bytes.size() - 8 - 2);  // drop the trailer (CRC, size) and the final empty block
  test::write_bytes(path, bytes);

  ImuReader r(path);
  core::ImuSample s;
  int count = 0;
  while (r.next(s)) ++count;
  EXPECT_EQ(count, 5);
  ASSERT_TRUE(r.damage()) << "a gzip file without its trailer read as complete";
  EXPECT_NE(r.damage()->find("after object 5"), std::string::npos) << *r.damage();
}

TEST(RawlogReader, DamageInTheMiddleStopsWithAWarning) {
  test::TempDir dir;
  const auto path = write_walk(dir, "plain.rawlog", false, 1000);
  auto bytes = test::read_bytes(path);
  for (std::size_t k = bytes.size() / 2; k < bytes.size() / 2 + 64; ++k) bytes[k] = '\x5a';
  test::write_bytes(path, bytes);
  ImuReader r(path);
  core::ImuSample s;
  std::size_t count = 0;
  while (r.next(s)) ++count;
  EXPECT_GT(count, 400u);
  EXPECT_LT(count, 600u);
  ASSERT_TRUE(r.damage());
  EXPECT_NE(r.damage()->find(path + ": "), std::string::npos);
}

TEST(RawlogReader, RandomBytesAreNotARawlog) {
  test::TempDir dir;
  const auto path = dir.file("random.rawlog");
  std::mt19937 rng(1234);
  std::string bytes(4096, '\0');
  for (auto& c : bytes) c = static_cast<char>(rng() & 0xff);
  test::write_bytes(path, bytes);
  EXPECT_NE(expect_io_error(path).find("not an MRPT rawlog"), std::string::npos);
}

TEST(RawlogReader, TextFileIsNotARawlog) {
  test::TempDir dir;
  const auto path = dir.file("notes.rawlog");
  test::write_bytes(path, "t,ax,ay,az\n0.00,0.1,0.2,9.8\n0.01,0.1,0.2,9.8\n");
  EXPECT_NE(expect_io_error(path).find("not an MRPT rawlog"), std::string::npos);
}

TEST(RawlogReader, MissingEmptyAndDirectoryPathsAreErrors) {
  test::TempDir dir;
  EXPECT_NE(expect_io_error(dir.file("missing.rawlog")).find("no such file"), std::string::npos);
  test::write_bytes(dir.file("empty.rawlog"), "");
  EXPECT_NE(expect_io_error(dir.file("empty.rawlog")).find("empty file"), std::string::npos);
  EXPECT_NE(expect_io_error(dir.path().string()).find("is a directory"), std::string::npos);
  {
    RawlogWriter w(dir.file("no_objects.rawlog"));
    w.commit();
  }
  EXPECT_NE(expect_io_error(dir.file("no_objects.rawlog")).find("contains no objects"),
            std::string::npos);
}

TEST(RawlogReader, ReadsImuInsideActionsAndSensoryFrames) {
  test::TempDir dir;
  const auto path = dir.file("sf.rawlog");
  const auto samples = test::make_samples(50, 2);
  {
    RawlogWriter w(path);
    for (const auto& s : samples) {
      mrpt::obs::CActionCollection acts;
      mrpt::obs::CActionRobotMovement2D odo;
      odo.timestamp = mrpt::Clock::fromDouble(s.t_s);
      acts.insert(odo);
      auto imu = mrpt::obs::CObservationIMU::Create();
      fill_observation(s, *imu);
      imu->sensorLabel = "IMU";
      mrpt::obs::CSensoryFrame sf;
      sf.insert(imu);
      w.write(acts);
      w.write(sf);
    }
    w.commit();
  }
  ImuReader r(path);
  core::ImuSample s;
  std::size_t i = 0;
  while (r.next(s)) {
    ASSERT_EQ(s.gyr_radps, samples[i].gyr_radps);
    ++i;
  }
  EXPECT_EQ(i, samples.size());
  EXPECT_FALSE(r.damage());
  EXPECT_EQ(r.rawlog().layout(), RawlogLayout::kActionsAndFrames);
  EXPECT_EQ(r.rawlog().objects_read(), 2 * samples.size());
  EXPECT_EQ((r.skipped().at({"CActionRobotMovement2D", ""})), samples.size());
}

TEST(ImuReader, LaserAndOdometryOnlyReportsNoImuAndWhatItHas) {
  test::TempDir dir;
  const auto path = dir.file("laser.rawlog");
  {
    RawlogWriter w(path);
    for (int k = 0; k < 30; ++k) {
      mrpt::obs::CObservation2DRangeScan scan;
      scan.sensorLabel = "LASER";
      scan.timestamp = mrpt::Clock::fromDouble(1.0e9 + 0.1 * k);
      scan.resizeScan(10);
      w.write(scan);
      mrpt::obs::CObservationOdometry odo;
      odo.sensorLabel = "ODOM";
      odo.timestamp = scan.timestamp;
      w.write(odo);
    }
    w.commit();
  }
  ImuReader r(path);
  core::ImuSample s;
  EXPECT_FALSE(r.next(s));
  EXPECT_EQ(r.samples_read(), 0u);
  EXPECT_EQ(r.no_imu_message(), path +
                                    ": no IMU observations (the file has 30 "
                                    "CObservation2DRangeScan 'LASER', 30 CObservationOdometry "
                                    "'ODOM')");
}

TEST(ImuReader, ReadsOneSensorLabelAndCountsTheOthers) {
  test::TempDir dir;
  const auto path = dir.file("two.rawlog");
  const auto samples = test::make_samples(20, 9);
  {
    RawlogWriter w(path);
    mrpt::obs::CObservationIMU obs;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      fill_observation(samples[k], obs);
      obs.sensorLabel = k % 2 ? "CHEST" : "WAIST";
      w.write(obs);
    }
    w.commit();
  }
  ImuReader first(path);
  core::ImuSample s;
  std::size_t n = 0;
  while (first.next(s)) ++n;
  EXPECT_EQ(first.sensor_label(), "WAIST");
  EXPECT_EQ(n, 10u);
  EXPECT_EQ((first.skipped().at({"CObservationIMU", "CHEST"})), 10u);

  ImuReader chest(path, {"CHEST"});
  ASSERT_TRUE(chest.next(s));
  EXPECT_EQ(s.acc_mps2, samples[1].acc_mps2);

  ImuReader none(path, {"HEAD"});
  EXPECT_FALSE(none.next(s));
  EXPECT_NE(none.no_imu_message().find("no IMU observations labelled 'HEAD'"), std::string::npos);
}

TEST(ImuReader, FieldsAbsentInTheObservationAreFlaggedAbsent) {
  test::TempDir dir;
  const auto path = dir.file("acc_only.rawlog");
  auto sample = test::make_samples(1, 4)[0];
  sample.has_gyr = sample.has_mag = false;
  {
    RawlogWriter w(path);
    w.write(sample);
    w.commit();
  }
  ImuReader r(path);
  core::ImuSample s;
  ASSERT_TRUE(r.next(s));
  EXPECT_TRUE(s.has_acc);
  EXPECT_FALSE(s.has_gyr);
  EXPECT_FALSE(s.has_mag);
  EXPECT_EQ(s.gyr_radps, Eigen::Vector3d::Zero());
}

TEST(Errors, BriefMessageTakesTheInnermostMrptMessage) {
  const std::string stacked =
      "==== MRPT exception ====\nMessage:  outer context\nOriginal exception:\n"
      "==== MRPT exception ====\nMessage:  the real cause (Perhaps it's a gz-compressed "
      "stream? Use a GZ-stream for reading)\nLocation: x.cpp:3: [f]\nCall stack backtrace:\n";
  EXPECT_EQ(core::brief_message(stacked), "the real cause");
  EXPECT_EQ(core::brief_message("  plain words\nsecond line"), "plain words");
}

}  // namespace
}  // namespace spinpdr::io
