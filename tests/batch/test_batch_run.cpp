// Running batches: failures, jobs, shards and merge, stopping.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <memory>

#include "batch_test_util.h"
#include "spinpdr/batch/batch_run.h"
#include "spinpdr/batch/merge.h"
#include "spinpdr/batch/summary.h"
#include "spinpdr/core/errors.h"
#include "test_support.h"

namespace spinpdr::batch {
namespace {

namespace fs = std::filesystem;

// Four runs on three short simulated walks and one file that is no rawlog.
class Batch : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<spinpdr::test::TempDir>();
    for (unsigned seed = 1; seed <= 3; ++seed)
      test::short_walk(dir_->path().string(), "w" + std::to_string(seed), seed);
    spinpdr::test::write_bytes(dir_->file("bad.rawlog"), "not a rawlog\n");
    spinpdr::test::write_bytes(dir_->file("batch.ini"),
                               "[batch]\n"
                               "runs = w1, bad, w2, w3\n"
                               "[heading]\n"
                               "algorithms = spincal, magnetic, madgwick\n"
                               "[run.w1]\ninput.rawlog = w1.rawlog\n"
                               "[run.bad]\ninput.rawlog = bad.rawlog\n"
                               "[run.w2]\ninput.rawlog = w2.rawlog\nstep_length.k = 0.08\n"
                               "[run.w3]\ninput.rawlog = w3.rawlog\n");
  }
  static void TearDownTestSuite() { dir_.reset(); }

  static std::string ini() { return dir_->file("batch.ini"); }
  std::string out(const std::string& name) const { return work.file(name); }

  // Runs the batch into `out_dir` and writes its summary, as `spinpdr run` does.
  static BatchResult run(const std::string& out_dir, int jobs,
                         std::optional<Shard> shard = std::nullopt) {
    BatchOptions o;
    o.jobs = jobs;
    o.shard = shard;
    const auto r = run_batch(load_batch(ini()), out_dir, o);
    write_summary(out_dir, make_summary(ini(), r, shard));
    return r;
  }

  static std::unique_ptr<spinpdr::test::TempDir> dir_;
  spinpdr::test::TempDir work;
};
std::unique_ptr<spinpdr::test::TempDir> Batch::dir_;

TEST_F(Batch, ABadRunAmongGoodOnesIsRecordedAndTheOthersComplete) {
  const auto r = run(out("o"), 2);
  ASSERT_EQ(r.results.size(), 4u);
  EXPECT_FALSE(r.interrupted);
  EXPECT_EQ(r.failed(), 1u);
  EXPECT_FALSE(r.results[1].ok);
  EXPECT_EQ(r.results[1].name, "bad");
  EXPECT_NE(r.results[1].error.find(dir_->file("bad.rawlog")), std::string::npos)
      << r.results[1].error;
  EXPECT_EQ(r.results[1].error.find('\n'), std::string::npos);
  for (std::size_t i : {0u, 2u, 3u}) {
    EXPECT_TRUE(r.results[i].ok) << r.results[i].name << ": " << r.results[i].error;
    EXPECT_TRUE(fs::exists(out("o") + "/" + r.results[i].name + "/metrics.json"));
  }
  EXPECT_EQ(eval::to_json(r.results[2].metrics)["run"], "w2");

  const std::string csv = spinpdr::test::read_bytes(out("o") + "/summary.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "run,algorithm,steps,distance_m,distance_error_pct,closed,closure_error_m,closure_pct,"
            "ate_rmse_m,final_error_m,waypoint_p75_m,status");
  EXPECT_NE(csv.find("\nbad,,,,,,,,,,,error\n"), std::string::npos) << csv;
  // A walk with ground truth but no waypoints: ATE filled, waypoint_p75_m empty.
  EXPECT_NE(csv.find("\nw1,magnetic,"), std::string::npos) << csv;
  EXPECT_LT(csv.find("\nw1,spincal,"), csv.find("\nw1,magnetic,")) << "metrics.json's order";
  EXPECT_NE(csv.find(",,ok\n"), std::string::npos) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 3 * 3 + 1) << csv;

  const auto j = nlohmann::json::parse(spinpdr::test::read_bytes(out("o") + "/summary.json"));
  const nlohmann::json expected_batch = {
      {"config", ini()},   {"runs_total", 4},      {"runs_done", 4},  {"runs_failed", 1},
      {"runs_skipped", 0}, {"interrupted", false}, {"shard", nullptr}};
  EXPECT_EQ(j["batch"], expected_batch);
  EXPECT_EQ(j.size(), 2u);
  ASSERT_EQ(j["runs"].size(), 4u);
  EXPECT_EQ(j["runs"][0],
            (nlohmann::json{{"name", "w1"}, {"status", "ok"}, {"error", nullptr}, {"dir", "w1"}}));
  EXPECT_EQ(j["runs"][1]["status"], "error");
  EXPECT_EQ(j["runs"][1]["error"], r.results[1].error);
  EXPECT_EQ(j["runs"][1]["dir"], "bad");
}

