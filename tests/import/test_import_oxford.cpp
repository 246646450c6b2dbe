// The Oxford step-counter importer (spinpdr/io/import_oxford.h).
#include "spinpdr/io/import_oxford.h"

#include <gtest/gtest.h>

#include <sstream>

#include "import_test_util.h"
#include "spinpdr/io/text_files.h"

namespace spinpdr::io {
namespace {

const std::string kOxford = test::data_file("oxford_hand_excerpt.csv");

struct Row {
  long long t_ns;
  double ax, ay, az;
  int truth;
};

Row parse(const std::string& line) {
  Row r{};
  int app = 0, hw = 0;
  EXPECT_EQ(std::sscanf(line.c_str(), "%lld,%lf,%lf,%lf,%d,%d,%d", &r.t_ns, &r.ax, &r.ay, &r.az,
                        &app, &r.truth, &hw),
            7)
      << line;
  return r;
}

TEST(OxfordImport, AccelerometerOnlyWithTrueStepsWhereTheCountIncrements) {
  test::TempDir dir;
  const auto r = test::import_into(dir, ImportFormat::kOxford, kOxford);
  const auto s = test::read_rawlog(dir.file("out.rawlog"));
  const auto lines = test::read_lines(kOxford);
  ASSERT_EQ(s.size(), lines.size());
  std::vector<double> expected_steps;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Row row = parse(lines[i]);
    // ns since boot to s; MRPT's 100 ns ticks bound the difference.
    EXPECT_NEAR(s[i].t_s, static_cast<double>(row.t_ns) * 1e-9, 1e-7) << "line " << i + 1;
    EXPECT_EQ(s[i].acc_mps2, Eigen::Vector3d(row.ax, row.ay, row.az)) << "line " << i + 1;
    EXPECT_TRUE(s[i].has_acc);
    EXPECT_FALSE(s[i].has_gyr || s[i].has_mag);
    if (i > 0 && row.truth > parse(lines[i - 1]).truth)
      expected_steps.push_back(static_cast<double>(row.t_ns) * 1e-9);
  }
  const auto steps = read_steps(dir.file("out_steps.txt"));
  ASSERT_EQ(steps.size(), expected_steps.size());
  // The excerpt's counter goes from 16 to 21: five steps, none before its first line.
  EXPECT_EQ(steps.size(),
            static_cast<std::size_t>(parse(lines.back()).truth - parse(lines.front()).truth));
  for (std::size_t i = 0; i < steps.size(); ++i) {
    EXPECT_NEAR(steps[i].t_s, expected_steps[i], 1e-9);
    EXPECT_FALSE(steps[i].length_m);
  }
  EXPECT_EQ(r.true_steps, steps.size());
  EXPECT_EQ(r.side_file, dir.file("out_steps.txt"));
}

TEST(OxfordImport, RepeatedLinesAreDroppedAndStepsStillCountedOnce) {
  test::TempDir dir;
  auto lines = test::read_lines(kOxford);
  std::size_t step_line = 0;
  for (std::size_t i = 1; i < lines.size() && !step_line; ++i)
    if (parse(lines[i]).truth > parse(lines[i - 1]).truth) step_line = i;
  ASSERT_GT(step_line, 0u);
  lines.insert(lines.begin() + static_cast<long>(step_line) + 1, lines[step_line]);
  test::write_lines(dir.file("dup.csv"), lines);
  const auto r = test::import_into(dir, ImportFormat::kOxford, dir.file("dup.csv"));
  EXPECT_EQ(r.non_increasing.count, 1u);
  EXPECT_EQ(r.non_increasing.first_line, static_cast<int>(step_line) + 2);
  EXPECT_EQ(r.samples, lines.size() - 1);
  EXPECT_EQ(read_steps(dir.file("out_steps.txt")).size(), 5u);
}

TEST(OxfordImport, MalformedVariants) {
  test::TempDir dir;
  auto lines = test::read_lines(kOxford);
  lines[3] = lines[3].substr(0, lines[3].rfind(','));                     // line 4: 6 fields
  lines[7] = lines[7].substr(0, lines[7].find(',')) + ",1,2,3,0,1.5,0";   // line 8: 1.5 steps
  lines[9] = lines[9].substr(0, lines[9].find(',')) + ",inf,2,3,0,16,0";  // line 10: Inf
  lines.back() = lines.back().substr(0, 10);                              // truncated
  test::write_lines(dir.file("bad.csv"), lines, false);
  const auto r = test::import_into(dir, ImportFormat::kOxford, dir.file("bad.csv"));
  EXPECT_EQ(r.malformed.count, 3u);
  EXPECT_EQ(r.malformed.first_line, 4);
  EXPECT_EQ(r.non_finite.count, 1u);
  EXPECT_EQ(r.non_finite.first_line, 10);
  EXPECT_EQ(r.samples, lines.size() - 4);
}

// Found by fuzz_import_oxford (out of memory): a count of a billion made a billion steps.
TEST(OxfordImport, ACountThatJumpsByFarMoreThanAWalkIsAMalformedLine) {
  test::TempDir dir;
  test::write_bytes(dir.file("j.csv"),
                    "1000000000,0,0,9.8,0,5,0\n"
                    "1010000000,0,0,9.8,0,1022441916,0\n"  // 10 ms later
                    "1020000000,0,0,9.8,0,6,0\n"
                    "61020000000,0,0,9.8,0,206,0\n");  // 60 s later: 200 steps is a walk
  const auto r = test::import_into(dir, ImportFormat::kOxford, dir.file("j.csv"));
  EXPECT_EQ(r.malformed.count, 1u);
  EXPECT_EQ(r.malformed.first_line, 2);
  EXPECT_EQ(r.samples, 3u);
  EXPECT_EQ(read_steps(dir.file("out_steps.txt")).size(), 201u);
  // Found by fuzz_import_oxford (UndefinedBehaviorSanitizer): a time 1e9 s later and the
  // largest count overflowed the integer bound; the check is done in doubles.
  test::write_bytes(dir.file("k.csv"),
                    "-9223372036854775807,0,0,9.8,0,-9223372036854775807,0\n"
                    "999999999999999999,0,0,9.8,0,9223372036854775807,0\n");
  const auto k = test::import_into(dir, ImportFormat::kOxford, dir.file("k.csv"));
  EXPECT_EQ(k.malformed.count, 1u);
  EXPECT_EQ(k.samples, 1u);
}

TEST(OxfordImport, ACountThatGoesDownIsWarnedAbout) {
  test::TempDir dir;
  test::write_bytes(dir.file("c.csv"),
                    "1000000000,0,0,9.8,0,5,0\n"
                    "1010000000,0,0,9.8,0,6,0\n"
                    "1020000000,0,0,9.8,0,2,0\n"
                    "1030000000,0,0,9.8,0,3,0\n");
  const auto r = test::import_into(dir, ImportFormat::kOxford, dir.file("c.csv"));
  const auto steps = read_steps(dir.file("out_steps.txt"));
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_DOUBLE_EQ(steps[0].t_s, 1.01);
  EXPECT_DOUBLE_EQ(steps[1].t_s, 1.03);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("c.csv:3: the ground-truth step count went down 1 time (first: "),
            std::string::npos)
      << r.warnings[0];
}

}  // namespace
}  // namespace spinpdr::io
