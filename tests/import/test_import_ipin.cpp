// The IPIN GetSensorData importer (spinpdr/io/import_ipin.h) on committed excerpts of an A5
// (gyro 100 Hz, acc/mag 50 Hz) and an S7 (all 50 Hz) logfile, and on variants of them.
#include "spinpdr/io/import_ipin.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "import_test_util.h"
#include "spinpdr/core/errors.h"
#include "spinpdr/io/text_files.h"

namespace spinpdr::io {
namespace {

const std::string kA5 = test::data_file("ipin_a5_trial01_excerpt.txt");
const std::string kS7 = test::data_file("ipin_s7_trial21_excerpt.txt");
// "% Date of creation: Wed Jun 14 10:00:58 GMT+02:00 2023" = 2023-06-14 08:00:58 UTC.
constexpr double kA5Origin_s = 1686729658.0;

struct Record {
  std::string type;
  std::vector<double> v;  // the numeric fields after the type
};

std::vector<Record> records(const std::string& path) {
  std::vector<Record> out;
  for (const auto& line : test::read_lines(path)) {
    if (line.empty() || line[0] == '%') continue;
    Record r;
    std::stringstream ss(line);
    std::string cell;
    std::getline(ss, cell, ';');
    r.type = cell;
    while (std::getline(ss, cell, ';')) r.v.push_back(cell.empty() ? 0.0 : std::atof(cell.c_str()));
    out.push_back(r);
  }
  return out;
}

std::vector<Record> of_type(const std::vector<Record>& all, const std::string& type) {
  std::vector<Record> out;
  std::copy_if(all.begin(), all.end(), std::back_inserter(out),
               [&](const Record& r) { return r.type == type; });
  return out;
}

double min_offset(const std::vector<Record>& stream) {
  double best = INFINITY;
  for (const auto& r : stream) best = std::min(best, r.v[0] - r.v[1]);
  return best;
}

// WGS84 east/north offsets from the radii of curvature: exact to well under a millimetre over
// the few metres between two waypoints, and independent of GeographicLib.
Eigen::Vector2d local_en(double lat0, double lon0, double lat, double lon) {
  const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
  const double phi = lat0 * M_PI / 180, s2 = std::sin(phi) * std::sin(phi);
  const double n = a / std::sqrt(1 - e2 * s2), m = a * (1 - e2) / std::pow(1 - e2 * s2, 1.5);
  return {n * std::cos(phi) * (lon - lon0) * M_PI / 180, m * (lat - lat0) * M_PI / 180};
}

TEST(IpinImport, A5ExcerptSamplesAreTheGyroRecordsWithAccAndMagInterpolated) {
  test::TempDir dir;
  const auto r = test::import_into(dir, ImportFormat::kIpin, kA5);
  const auto s = test::read_rawlog(dir.file("out.rawlog"));
  const auto all = records(kA5);
  const auto gyro = of_type(all, "GYRO"), acce = of_type(all, "ACCE");
  const double off_g = min_offset(gyro), off_a = min_offset(acce);
  // Only timeline samples before the first or after the last sample of another stream go.
  ASSERT_LE(s.size(), gyro.size());
  ASSERT_GE(s.size(), gyro.size() - 4);
  std::size_t g = 0, with_acc = 0;
  for (const auto& x : s) {
    // 1e-6 s: the rawlog's 100 ns ticks and a UNIX-sized double.
    while (g < gyro.size() && kA5Origin_s + gyro[g].v[1] + off_g < x.t_s - 1e-6) ++g;
    ASSERT_LT(g, gyro.size()) << "a sample after the last GYRO record, t = " << x.t_s;
    EXPECT_NEAR(x.t_s, kA5Origin_s + gyro[g].v[1] + off_g, 1e-6);
    EXPECT_EQ(x.gyr_radps, Eigen::Vector3d(gyro[g].v[2], gyro[g].v[3], gyro[g].v[4]));
    if (!x.has_acc) continue;
    ++with_acc;
    const double t = x.t_s - kA5Origin_s - off_a;  // on the ACCE sensor clock
    const auto b =
        std::find_if(acce.begin(), acce.end(), [&](const Record& a) { return a.v[1] >= t; });
    ASSERT_TRUE(b != acce.begin() && b != acce.end());
    const auto& a = *(b - 1);
    const double w = (t - a.v[1]) / (b->v[1] - a.v[1]);
    EXPECT_LE(b->v[1] - a.v[1], 0.1);  // never across a longer gap
    // 1e-4 m/s^2: t comes back in 100 ns ticks, which moves w by up to 5e-6.
    EXPECT_NEAR(x.acc_mps2.y(), a.v[3] + w * (b->v[3] - a.v[3]), 1e-4);
  }
  // The three windows of the excerpt each lose a sample or two at their edges to ACCE.
  EXPECT_GE(with_acc, s.size() - 6);
  EXPECT_EQ(r.acc, with_acc);
  // The 40 ms ACCE dropout at AppTimestamp 73.90 s is bridged: every sample around it has acc.
  std::size_t around_gap = 0;
  for (const auto& x : s) {
    if (x.t_s < kA5Origin_s + 73.85 || x.t_s > kA5Origin_s + 73.95) continue;
    ++around_gap;
    EXPECT_TRUE(x.has_acc) << "t = " << x.t_s;
  }
  EXPECT_GE(around_gap, 9u);  // 0.1 s of 100 Hz gyro
  EXPECT_EQ(r.skipped_records.at("AHRS"), of_type(all, "AHRS").size());
  EXPECT_EQ(r.skipped_records.at("BLE4"), of_type(all, "BLE4").size());
  EXPECT_EQ(r.skipped_records.count("ACCE"), 0u);
}

TEST(IpinImport, PosiRecordsBecomeEnuWaypointsOnTheSampleClock) {
  test::TempDir dir;
  const auto r = test::import_into(dir, ImportFormat::kIpin, kA5);
  const auto posi = of_type(records(kA5), "POSI");
  ASSERT_EQ(posi.size(), 2u);
  const auto w = read_waypoints(dir.file("out_waypoints.txt"));
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(r.waypoints, 2u);
  EXPECT_EQ(w[0].x_m, 0.0);
  EXPECT_EQ(w[0].y_m, 0.0);
  const auto en = local_en(posi[0].v[2], posi[0].v[3], posi[1].v[2], posi[1].v[3]);
  EXPECT_NEAR(w[1].x_m, en.x(), 1e-3);
  EXPECT_NEAR(w[1].y_m, en.y(), 1e-3);
  EXPECT_NEAR(w[0].t_s, kA5Origin_s + 61.4235, 1e-6);
  EXPECT_NEAR(w[1].t_s, kA5Origin_s + 68.0502, 1e-6);
  EXPECT_EQ(w[1].floor, 0);
  const auto s = test::read_rawlog(dir.file("out.rawlog"));
  EXPECT_GT(w[0].t_s, s.front().t_s);
  EXPECT_LT(w[1].t_s, s.back().t_s);
}

TEST(IpinImport, S7ExcerptRunsAt50HzOnFloorMinusTwo) {
  test::TempDir dir;
  test::import_into(dir, ImportFormat::kIpin, kS7);
  const auto s = test::read_rawlog(dir.file("out.rawlog"));
  ASSERT_GT(s.size(), 20u);
  std::vector<double> steps;
  for (std::size_t i = 1; i < s.size(); ++i) steps.push_back(s[i].t_s - s[i - 1].t_s);
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  EXPECT_NEAR(steps[steps.size() / 2], 0.02, 0.001);
  const auto w = read_waypoints(dir.file("out_waypoints.txt"));
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].floor, -2);
}

