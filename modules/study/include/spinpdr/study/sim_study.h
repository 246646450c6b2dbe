#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "spinpdr/eval/run_metrics.h"
#include "spinpdr/sim/scenario.h"

namespace spinpdr::study {

/// One seed of a simulated scenario, run through the pipeline.
struct SeedRun {
  std::uint64_t seed = 0;
  eval::RunMetrics metrics;  ///< the run's metrics.json
};

/// Simulates `scenario_ini` once per seed into `work_dir` and runs each rawlog with the run
/// configuration `run_ini`, its [input] pointed at the simulated rawlog and ground truth.
std::vector<SeedRun> simulate_and_run(const std::string& scenario_ini, const std::string& run_ini,
                                      const std::vector<std::uint64_t>& seeds,
                                      const std::string& work_dir);
/// The same for a scenario already loaded (e.g. with keys overridden); its seed is replaced.
std::vector<SeedRun> simulate_and_run(const sim::Scenario& scenario, const std::string& run_ini,
                                      const std::vector<std::uint64_t>& seeds,
                                      const std::string& work_dir);

/// Per algorithm over the seeds: median and worst closure %, median ATE, median final error,
/// and the worst step-count error. A Markdown table, algorithms in the run's order.
std::string seed_summary_table(const std::vector<SeedRun>& runs);

/// The median of an algorithm's figure over the seeds that have it; NaN if none does.
double median_over_seeds(const std::vector<SeedRun>& runs, const std::string& algorithm,
                         eval::Figure figure);

/// The largest |detected - true| step count over the seeds.
long long worst_step_error(const std::vector<SeedRun>& runs);

}  // namespace spinpdr::study