TEST_F(Batch, OutputsDoNotDependOnTheNumberOfJobs) {
  run(out("j1"), 1);
  run(out("j2"), 2);
  const auto a = test::tree(out("j1"));
  const auto b = test::tree(out("j2"));
  ASSERT_GE(a.size(), 3u * 5u + 2u);  // five files or more per good run, and the summaries
  EXPECT_EQ(a, b);
}

TEST_F(Batch, ShardsMergedEqualTheWholeBatch) {
  run(out("whole"), 2);
  const auto s0 = run(out("s0"), 2, Shard{0, 2});
  const auto s1 = run(out("s1"), 1, Shard{1, 2});
  ASSERT_EQ(s0.results.size(), 2u);
  EXPECT_EQ(s0.results[1].name, "w2");
  EXPECT_EQ(s1.results[0].name, "bad");
  const auto s0_json = read_summary(out("s0"));
  EXPECT_EQ(s0_json.shard->text(), "0/2");
  EXPECT_EQ(s0_json.runs_total, 2u);

  const auto merged = merge_outputs({out("s1"), out("s0")}, out("merged"));
  EXPECT_EQ(merged.runs.size(), 4u);
  for (const char* f :
       {"summary.csv", "summary.json", "w1/metrics.json", "w2/metrics.json", "w3/metrics.json"})
    EXPECT_EQ(spinpdr::test::read_bytes(out("merged") + "/" + f),
              spinpdr::test::read_bytes(out("whole") + "/" + f))
        << f;
  EXPECT_EQ(test::tree(out("merged")), test::tree(out("whole")));
  EXPECT_TRUE(fs::exists(out("s0") + "/w1/metrics.json"));  // copied, not moved
}

// A second batch into the same --out: the first one's run folders stay (nothing is deleted),
// and are named, since summary.csv and the report now list only the second batch's runs.
TEST_F(Batch, RunFoldersOfAnEarlierBatchAreNamed) {
  run(out("o"), 2);
  fs::create_directories(out("o") + "/old_walk");
  spinpdr::test::write_bytes(out("o") + "/old_walk/metrics.json", "{}");
  fs::create_directories(out("o") + "/not_a_run");  // no metrics.json: not a run folder
  const std::vector<std::string> names = {"w1", "bad", "w2", "w3"};
  EXPECT_EQ(earlier_run_folders(out("o"), names), std::vector<std::string>{"old_walk"});
  const auto w = earlier_runs_warning(out("o"), earlier_run_folders(out("o"), names));
  EXPECT_EQ(w.rfind(out("o") + " holds 1 run folder of an earlier batch (old_walk): kept", 0), 0u)
      << w;
  // The runs of this batch, and a folder without runs, give no warning.
  EXPECT_TRUE(earlier_run_folders(out("o"), {"w1", "bad", "w2", "w3", "old_walk"}).empty());
  EXPECT_TRUE(earlier_run_folders(out("missing"), names).empty());
  EXPECT_EQ(earlier_runs_warning(out("o"), {}), "");
}

