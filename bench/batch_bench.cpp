// batch_bench [RUNS]: the time of a simulated batch (default 40 runs) with --jobs 1 and
// --jobs 2, in one process. Each run is a short walk of the paper's scenario (a 20 m loop
// after two turns in place, about 25 s at 100 Hz) with its own seed, run with every heading
// algorithm; the walks are simulated first, outside the timings.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>

#include "spinpdr/batch/batch_run.h"
#include "spinpdr/batch/summary.h"
#include "spinpdr/config/ini.h"
#include "spinpdr/sim/scenario.h"
#include "spinpdr/study/simulation.h"

namespace fs = std::filesystem;
namespace batch = spinpdr::batch;
namespace config = spinpdr::config;
namespace sim = spinpdr::sim;
namespace study = spinpdr::study;

namespace {

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double time_batch(const batch::BatchSpec& spec, const std::string& out, int jobs,
                  std::size_t& failed) {
  batch::BatchOptions o;
  o.jobs = jobs;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = batch::run_batch(spec, out, o);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  batch::write_summary(out, batch::make_summary(spec.config_path, r, std::nullopt));
  failed = r.failed();
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 40;
  if (runs < 1) {
    std::cerr << "usage: batch_bench [RUNS]\n";
    return 2;
  }
  const fs::path dir =
      fs::temp_directory_path() / ("spinpdr_batch_bench_" + std::to_string(::getpid()));
  fs::create_directories(dir / "walks");
  try {
    auto ini = config::Ini::load(std::string(SPINPDR_SOURCE_DIR) +
                                 "/config_ini/scenarios/paper_loop150.ini");
    ini.set("route", "length_m", "20", "bench");
    ini.set("spin", "turns", "2", "bench");
    std::uint64_t samples = 0;
    for (int i = 1; i <= runs; ++i) {
      auto scenario = sim::load_scenario(ini);
      scenario.seed = static_cast<std::uint64_t>(i);
      char name[32];
      std::snprintf(name, sizeof name, "walk%03d", i);
      samples +=
          study::write_simulation(scenario, (dir / "walks" / name).string(), {1, "IMU"}).samples;
    }
    std::ofstream(dir / "batch.ini")
        << "[batch]\nrawlogs = walks/*.rawlog\n[sensor]\nup_axis = +x\nforward_axis = +z\n"
           "[heading]\nalgorithms = spincal, magnetic, rotvec, heuristic, madgwick, mahony, "
           "spincal3d, fused\n[step_length]\nk = 0.091\n";
    const auto spec = batch::load_batch((dir / "batch.ini").string());
    std::size_t failed1 = 0, failed2 = 0;
    const double t1 = time_batch(spec, (dir / "out1").string(), 1, failed1);
    const double t2 = time_batch(spec, (dir / "out2").string(), 2, failed2);
    const bool same =
        read((dir / "out1/summary.csv").string()) == read((dir / "out2/summary.csv").string());
    std::printf("batch of %d simulated runs (%llu IMU samples, 8 algorithms each), %u cores\n",
                runs, static_cast<unsigned long long>(samples),
                std::thread::hardware_concurrency());
    std::printf("  --jobs 1: %7.2f s (%d failed)\n", t1, static_cast<int>(failed1));
    std::printf("  --jobs 2: %7.2f s (%d failed)\n", t2, static_cast<int>(failed2));
    std::printf("  speed-up jobs 1 / jobs 2: %.2f; summary.csv identical: %s\n", t1 / t2,
                same ? "yes" : "NO");
    fs::remove_all(dir);
    return same && failed1 == 0 && failed2 == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "batch_bench: " << e.what() << "\n";
    fs::remove_all(dir);
    return 1;
  }
}
