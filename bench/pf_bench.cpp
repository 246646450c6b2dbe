// pf_bench [--particles N] [--repeat R]
//
// Nanoseconds per particle-step of the map-constrained particle filter on the real Malaga
// campus map (Debian's mrpt-common): a walk of 400 steps of 0.7 m along a corridor and back
// (its heading 5 degrees off, its steps 8 % long, as in the office_floorplan study), timed
// over ParticleFilter::step only (propagation, exact wall test, weights, mean, ancestry,
// resampling), on one thread. Prints one Markdown table: the median and fastest of R runs in
// thread CPU time, and the median wall-clock time, per particle-step as stepped: the fixed
// count; KLD-sampling with max_particles N and 4N (the count then follows the cloud); and the fixed
// count with the pipeline's per-step confidence (ModeFinder::find) timed as well.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "spinpdr/core/angles.h"
#include "spinpdr/mapmatch/grid.h"
#include "spinpdr/mapmatch/map_file.h"
#include "spinpdr/mapmatch/modes.h"
#include "spinpdr/mapmatch/particle_filter.h"

namespace {

// CPU time of this thread: other processes on a shared machine do not count against it.
double thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e9 * static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec);
}

using spinpdr::mapmatch::StepInput;

// Back and forth along the corridor the office_floorplan route starts in (x from 8 to 40 m
// at y = 0.8 on that map), 45 steps each way.
std::vector<StepInput> corridor_walk(std::size_t steps) {
  std::vector<StepInput> v;
  double t = 0.0;
  for (std::size_t k = 0; k < steps; ++k) {
    const bool back = (k / 45) % 2 == 1;
    t += 0.55;
    v.push_back(
        {t, 0.7 * 1.08, (back ? M_PI : 0.0) + 5.0 * spinpdr::core::kDegToRad, std::nullopt});
  }
  return v;
}

struct Row {
  std::string filter;
  double particles = 0.0;  ///< mean per step
  std::vector<double> ns, wall_ns;
  std::size_t reseeds = 0;
};

// `repeat` runs of the walk from the corridor's start; with `modes`, ModeFinder::find after
// every step is timed too (the pipeline's confidence sidecar).
Row bench(const std::string& name, spinpdr::mapmatch::FilterParams p,
          const spinpdr::mapmatch::OccupancyBitmap& map, const std::vector<StepInput>& walk,
          int repeat, bool modes) {
  Row row{name, 0.0, {}, {}, 0};
  for (int r = 0; r < repeat; ++r) {
    p.seed = r + 1;
    spinpdr::mapmatch::ParticleFilter pf(p, map);
    spinpdr::mapmatch::ModeFinder finder(map, p);
    pf.reset_at(0.0, 8.0, 0.8, walk.front().heading_rad);
    const double c0 = thread_cpu_ns();
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& s : walk) {
      pf.step(s);
      if (modes) finder.find(pf);
    }
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = thread_cpu_ns();
    // Particle-steps as stepped: with KLD-sampling the count changes from step to step.
    double particle_steps = 0.0;
    const auto& est = pf.estimates();
    for (std::size_t k = 1; k < est.size(); ++k)
      particle_steps += static_cast<double>(est[k].particles);
    row.ns.push_back((c1 - c0) / particle_steps);
    row.wall_ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() /
                          particle_steps);
    row.particles += particle_steps / static_cast<double>(walk.size()) / repeat;
    row.reseeds += pf.reseeds().size();
  }
  std::sort(row.ns.begin(), row.ns.end());
  std::sort(row.wall_ns.begin(), row.wall_ns.end());
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  int particles = 5000, repeat = 5;
  const auto usage = [] {
    std::cerr << "usage: pf_bench [--particles N] [--repeat R]\n";
    return 2;
  };
  // Options come in pairs: a lone one (--help) is a mistake, not a run with the defaults.
  if ((argc - 1) % 2 != 0) return usage();
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--particles")
      particles = std::atoi(argv[i + 1]);
    else if (a == "--repeat")
      repeat = std::atoi(argv[i + 1]);
    else {
      return usage();
    }
  }
  const std::string map_path = "/usr/share/mrpt/datasets/2006-MalagaCampus.gridmap.gz";
  if (!std::filesystem::exists(map_path)) {
    std::cerr << map_path << ": missing (Debian package mrpt-common)\n";
    return 1;
  }
  spinpdr::mapmatch::FilterParams p;
  p.particles = particles;
  p.bias_spread_deg = 8.0;
  p.scale_spread = 0.12;
  const auto map = spinpdr::mapmatch::make_bitmap(spinpdr::mapmatch::load_map(map_path), 0.5);
  const auto walk = corridor_walk(400);
  auto kld = p;
  kld.kld = true;
  kld.max_particles = particles;
  kld.min_particles = std::min(kld.min_particles, particles);
  auto kld_wide = kld;
  kld_wide.max_particles = 4 * particles;
  const Row rows[] = {bench("fixed", p, map, walk, repeat, false),
                      bench("KLD-sampling, max_particles N", kld, map, walk, repeat, false),
                      bench("KLD-sampling, max_particles 4N", kld_wide, map, walk, repeat, false),
                      bench("fixed + confidence", p, map, walk, repeat, true)};
  std::cout << "| filter | particles (mean per step) | steps | runs | CPU ns per particle-step "
               "(median) | fastest | wall clock (median) | re-seeds |\n"
            << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows)
    std::cout << "| " << r.filter << " | " << std::fixed << std::setprecision(0) << r.particles
              << " | " << walk.size() << " | " << repeat << " | " << std::setprecision(1)
              << r.ns[r.ns.size() / 2] << " | " << r.ns.front() << " | "
              << r.wall_ns[r.wall_ns.size() / 2] << " | " << r.reseeds << " |\n";
  return 0;
}
