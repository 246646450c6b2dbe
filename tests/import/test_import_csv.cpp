// The [csv] importer (spinpdr/io/import_csv.h) on the Fusion AHRS excerpt and on variants.
#include "spinpdr/io/import_csv.h"

#include <gtest/gtest.h>

#include <cmath>

#include "import_test_util.h"
#include "spinpdr/config/ini.h"

namespace spinpdr::io {
namespace {

const std::string kFusion = test::data_file("fusion_ahrs_head.csv");
const std::string kFusionIni =
    std::string(SPINPDR_SOURCE_DIR) + "/config_ini/import/fusion_ahrs_csv.ini";
constexpr double kDeg = M_PI / 180.0;
// The rawlog stores the magnetometer in gauss: uT / 100 * 100 is within an ulp or two.
constexpr double kMagTol_uT = 1e-12;

ImportOptions fusion_options() {
  return load_import_options(config::Ini::load(kFusionIni));
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(CsvImport, FusionExampleConfigConvertsDegreesGAndMicrotesla) {
  test::TempDir dir;
  const auto r = test::import_into(dir, ImportFormat::kCsv, kFusion, fusion_options());
  std::string label;
  const auto s = test::read_rawlog(dir.file("out.rawlog"), &label);
  ASSERT_EQ(s.size(), 200u);  // the excerpt: a header and 200 rows
  EXPECT_EQ(r.samples, 200u);
  EXPECT_EQ(label, "FUSION");
  // First row: 0,0.01644619,-0.1517251,0.1080897,0.001015204,-0.02045836,0.9970807,
  //            15.3017,0.4328527,-41.06483
  EXPECT_EQ(s[0].t_s, 0.0);
  EXPECT_NEAR(s[1].t_s, 0.010078907, 1e-7);  // MRPT keeps 100 ns ticks
  EXPECT_DOUBLE_EQ(s[0].gyr_radps.x(), 0.01644619 * kDeg);
  EXPECT_DOUBLE_EQ(s[0].gyr_radps.y(), -0.1517251 * kDeg);
  EXPECT_DOUBLE_EQ(s[0].acc_mps2.z(), 0.9970807 * 9.80665);
  EXPECT_DOUBLE_EQ(s[0].acc_mps2.x(), 0.001015204 * 9.80665);
  EXPECT_NEAR(s[0].mag_uT.x(), 15.3017, kMagTol_uT);
  EXPECT_NEAR(s[0].mag_uT.z(), -41.06483, kMagTol_uT);
  EXPECT_TRUE(s[0].has_acc && s[0].has_gyr && s[0].has_mag);
  EXPECT_EQ(r.malformed.count + r.non_finite.count + r.non_increasing.count, 0u);
}

TEST(CsvImport, IndicesWhitespaceMillisecondsAxesAndAMissingSensor) {
  test::TempDir dir;
  test::write_bytes(dir.file("log.txt"),
                    "# logger v1\n"
                    "1000   0.1 0.2 9.8   10 20 30\n"
                    "1010\t0.1 0.2 9.8   10 20 30\n");
  const auto o = test::options_from(dir,
                                    "[csv]\nheader = false\ndelimiter = whitespace\n"
                                    "time_column = 0\ntime_unit = ms\n"
                                    "acc_columns = 1, 2, 3\nacc_axes = -y, x, z\n"
                                    "gyr_columns = 4, 5, 6\ngyr_unit = deg/s\n");
  const auto r = test::import_into(dir, ImportFormat::kCsv, dir.file("log.txt"), o);
  const auto s = test::read_rawlog(dir.file("out.rawlog"));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s[0].t_s, 1.0);
  EXPECT_DOUBLE_EQ(s[1].t_s, 1.01);
  EXPECT_EQ(s[0].acc_mps2, Eigen::Vector3d(-0.2, 0.1, 9.8));
  EXPECT_DOUBLE_EQ(s[0].gyr_radps.z(), 30 * kDeg);
  EXPECT_FALSE(s[0].has_mag);  // no mag_columns: samples without the field
  EXPECT_EQ(r.mag, 0u);
  EXPECT_EQ(r.acc, 2u);
}

TEST(CsvImport, EmptySensorCellsGiveASampleWithoutThatSensor) {
  test::TempDir dir;
  test::write_bytes(dir.file("log.csv"),
                    "t;ax;ay;az;mx;my;mz\n"
                    "0.00;0;0;9.8;1;2;3\n"
                    "0.01;0;0;9.8;;;\n"
                    "0.02;0;0;9.8;1;;3\n");
  const auto o = test::options_from(dir,
                                    "[csv]\ndelimiter = \";\"\ntime_column = t\n"
                                    "acc_columns = ax, ay, az\n"
                                    "mag_columns = mx, my, mz\nmag_unit = gauss\n");
  const auto r = test::import_into(dir, ImportFormat::kCsv, dir.file("log.csv"), o);
  const auto s = test::read_rawlog(dir.file("out.rawlog"));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_TRUE(s[0].has_mag);
  EXPECT_NEAR(s[0].mag_uT.y(), 200.0, 1e-12);  // 2 gauss
  EXPECT_FALSE(s[1].has_mag);
  EXPECT_EQ(r.malformed.count, 1u);  // one of three cells empty: not a sample
  EXPECT_EQ(r.malformed.first_line, 4);
}

TEST(CsvImport, MalformedVariantsAreSkippedCountedAndLocated) {
  test::TempDir dir;
  auto lines = test::read_lines(kFusion);
  ASSERT_EQ(lines.size(), 201u);
  lines[9] = "0.09,abc,0,0,0,0,1,1,1,1";                      // line 10: not a number
  lines[19] = lines[19].substr(0, lines[19].rfind(','));      // line 20: a field missing
  lines[29] = "0.29,nan,0,0,0,0,1,1,1,1";                     // line 30: NaN
  lines[39] = "0.3" + lines[39].substr(lines[39].find(','));  // line 40: time goes back
  lines[200] = lines[200].substr(0, 30);                      // line 201: cut, no newline
  test::write_lines(dir.file("bad.csv"), lines, false);
  const auto r = test::import_into(dir, ImportFormat::kCsv, dir.file("bad.csv"), fusion_options());
  EXPECT_EQ(r.malformed.count, 3u);
  EXPECT_EQ(r.malformed.first_line, 10);
  EXPECT_EQ(r.non_finite.count, 1u);
  EXPECT_EQ(r.non_finite.first_line, 30);
  EXPECT_EQ(r.non_increasing.count, 1u);
  EXPECT_EQ(r.non_increasing.first_line, 40);
  EXPECT_EQ(r.samples, 195u);
  EXPECT_EQ(test::read_rawlog(dir.file("out.rawlog")).size(), 195u);
  const auto w = issue_warnings(r);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NE(w[0].find("bad.csv:10: 3 malformed lines skipped (first: not a number in gyr)"),
            std::string::npos)
      << w[0];
}

TEST(CsvImport, TruncatedLastLineIsReportedAsSuch) {
  test::TempDir dir;
  auto lines = test::read_lines(kFusion);
  lines.back() = lines.back().substr(0, 20);
  test::write_lines(dir.file("cut.csv"), lines, false);
  const auto r = test::import_into(dir, ImportFormat::kCsv, dir.file("cut.csv"), fusion_options());
  EXPECT_EQ(r.malformed.count, 1u);
  EXPECT_EQ(r.malformed.first_line, 201);
  EXPECT_NE(r.malformed.first_reason.find("truncated"), std::string::npos);
  EXPECT_EQ(r.samples, 199u);
}

TEST(CsvOptions, UnknownUnitNamesTheIniLine) {
  test::TempDir dir;
  const auto e = error_of([&] {
    test::options_from(dir, "[csv]\ntime_column = t\nacc_columns = a, b, c\nacc_unit = mps\n");
  });
  EXPECT_NE(e.find("import.ini:4: [csv] acc_unit: 'mps' is not one of m/s^2, g"), std::string::npos)
      << e;
  const auto t = error_of([&] {
    test::options_from(dir, "[csv]\ntime_column = t\ntime_unit = sec\nacc_columns = a, b, c\n");
  });
  EXPECT_NE(t.find("import.ini:3: [csv] time_unit: 'sec' is not one of s, ms, us, ns"),
            std::string::npos)
      << t;
  const auto m = error_of([&] {
    test::options_from(dir, "[csv]\ntime_column = t\nmag_columns = a, b, c\nmag_unit = mT\n");
  });
  EXPECT_NE(m.find("import.ini:4: [csv] mag_unit: 'mT' is not one of T, uT, nT, gauss"),
            std::string::npos)
      << m;
}

TEST(CsvOptions, StrictKeysNumbersListsAndAxes) {
  test::TempDir dir;
  const std::string base = "[csv]\ntime_column = t\nacc_columns = a, b, c\n";
  EXPECT_NE(error_of([&] { test::options_from(dir, base + "acc_colums = a, b, c\n"); })
                .find("import.ini:4: unknown key 'acc_colums' in [csv] (did you mean "
                      "'acc_columns'?)"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              test::options_from(dir, base + "skip_lines = 2x\n");
            }).find("import.ini:4: [csv] skip_lines: '2x' is not a whole number"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              test::options_from(dir, base + "gyr_columns = a, b\n");
            }).find("import.ini:4: [csv] gyr_columns: expected three columns"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              test::options_from(dir, base + "acc_axes = x, x, z\n");
            }).find("import.ini:4: [csv] acc_axes: axis x appears twice"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              test::options_from(dir, base + "delimiter = ;\n");
            }).find("import.ini:4: [csv] delimiter: '' is not one character"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              test::options_from(dir, "[csv]\nacc_columns = a, b, c\n");
            }).find("import.ini:1: [csv] time_column is required"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              test::options_from(dir, "[csv]\ntime_column = t\n");
            }).find("names no sensor columns"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              test::options_from(dir, "[cvs]\n");
            }).find("import.ini:1: unknown section [cvs]"),
            std::string::npos);
}

