// Damaged length fields: MRPT would allocate (and zero) what a 32-bit length claims before
// reading a byte of it; RawlogReader must stop at such an object with a one-line message
// instead, and keep everything before it.
#include <gtest/gtest.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CSensoryFrame.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "spinpdr/core/errors.h"
#include "spinpdr/io/imu_reader.h"
#include "spinpdr/io/rawlog_reader.h"
#include "spinpdr/io/rawlog_writer.h"
#include "test_support.h"

namespace spinpdr::io {
namespace {

// A plain rawlog of n IMU samples labelled "IMU", and its bytes.
std::string plain_walk(const test::TempDir& dir, std::size_t n) {
  const auto path = dir.file("walk.rawlog");
  RawlogWriter w(path, {false, 1, "IMU"});
  for (const auto& s : test::make_samples(n, 5)) w.write(s);
  w.commit();
  return test::read_bytes(path);
}

// Sets the 32-bit little-endian length in front of the k-th (0-based) "IMU" label.
std::string with_label_length(std::string bytes, std::size_t k, std::uint32_t length) {
  std::size_t at = 0;
  for (std::size_t i = 0; i <= k; ++i) {
    at = bytes.find(std::string("\x03\x00\x00\x00IMU\x88", 8), i == 0 ? 0 : at + 1);
    if (at == std::string::npos) throw std::runtime_error("label not found");
  }
  for (int b = 0; b < 4; ++b) bytes[at + b] = static_cast<char>((length >> (8 * b)) & 0xFF);
  return bytes;
}

TEST(LengthGuard, StopsAtAHugeSensorLabelAndKeepsWhatCameBefore) {
  test::TempDir dir;
  const auto path = dir.file("damaged.rawlog");
  test::write_bytes(path, with_label_length(plain_walk(dir, 50), 20, 0x80000000u));
  ImuReader r(path);
  core::ImuSample s;
  while (r.next(s)) {
  }
  EXPECT_EQ(r.samples_read(), 20u);
  ASSERT_TRUE(r.damage().has_value());
  EXPECT_EQ(*r.damage(),
            path +
                ": damaged after object 20 (the last good one): CObservationIMU "
                "declares a sensor label of 2147483648 bytes (a damaged length field)");
}

TEST(LengthGuard, AHugeLabelInTheFirstObjectIsNotARawlog) {
  test::TempDir dir;
  const auto path = dir.file("damaged.rawlog");
  test::write_bytes(path, with_label_length(plain_walk(dir, 3), 0, 0xFFFFFFFFu));
  try {
    RawlogReader r(path);
    FAIL() << "no error";
  } catch (const core::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("not an MRPT rawlog (its first object cannot be read: "
                                         "CObservationIMU declares a sensor label of 4294967295"),
              std::string::npos)
        << e.what();
  }
}

TEST(LengthGuard, ALongButPlausibleLabelIsRead) {
  // 4096 bytes is the limit: a label that long is odd but not damage.
  test::TempDir dir;
  const auto path = dir.file("long_label.rawlog");
  {
    RawlogWriter w(path, {false, 1, std::string(4096, 'L')});
    for (const auto& s : test::make_samples(3, 5)) w.write(s);
    w.commit();
  }
  ImuReader r(path);
  core::ImuSample s;
  while (r.next(s)) {
  }
  EXPECT_EQ(r.samples_read(), 3u);
  EXPECT_FALSE(r.damage().has_value());
}

// Writes a rawlog of one object (an empty container ends with its entry count, 0, and the
// end-of-object flag) and returns its bytes.
std::string one_object_rawlog(const std::string& path,
                              const mrpt::serialization::CSerializable& object) {
  {
    RawlogWriter w(path, {false, 1, "IMU"});
    w.write(object);
    w.commit();
  }
  return test::read_bytes(path);
}

// Writes `bytes` to `path`; RawlogReader must refuse it with a message containing `expected`.
void expect_refused(const std::string& path, const std::string& bytes,
                    const std::string& expected) {
  test::write_bytes(path, bytes);
  try {
    RawlogReader r(path);
    FAIL() << "no error";
  } catch (const core::IoError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST(LengthGuard, StopsAtASensoryFrameClaimingBillionsOfEntries) {
  test::TempDir dir;
  const auto path = dir.file("frame.rawlog");
  std::string bytes = one_object_rawlog(path, mrpt::obs::CSensoryFrame());
  ASSERT_GE(bytes.size(), 5u);
  bytes.replace(bytes.size() - 5, 4, std::string("\x00\x00\x00\x40", 4));
  expect_refused(path, bytes, "CSensoryFrame declares 1073741824 entries");
}

// Found by fuzz_rawlog (out of memory): a top-level CImage, which MRPT knows but a rawlog does
// not hold, whose damaged string length asked for 4 GB. The fuzzer's 35 bytes.
TEST(LengthGuard, RefusesATopLevelObjectThatNoRawlogHolds) {
  test::TempDir dir;
  const std::string bytes(
      "\x92mrpt::img'::CImage\x09\x09\xfe\xff\xff\xff\xff\xff\xfe\x10\x09"
      "\x00\x00\x00\x00\x1a",
      35);
  expect_refused(dir.file("image.rawlog"), bytes,
                 "its first object cannot be read: an object of class 'mrpt::img'::CImage', "
                 "which a rawlog does not hold");
}

}  // namespace
}  // namespace spinpdr::io

namespace spinpdr::io {
namespace {

int open_descriptors() {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) ++n;
  return n;
}

// Found by fuzz_rawlog (LeakSanitizer): a constructor that threw left the gzip file open.
TEST(RawlogReaderErrors, ARejectedFileIsClosed) {
  test::TempDir dir;
  const auto path = dir.file("text.rawlog");
  test::write_bytes(path, "this is text, not MRPT serialization\n");
  const int before = open_descriptors();
  for (int i = 0; i < 20; ++i) EXPECT_THROW(RawlogReader r(path), core::IoError);
  EXPECT_EQ(open_descriptors(), before);
}

}  // namespace
}  // namespace spinpdr::io

