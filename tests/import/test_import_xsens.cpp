// The Xsens MTi CSV importer (spinpdr/io/import_xsens.h) on the committed excerpt and variants.
#include "spinpdr/io/import_xsens.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <sstream>

#include "import_test_util.h"
#include "spinpdr/core/errors.h"

namespace spinpdr::io {
namespace {

const std::string kXsens = test::data_file("xsens_k_calibration_test1_head.txt");

std::vector<double> row_values(const std::string& line) {
  std::vector<double> v;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
  return v;
}

// The excerpt with SampleTimeFine rewritten to start at `first_tick` (mod 2^32).
std::vector<std::string> with_ticks_from(std::int64_t first_tick) {
  auto lines = test::read_lines(kXsens);
  const auto t0 = static_cast<std::int64_t>(row_values(lines[1])[1]);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    auto& l = lines[i];
    const auto a = l.find(',') + 1;
    const auto b = l.find(',', a);
    const std::int64_t tick = std::stoll(l.substr(a, b - a)) - t0 + first_tick;
    l = l.substr(0, a) + std::to_string(tick % (std::int64_t{1} << 32)) + l.substr(b);
  }
  return lines;
}

TEST(XsensImport, ExcerptKeepsValuesAndStartsTimeAtZero) {
  test::TempDir dir;
  const auto r = test::import_into(dir, ImportFormat::kXsens, kXsens);
  std::string label;
  const auto s = test::read_rawlog(dir.file("out.rawlog"), &label);
  const auto lines = test::read_lines(kXsens);
  ASSERT_EQ(s.size(), lines.size() - 1);
  EXPECT_EQ(r.samples, 200u);
  EXPECT_EQ(label, "XSENS");
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto v = row_values(lines[i + 1]);
    EXPECT_EQ(s[i].acc_mps2, Eigen::Vector3d(v[2], v[3], v[4])) << "sample " << i;
    EXPECT_EQ(s[i].gyr_radps, Eigen::Vector3d(v[5], v[6], v[7])) << "sample " << i;
    // 50 uT per normalised unit; the gauss round trip costs an ulp or two.
    EXPECT_NEAR(s[i].mag_uT.y(), v[9] * 50.0, 1e-12) << "sample " << i;
    // SampleTimeFine steps of 100 ticks = 10 ms; MRPT keeps 100 ns, so 1e-9 s is exact enough.
    EXPECT_NEAR(s[i].t_s, (v[1] - 281696.0) * 1e-4, 1e-9) << "sample " << i;
  }
}

TEST(XsensImport, MagnetometerScaleComesFromTheIni) {
  test::TempDir dir;
  const auto o = test::options_from(dir, "[xsens]\nmag_scale_uT = 25\nsensor_label = MTI\n");
  test::import_into(dir, ImportFormat::kXsens, kXsens, o);
  std::string label;
  const auto s = test::read_rawlog(dir.file("out.rawlog"), &label);
  EXPECT_EQ(label, "MTI");
  EXPECT_NEAR(s[0].mag_uT.x(), -0.587153 * 25.0, 1e-12);
  EXPECT_THROW(test::options_from(dir, "[xsens]\nmag_scale_uT = fifty\n"), config::ConfigError);
  EXPECT_THROW(test::options_from(dir, "[xsens]\nmag_scale = 50\n"), config::ConfigError);
}

TEST(XsensImport, SampleTimeFineWrapsAt2To32) {
  test::TempDir dir;
  // Starting 550 ticks before the wrap: the sixth sample lands on 0 again.
  test::write_lines(dir.file("wrap.txt"), with_ticks_from((std::int64_t{1} << 32) - 550));
  const auto r = test::import_into(dir, ImportFormat::kXsens, dir.file("wrap.txt"));
  const auto s = test::read_rawlog(dir.file("out.rawlog"));
  ASSERT_EQ(s.size(), 200u);
  EXPECT_EQ(r.non_increasing.count, 0u);
  for (std::size_t i = 1; i < s.size(); ++i)
    EXPECT_NEAR(s[i].t_s - s[i - 1].t_s, 0.01, 1e-6) << "sample " << i;
}

TEST(TickUnwrapper, WrapsOnlyOnLargeStepsBack) {
  TickUnwrapper u;
  EXPECT_EQ(u.next(4294967000u), 4294967000);
  EXPECT_EQ(u.next(4294967295u), 4294967295);
  EXPECT_EQ(u.next(100u), 4294967296 + 100);
  EXPECT_EQ(u.next(50u), 4294967296 + 50);  // a small step back is not a wrap
}

TEST(XsensImport, MalformedVariants) {
  test::TempDir dir;
  auto lines = test::read_lines(kXsens);
  lines[5] = lines[5].substr(0, lines[5].rfind(','));  // line 6: a field missing
  const auto c = lines[10].find(',', lines[10].find(',') + 1);
  lines[10] = lines[10].substr(0, c) + ",x.5" + lines[10].substr(lines[10].find(',', c + 1));
  lines[20] = lines[20].substr(0, lines[20].find(',', lines[20].find(',') + 1)) +
              ",nan,0,0,0,0,0,0,0,0,0,0,0";  // line 21: NaN
  lines[30] = lines[29];                     // line 31: the same tick again
  lines[200] = lines[200].substr(0, 17);     // line 201: truncated
  test::write_lines(dir.file("bad.txt"), lines, false);
  const auto r = test::import_into(dir, ImportFormat::kXsens, dir.file("bad.txt"));
  EXPECT_EQ(r.malformed.count, 3u);
  EXPECT_EQ(r.malformed.first_line, 6);
  EXPECT_EQ(r.non_finite.count, 1u);
  EXPECT_EQ(r.non_finite.first_line, 21);
  EXPECT_EQ(r.non_increasing.count, 1u);
  EXPECT_EQ(r.non_increasing.first_line, 31);
  EXPECT_EQ(r.samples, 195u);
}

TEST(XsensImport, MissingMagColumnsGiveSamplesWithoutMag) {
  test::TempDir dir;
  test::write_bytes(dir.file("nomag.txt"),
                    "// Start Time: Unknown\n"
                    "PacketCounter\tSampleTimeFine\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n"
                    "1\t100\t0\t0\t9.8\t0\t0\t0.1\n"
                    "2\t200\t0\t0\t9.8\t0\t0\t0.2\n"
                    "4\t400\t0\t0\t9.8\t0\t0\t0.3\n");
  const auto r = test::import_into(dir, ImportFormat::kXsens, dir.file("nomag.txt"));
  const auto s = test::read_rawlog(dir.file("out.rawlog"));
  ASSERT_EQ(s.size(), 3u);
  EXPECT_FALSE(s[0].has_mag);
  EXPECT_TRUE(s[0].has_gyr);
  EXPECT_DOUBLE_EQ(s[2].t_s, 0.03);
  ASSERT_EQ(r.warnings.size(), 1u);  // packet 3 is missing
  EXPECT_NE(r.warnings[0].find("1 packets missing"), std::string::npos) << r.warnings[0];
}

TEST(XsensImport, AFileWithoutSampleTimeFineIsRejected) {
  test::TempDir dir;
  test::write_bytes(dir.file("x.txt"), "PacketCounter,Acc_X,Acc_Y,Acc_Z\n1,0,0,9.8\n");
  try {
    test::import_into(dir, ImportFormat::kXsens, dir.file("x.txt"));
    FAIL() << "no exception";
  } catch (const core::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("x.txt:1: no SampleTimeFine column"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.rawlog")));
}

}  // namespace
}  // namespace spinpdr::io
