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
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "spinpdr/batch/batch_run.h"
#include "spinpdr/eval/metrics.h"

namespace {

const char* kKeys[] = {"closure_pct", "waypoint_p75_m", "waypoint_aligned_p75_m"};

std::string fixed(const nlohmann::ordered_json& v, int digits) {
  if (!v.is_number()) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v.get<double>();
  return o.str();
}

std::string cell(const nlohmann::ordered_json& a) {
  std::string s;
  for (int i = 0; i < 3; ++i)
    s += (i ? " / " : "") + fixed(a.contains(kKeys[i]) ? a[kKeys[i]] : nullptr, 1);
  return s;
}

void print_table(const std::vector<spinpdr::batch::RunResult>& runs) {
  std::vector<std::string> algos;
  for (const auto& r : runs)
    for (const auto& [name, a] : r.metrics["algorithms"].items())
      if (std::find(algos.begin(), algos.end(), name) == algos.end()) algos.push_back(name);
  std::cout << "| run |";
  for (const auto& a : algos) std::cout << ' ' << a << " |";
  std::cout << "\n|---|";
  for (std::size_t i = 0; i < algos.size(); ++i) std::cout << "---:|";
  std::cout << '\n';
  for (const auto& r : runs) {
    std::cout << "| " << r.name << " |";
    for (const auto& a : algos) {
      const auto& all = r.metrics["algorithms"];
      std::cout << ' ' << (all.contains(a) ? cell(all[a]) : std::string("-")) << " |";
    }
    std::cout << '\n';
  }
  std::cout << "| **median** |";
  for (const auto& a : algos) {
    std::string s;
    for (int i = 0; i < 3; ++i) {
      std::vector<double> v;
      for (const auto& r : runs) {
        const auto& all = r.metrics["algorithms"];
        if (all.contains(a) && all[a].contains(kKeys[i]) && all[a][kKeys[i]].is_number())
          v.push_back(all[a][kKeys[i]].get<double>());
      }
      // A median over fewer runs than the table has would flatter the method: none then.
      const auto m = v.size() == runs.size() ? spinpdr::eval::quantile(v, 0.5) : std::nullopt;
      s += (i ? " / " : "") + (m ? fixed(*m, 1) : std::string("-"));
    }
    std::cout << " **" << s << "** |";
  }
  std::cout
      << "\n\nEach cell: closure % / waypoint p75 m / aligned waypoint p75 m; '-': the method "
         "could not run (no spin found, ...).\n";
}

}  // namespace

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
  std::vector<spinpdr::batch::RunResult> ok;
  for (const auto& r : result.results) {
    if (r.skipped)
      std::cerr << "real_accuracy: skipped: run " << r.name << ": " << r.error << "\n";
    else if (!r.ok)
      std::cerr << "real_accuracy: error: run " << r.name << ": " << r.error << "\n";
    else
      ok.push_back(r);
  }
  fs::remove_all(work);
  if (ok.empty()) {
    std::cerr << "real_accuracy: no run of " << ini << " ran\n";
    return 1;
  }
  std::cout << ini << ": " << ok.size() << " of " << result.results.size() << " runs\n\n";
  print_table(ok);
  return result.failed() > 0 ? 1 : 0;
} catch (const std::exception& e) {
  std::cerr << "real_accuracy: " << e.what() << "\n";
  return 1;
}