TEST_F(Batch, AShardWithoutRunsWritesAnEmptySummary) {
  const auto r = run(out("none/deeper"), 1, Shard{5, 8});  // four runs: indices 0..3
  EXPECT_TRUE(r.results.empty());
  EXPECT_FALSE(r.interrupted);
  const auto s = read_summary(out("none/deeper"));
  EXPECT_EQ(s.runs_total, 0u);
  EXPECT_EQ(s.shard->text(), "5/8");
  EXPECT_EQ(spinpdr::test::read_bytes(out("none/deeper") + "/summary.csv"),
            "run,algorithm,steps,distance_m,distance_error_pct,closed,closure_error_m,closure_pct,"
            "ate_rmse_m,final_error_m,waypoint_p75_m,status\n");
}

TEST_F(Batch, MergeRefusesDuplicatesMissingShardsAndExistingFolders) {
  run(out("s0"), 1, Shard{0, 2});
  run(out("s1"), 1, Shard{1, 2});
  const auto expect_refusal = [](const std::vector<std::string>& dirs, const std::string& to,
                                 const std::string& fragment) {
    try {
      merge_outputs(dirs, to);
      ADD_FAILURE() << "merged; expected an error containing: " << fragment;
    } catch (const core::IoError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_refusal({out("s0"), out("s0")}, out("m"), "shard 0/2 is given twice");
  expect_refusal({out("s0")}, out("m"), "shard 1/2 is missing from the merge");
  EXPECT_FALSE(fs::exists(out("m")));  // refused before anything was written
  merge_outputs({out("s0"), out("s1")}, out("m"));
  expect_refusal({out("m"), out("s0")}, out("m3"), "mixes sharded and unsharded outputs");
  // A run folder of that name in the target already: refused, nothing copied.
  fs::create_directories(out("m4/w2"));
  expect_refusal({out("s0"), out("s1")}, out("m4"), "m4/w2: exists already");
  EXPECT_FALSE(fs::exists(out("m4/w1")));
}

TEST_F(Batch, AStopRequestStartsNoNewRunAndLeavesOnlyCompleteFiles) {
  std::atomic<bool> stop{false};
  BatchOptions o;
  o.jobs = 1;
  o.stop = &stop;
  std::vector<std::string> in_order;
  o.on_finished = [&](const RunResult&, const Progress& p) {
    EXPECT_EQ(p.total, 4u);
    stop = true;  // as the SIGINT handler does, after the first run
  };
  o.on_in_order = [&](const RunResult& r) { in_order.push_back(r.name); };
  const auto r = run_batch(load_batch(ini()), out("i"), o);
  EXPECT_TRUE(r.interrupted);
  ASSERT_EQ(r.results.size(), 1u);
  EXPECT_EQ(in_order, (std::vector<std::string>{"w1"}));
  write_summary(out("i"), make_summary(ini(), r, std::nullopt));
  const auto s = read_summary(out("i"));
  EXPECT_TRUE(s.interrupted);
  EXPECT_EQ(s.runs_total, 4u);
  EXPECT_EQ(s.runs_done, 1u);
  EXPECT_EQ(test::temp_files(out("i")), std::vector<std::string>{});
  EXPECT_FALSE(fs::exists(out("i") + "/w2"));
}

TEST_F(Batch, RunsFinishInBatchOrderForOrderedOutputWhateverTheJobs) {
  BatchOptions o;
  o.jobs = 2;
  std::vector<std::size_t> order;
  o.on_in_order = [&](const RunResult& r) { order.push_back(r.index); };
  run_batch(load_batch(ini()), out("ord"), o);
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3}));
}

}  // namespace
}  // namespace spinpdr::batch