TEST(IpinImport, TimelineCanBeTheAccelerometer) {
  test::TempDir dir;
  const auto o = test::options_from(dir, "[ipin]\ntimeline = ACCE\nmax_gap_s = 0.05\n");
  const auto r = test::import_into(dir, ImportFormat::kIpin, kA5, o);
  const auto acce = of_type(records(kA5), "ACCE");
  EXPECT_LE(r.samples, acce.size());
  EXPECT_GE(r.samples, acce.size() - 4);
  EXPECT_GE(r.gyr, r.samples - 6);
  EXPECT_THROW(test::options_from(dir, "[ipin]\ntimeline = gyro\n"), config::ConfigError);
}

TEST(IpinImport, MalformedVariantsAreSkippedAndCounted) {
  test::TempDir dir;
  auto lines = test::read_lines(kA5);
  std::map<std::string, std::vector<std::size_t>> at;
  for (std::size_t i = 0; i < lines.size(); ++i) at[lines[i].substr(0, 4)].push_back(i);
  const auto acc1 = at["ACCE"][5], acc2 = at["ACCE"][9], gyr = at["GYRO"][20];
  const auto mag = at["MAGN"][3], posi = at["POSI"][1];
  lines[acc1] = lines[acc1].substr(0, lines[acc1].rfind(';'));  // 6 fields
  lines[gyr] = "GYRO;61.4;65155.0;nan;0;0;3";
  // A SensorTimestamp equal to the previous ACCE's.
  lines[acc2] = lines[at["ACCE"][8]];
  // The header's layout for MAGN, with an empty field after Mag_X: accepted.
  std::size_t after_x = 0;
  for (int i = 0; i < 4; ++i) after_x = lines[mag].find(';', after_x) + 1;
  lines[mag].insert(after_x, ";");
  ASSERT_EQ(std::count(lines[mag].begin(), lines[mag].end(), ';'), 7);
  lines[posi] = "POSI;68.0502;2;123.0;11.1;0;100";
  ASSERT_GT(acc1, 40u);
  lines.insert(lines.begin() + 40, "hello world");  // line 41, the first malformed one
  lines.push_back("ACCE;74.2;65167.7");             // truncated: no end of line
  test::write_lines(dir.file("bad.txt"), lines, false);
  const auto r = test::import_into(dir, ImportFormat::kIpin, dir.file("bad.txt"));
  EXPECT_EQ(r.malformed.count, 4u);  // the short ACCE, hello world, the POSI, the last line
  EXPECT_EQ(r.non_finite.count, 1u);
  EXPECT_EQ(r.non_increasing.count, 1u);
  EXPECT_NE(r.non_increasing.first_reason.find("ACCE SensorTimestamp"), std::string::npos);
  EXPECT_EQ(r.waypoints, 1u);
  // Every MAGN record was read, also the one in the header's layout.
  const auto magn = of_type(records(kA5), "MAGN").size();
  EXPECT_TRUE(std::any_of(r.notes.begin(), r.notes.end(), [&](const std::string& n) {
    return n.rfind("MAGN: " + std::to_string(magn) + " samples", 0) == 0;
  }));
  const auto w = issue_warnings(r);
  ASSERT_GE(w.size(), 3u);
  EXPECT_NE(w[0].find("bad.txt:41: 4 malformed lines skipped (first: not a GetSensorData record)"),
            std::string::npos)
      << w[0];
}