namespace spinpdr::io {
namespace {

// Found by fuzz_rawlog (UBSan): MRPT copies the data-present flags from the file byte for
// byte, so a damaged byte such as 0xF9 sat in a bool and reading it was undefined behaviour.
// Any byte but 0 now reads as present (this test fails under the sanitizer build without it).
TEST(RawlogReaderErrors, ADataPresentByteThatIsNotABool) {
  test::TempDir dir;
  const auto path = dir.file("flags.rawlog");
  {
    RawlogWriter w(path, {false, 1, "IMU"});
    auto samples = test::make_samples(2, 9);
    samples[1].has_mag = false;
    for (const auto& s : samples) w.write(s);
    w.commit();
  }
  std::string bytes = test::read_bytes(path);
  // Object 2: [flags][timestamp][doubles][label length]["IMU"][end flag]
  const auto label = bytes.rfind(std::string("\x03\x00\x00\x00IMU\x88", 8));
  ASSERT_NE(label, std::string::npos);
  const std::size_t n = mrpt::obs::COUNT_IMU_DATA_FIELDS;
  const std::size_t flags = label - 8 * n - 8 - n;
  ASSERT_EQ(bytes[flags + mrpt::obs::IMU_MAG_X], '\0');  // the magnetometer flags are off
  for (int k = 0; k < 3; ++k) bytes[flags + mrpt::obs::IMU_MAG_X + k] = '\xf9';
  test::write_bytes(path, bytes);
  ImuReader r(path);
  core::ImuSample s;
  ASSERT_TRUE(r.next(s));
  ASSERT_TRUE(r.next(s));
  EXPECT_TRUE(s.has_mag);
}

}  // namespace
}  // namespace spinpdr::io

