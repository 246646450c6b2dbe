// The run's streamed outputs against their whole-track definitions: the truth read as the clock
// advances, the tracks judged pose by pose, and the thinned per-sample files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include "spinpdr/config/ini.h"
#include "spinpdr/eval/metrics.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/pipeline/run.h"
#include "spinpdr/pipeline/truth_stream.h"
#include "test_support.h"

namespace spinpdr::pipeline {
namespace {

const std::string kRawlogs = std::string(SPINPDR_SOURCE_DIR) + "/rawlogs/";

core::Track wiggly_track() {
  core::Track t;
  for (int k = 0; k < 2000; ++k) {
    const double s = 0.01 * k;
    t.push_back(
        {100.0 + s, {std::cos(s) * 10.0, std::sin(2 * s) * 5.0, std::remainder(3 * s, 2 * M_PI)}});
  }
  return t;
}

TEST(TruthStream, InterpolatesAsTheWholeTrackDoesForwardAndSlightlyBack) {
  test::TempDir dir;
  const auto truth = wiggly_track();
  io::write_track(dir.file("gt.txt"), truth);
  TruthStream stream(dir.file("gt.txt"), 105.0, 5.0);
  EXPECT_FALSE(stream.at(99.0));  // before the truth starts
  for (double t = 100.0; t < 120.0; t += 0.237) {
    for (const double q : {t, t - 0.02, t - 4.9}) {  // a step is reported after its peak
      if (q < 100.0) continue;
      const auto a = stream.at(q), b = eval::interpolate(truth, q);
      ASSERT_EQ(a.has_value(), b.has_value()) << q;
      EXPECT_NEAR(a->x(), b->x(), 1e-12);
      EXPECT_NEAR(a->y(), b->y(), 1e-12);
      EXPECT_NEAR(a->phi(), b->phi(), 1e-12);
    }
  }
  EXPECT_THROW(stream.at(110.0), std::logic_error);  // more than history_s back
  EXPECT_FALSE(stream.at(200.0));                    // after its end
  core::Track walking;
  for (const auto& p : truth)
    if (p.t_s >= 105.0) walking.push_back(p);
  EXPECT_NEAR(stream.walking_length_m(), eval::path_length_m(walking), 1e-9);
}

TEST(TruthStream, AMalformedLineIsAnErrorWithFileAndLine) {
  test::TempDir dir;
  test::write_bytes(dir.file("gt.txt"), "1 0 0 0\n2 0 0 0\n3 0 zero 0\n");
  TruthStream stream(dir.file("gt.txt"), 0.0);
  EXPECT_TRUE(stream.at(1.5));
  try {
    stream.at(2.5);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("gt.txt:3"), std::string::npos) << e.what();
  }
}

RunOutcome run_loop(const test::TempDir& dir, const std::string& extra) {
  test::write_bytes(dir.file("run.ini"), "[input]\nrawlog = " + kRawlogs +
                                             "paper_loop150.rawlog\n[heading]\nalgorithms = "
                                             "spincal, madgwick\n" +
                                             extra);
  return run(RunConfig::load(config::Ini::load(dir.file("run.ini"))), dir.file("out"));
}

std::vector<std::string> data_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') out.push_back(line);
  return out;
}

TEST(Run, StreamedTrackMetricsEqualTheWholeTrackOnes) {
  test::TempDir dir;
  const auto out = run_loop(dir, "");
  const auto m = eval::to_json(out.metrics)["algorithms"]["spincal"];
  const auto track = io::read_track(out.out_dir + "/track_spincal.txt");
  core::Track walking;
  for (const auto& p : io::read_track(kRawlogs + "paper_loop150_gt.txt"))
    if (p.t_s >= eval::to_json(out.metrics)["walk_start_s"].get<double>()) walking.push_back(p);
  const auto e = eval::compare_to_ground_truth(track, walking);
  ASSERT_TRUE(e.ate_rmse_m);
  // The track file has 17 digits; the run judged the poses before printing them.
  EXPECT_NEAR(m["ate_rmse_m"].get<double>(), *e.ate_rmse_m, 1e-9);
  EXPECT_NEAR(m["final_error_m"].get<double>(), *e.final_error_m, 1e-9);
  EXPECT_NEAR(m["closure_error_m"].get<double>(), eval::closure_error_m(track), 1e-9);
  EXPECT_NEAR(eval::to_json(out.metrics)["walked_distance_m"].get<double>(),
              eval::path_length_m(walking), 1e-9);
  EXPECT_EQ(m["steps"].get<std::size_t>() + 1, track.size());
}

TEST(Run, OutputSampleRateThinsTheHeadingAndAttitudeRowsToExactSamples) {
  test::TempDir all_dir, thin_dir;
  const auto all = run_loop(all_dir, "[output]\nsample_rate_hz = 0\n");
  const auto thin = run_loop(thin_dir, "");  // the default, 10 Hz
  for (const char* f : {"heading_spincal.txt", "heading_madgwick.txt", "attitude_madgwick.txt"}) {
    const auto a = data_lines(all.out_dir + "/" + f), t = data_lines(thin.out_dir + "/" + f);
    ASSERT_GT(a.size(), 1000u) << f;
    // The committed rawlog is 100 Hz: every 10th sample, the first one included.
    EXPECT_NEAR(static_cast<double>(t.size()), a.size() / 10.0, 1.0) << f;
    const std::set<std::string> rows(a.begin(), a.end());
    for (const auto& line : t) ASSERT_TRUE(rows.count(line)) << f << ": " << line;
  }
  EXPECT_EQ(data_lines(all.out_dir + "/heading_madgwick.txt").size(),
            eval::to_json(all.metrics)["samples"].get<std::size_t>());
  // Thinning touches the files only: the estimators saw every sample.
  EXPECT_EQ(eval::to_json(all.metrics)["algorithms"]["madgwick"]["ate_rmse_m"],
            eval::to_json(thin.metrics)["algorithms"]["madgwick"]["ate_rmse_m"]);
}

}  // namespace
}  // namespace spinpdr::pipeline
