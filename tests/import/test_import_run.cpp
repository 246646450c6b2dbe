// run_import (spinpdr/io/import.h): outputs, side files, refusals and never half-written files.
#include "spinpdr/io/import.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "import_test_util.h"
#include "spinpdr/config/ini.h"
#include "spinpdr/core/errors.h"

namespace spinpdr::io {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> files_in(const test::TempDir& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir.path()))
    out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(SideFilePath, ReplacesTheRawlogExtension) {
  EXPECT_EQ(side_file_path("dir/walk.rawlog", "_waypoints.txt"), "dir/walk_waypoints.txt");
  EXPECT_EQ(side_file_path("walk.rawlog", "_steps.txt"), "walk_steps.txt");
  EXPECT_EQ(side_file_path("/a/b/walk", "_steps.txt"), "/a/b/walk_steps.txt");
}

TEST(ImportFormat, NamesRoundTrip) {
  for (const auto& name : import_format_names()) {
    const auto f = parse_import_format(name);
    ASSERT_TRUE(f) << name;
    EXPECT_EQ(to_string(*f), name);
  }
  EXPECT_FALSE(parse_import_format("CSV"));
}

TEST(RunImport, RefusesToWriteOverTheInput) {
  test::TempDir dir;
  fs::copy_file(test::data_file("xsens_k_calibration_test1_head.txt"), dir.file("walk.rawlog"));
  const auto before = test::read_bytes(dir.file("walk.rawlog"));
  try {
    run_import(ImportFormat::kXsens, dir.file("walk.rawlog"), dir.file("walk.rawlog"), {});
    FAIL() << "no exception";
  } catch (const core::IoError& e) {
    EXPECT_NE(
        std::string(e.what()).find("walk.rawlog: is the input file: refusing to overwrite it"),
        std::string::npos)
        << e.what();
  }
  EXPECT_EQ(test::read_bytes(dir.file("walk.rawlog")), before);
  // Nor over it as the side file of the output.
  fs::copy_file(test::data_file("oxford_hand_excerpt.csv"), dir.file("w_steps.txt"));
  EXPECT_THROW(run_import(ImportFormat::kOxford, dir.file("w_steps.txt"), dir.file("w.rawlog"), {}),
               core::IoError);
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"w_steps.txt", "walk.rawlog"}));
}

TEST(RunImport, MissingInputNamesThePath) {
  try {
    run_import(ImportFormat::kOxford, "/no/such/walk.csv", "/tmp/never.rawlog", {});
    FAIL() << "no exception";
  } catch (const core::IoError& e) {
    EXPECT_STREQ(e.what(), "/no/such/walk.csv: no such file");
  }
}

TEST(RunImport, CsvWithoutAConfigSectionIsAConfigError) {
  test::TempDir dir;
  EXPECT_THROW(test::import_into(dir, ImportFormat::kCsv, test::data_file("fusion_ahrs_head.csv")),
               config::ConfigError);
  EXPECT_TRUE(files_in(dir).empty());
}

TEST(RunImport, AFailedSideFileTakesTheNewRawlogWithIt) {
  test::TempDir dir;
  // A directory where the waypoints file must go: its rename fails after the rawlog's.
  fs::create_directory(dir.file("out_waypoints.txt"));
  fs::create_directory(dir.file("out_waypoints.txt/keep"));
  EXPECT_THROW(
      test::import_into(dir, ImportFormat::kIpin, test::data_file("ipin_a5_trial01_excerpt.txt")),
      core::IoError);
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"out_waypoints.txt"});
}

TEST(RunImport, AFailedRawlogLeavesNoSideFile) {
  test::TempDir dir;
  fs::create_directory(dir.file("out.rawlog"));  // the rawlog's rename fails
  fs::create_directory(dir.file("out.rawlog/keep"));
  EXPECT_THROW(
      test::import_into(dir, ImportFormat::kOxford, test::data_file("oxford_hand_excerpt.csv")),
      core::IoError);
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"out.rawlog"});
}

TEST(RunImport, ReplacesAnOlderImportAndWarnsAboutForeignSideFiles) {
  test::TempDir dir;
  test::import_into(dir, ImportFormat::kOxford, test::data_file("oxford_hand_excerpt.csv"));
  const auto r = test::import_into(dir, ImportFormat::kXsens,
                                   test::data_file("xsens_k_calibration_test1_head.txt"));
  EXPECT_EQ(test::read_rawlog(dir.file("out.rawlog")).size(), 200u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("out_steps.txt: exists beside the output but this import did not "
                               "write it"),
            std::string::npos)
      << r.warnings[0];
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"out.rawlog", "out_steps.txt"}));
}

TEST(ImportOptions, ExampleConfigsLoad) {
  const auto dir = fs::path(SPINPDR_SOURCE_DIR) / "config_ini" / "import";
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".ini") continue;
    ++n;
    EXPECT_NO_THROW(load_import_options(config::Ini::load(e.path().string()))) << e.path();
  }
  EXPECT_GE(n, 2u);
}

TEST(ImportOptions, DefaultsIniMatchesTheBuiltInDefaults) {
  const auto path = std::string(SPINPDR_SOURCE_DIR) + "/config_ini/import/defaults.ini";
  const auto o = load_import_options(config::Ini::load(path));
  const ImportOptions d;
  EXPECT_EQ(o.ipin.timeline, d.ipin.timeline);
  EXPECT_EQ(o.ipin.max_gap_s, d.ipin.max_gap_s);
  EXPECT_EQ(o.ipin.sensor_label, d.ipin.sensor_label);
  EXPECT_EQ(o.xsens.mag_scale_uT, d.xsens.mag_scale_uT);
  EXPECT_EQ(o.xsens.sensor_label, d.xsens.sensor_label);
  EXPECT_EQ(o.oxford.sensor_label, d.oxford.sensor_label);
  EXPECT_FALSE(o.csv);
}

}  // namespace
}  // namespace spinpdr::io