TEST(IpinImport, NoInertialRecordsIsAnError) {
  test::TempDir dir;
  test::write_bytes(dir.file("posi.txt"),
                    "% Date of creation: Wed Jun 14 10:00:58 GMT+02:00 2023\n"
                    "POSI;61.4235;1;49.461316433032;11.110964442580;0;100\n"
                    "WIFI;61.5;1;eduroam;00:11:22:33:44:55;2412;-70\n");
  try {
    test::import_into(dir, ImportFormat::kIpin, dir.file("posi.txt"));
    FAIL() << "no exception";
  } catch (const core::IoError& e) {
    EXPECT_NE(
        std::string(e.what()).find("posi.txt: no inertial records (ACCE, GYRO, MAGN) in 3 lines"),
        std::string::npos)
        << e.what();
  }
  // Nothing written, not even a temporary file.
  std::vector<std::string> left;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"posi.txt"});
}

TEST(IpinImport, WithoutACreationDateTimeIsSecondsSinceTheLogStarted) {
  test::TempDir dir;
  auto lines = test::read_lines(kA5);
  lines.erase(std::remove_if(lines.begin(), lines.end(),
                             [](const std::string& l) {
                               return l.find("Date of creation") != std::string::npos;
                             }),
              lines.end());
  test::write_lines(dir.file("nodate.txt"), lines);
  const auto r = test::import_into(dir, ImportFormat::kIpin, dir.file("nodate.txt"));
  ASSERT_TRUE(r.t_first_s);
  EXPECT_NEAR(*r.t_first_s, 61.3, 0.05);  // the excerpt starts at AppTimestamp 61.30 s
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("no '% Date of creation"), std::string::npos);
  EXPECT_NEAR(read_waypoints(dir.file("out_waypoints.txt"))[0].t_s, 61.4235, 1e-9);
}