namespace spinpdr::io {
namespace {

// Found by fuzz_rawlog (-malloc_limit_mb): one byte of the nested class name changed
// ("mrpt::posew::CPose3D", still CPose3D to MRPT, which ignores the namespace) hid a damaged
// label length from the guard, and MRPT allocated 3 GB. A nested class MRPT does not know at
// all is damage too.
TEST(LengthGuard, FindsTheLabelBehindADamagedPoseName) {
  test::TempDir dir;
  const auto path = dir.file("pose.rawlog");
  std::string bytes = with_label_length(plain_walk(dir, 10), 4, 0xC0000000u);
  std::size_t at = 0;
  for (int k = 0; k < 5; ++k) at = bytes.find("mrpt::poses::CPose3D", at + 1);
  ASSERT_NE(at, std::string::npos);
  bytes[at + std::string("mrpt::pose").size()] = 'w';
  std::size_t at2 = at;
  for (int k = 0; k < 3; ++k) at2 = bytes.find("mrpt::poses::CPose3D", at2 + 1);
  ASSERT_NE(at2, std::string::npos);
  bytes[at2 + std::string("mrpt::poses::CPose").size()] = 'X';  // object 8: "CPoseX"... unknown
  bytes[at2 + std::string("mrpt::poses::CPose").size() + 1] = 'X';
  test::write_bytes(path, bytes);
  ImuReader r(path);
  core::ImuSample s;
  while (r.next(s)) {
  }
  EXPECT_EQ(r.samples_read(), 4u);
  ASSERT_TRUE(r.damage().has_value());
  EXPECT_NE(r.damage()->find("damaged after object 4 (the last good one): CObservationIMU "
                             "declares a sensor label of 3221225472 bytes"),
            std::string::npos)
      << *r.damage();
  // The same file from object 7 on (the search skips offset 0): object 8 has a pose of a class
  // MRPT does not know.
  const auto rest = dir.file("rest.rawlog");
  std::size_t object6 = 0;
  for (int k = 0; k < 6; ++k) object6 = bytes.find("\x9amrpt::obs::CObservationIMU", object6 + 1);
  test::write_bytes(rest, bytes.substr(object6));
  ImuReader r2(rest);
  while (r2.next(s)) {
  }
  EXPECT_EQ(r2.samples_read(), 1u);
  ASSERT_TRUE(r2.damage().has_value());
  EXPECT_NE(r2.damage()->find("CObservationIMU does not start with its sensor pose"),
            std::string::npos)
      << *r2.damage();
}

}  // namespace
}  // namespace spinpdr::io

namespace spinpdr::io {
namespace {

// Found by fuzz_rawlog (-malloc_limit_mb): a damaged top-level class name
// ("mrpt:;obs::CObservationIMU", which MRPT still reads as CObservationIMU: it ignores the
// namespace) hid a damaged label length from the guard, and MRPT allocated 2 GB.
TEST(LengthGuard, FindsTheLabelBehindADamagedClassName) {
  test::TempDir dir;
  const auto path = dir.file("class.rawlog");
  std::string bytes = with_label_length(plain_walk(dir, 10), 6, 0x90000000u);
  std::size_t at = 0;
  for (int k = 0; k < 7; ++k) at = bytes.find("mrpt::obs::CObservationIMU", at + 1);
  ASSERT_NE(at, std::string::npos);
  bytes[at + 5] = ';';
  test::write_bytes(path, bytes);
  ImuReader r(path);
  core::ImuSample s;
  while (r.next(s)) {
  }
  EXPECT_EQ(r.samples_read(), 6u);
  ASSERT_TRUE(r.damage().has_value());
  EXPECT_NE(r.damage()->find("damaged after object 6 (the last good one): CObservationIMU "
                             "declares a sensor label of 2415919104 bytes"),
            std::string::npos)
      << *r.damage();
}

// Found by fuzz_rawlog (out of memory): a damaged first letter that MRPT still resolves hid
// an action collection's count from the guard, and MRPT grew a deque of a billion actions.
TEST(LengthGuard, FindsTheCountBehindADamagedContainerName) {
  test::TempDir dir;
  const auto path = dir.file("actions.rawlog");
  std::string bytes = one_object_rawlog(path, mrpt::obs::CActionCollection());
  const auto at = bytes.find("mrpt::obs::CActionCollection");
  ASSERT_NE(at, std::string::npos);
  bytes[at] = 'M';
  ASSERT_GE(bytes.size(), 5u);
  bytes.replace(bytes.size() - 5, 4, std::string("\x72\x70\x74\x3a", 4));  // the fuzzer's
  expect_refused(path, bytes, "CActionCollection declares 980709490 entries");
}

}  // namespace
}  // namespace spinpdr::io