TEST(CsvImport, ColumnNotInTheHeaderNamesTheIniLineAndSuggests) {
  test::TempDir dir;
  const auto o = test::options_from(
      dir,
      "[csv]\ntime_column = Time(s)\nacc_columns = Accelerometer X (g), Accelerometer Y (g), "
      "Accelerometer Z (g)\n");
  const auto e = error_of([&] { test::import_into(dir, ImportFormat::kCsv, kFusion, o); });
  EXPECT_NE(e.find("import.ini:2: [csv] time_column: no column 'Time(s)' in the header at "),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("fusion_ahrs_head.csv:1 (did you mean 'Time (s)'?)"), std::string::npos) << e;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.rawlog")));
}

// Windows editors save UTF-8 with a byte-order mark: it is no part of the first column's name
// (or the first number, without a header).
TEST(CsvImport, AByteOrderMarkAtTheStartIsIgnored) {
  test::TempDir dir;
  test::write_bytes(dir.file("log.csv"), "\xEF\xBB\xBFt,ax,ay,az\r\n0,0,0,9.8\r\n0.01,0,0,9.8\r\n");
  auto o = test::options_from(dir, "[csv]\ntime_column = t\nacc_columns = ax, ay, az\n");
  EXPECT_EQ(test::import_into(dir, ImportFormat::kCsv, dir.file("log.csv"), o).samples, 2u);
  test::write_bytes(dir.file("log.csv"),
                    "\xEF\xBB\xBF"
                    "0,0,0,9.8\n0.01,0,0,9.8\n");
  o = test::options_from(dir, "[csv]\nheader = false\ntime_column = 0\nacc_columns = 1, 2, 3\n");
  const auto r = test::import_into(dir, ImportFormat::kCsv, dir.file("log.csv"), o);
  EXPECT_EQ(r.samples, 2u);
  EXPECT_EQ(r.malformed.count, 0u);
  // On a later line the mark is data, not dropped: that line is malformed.
  test::write_bytes(dir.file("log.csv"),
                    "0,0,0,9.8\n\xEF\xBB\xBF"
                    "0.01,0,0,9.8\n0.02,0,0,9.8\n");
  const auto later = test::import_into(dir, ImportFormat::kCsv, dir.file("log.csv"), o);
  EXPECT_EQ(later.samples, 2u);
  EXPECT_EQ(later.malformed.count, 1u);
  EXPECT_EQ(later.malformed.first_line, 2);
}