TEST(JavaDate, ParsesGmtOffsetsOnly) {
  EXPECT_EQ(parse_java_date("Wed Jun 14 10:00:58 GMT+02:00 2023"), kA5Origin_s);
  EXPECT_EQ(parse_java_date("Thu Jan 01 00:00:00 GMT 1970"), 0.0);
  EXPECT_EQ(parse_java_date("Thu Jan 01 00:00:00 UTC 1970"), 0.0);
  EXPECT_EQ(parse_java_date("Wed Dec 31 19:30:00 GMT-04:30 1969"), 0.0);
  EXPECT_FALSE(parse_java_date("Wed Jun 14 10:00:58 CEST 2023"));
  EXPECT_FALSE(parse_java_date("Wed Jux 14 10:00:58 GMT 2023"));
  EXPECT_FALSE(parse_java_date("yesterday"));
}

IpinStream line_stream(const std::vector<double>& sensor_t, const std::vector<double>& latency) {
  IpinStream s;
  for (std::size_t i = 0; i < sensor_t.size(); ++i)
    s.push_back({sensor_t[i] + 100.0 + latency[i], sensor_t[i],
                 Eigen::Vector3d(sensor_t[i], 2 * sensor_t[i], -1)});
  return s;
}

TEST(IpinMerge, OffsetIsTheLeastDelayedDelivery) {
  const auto s = line_stream({0.0, 0.02, 0.04, 0.06}, {0.005, 0.002, 0.06, 0.004});
  EXPECT_NEAR(sensor_to_app_offset_s(s), 100.002, 1e-12);
}

TEST(IpinMerge, InterpolatesLinearlyButNotAcrossGapsOrBeyondTheEnds) {
  const auto s = line_stream({0.0, 0.02, 0.04, 0.30, 0.32}, {0, 0, 0, 0, 0});
  std::size_t cursor = 0;
  Eigen::Vector3d v;
  ASSERT_TRUE(interpolate_stream(s, 0.005, 0.1, cursor, v));
  EXPECT_NEAR(v.x(), 0.005, 1e-15);
  EXPECT_NEAR(v.y(), 0.010, 1e-15);
  ASSERT_TRUE(interpolate_stream(s, 0.04, 0.1, cursor, v));  // a sample at a gap's edge
  EXPECT_EQ(v.x(), 0.04);
  EXPECT_FALSE(interpolate_stream(s, 0.1, 0.1, cursor, v));  // inside the 0.26 s gap
  EXPECT_TRUE(interpolate_stream(s, 0.1, 0.3, cursor, v));   // allowed with a larger limit
  EXPECT_NEAR(v.x(), 0.1, 1e-15);
  EXPECT_FALSE(interpolate_stream(s, -0.001, 0.1, cursor, v));
  EXPECT_FALSE(interpolate_stream(s, 0.321, 0.1, cursor, v));
  ASSERT_TRUE(interpolate_stream(s, 0.32, 0.1, cursor, v));
  EXPECT_EQ(v.x(), 0.32);
  ASSERT_TRUE(interpolate_stream(s, 0.01, 0.1, cursor, v));  // the cursor also goes back
  EXPECT_NEAR(v.x(), 0.01, 1e-15);
}

}  // namespace
}  // namespace spinpdr::io
