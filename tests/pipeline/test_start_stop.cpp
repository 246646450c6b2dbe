// Edge steps on a simulated start-stop walk (config_ini/scenarios/start_stop.ini: the paper's
// 150 m loop in six bouts): the run with [step_length] edge_steps = bounded against the same
// run with the raw model lengths, both judged by the simulator's true steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "spinpdr/config/ini.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/pipeline/run.h"
#include "spinpdr/sim/scenario.h"
#include "spinpdr/study/simulation.h"
#include "test_support.h"

namespace spinpdr::pipeline {
namespace {

const std::string kSource = SPINPDR_SOURCE_DIR;

struct CsvStep {
  double t_s = 0.0, length_m = 0.0;
};

std::vector<CsvStep> read_steps_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<CsvStep> out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    CsvStep s;
    char comma = 0;
    row >> s.t_s >> comma >> s.length_m;
    out.push_back(s);
  }
  return out;
}

struct Walk {
  RunOutcome outcome;
  std::vector<CsvStep> steps;
};

Walk run_walk(const test::TempDir& dir, const study::SimReport& sim, const std::string& edges) {
  const std::string ini = dir.file(edges + ".ini");
  // The simulated chest mount, with demo.ini's step constant for the simulated walker.
  test::write_bytes(
      ini, "[input]\nrawlog = " + sim.files.rawlog + "\nground_truth = " + sim.files.ground_truth +
               "\ntrue_steps = " + sim.files.steps +
               "\n[sensor]\nup_axis = +x\nforward_axis = +z\n[heading]\n"
               "algorithms = spincal, smoothed\n[step_length]\nk = 0.091\nedge_steps = " +
               edges + "\n");
  Walk w;
  w.outcome = run(RunConfig::load(config::Ini::load(ini)), dir.file("out_" + edges));
  w.steps = read_steps_csv(w.outcome.out_dir + "/steps.csv");
  return w;
}

// The simulator's starting and closing steps carry the |a| range of a full foot step while the
// torso moves half a step (gait.h), so their model lengths come out near a full step, about
// twice the truth, but not above their neighbours: the cap of pdr/edge_steps.h (which is for
// edge steps inflated by the starting or braking acceleration, as the unit tests make them)
// has little to do here. What the walk checks: the 2 s bout gap finds the six bouts and
// splits none, only edge steps change and only downwards, the lanes' tracks walk the
// bounded lengths of steps.csv, and nothing gets worse against the truth.
TEST(StartStop, BoundsOnlyEdgeStepsAndNothingGetsWorse) {
  test::TempDir dir;
  const auto scenario =
      sim::load_scenario_file(kSource + "/config_ini/scenarios/start_stop.ini");  // seed 1
  ASSERT_EQ(scenario.timeline.walking_bouts, 6);
  const auto sim = study::write_simulation(scenario, dir.file("ss"), {1, "IMU"});
  const auto truth = io::read_steps(sim.files.steps);
  const Walk raw = run_walk(dir, sim, "raw");
  const Walk bounded = run_walk(dir, sim, "bounded");
  ASSERT_EQ(raw.steps.size(), bounded.steps.size());
  ASSERT_GT(raw.steps.size(), 200u);

  // Bouts as the bounder sees them (pdr::EdgeStepParams::bout_gap_s).
  std::vector<bool> edge(raw.steps.size(), false);
  std::size_t bouts = 0;
  for (std::size_t i = 0; i < raw.steps.size(); ++i) {
    const bool first = i == 0 || raw.steps[i].t_s - raw.steps[i - 1].t_s >= 2.0;
    const bool last = i + 1 == raw.steps.size() || raw.steps[i + 1].t_s - raw.steps[i].t_s >= 2.0;
    bouts += first;
    edge[i] = first || last;
  }
  EXPECT_EQ(bouts, 6u);
  double raw_m = 0.0, bounded_m = 0.0, true_m = 0.0;
  for (std::size_t i = 0; i < raw.steps.size(); ++i) {
    raw_m += raw.steps[i].length_m;
    bounded_m += bounded.steps[i].length_m;
    EXPECT_EQ(raw.steps[i].t_s, bounded.steps[i].t_s) << i;
    if (!edge[i]) {
      EXPECT_EQ(bounded.steps[i].length_m, raw.steps[i].length_m) << i;
    }
    EXPECT_LE(bounded.steps[i].length_m, raw.steps[i].length_m) << i;
    if (!edge[i]) continue;
    // Every edge step has its true step within a sample period or so: the bounded length is
    // no further from it than the raw one (a cap at a full step never goes below a half step).
    const auto k = std::min_element(truth.begin(), truth.end(), [&](const auto& a, const auto& b) {
      return std::abs(a.t_s - raw.steps[i].t_s) < std::abs(b.t_s - raw.steps[i].t_s);
    });
    ASSERT_LT(std::abs(k->t_s - raw.steps[i].t_s), 0.1) << i;
    EXPECT_LE(std::abs(bounded.steps[i].length_m - *k->length_m),
              std::abs(raw.steps[i].length_m - *k->length_m) + 1e-12)
        << i;
  }
  for (const auto& s : truth) true_m += s.length_m.value_or(0.0);
  EXPECT_LE(std::abs(bounded_m - true_m), std::abs(raw_m - true_m));
  const auto* r = eval::find(raw.outcome.metrics.algorithms, "spincal");
  const auto* b = eval::find(bounded.outcome.metrics.algorithms, "spincal");
  ASSERT_TRUE(r && b && r->closure_error_m && b->closure_error_m && r->ate_rmse_m && b->ate_rmse_m);
  // The lanes walk what steps.csv says (the bounded lengths), streaming and batch alike.
  EXPECT_NEAR(*b->distance_m, bounded_m, 1e-6);
  const auto* smoothed = eval::find(bounded.outcome.metrics.algorithms, "smoothed");
  ASSERT_TRUE(smoothed && smoothed->distance_m);
  if (smoothed->standing_steps_dropped.value_or(0) == 0) {
    EXPECT_NEAR(*smoothed->distance_m, bounded_m, 1e-6);
  }
  EXPECT_LE(*b->closure_error_m, *r->closure_error_m + 0.01);
  EXPECT_LE(*b->ate_rmse_m, *r->ate_rmse_m + 0.01);
}

}  // namespace
}  // namespace spinpdr::pipeline
