// sim_study SCENARIO.ini RUN.ini [FIRST_SEED LAST_SEED]
//
// Simulates the scenario once per seed (default 1 to 10), runs each rawlog through the
// pipeline with RUN.ini (its [input] pointed at the simulated files) and prints, per
// algorithm, the median and worst closure %, the median ATE and final error over the seeds,
// then the worst step-count error. For the README's accuracy tables on simulated walks.
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <numeric>

#include "spinpdr/study/sim_study.h"

int main(int argc, char** argv) try {
  namespace fs = std::filesystem;
  if (argc != 3 && argc != 5) {
    std::cerr << "usage: sim_study SCENARIO.ini RUN.ini [FIRST_SEED LAST_SEED]\n";
    return 2;
  }
  const std::uint64_t first = argc == 5 ? std::stoull(argv[3]) : 1;
  const std::uint64_t last = argc == 5 ? std::stoull(argv[4]) : 10;
  std::vector<std::uint64_t> seeds(last - first + 1);
  std::iota(seeds.begin(), seeds.end(), first);
  const auto work = fs::temp_directory_path() / ("spinpdr-sim-study-" + std::to_string(::getpid()));
  const auto runs = spinpdr::study::simulate_and_run(argv[1], argv[2], seeds, work.string());
  std::cout << fs::path(argv[1]).filename().string() << ", seeds " << first << "-" << last
            << ", run " << fs::path(argv[2]).filename().string() << ":\n\n"
            << spinpdr::study::seed_summary_table(runs)
            << "\nworst step-count error over the seeds: " << spinpdr::study::worst_step_error(runs)
            << " steps\n";
  fs::remove_all(work);
  return 0;
} catch (const std::exception& e) {
  std::cerr << "sim_study: " << e.what() << "\n";
  return 1;
}
