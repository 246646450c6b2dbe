#include "spinpdr/study/sim_study.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>
#include <utility>

#include "spinpdr/config/ini.h"
#include "spinpdr/pipeline/run.h"
#include "spinpdr/sim/scenario.h"
#include "spinpdr/stats/order.h"
#include "spinpdr/study/simulation.h"

namespace spinpdr::study {
namespace {

std::vector<double> figures(const std::vector<SeedRun>& runs, const std::string& algorithm,
                            eval::Figure figure) {
  std::vector<double> v;
  for (const auto& r : runs) {
    const auto* a = eval::find(r.metrics.algorithms, algorithm);
    if (a && a->*figure) v.push_back(*(a->*figure));
  }
  return v;
}

double median(std::vector<double> v) {
  return stats::median(std::move(v)).value_or(std::numeric_limits<double>::quiet_NaN());
}

std::string fixed(double v, int digits) {
  if (std::isnan(v)) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

}  // namespace

std::vector<SeedRun> simulate_and_run(const std::string& scenario_ini, const std::string& run_ini,
                                      const std::vector<std::uint64_t>& seeds,
                                      const std::string& work_dir) {
  return simulate_and_run(sim::load_scenario_file(scenario_ini), run_ini, seeds, work_dir);
}

std::vector<SeedRun> simulate_and_run(const sim::Scenario& base, const std::string& run_ini,
                                      const std::vector<std::uint64_t>& seeds,
                                      const std::string& work_dir) {
  namespace fs = std::filesystem;
  fs::create_directories(work_dir);
  std::vector<SeedRun> out;
  for (const auto seed : seeds) {
    auto scenario = base;
    scenario.seed = seed;
    const std::string prefix = (fs::path(work_dir) / ("seed" + std::to_string(seed))).string();
    const auto sim = write_simulation(scenario, prefix, {1, "IMU"});
    auto ini = config::Ini::load(run_ini);
    ini.set("input", "rawlog", sim.files.rawlog, "study");
    ini.set("input", "ground_truth", sim.files.ground_truth, "study");
    ini.set("input", "true_steps", sim.files.steps, "study");
    const auto cfg = pipeline::RunConfig::load(ini);
    out.push_back({seed, pipeline::run(cfg, (fs::path(work_dir) / "out").string()).metrics});
  }
  return out;
}

double median_over_seeds(const std::vector<SeedRun>& runs, const std::string& algorithm,
                         eval::Figure figure) {
  return median(figures(runs, algorithm, figure));
}

long long worst_step_error(const std::vector<SeedRun>& runs) {
  long long worst = 0;
  for (const auto& r : runs) {
    if (const auto e = r.metrics.steps.error) worst = std::max(worst, std::llabs(*e));
  }
  return worst;
}

std::string seed_summary_table(const std::vector<SeedRun>& runs) {
  std::ostringstream o;
  o << "| algorithm | median closure % | worst closure % | median ATE m | median final m | "
       "runs ok |\n|---|---:|---:|---:|---:|---:|\n";
  if (runs.empty()) return o.str();
  using eval::AlgorithmMetrics;
  for (const auto& [name, unused] : runs.front().metrics.algorithms) {
    (void)unused;
    const auto closure = figures(runs, name, &AlgorithmMetrics::closure_pct);
    const double worst =
        closure.empty() ? std::nan("") : *std::max_element(closure.begin(), closure.end());
    o << "| " << name << " | " << fixed(median(closure), 2) << " | " << fixed(worst, 2) << " | "
      << fixed(median_over_seeds(runs, name, &AlgorithmMetrics::ate_rmse_m), 2) << " | "
      << fixed(median_over_seeds(runs, name, &AlgorithmMetrics::final_error_m), 2) << " | "
      << closure.size() << "/" << runs.size() << " |\n";
  }
  return o.str();
}

}  // namespace spinpdr::study
