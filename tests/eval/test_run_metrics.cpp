#include "spinpdr/eval/run_metrics.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "spinpdr/core/errors.h"

namespace spinpdr::eval {
namespace {

// Every optional key set, so that every key is written.
AlgorithmMetrics full() {
  AlgorithmMetrics m;
  m.ok = false;
  m.error = "why";
  m.steps = 12;
  m.distance_m = 10.5;
  m.closure_error_m = 0.25;
  m.closure_pct = 2.5;
  m.distance_source = "ground_truth";
  m.ate_rmse_m = 0.5;
  m.final_error_m = 0.75;
  m.heading_vs_reference_rad = -0.01;
  m.heading_rmse_rad = 0.02;
  m.waypoint_mean_m = 1.0;
  m.waypoint_p75_m = 1.5;
  m.waypoint_max_m = 2.0;
  m.waypoint_aligned_mean_m = 0.5;
  m.waypoint_aligned_p75_m = 0.75;
  m.waypoint_aligned_max_m = 1.25;
  m.relative = true;
  m.aligned_to = "spincal";
  m.standing_steps_dropped = 3;
  m.diagnostics = {{"grid_deg", 14.5}, {"snapped_steps", 40}};
  m.wall_crossings = 0;
  m.reseeds = 2;
  m.converged_step = 40;
  m.pdr_step_scale = 1.08;
  m.pdr_step_scale_sd = 0.015;
  m.pdr_heading_bias_deg = 4.5;
  m.pdr_heading_bias_sd_deg = 0.8;
  return m;
}

TEST(RunMetrics, AnAlgorithmWritesEverySchemaKeyInTheSchemasOrder) {
  std::vector<std::string> written, schema;
  const auto j = to_json(full());
  for (const auto& [key, value] : j.items()) written.push_back(key);
  for (const auto& row : algorithm_schema()) schema.push_back(row.key);
  EXPECT_EQ(written, schema);
}

TEST(RunMetrics, AnAlgorithmReadsBackAsItWasWritten) {
  const auto j = to_json(full());
  EXPECT_EQ(to_json(algorithm_metrics_from_json(j, "x", "a")), j);
  // The least an entry holds: no error, not relative, nulls.
  AlgorithmMetrics bare;
  bare.steps = 4;
  const auto b = to_json(bare);
  EXPECT_FALSE(b.contains("aligned_to"));
  EXPECT_TRUE(b["closure_pct"].is_null());
  EXPECT_EQ(to_json(algorithm_metrics_from_json(b, "x", "a")), b);
  // Relative, but aligned to nothing: the key is there, null.
  bare.relative = true;
  const auto r = to_json(bare);
  ASSERT_TRUE(r.contains("aligned_to"));
  EXPECT_TRUE(r["aligned_to"].is_null());
  EXPECT_EQ(to_json(algorithm_metrics_from_json(r, "x", "a")), r);
}

TEST(RunMetrics, ARunReadsBackAsItWasWritten) {
  RunMetrics m;
  m.run = "walk";
  m.rawlog = "walk.rawlog";
  m.samples = 1000;
  m.t0_s = 1700000000.0;
  m.walk_start_s = 1700000010.5;
  m.walk_start_source = "walking_bout";
  m.ground_truth = "walk_gt.txt";
  m.walked_distance_m = 150.0;
  m.walked_distance_source = "ground_truth";
  m.calibration = {{"status", "ok"}, {"radius", 40.0}};
  m.calibration_3d = {{"status", "error"}, {"error", "no motion"}};
  m.steps = {210, 6, 208, 2};
  m.algorithms = {{"spincal", full()}, {"magnetic", AlgorithmMetrics{}}};
  m.warnings = {"a warning"};
  m.diagnostics = {{"step_signal", "step_signal.txt"}};
  m.particle = {{"map", "map.yaml"}};
  const auto j = to_json(m);
  EXPECT_EQ(to_json(run_metrics_from_json(j, "metrics.json")), j);
  ASSERT_NE(find(m.algorithms, "magnetic"), nullptr);
  EXPECT_EQ(find(m.algorithms, "fused"), nullptr);
}

TEST(RunMetrics, AFileWithoutTheSchemaNamesTheKey) {
  auto j = to_json(full());
  j.erase("steps");
  try {
    algorithm_metrics_from_json(j, "out/metrics.json", "fused");
    FAIL() << "no error";
  } catch (const core::IoError& e) {
    EXPECT_EQ(e.path(), "out/metrics.json");
    EXPECT_STREQ(e.what(), "out/metrics.json: fused: \"steps\" is missing");
  }
  j = to_json(full());
  j["closure_pct"] = "high";
  EXPECT_THROW(algorithm_metrics_from_json(j, "x", "a"), core::IoError);
}

FloorMetrics two_floors() {
  FloorMetrics f;
  f.pressure = "walk_pressure.txt";
  f.samples = 2471;
  f.storey_height_m = 3.5;
  f.changes = {{1700000075.5, 0, -2, -5.8}, {1700000131.0, -2, 0, 5.7}};
  f.waypoints_agree = true;
  return f;
}

TEST(RunMetrics, FloorsWriteEverySchemaKeyAndReadBack) {
  std::vector<std::string> written, schema;
  const auto j = to_json(two_floors());
  for (const auto& [key, value] : j.items()) written.push_back(key);
  for (const auto& row : floors_schema()) schema.push_back(row.key);
  EXPECT_EQ(written, schema);
  EXPECT_EQ(j["change_count"], 2);
  EXPECT_EQ(j["changes"][1]["to"], 0);
  EXPECT_EQ(to_json(floor_metrics_from_json(j, "m.json")), j);
  // In a whole run: there, or null, or absent (a run before the barometer was read).
  RunMetrics m;
  m.floors = two_floors();
  auto r = to_json(m);
  EXPECT_EQ(to_json(run_metrics_from_json(r, "m.json")), r);
  m.floors.reset();
  r = to_json(m);
  EXPECT_TRUE(r["floors"].is_null());
  r.erase("floors");
  EXPECT_FALSE(run_metrics_from_json(r, "m.json").floors);
}

TEST(RunMetrics, FloorsWithoutTheSchemaNameTheKey) {
  auto j = to_json(two_floors());
  j["changes"][0].erase("to");
  try {
    floor_metrics_from_json(j, "out/metrics.json");
    FAIL() << "no error";
  } catch (const core::IoError& e) {
    EXPECT_STREQ(e.what(), "out/metrics.json: floors: changes: \"to\" is missing");
  }
  j = to_json(two_floors());
  j["change_count"] = 3;
  EXPECT_THROW(floor_metrics_from_json(j, "x"), core::IoError);
  j = to_json(two_floors());
  j["changes"] = "two";
  EXPECT_THROW(floor_metrics_from_json(j, "x"), core::IoError);
}

// The table of the keys in docs/outputs.md is the one the code writes.
TEST(RunMetrics, TheReadmeSchemaTableIsTheCodes) {
  std::ifstream in(std::string(SPINPDR_SOURCE_DIR) + "/docs/outputs.md");
  ASSERT_TRUE(in) << "docs/outputs.md not found beside " << SPINPDR_SOURCE_DIR;
  std::stringstream text;
  text << in.rdbuf();
  const std::string begin = "<!-- metrics-schema: generated, tests/eval/test_run_metrics.cpp -->\n";
  const std::string end = "<!-- metrics-schema end -->";
  const auto a = text.str().find(begin);
  const auto b = text.str().find(end);
  ASSERT_NE(a, std::string::npos) << "docs/outputs.md has no line " << begin;
  ASSERT_NE(b, std::string::npos) << "docs/outputs.md has no line " << end;
  EXPECT_EQ(text.str().substr(a + begin.size(), b - a - begin.size()), schema_markdown())
      << "put this table between the two markers in docs/outputs.md:\n"
      << schema_markdown();
}

}  // namespace
}  // namespace spinpdr::eval
