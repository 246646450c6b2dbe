// sim_study SCENARIO.ini RUN.ini [FIRST_SEED LAST_SEED] [--set section.key=value]...
//
// Simulates the scenario once per seed (default 1 to 10), runs each rawlog through the
// pipeline with RUN.ini (its [input] pointed at the simulated files) and prints, per
// algorithm, the median and worst closure %, the median ATE and final error over the seeds,
// then the worst step-count error. For the accuracy tables on simulated walks in docs/accuracy.md.
// --set overrides a scenario key, as `spinpdr sim --set` does (e.g. anomalies.random_count=0).
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <numeric>
#include <string>
#include <vector>

#include "spinpdr/batch/batch_config.h"
#include "spinpdr/config/ini.h"
#include "spinpdr/sim/scenario.h"
#include "spinpdr/study/sim_study.h"

int main(int argc, char** argv) try {
  namespace fs = std::filesystem;
  std::vector<std::string> positional, sets;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--set" && i + 1 < argc)
      sets.push_back(argv[++i]);
    else
      positional.push_back(a);
  }
  if (positional.size() != 2 && positional.size() != 4) {
    std::cerr << "usage: sim_study SCENARIO.ini RUN.ini [FIRST_SEED LAST_SEED] "
                 "[--set section.key=value]...\n";
    return 2;
  }
  const std::uint64_t first = positional.size() == 4 ? std::stoull(positional[2]) : 1;
  const std::uint64_t last = positional.size() == 4 ? std::stoull(positional[3]) : 10;
  std::vector<std::uint64_t> seeds(last - first + 1);
  std::iota(seeds.begin(), seeds.end(), first);
  auto ini = spinpdr::config::Ini::load(positional[0]);
  spinpdr::batch::apply_sets(ini, sets);
  const auto scenario = spinpdr::sim::load_scenario(ini);
  const auto work = fs::temp_directory_path() / ("spinpdr-sim-study-" + std::to_string(::getpid()));
  const auto runs = spinpdr::study::simulate_and_run(scenario, positional[1], seeds, work.string());
  std::cout << fs::path(positional[0]).filename().string();
  for (const auto& text : sets) std::cout << " --set " << text;
  std::cout << ", seeds " << first << "-" << last << ", run "
            << fs::path(positional[1]).filename().string() << ":\n\n"
            << spinpdr::study::seed_summary_table(runs)
            << "\nworst step-count error over the seeds: " << spinpdr::study::worst_step_error(runs)
            << " steps\n";
  fs::remove_all(work);
  return 0;
} catch (const std::exception& e) {
  std::cerr << "sim_study: " << e.what() << "\n";
  return 1;
}
