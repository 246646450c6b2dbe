// Batches through the real command line: shards merged by `spinpdr merge` equal the whole
// batch, and Ctrl-C after the first run leaves complete files only, a summary that says so and
// exit status 130.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "batch_test_util.h"
#include "test_support.h"

namespace spinpdr::batch {
namespace {

namespace fs = std::filesystem;

// Three short walks and a file that is no rawlog.
std::string write_batch(const spinpdr::test::TempDir& dir) {
  std::string ini = "[batch]\nruns = w1, bad, w2, w3\n[heading]\nalgorithms = spincal, rotvec\n";
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const std::string w = "w" + std::to_string(seed);
    test::short_walk(dir.path().string(), w, seed);
    ini += "[run." + w + "]\ninput.rawlog = " + w + ".rawlog\n";
  }
  spinpdr::test::write_bytes(dir.file("bad.rawlog"), "not a rawlog\n");
  ini += "[run.bad]\ninput.rawlog = bad.rawlog\n";
  spinpdr::test::write_bytes(dir.file("batch.ini"), ini);
  return dir.file("batch.ini");
}

int spinpdr_exit(const std::string& args) {
  int status = 0;
  spinpdr::test::run_command(std::string(SPINPDR_EXE) + " " + args + " 2>/dev/null", status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(BatchCli, ShardsMergedBySpinpdrMergeEqualTheWholeBatch) {
  spinpdr::test::TempDir dir;
  const std::string ini = write_batch(dir);
  const auto out = [&](const std::string& n) { return dir.file(n); };
  EXPECT_EQ(spinpdr_exit("run " + ini + " --quiet --out " + out("whole")), 1);  // 'bad' fails
  EXPECT_EQ(spinpdr_exit("run " + ini + " --quiet --jobs 2 --shard 0/2 --out " + out("s0")), 0);
  EXPECT_EQ(spinpdr_exit("run " + ini + " --quiet --jobs 1 --shard 1/2 --out " + out("s1")), 1);
  EXPECT_EQ(spinpdr_exit("merge " + out("s1") + " " + out("s0") + " -o " + out("merged")), 0);
  for (const char* f :
       {"summary.csv", "summary.json", "w1/metrics.json", "w2/metrics.json", "w3/metrics.json"}) {
    ASSERT_TRUE(fs::exists(out("whole") + "/" + f)) << f;
    EXPECT_EQ(spinpdr::test::read_bytes(out("merged") + "/" + f),
              spinpdr::test::read_bytes(out("whole") + "/" + f))
        << f;
  }
  EXPECT_EQ(test::tree(out("merged")), test::tree(out("whole")));
  // A second merge into the same folder would overwrite runs: refused.
  EXPECT_EQ(spinpdr_exit("merge " + out("s0") + " " + out("s1") + " -o " + out("merged")), 1);
}

TEST(BatchCli, SigintAfterTheFirstRunWritesAnInterruptedSummaryAndExits130) {
  spinpdr::test::TempDir dir;
  const int kRuns = 8;
  std::string ini = "[batch]\nruns = r1";
  for (int i = 2; i <= kRuns; ++i) ini += ", r" + std::to_string(i);
  ini += "\n";
  for (int i = 1; i <= kRuns; ++i) {
    const std::string walk = "w" + std::to_string(1 + (i - 1) % 3);
    test::short_walk(dir.path().string(), walk, static_cast<unsigned>(1 + (i - 1) % 3));
    ini += "[run.r" + std::to_string(i) + "]\ninput.rawlog = " + walk + ".rawlog\n";
  }
  spinpdr::test::write_bytes(dir.file("batch.ini"), ini);
  const std::string out = dir.file("out");

  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(SPINPDR_EXE, SPINPDR_EXE, "run", dir.file("batch.ini").c_str(), "--out", out.c_str(),
            "--jobs", "1", "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // The first run's metrics.json is its last file: once it is there, seven runs remain.
  // (A time-out only keeps a broken build from hanging the suite; nothing is timed.)
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(out + "/r1/metrics.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 130);

  const auto j = nlohmann::json::parse(spinpdr::test::read_bytes(out + "/summary.json"));
  EXPECT_EQ(j["batch"]["interrupted"], true);
  EXPECT_EQ(j["batch"]["runs_total"], kRuns);
  const int done = j["batch"]["runs_done"];
  EXPECT_GE(done, 1);
  EXPECT_LT(done, kRuns);
  EXPECT_EQ(j["runs"].size(), static_cast<std::size_t>(done));
  for (const auto& r : j["runs"]) {
    EXPECT_EQ(r["status"], "ok") << r.dump();
    EXPECT_TRUE(fs::exists(out + "/" + r["dir"].get<std::string>() + "/metrics.json"));
  }
  EXPECT_FALSE(fs::exists(out + "/r" + std::to_string(done + 1)));  // never started
  EXPECT_EQ(test::temp_files(out), std::vector<std::string>{});
  const std::string csv = spinpdr::test::read_bytes(out + "/summary.csv");
  EXPECT_NE(csv.find("\nr1,"), std::string::npos);
}

}  // namespace
}  // namespace spinpdr::batch
