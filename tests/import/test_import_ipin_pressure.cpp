// The IPIN importer's barometer (PRES records -> `<rawlog stem>_pressure.txt`) on the committed
// A5 excerpt and on variants of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "import_test_util.h"
#include "spinpdr/io/import_ipin.h"
#include "spinpdr/io/text_files.h"

namespace spinpdr::io {
namespace {

const std::string kA5 = test::data_file("ipin_a5_trial01_excerpt.txt");
// "% Date of creation: Wed Jun 14 10:00:58 GMT+02:00 2023" = 2023-06-14 08:00:58 UTC.
constexpr double kA5Origin_s = 1686729658.0;

struct Pres {
  double app_t_s, sensor_t_s, pressure_hpa;
};

std::vector<Pres> pres_records(const std::string& path) {
  std::vector<Pres> out;
  for (const auto& line : test::read_lines(path)) {
    if (line.rfind("PRES;", 0) != 0) continue;
    std::stringstream ss(line.substr(5));
    std::string a, s, p;
    std::getline(ss, a, ';');
    std::getline(ss, s, ';');
    std::getline(ss, p, ';');
    out.push_back({std::atof(a.c_str()), std::atof(s.c_str()), std::atof(p.c_str())});
  }
  return out;
}

TEST(IpinPressure, PresRecordsGoToThePressureFileOnTheSampleClock) {
  test::TempDir dir;
  const auto r = test::import_into(dir, ImportFormat::kIpin, kA5);
  const auto pres = pres_records(kA5);
  ASSERT_EQ(pres.size(), 6u);
  EXPECT_EQ(r.pressure_file, dir.file("out_pressure.txt"));
  EXPECT_EQ(r.pressure_samples, pres.size());
  EXPECT_EQ(r.skipped_records.count("PRES"), 0u);
  const auto p = read_pressure(dir.file("out_pressure.txt"));
  ASSERT_EQ(p.size(), pres.size());
  double offset_s = INFINITY;
  for (const auto& x : pres) offset_s = std::min(offset_s, x.app_t_s - x.sensor_t_s);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p[i].pressure_hpa, pres[i].pressure_hpa) << i;
    EXPECT_NEAR(p[i].t_s, kA5Origin_s + pres[i].sensor_t_s + offset_s, 1e-6) << i;
  }
  // The header comment says what the file is.
  const auto lines = test::read_lines(dir.file("out_pressure.txt"));
  ASSERT_GE(lines.size(), 2u);
  EXPECT_EQ(lines[0].rfind("# IPIN PRES barometer of ", 0), 0u) << lines[0];
  EXPECT_NE(format_import_report(r).find("6 pressure samples -> " + r.pressure_file),
            std::string::npos)
      << format_import_report(r);
  // Before the first POSI, during the app's start: within the samples' span.
  const auto s = test::read_rawlog(dir.file("out.rawlog"));
  EXPECT_NEAR(p.front().t_s, s.front().t_s, 0.2);
}

TEST(IpinPressure, MalformedPresLinesAreSkippedAndCountedWithTheirLine) {
  test::TempDir dir;
  auto lines = test::read_lines(kA5);
  std::vector<std::size_t> at;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].rfind("PRES;", 0) == 0) at.push_back(i);
  ASSERT_EQ(at.size(), 6u);
  lines[at[0]] = "PRES;61.31;65155.0;977.1";    // 4 fields
  lines[at[1]] = "PRES;61.41;65155.1;9x7.1;3";  // not a number
  lines[at[2]] = "PRES;61.51;65155.2;0.0;3";    // out of range
  lines[at[3]] = "PRES;67.95;65161.7;nan;3";    // NaN
  lines[at[5]] = lines[at[4]];                  // the same SensorTimestamp again
  test::write_lines(dir.file("bad.txt"), lines);
  const auto r = test::import_into(dir, ImportFormat::kIpin, dir.file("bad.txt"));
  EXPECT_EQ(r.malformed.count, 3u);
  EXPECT_EQ(r.malformed.first_line, static_cast<int>(at[0]) + 1);
  EXPECT_NE(r.malformed.first_reason.find("expected 5 fields PRES"), std::string::npos)
      << r.malformed.first_reason;
  EXPECT_EQ(r.non_finite.count, 1u);
  EXPECT_EQ(r.non_increasing.count, 1u);
  EXPECT_NE(r.non_increasing.first_reason.find("PRES SensorTimestamp"), std::string::npos);
  EXPECT_EQ(r.pressure_samples, 1u);  // only the fifth record is left
  const auto w = issue_warnings(r);
  ASSERT_FALSE(w.empty());
  EXPECT_NE(w[0].find("bad.txt:" + std::to_string(at[0] + 1) + ": 3 malformed lines skipped"),
            std::string::npos)
      << w[0];
}

TEST(IpinPressure, APhoneWithoutABarometerWritesNoPressureFile) {
  test::TempDir dir;
  auto lines = test::read_lines(kA5);
  lines.erase(std::remove_if(lines.begin(), lines.end(),
                             [](const std::string& l) { return l.rfind("PRES;", 0) == 0; }),
              lines.end());
  test::write_lines(dir.file("nopres.txt"), lines);
  // A pressure file of an older import beside the output is named, not taken as this one's.
  test::write_lines(dir.file("out_pressure.txt"), {"1 1000"});
  const auto r = test::import_into(dir, ImportFormat::kIpin, dir.file("nopres.txt"));
  EXPECT_TRUE(r.pressure_file.empty());
  EXPECT_EQ(r.pressure_samples, 0u);
  EXPECT_TRUE(std::any_of(r.warnings.begin(), r.warnings.end(), [&](const std::string& w) {
    return w.find("out_pressure.txt: exists beside the output but this import did not") !=
           std::string::npos;
  }));
}

}  // namespace
}  // namespace spinpdr::io