// Anywhere else the mark is data: a header name that holds one is shown with it.
TEST(CsvImport, InvisibleCharactersInTheHeaderAreShownEscaped) {
  test::TempDir dir;
  test::write_bytes(dir.file("log.csv"),
                    "t,\xEF\xBB\xBF"
                    "ax,ay\xE2\x80\x8B,az\xC2\xA0\n0,0,0,9.8\n");
  const auto o = test::options_from(dir, "[csv]\ntime_column = t\nacc_columns = ax, ay, az\n");
  const auto e =
      error_of([&] { test::import_into(dir, ImportFormat::kCsv, dir.file("log.csv"), o); });
  EXPECT_NE(e.find("import.ini:3: [csv] acc_columns: no column 'ax' in the header at " +
                   dir.file("log.csv") +
                   ":1 (did you mean '\\ufeffax'?); it has t, \\ufeffax, ay\\u200b, az\\u00a0"),
            std::string::npos)
      << e;
}

// A header that did not split holds the delimiter it was written with: the message names it.
TEST(CsvImport, AHeaderOfOneFieldSuggestsTheDelimiterItHolds) {
  test::TempDir dir;
  test::write_bytes(dir.file("log.csv"), "t;ax;ay;az;mx;my;mz;n\n0;0;0;9.8;1;2;3;0\n");
  const auto o = test::options_from(dir, "[csv]\ntime_column = t\nacc_columns = ax, ay, az\n");
  EXPECT_EQ(error_of([&] { test::import_into(dir, ImportFormat::kCsv, dir.file("log.csv"), o); }),
            dir.file("import.ini") + ":2: [csv] time_column: no column 't' in the header at " +
                dir.file("log.csv") +
                ":1; the header is one field; it holds ';' 7 times: set delimiter = semicolon");
  test::write_bytes(dir.file("log.csv"), "t\tax\tay\taz\n0\t0\t0\t9.8\n");
  EXPECT_NE(error_of([&] {
              test::import_into(dir, ImportFormat::kCsv, dir.file("log.csv"), o);
            }).find("; the header is one field; it holds '\\t' 3 times: set delimiter = tab"),
            std::string::npos);
  test::write_bytes(dir.file("log.csv"), "0|0|0|9.8\n");
  const auto no_header =
      test::options_from(dir, "[csv]\nheader = false\ntime_column = 0\nacc_columns = 1, 2, 3\n");
  EXPECT_EQ(
      error_of([&] { test::import_into(dir, ImportFormat::kCsv, dir.file("log.csv"), no_header); }),
      dir.file("log.csv") +
          ":1: has 1 fields, but [csv] uses column 3; the first line is one field; it "
          "holds '|' 3 times: set delimiter = |");
}

