// Text parsing, the sample sink and the report of spinpdr/io/import_common.h.
#include "spinpdr/io/import_common.h"

#include <gtest/gtest.h>

#include "import_test_util.h"
#include "spinpdr/core/errors.h"

namespace spinpdr::io {
namespace {

TEST(ParseNumber, AcceptsWholeCellsOnly) {
  double v = 0;
  EXPECT_EQ(parse_number("1.5", v), CellStatus::kOk);
  EXPECT_EQ(v, 1.5);
  EXPECT_EQ(parse_number("  -2e-3\t", v), CellStatus::kOk);
  EXPECT_EQ(v, -2e-3);
  EXPECT_EQ(parse_number("\"3.25\"", v), CellStatus::kOk);
  EXPECT_EQ(v, 3.25);
  EXPECT_EQ(parse_number("+4", v), CellStatus::kOk);
  EXPECT_EQ(v, 4.0);
  EXPECT_EQ(parse_number("1.2abc", v), CellStatus::kMalformed);
  EXPECT_EQ(parse_number("", v), CellStatus::kMalformed);
  EXPECT_EQ(parse_number("  ", v), CellStatus::kMalformed);
  EXPECT_EQ(parse_number("1,5", v), CellStatus::kMalformed);
  EXPECT_EQ(parse_number("1e999", v), CellStatus::kMalformed);  // out of range
  EXPECT_EQ(parse_number("nan", v), CellStatus::kNonFinite);
  EXPECT_EQ(parse_number("-inf", v), CellStatus::kNonFinite);
  EXPECT_EQ(parse_number("NaN", v), CellStatus::kNonFinite);
}

TEST(ParseInteger, RejectsFractionsAndText) {
  long long v = 0;
  EXPECT_EQ(parse_integer("01385", v), CellStatus::kOk);
  EXPECT_EQ(v, 1385);
  EXPECT_EQ(parse_integer("-2", v), CellStatus::kOk);
  EXPECT_EQ(v, -2);
  EXPECT_EQ(parse_integer("1.0", v), CellStatus::kMalformed);
  EXPECT_EQ(parse_integer("x", v), CellStatus::kMalformed);
}

TEST(ParseTime, KeepsUnixNanosecondsToDoublePrecision) {
  double t = 0;
  // 1.7e18 ns is beyond 2^53: parsed as one double it would be off by up to 128 ns before the
  // division; split into whole seconds and nanoseconds it is the double nearest the truth.
  ASSERT_EQ(parse_time_s("1700000000123456789", 9, t), CellStatus::kOk);
  EXPECT_EQ(t, 1700000000.0 + 0.123456789);
  ASSERT_EQ(parse_time_s("1500", 3, t), CellStatus::kOk);
  EXPECT_EQ(t, 1.5);
  ASSERT_EQ(parse_time_s("2.5", 3, t), CellStatus::kOk);  // fractional milliseconds
  EXPECT_DOUBLE_EQ(t, 0.0025);
  ASSERT_EQ(parse_time_s("-1500", 3, t), CellStatus::kOk);
  EXPECT_EQ(t, -1.5);
  EXPECT_EQ(parse_time_s("12:00", 0, t), CellStatus::kMalformed);
  EXPECT_EQ(parse_time_s("inf", 0, t), CellStatus::kNonFinite);
}

TEST(SplitFields, KeepsEmptyFieldsOrMergesBlanks) {
  std::vector<std::string_view> f;
  split_fields("a,,b,", ',', false, f);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[1], "");
  EXPECT_EQ(f[3], "");
  split_fields("  1.0 \t 2.0   3 ", ' ', true, f);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[2], "3");
  split_fields("", ',', false, f);
  EXPECT_EQ(f.size(), 1u);
}

TEST(SampleSink, DropsNonIncreasingTimesAndCountsThem) {
  ImportReport report;
  std::vector<double> written;
  SampleSink sink(report, [&](const core::ImuSample& s) { written.push_back(s.t_s); });
  core::ImuSample s;
  s.has_acc = true;
  for (const auto& [t, line] : std::vector<std::pair<double, int>>{
           {1.0, 1}, {1.01, 2}, {1.01, 3}, {1.005, 4}, {1.02, 5}, {1.5, 6}}) {
    s.t_s = t;
    sink.push(s, line);
  }
  EXPECT_EQ(written, (std::vector<double>{1.0, 1.01, 1.02, 1.5}));
  EXPECT_EQ(report.samples, 4u);
  EXPECT_EQ(report.acc, 4u);
  EXPECT_EQ(report.gyr, 0u);
  EXPECT_EQ(report.non_increasing.count, 2u);
  EXPECT_EQ(report.non_increasing.first_line, 3);
  EXPECT_DOUBLE_EQ(report.max_step_s, 0.48);
  EXPECT_DOUBLE_EQ(*report.mean_rate_hz(), 3 / 0.5);
}

TEST(ImportReport, WarningsNameFileLineAndCount) {
  ImportReport r;
  r.input = "walk.csv";
  r.malformed.add(7, "expected 4 fields, found 2");
  r.malformed.add(9, "later");
  r.non_finite.add(12, "NaN or Inf in acc");
  const auto w = issue_warnings(r);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], "walk.csv:7: 2 malformed lines skipped (first: expected 4 fields, found 2)");
  EXPECT_EQ(w[1], "walk.csv:12: 1 line with NaN or Inf skipped (first: NaN or Inf in acc)");
}

TEST(LineReader, FlagsAnUnterminatedLastLineAndStripsCarriageReturns) {
  test::TempDir dir;
  test::write_bytes(dir.file("a.txt"), "one\r\ntwo\nthr");
  LineReader in(dir.file("a.txt"));
  std::string line;
  ASSERT_TRUE(in.next(line));
  EXPECT_EQ(line, "one");
  EXPECT_FALSE(in.unterminated());
  ASSERT_TRUE(in.next(line));
  EXPECT_FALSE(in.unterminated());
  ASSERT_TRUE(in.next(line));
  EXPECT_EQ(line, "thr");
  EXPECT_TRUE(in.unterminated());
  EXPECT_EQ(in.line_number(), 3);
  EXPECT_FALSE(in.next(line));
  EXPECT_NE(line_problem(in, "x").find("truncated"), std::string::npos);
}

TEST(LineReader, MissingFileIsAnIoErrorNamingIt) {
  try {
    LineReader in("/no/such/walk.csv");
    FAIL() << "no exception";
  } catch (const core::IoError& e) {
    EXPECT_STREQ(e.what(), "/no/such/walk.csv: no such file");
  }
}

}  // namespace
}  // namespace spinpdr::io
