// The four output files: determinism, contents, agreement with each other and with MRPT's tools.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <regex>

#include "sim_test_util.h"
#include "spinpdr/io/imu_reader.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/study/simulation.h"
#include "test_support.h"

namespace spinpdr::sim {
namespace {

using spinpdr::test::read_bytes;
using spinpdr::test::TempDir;

TEST(SimOutputs, SameScenarioAndSeedGiveByteIdenticalFiles) {
  TempDir a, b;
  const Scenario sc = test::load("indoor_disturbed");  // every random stream in use
  const auto fa = study::write_simulation(sc, a.file("walk")).files;
  const auto fb = study::write_simulation(sc, b.file("walk")).files;
  for (const auto& [x, y] : {std::pair{fa.rawlog, fb.rawlog},
                             {fa.ground_truth, fb.ground_truth},
                             {fa.steps, fb.steps},
                             {fa.meta, fb.meta}})
    EXPECT_TRUE(read_bytes(x) == read_bytes(y)) << x << " differs from " << y;
}

TEST(SimOutputs, AnotherSeedGivesAnotherWalkOfTheSameRoute) {
  TempDir dir;
  Scenario sc = test::load("paper_loop150");
  const auto one = study::write_simulation(sc, dir.file("one"));
  sc.seed = 99;
  const auto two = study::write_simulation(sc, dir.file("two"));
  EXPECT_EQ(two.meta["seed"], 99);
  EXPECT_NE(read_bytes(one.files.rawlog), read_bytes(two.files.rawlog));
  EXPECT_NE(read_bytes(one.files.steps), read_bytes(two.files.steps));
  EXPECT_EQ(one.meta["distance_m"], two.meta["distance_m"]);
}

TEST(SimOutputs, MetaHasTheAgreedKeys) {
  const auto& m = test::simulated("paper_loop150").meta;
  for (const char* key :
       {"distance_m", "steps", "spin_window_s", "walk_start_s", "hard_iron", "soft_iron", "seed",
        "rate_hz", "turns", "noise_profile", "earth_field", "mounting", "gyro_bias_radps"})
    EXPECT_TRUE(m.contains(key)) << key;
  EXPECT_EQ(m["hard_iron"].size(), 3u);
  EXPECT_EQ(m["soft_iron"].size(), 9u);
  EXPECT_EQ(m["gyro_bias_radps"].size(), 3u);
  EXPECT_EQ(m["turns"], 3);
  EXPECT_EQ(m["noise_profile"], "ellipse_n");
  EXPECT_NEAR(m["distance_m"].get<double>(), 150.0, 1e-6);
  EXPECT_EQ(m["mounting"]["up_axis"], "+x");
  EXPECT_EQ(m["mounting"]["forward_axis"], "+z");
  // 3 degrees about an up axis leaning 8 degrees: atan(tan 3 / cos 8) seen from above.
  EXPECT_NEAR(m["mounting"]["forward_axis_yaw_offset_deg"].get<double>(), 3.0294, 1e-4);
  for (const char* key : {"intensity_uT", "inclination_deg", "declination_deg"})
    EXPECT_TRUE(m["earth_field"].contains(key)) << key;
  // Timeline: 3 s standing, spin, 3 s standing, walk, in UNIX seconds.
  const double s0 = m["spin_window_s"][0], s1 = m["spin_window_s"][1];
  EXPECT_DOUBLE_EQ(s0, 1700000003.0);
  EXPECT_NEAR(m["walk_start_s"].get<double>() - s1, 3.0, 1e-9);
  EXPECT_GT(s1 - s0, 3 * 1.8);
}

TEST(SimOutputs, RawlogGroundTruthAndMetaAgreeSampleForSample) {
  const auto& run = test::simulated("paper_loop150");
  ASSERT_EQ(run.samples.size(), run.truth.size());
  EXPECT_EQ(run.meta["samples"], run.samples.size());
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    // No jitter here: the stamp is the sampling time, in MRPT's 100 ns ticks.
    ASSERT_NEAR(run.samples[k].t_s, run.truth[k].t_s, 1e-6);
    ASSERT_NEAR(run.truth[k].t_s, 1700000000.0 + k * 0.01, 1e-6);
    ASSERT_TRUE(run.samples[k].has_acc && run.samples[k].has_gyr && run.samples[k].has_mag);
  }
}

TEST(SimOutputs, JitterAndDropsAreWhatTheScenarioAsks) {
  const auto& run = test::simulated("indoor_disturbed");
  const std::size_t kept = run.samples.size(), dropped = run.meta["dropped_samples"];
  // Binomial with p = 0.01: sd = sqrt(n p) ~ 9.6; 5 sd either side.
  const double expected = 0.01 * (kept + dropped);
  EXPECT_NEAR(double(dropped), expected, 5.0 * std::sqrt(expected));
  double sum2 = 0.0;
  for (std::size_t k = 0; k < kept; ++k) {
    if (k > 0) {
      ASSERT_GT(run.samples[k].t_s, run.samples[k - 1].t_s);
    }
    const double e = run.samples[k].t_s - run.truth[k].t_s;
    ASSERT_LE(std::abs(e), 0.0045 + 1e-6);  // clipped at 0.45 of a sample period
    sum2 += e * e;
  }
  // 2 ms jitter, clipped at 2.25 sd: the rms shrinks by about 2 %.
  EXPECT_NEAR(std::sqrt(sum2 / kept), 0.002, 0.0002);
}

TEST(SimOutputs, RawlogEditInfoCountsEveryImuObservation) {
  if (std::system("command -v rawlog-edit >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "rawlog-edit not found on PATH (Debian package mrpt-apps): not checked";
  const auto& run = test::simulated("indoor_disturbed");
  int status = -1;
  const auto out =
      spinpdr::test::run_command("rawlog-edit --info -i '" + run.files.rawlog + "' 2>&1", status);
  ASSERT_EQ(status, 0) << out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex(R"(Overall number of objects\s*:\s*(\d+))")))
      << out;
  EXPECT_EQ(std::stoul(m[1]), run.samples.size());
  ASSERT_TRUE(std::regex_search(out, m, std::regex(R"(IMU\s*/\s*(\d+)\s*/)"))) << out;
  EXPECT_EQ(std::stoul(m[1]), run.samples.size());
}

// rawlogs/paper_loop150* must be what rawlogs/README.md's command makes now (compared by
// value, not bytes, so that a last-bit difference of another libm does not fail the test).
TEST(CommittedRawlog, MatchesTheDocumentedCommand) {
  const std::string base = std::string(SPINPDR_SOURCE_DIR) + "/rawlogs/paper_loop150";
  if (!std::filesystem::exists(base + ".rawlog")) GTEST_SKIP() << base << ".rawlog missing";
  const auto& fresh = test::simulated("paper_loop150");
  io::ImuReader reader(base + ".rawlog");
  core::ImuSample s;
  std::size_t k = 0;
  for (; reader.next(s); ++k) {
    ASSERT_LT(k, fresh.samples.size());
    const auto& f = fresh.samples[k];
    ASSERT_NEAR(s.t_s, f.t_s, 1e-6);
    ASSERT_LT((s.acc_mps2 - f.acc_mps2).norm(), 1e-9) << k;
    ASSERT_LT((s.gyr_radps - f.gyr_radps).norm(), 1e-9) << k;
    ASSERT_LT((s.mag_uT - f.mag_uT).norm(), 1e-9) << k;
  }
  EXPECT_EQ(k, fresh.samples.size());
  const auto truth = io::read_track(base + "_gt.txt");
  ASSERT_EQ(truth.size(), fresh.truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i)
    ASSERT_LT(std::hypot(truth[i].pose.x() - fresh.truth[i].pose.x(),
                         truth[i].pose.y() - fresh.truth[i].pose.y()),
              1e-9);
  EXPECT_EQ(io::read_steps(base + "_steps.txt").size(), fresh.steps.size());
  const auto meta = nlohmann::json::parse(read_bytes(base + "_meta.json"));
  EXPECT_EQ(meta["steps"], fresh.meta["steps"]);
  EXPECT_EQ(meta["hard_iron"], fresh.meta["hard_iron"]);
}

}  // namespace
}  // namespace spinpdr::sim
