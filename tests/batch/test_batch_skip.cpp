// [batch] skip_missing: runs whose input file is absent are skipped, not failed.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "batch_test_util.h"
#include "spinpdr/batch/batch_run.h"
#include "spinpdr/batch/merge.h"
#include "spinpdr/batch/summary.h"
#include "spinpdr/config/ini.h"
#include "test_support.h"

namespace spinpdr::batch {
namespace {

// One walk that exists, one rawlog and one importer source that do not.
std::string write_batch(const spinpdr::test::TempDir& dir, const std::string& skip_line) {
  test::short_walk(dir.path().string(), "w1", 1);
  const std::string ini = dir.file("batch.ini");
  spinpdr::test::write_bytes(ini,
                             "[batch]\n"
                             "runs = w1, gone, gone_source\n" +
                                 skip_line +
                                 "[heading]\nalgorithms = magnetic\n"
                                 "[run.w1]\ninput.rawlog = w1.rawlog\n"
                                 "[run.gone]\ninput.rawlog = nowhere.rawlog\n"
                                 "[run.gone_source]\ninput.source = data/trial.txt\n"
                                 "input.importer = ipin\n");
  return ini;
}

TEST(SkipMissing, RunsWithAMissingInputAreSkippedWithThePathAndDoNotFail) {
  spinpdr::test::TempDir dir;
  const auto ini = write_batch(dir, "skip_missing = true\n");
  const auto spec = load_batch(ini);
  EXPECT_TRUE(spec.skip_missing);
  const std::string out = dir.file("out");
  BatchOptions o;
  o.jobs = 2;
  const auto r = run_batch(spec, out, o);
  ASSERT_EQ(r.results.size(), 3u);
  EXPECT_TRUE(r.results[0].ok) << r.results[0].error;
  EXPECT_EQ(r.failed(), 0u);
  EXPECT_EQ(r.skipped(), 2u);
  EXPECT_FALSE(r.interrupted);
  EXPECT_TRUE(r.results[1].skipped);
  EXPECT_FALSE(r.results[1].ok);
  EXPECT_EQ(r.results[1].error, "input.rawlog " + dir.file("nowhere.rawlog") + " does not exist");
  EXPECT_EQ(r.results[2].error, "input.source " + dir.file("data/trial.txt") + " does not exist");
  // A skipped run writes nothing: no folder that could pass for a result.
  EXPECT_FALSE(std::filesystem::exists(out + "/gone"));

  const auto summary = make_summary(ini, r, std::nullopt);
  EXPECT_EQ(summary.runs_failed, 0u);
  EXPECT_EQ(summary.runs_skipped, 2u);
  EXPECT_EQ(summary.runs_done, 3u);
  write_summary(out, summary);
  const auto j = nlohmann::json::parse(spinpdr::test::read_bytes(out + "/summary.json"));
  EXPECT_EQ(j["batch"]["runs_skipped"], 2);
  EXPECT_EQ(j["batch"]["runs_failed"], 0);
  EXPECT_EQ(j["runs"][0]["status"], "ok");
  EXPECT_EQ(j["runs"][1]["status"], "skipped");
  EXPECT_EQ(j["runs"][1]["error"], r.results[1].error);
  const std::string csv = spinpdr::test::read_bytes(out + "/summary.csv");
  EXPECT_NE(csv.find("\ngone,,,,,,,,,,,skipped\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\ngone_source,,,,,,,,,,,skipped\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nw1,magnetic,"), std::string::npos) << csv;

  // The summary reads back as written, and a merge keeps the skipped runs as skipped.
  const auto back = read_summary(out);
  ASSERT_EQ(back.runs.size(), 3u);
  EXPECT_TRUE(back.runs[1].skipped);
  EXPECT_EQ(back.runs[1].error, r.results[1].error);
  const auto merged = merge_outputs({out}, dir.file("merged"));
  EXPECT_EQ(merged.runs_skipped, 2u);
  EXPECT_EQ(merged.runs_failed, 0u);
  EXPECT_TRUE(merged.runs[2].skipped);
}

TEST(SkipMissing, ByDefaultAMissingInputIsAFailedRun) {
  spinpdr::test::TempDir dir;
  const auto spec = load_batch(write_batch(dir, ""));
  EXPECT_FALSE(spec.skip_missing);
  const auto r = run_batch(spec, dir.file("out"), {});
  ASSERT_EQ(r.results.size(), 3u);
  EXPECT_EQ(r.failed(), 2u);
  EXPECT_EQ(r.skipped(), 0u);
  EXPECT_FALSE(r.results[1].skipped);
  EXPECT_NE(r.results[1].error.find(dir.file("nowhere.rawlog")), std::string::npos)
      << r.results[1].error;
}

TEST(SkipMissing, AValueThatIsNoBooleanNamesTheLine) {
  spinpdr::test::TempDir dir;
  const auto ini = write_batch(dir, "skip_missing = maybe\n");
  try {
    load_batch(ini);
    FAIL() << "skip_missing = maybe was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("batch.ini:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("skip_missing"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace spinpdr::batch
