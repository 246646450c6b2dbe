// real_accuracy [BATCH_INI] [--jobs N]
//
// Runs a batch INI over real recordings (default: config_ini/real/ipin2023.ini, the six shared
// IPIN 2023 trials, every heading method, its k as fitted by `spinpdr fit-steps`) and prints
// per run and algorithm the closure % of the walked length, the 75th-percentile waypoint error
// with the track started at the first waypoint and the same after least-squares SE(2)
// alignment (metrics.json closure_pct, waypoint_p75_m, waypoint_aligned_p75_m), then the
// median of each over the runs. The k is the one of the INI, fitted on these same trials (not
// leave one out: bench/ipin_loo does that). Runs whose recording is absent are skipped.
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "spinpdr/batch/batch_run.h"
#include "spinpdr/study/study.h"

int main(int argc, char** argv) try {
  namespace fs = std::filesystem;
  std::string ini = std::string(SPINPDR_SOURCE_DIR) + "/config_ini/real/ipin2023.ini";
  int jobs = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--jobs" && i + 1 < argc) {
      jobs = std::max(1, std::atoi(argv[++i]));
    } else if (a.rfind("--", 0) == 0) {
      std::cerr << "usage: real_accuracy [BATCH_INI] [--jobs N]\n";
      return 2;
    } else {
      ini = a;
    }
  }
  const auto spec = spinpdr::batch::load_batch(ini);
  const auto work =
      fs::temp_directory_path() / ("spinpdr-real-accuracy-" + std::to_string(::getpid()));
  spinpdr::batch::BatchOptions options;
  options.jobs = jobs;
  const auto result = spinpdr::batch::run_batch(spec, work.string(), options);
  std::vector<spinpdr::study::RecordingRun> ok;
  for (const auto& r : result.results) {
    if (r.skipped)
      std::cerr << "real_accuracy: skipped: run " << r.name << ": " << r.error << "\n";
    else if (!r.ok)
      std::cerr << "real_accuracy: error: run " << r.name << ": " << r.error << "\n";
    else
      ok.push_back({r.name, r.metrics});
  }
  fs::remove_all(work);
  if (ok.empty()) {
    std::cerr << "real_accuracy: no run of " << ini << " ran\n";
    return 1;
  }
  std::cout << ini << ": " << ok.size() << " of " << result.results.size() << " runs\n\n";
  std::cout << spinpdr::study::waypoint_table(ok, "run", true);
  return result.failed() > 0 ? 1 : 0;
} catch (const std::exception& e) {
  std::cerr << "real_accuracy: " << e.what() << "\n";
  return 1;
}
