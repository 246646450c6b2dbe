// The batch INI: runs, overrides and their precedence, and the errors a typo gets.
#include <gtest/gtest.h>

#include <filesystem>

#include "spinpdr/batch/batch_config.h"
#include "spinpdr/config/section.h"
#include "test_support.h"

namespace spinpdr::batch {
namespace {

namespace fs = std::filesystem;

// Runs `body`, expecting a ConfigError whose one-line message contains `fragment`.
template <typename F>
void expect_error(F&& body, const std::string& fragment) {
  try {
    body();
    ADD_FAILURE() << "no ConfigError; expected one containing: " << fragment;
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

class BatchIni : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* n : {"a.rawlog", "b.rawlog", "c.rawlog"}) test::write_bytes(dir.file(n), "x");
  }
  // Writes b.ini and loads it.
  BatchSpec load(const std::string& text, const std::vector<std::string>& sets = {}) {
    test::write_bytes(dir.file("b.ini"), text);
    std::vector<SetOverride> parsed;
    for (const auto& s : sets) parsed.push_back(parse_set(s));
    return load_batch(dir.file("b.ini"), parsed);
  }
  std::string ini_path() const { return dir.file("b.ini"); }
  test::TempDir dir;
};

const char* kTwoRuns =
    "[batch]\n"                   // 1
    "runs = walk_a, walk_b\n"     // 2
    "[step_length]\n"             // 3
    "k = 0.1\n"                   // 4
    "[run.walk_a]\n"              // 5
    "input.rawlog = a.rawlog\n"   // 6
    "step_length.k = 0.2\n"       // 7
    "[run.walk_b]\n"              // 8
    "input.rawlog = b.rawlog\n";  // 9

TEST_F(BatchIni, PrecedenceIsDefaultsGlobalRunThenSet) {
  const auto spec = load(kTwoRuns);
  ASSERT_EQ(spec.runs.size(), 2u);
  const auto a = spec.runs[0].config;
  const auto b = spec.runs[1].config;
  EXPECT_EQ(a.name, "walk_a");
  EXPECT_EQ(b.name, "walk_b");
  EXPECT_DOUBLE_EQ(a.step_length.k, 0.2);  // [run.walk_a] over the global section
  EXPECT_DOUBLE_EQ(b.step_length.k, 0.1);  // the global section over the default
  EXPECT_DOUBLE_EQ(b.step_detection.lowpass_hz, pdr::StepDetectionParams{}.lowpass_hz);
  EXPECT_EQ(a.input.rawlog, dir.file("a.rawlog"));  // relative to the batch INI
  const auto set = load(kTwoRuns, {"step_length.k=0.3"});
  EXPECT_DOUBLE_EQ(set.runs[0].config.step_length.k, 0.3);  // --set over everything
  EXPECT_DOUBLE_EQ(set.runs[1].config.step_length.k, 0.3);
  // --dry-run says where each value came from.
  const std::string text = describe_run(set.runs[0]);
  EXPECT_NE(text.find("input.rawlog = a.rawlog  ; " + ini_path() + ":6"), std::string::npos)
      << text;
  EXPECT_NE(text.find("step_length.k = 0.3  ; --set step_length.k=0.3"), std::string::npos) << text;
}

TEST_F(BatchIni, AnUnknownKeyInARunSectionNamesItsLineAndTheNearestKey) {
  expect_error([&] { load(std::string(kTwoRuns) + "step_length.kk = 0.2\n"); },
               ini_path() + ":10: unknown key 'kk' in [step_length] (did you mean 'k'?)");
  expect_error([&] { load(std::string(kTwoRuns) + "sensr.up_axis = +x\n"); },
               ini_path() +
                   ":10: [run.walk_b] sensr.up_axis: unknown section [sensr] (did you "
                   "mean [sensor]?)");
  expect_error([&] { load(std::string(kTwoRuns) + "up_axis = +x\n"); },
               ini_path() + ":10: [run.walk_b] 'up_axis': expected section.key = value");
}

TEST_F(BatchIni, MalformedValuesAndStraySectionsAreErrorsWithTheirLine) {
  expect_error([&] { load(std::string(kTwoRuns) + "step_length.k = 0.1x\n"); },
               ini_path() + ":10: [step_length] k: '0.1x' is not a number");
  expect_error(
      [&] { load(std::string(kTwoRuns) + "[run.walk_c]\ninput.rawlog = c.rawlog\n"); },
      ini_path() + ":10: [run.walk_c] is no run of this batch (did you mean [run.walk_a]?)");
  expect_error([&] { load(std::string(kTwoRuns) + "[bach]\n"); },
               ini_path() + ":10: unknown section [bach] (did you mean [batch]?)");
  expect_error([&] { load("[batch]\nrunz = a\n"); }, ":2: unknown key 'runz' in [batch]");
  expect_error([&] { load("[batch]\nruns = a, a\n[run.a]\ninput.rawlog = a.rawlog\n"); },
               ":2: [batch] runs: 'a' listed twice");
  expect_error([&] { load("[batch]\nruns = a, b\n[run.a]\ninput.rawlog = a.rawlog\n"); },
               ":2: [batch] runs: 'b' has no [run.b] section");
  expect_error([&] { load("[batch]\nruns = a/b\n[run.a/b]\ninput.rawlog = a.rawlog\n"); },
               "run name 'a/b' must be letters");
  expect_error([&] { load("[batch]\n[input]\nrawlog = a.rawlog\n"); },
               ":1: [batch] needs exactly one of runs");
  expect_error([&] { load("[input]\nrawlog = a.rawlog\n[run.a]\n"); },
               ":3: [run.a] needs a [batch] section");
  expect_error([&] { load(kTwoRuns, {"sensr.up_axis=+x"}); },
               "--set sensr.up_axis=+x: unknown section [sensr] (did you mean [sensor]?)");
  expect_error([&] { parse_set("k=1"); }, "--set k=1: expected section.key=value");
}

TEST_F(BatchIni, AGlobMakesOneRunPerFileSortedAndNamedAfterIt) {
  const auto spec =
      load("[batch]\nrawlogs = *.rawlog\n[run.b]\nstep_length.k = 0.3\n[step_length]\nk = 0.1\n");
  ASSERT_EQ(spec.runs.size(), 3u);
  EXPECT_EQ(spec.runs[0].name, "a");
  EXPECT_EQ(spec.runs[1].name, "b");
  EXPECT_EQ(spec.runs[2].name, "c");
  EXPECT_EQ(spec.runs[2].config.input.rawlog, dir.file("c.rawlog"));
  EXPECT_DOUBLE_EQ(spec.runs[1].config.step_length.k, 0.3);
  EXPECT_DOUBLE_EQ(spec.runs[0].config.step_length.k, 0.1);
  expect_error([&] { load("[batch]\nrawlogs = none/*.rawlog\n"); },
               ":2: [batch] rawlogs: '" + dir.file("none/*.rawlog") + "' matches no file");
  expect_error([&] { load("[batch]\nrawlogs = *.rawlog\n[run.d]\nstep_length.k = 1\n"); },
               ":3: [run.d] is no run of this batch");
  test::write_bytes(dir.file("a.log"), "x");
  expect_error([&] { load("[batch]\nrawlogs = a.*\n"); }, "two files make run 'a'");
}

TEST_F(BatchIni, AnIniWithoutBatchIsABatchOfOne) {
  const auto spec = load("[input]\nrawlog = b.rawlog\n", {"step_length.k=0.4"});
  ASSERT_EQ(spec.runs.size(), 1u);
  EXPECT_EQ(spec.runs[0].name, "b");
  EXPECT_DOUBLE_EQ(spec.runs[0].config.step_length.k, 0.4);
  expect_error([&] { load("[input]\nrawlog = b.rawlog\n[step_length]\nkk = 1\n"); },
               ":4: unknown key 'kk' in [step_length] (did you mean 'k'?)");
}

TEST(ApplySets, SetsInOrderAndNamesTheMalformedOne) {
  auto ini = config::Ini::parse("[walk]\nspeed_mps = 1.2\n", "s.ini", ".");
  apply_sets(ini, {"walk.speed_mps=1.4", "walk.speed_mps=1.5", "seed.value=3"});
  EXPECT_EQ(ini.find("walk", "speed_mps")->text, "1.5");
  EXPECT_EQ(ini.find("walk", "speed_mps")->origin, "--set walk.speed_mps=1.5");
  EXPECT_EQ(ini.find("seed", "value")->text, "3");
  expect_error(
      [&] {
        apply_sets(ini, {"walk.speed_mps=2", "speed=3"});
      },
      "--set speed=3: expected section.key=value");
  EXPECT_EQ(ini.find("walk", "speed_mps")->text, "2");  // those before it are set
}

TEST(Shard, SelectsTheRunsWhoseIndexModNIsK) {
  EXPECT_EQ(shard_indices(5, Shard{1, 2}), (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(shard_indices(5, Shard{0, 2}), (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_EQ(shard_indices(3, std::nullopt), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(shard_indices(2, Shard{3, 4}), (std::vector<std::size_t>{}));
  EXPECT_EQ(parse_shard("3/4").text(), "3/4");
  expect_error([] { parse_shard("4/4"); }, "--shard 4/4: K must be in 0..3");
  expect_error([] { parse_shard("1"); }, "--shard 1: expected K/N");
  expect_error([] { parse_shard("-1/2"); }, "K must be in 0..1");
}

// demo.ini documents every key; config_ini/paper_chest.ini is the single run that the study
// benchmarks use. Its settings must stay those of the demo's paper_loop150 run.
TEST(DemoBatch, ThePaperRunResolvesLikePaperChestIni) {
  const std::string src = SPINPDR_SOURCE_DIR;
  const auto demo = load_batch(src + "/config_ini/demo.ini");
  ASSERT_EQ(demo.runs.size(), 2u);
  EXPECT_EQ(demo.runs[0].name, "paper_loop150");
  EXPECT_EQ(demo.runs[1].name, "xsens_k_calibration_test1");
  const auto chest = load_batch(src + "/config_ini/paper_chest.ini");
  ASSERT_EQ(chest.runs.size(), 1u);
  const auto& a = demo.runs[0].ini;
  const auto& b = chest.runs[0].ini;
  for (const auto& pair : {std::make_pair(&a, &b), std::make_pair(&b, &a)}) {
    for (const auto& s : pair.first->sections())
      for (const auto& k : pair.first->keys(s)) {
        const auto* other = pair.second->find(s, k);
        ASSERT_NE(other, nullptr) << s << "." << k;
        EXPECT_EQ(other->text, pair.first->find(s, k)->text) << s << "." << k;
      }
  }
  const auto xsens = demo.runs[1].config;
  EXPECT_EQ(xsens.input.sensor_label, "XSENS");
  EXPECT_EQ(fs::path(xsens.input.rawlog).filename(), "xsens_k_calibration_test1.rawlog");
}

}  // namespace
}  // namespace spinpdr::batch
