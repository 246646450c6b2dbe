// The field's turns against the gyro's while walking (field_check.h): the share in the
// diagnostics of the algorithms that follow the field, and the warning when under half.
#include "spinpdr/pipeline/field_check.h"

#include <gtest/gtest.h>

#include "spinpdr/config/ini.h"
#include "spinpdr/eval/metrics.h"
#include "spinpdr/pipeline/run.h"
#include "spinpdr/sim/scenario.h"
#include "spinpdr/study/simulation.h"
#include "test_support.h"

namespace spinpdr::pipeline {
namespace {

const std::string kSource = SPINPDR_SOURCE_DIR;

double diagnostic(const eval::RunMetrics& m, const std::string& algorithm, const std::string& key) {
  const auto* a = eval::find(m.algorithms, algorithm);
  if (!a) return -1.0;
  for (const auto& [k, v] : a->diagnostics)
    if (k == key) return v;
  return -1.0;
}

TEST(FieldTurnWarning, UnderHalfNamesTheAlgorithmsThatFollowTheFieldAndTheFilterOnThem) {
  EXPECT_FALSE(field_turn_warning({1000, 50.0}, {"spincal"}, {}));  // a majority turned
  EXPECT_FALSE(field_turn_warning({1000, 10.0}, {}, {}));           // nothing follows it
  const auto w = field_turn_warning({1000, 32.4}, {"spincal", "spincal3d"}, {});
  ASSERT_TRUE(w);
  EXPECT_NE(w->find("turned with the gyro on 32 % of its 1000 samples"), std::string::npos) << *w;
  EXPECT_NE(w->find("spincal, spincal3d follow the field and turn with it"), std::string::npos)
      << *w;
  EXPECT_EQ(w->find("particle filter"), std::string::npos) << *w;
  // The filter on one of them: said, with the key that gives it the gyro's turns.
  const auto pf = field_turn_warning({1000, 32.4}, {"spincal"}, {"spincal", "fused"});
  ASSERT_TRUE(pf);
  EXPECT_NE(pf->find("spincal follows the field and turns with it, and so does the particle "
                     "filter on spincal ([particle_filter] algorithms = smoothed or fused"),
            std::string::npos)
      << *pf;
  // The filter on a heading that holds the gyro's turns: not its problem.
  const auto other = field_turn_warning({1000, 32.4}, {"spincal"}, {"smoothed"});
  ASSERT_TRUE(other);
  EXPECT_EQ(other->find("particle filter"), std::string::npos) << *other;
}

RunOutcome run_on(const test::TempDir& dir, const std::string& config, const std::string& rawlog,
                  const std::string& algorithms) {
  auto ini = config::Ini::load(kSource + "/" + config);
  ini.set("input", "rawlog", rawlog, "test");
  ini.set("heading", "algorithms", algorithms, "test");
  return run(RunConfig::load(ini), dir.file("out-" + algorithms));
}

// indoor_disturbed.ini walks past 18 steel dipoles: spincal's heading turns with them while
// the gyro does not (42 % of the walk's fields turned with the gyro when measured). The
// paper's loop has no steel (100 %).
TEST(FieldTurnWarning, AWalkPastSteelIsSaidAndAWalkWithoutIsNot) {
  test::TempDir dir;
  const auto sc = sim::load_scenario_file(kSource + "/config_ini/scenarios/indoor_disturbed.ini");
  const auto sim = study::write_simulation(sc, dir.file("steel"));
  const auto steel =
      run_on(dir, "config_ini/sim/indoor_disturbed.ini", sim.files.rawlog, "spincal");
  const std::string w = test::joined_lines(steel.metrics.warnings);
  EXPECT_NE(w.find("while walking, the field turned with the gyro on"), std::string::npos) << w;
  // What the CLI prints is what metrics.json keeps.
  EXPECT_EQ(test::joined_lines(steel.warnings), w);
  const double share = diagnostic(steel.metrics, "spincal", "walk_field_turn_ok_pct");
  EXPECT_GE(share, 0.0);
  EXPECT_LT(share, kFieldTurnWarning_pct);
  EXPECT_GT(diagnostic(steel.metrics, "spincal", "walk_field_samples"), 1000.0);
  // With fused in the run the check reads fused's own lane: the same count.
  const auto with_fused =
      run_on(dir, "config_ini/sim/indoor_disturbed.ini", sim.files.rawlog, "spincal, fused");
  EXPECT_DOUBLE_EQ(diagnostic(with_fused.metrics, "spincal", "walk_field_turn_ok_pct"), share);
  // Without an algorithm that follows the field: no count and no warning.
  const auto no_field =
      run_on(dir, "config_ini/sim/indoor_disturbed.ini", sim.files.rawlog, "fused");
  EXPECT_EQ(test::joined_lines(no_field.metrics.warnings).find("turned with the gyro"),
            std::string::npos);
  EXPECT_LT(diagnostic(no_field.metrics, "fused", "walk_field_turn_ok_pct"), 0.0);

  const auto clean = run_on(dir, "config_ini/paper_chest.ini",
                            kSource + "/rawlogs/paper_loop150.rawlog", "spincal");
  EXPECT_EQ(test::joined_lines(clean.metrics.warnings).find("turned with the gyro"),
            std::string::npos)
      << test::joined_lines(clean.metrics.warnings);
  EXPECT_GT(diagnostic(clean.metrics, "spincal", "walk_field_turn_ok_pct"), 90.0);
}

}  // namespace
}  // namespace spinpdr::pipeline