TEST(CsvImport, IndexBeyondTheFirstRowIsAConfigError) {
  test::TempDir dir;
  test::write_bytes(dir.file("log.txt"), "1,2,3\n");
  const auto o = test::options_from(dir,
                                    "[csv]\nheader = false\ntime_column = 0\n"
                                    "acc_columns = 1, 2, 3\n");
  EXPECT_NE(error_of([&] {
              test::import_into(dir, ImportFormat::kCsv, dir.file("log.txt"), o);
            }).find("log.txt:1: has 3 fields, but [csv] uses column 3"),
            std::string::npos);
}

TEST(AxisMap, PermutesAndFlips) {
  const auto m = parse_axis_map({"-y", "+x", "z"});
  EXPECT_EQ(m.apply({1, 2, 3}), Eigen::Vector3d(-2, 1, 3));
  EXPECT_FALSE(m.is_identity());
  EXPECT_TRUE(parse_axis_map({"x", "y", "z"}).is_identity());
  EXPECT_THROW(parse_axis_map({"x", "y"}), std::invalid_argument);
  EXPECT_THROW(parse_axis_map({"x", "y", "w"}), std::invalid_argument);
  EXPECT_THROW(parse_axis_map({"x", "-x", "z"}), std::invalid_argument);
}

}  // namespace
}  // namespace spinpdr::io
