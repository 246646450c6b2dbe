// pf_study [--scenario INI] [--seeds N] [--particles N] [--uniform-particles N]
//          [--algorithm NAME] [--set key=value]... [--noise defaults] [--keep DIR]
//
// The issue-8 study: config_ini/scenarios/office_floorplan.ini (the real Malaga campus map)
// simulated for seeds 1..N (default 10), each run through the pipeline with 5 degrees of
// heading bias and 8 % long steps injected ([perturb]), the filter started at the route's
// first stop and, separately, uniformly over the whole map. Prints the per-seed table and the
// goals met. tests/mapmatch/test_office_floorplan.cpp holds a smaller version to the goals.
// --scenario runs another walk on a map the same way (building_floorplan.ini: the Malaga
// computer science building of share/maps; building_walk.ini: its rooms and wings).
// --algorithm filters that heading algorithm's track instead of the paper's (spincal), e.g.
// smoothed (offline) or live (causal) in a building whose steel turns the raw field.
// --noise defaults leaves out the study's start spread, error spreads and process noise (the
// filter's defaults, as a new user would run it).
// --keep DIR runs in DIR and leaves the simulations and run folders there for a look.
// A second table: the filter's own converged_step against the truth's, steps it called itself
// converged while over 5 m off, and a third run per seed, the uniform start with KLD-sampling,
// against the fixed count (particles after convergence, process CPU time, smoothed ATE).
// A third table: the PDR's step scale and heading bias as the converged filter learnt them
// (metrics.json pdr_step_scale, pdr_heading_bias_deg) against those of its input track.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <string>

#include "office_study.h"

int main(int argc, char** argv) try {
  spinpdr::mapmatch::OfficeStudyOptions o;
  o.kld = true;
  int seeds = 10;
  std::string keep;
  const auto usage = [] {
    std::cerr
        << "usage: pf_study [--scenario INI] [--seeds N] [--particles N] [--uniform-particles N] "
           "[--algorithm NAME] [--set particle_filter_key=value]... [--noise defaults] [--keep "
           "DIR]\n";
    return 2;
  };
  // Options come in pairs: a lone one (--help) is a mistake, not a run with the defaults.
  if ((argc - 1) % 2 != 0) return usage();
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--seeds")
      seeds = std::atoi(argv[i + 1]);
    else if (a == "--particles")
      o.particles_pose = std::atoi(argv[i + 1]);
    else if (a == "--uniform-particles")
      o.particles_uniform = std::atoi(argv[i + 1]);
    else if (a == "--scenario")
      o.scenario = argv[i + 1];
    else if (a == "--algorithm")
      o.algorithm = argv[i + 1];
    else if (a == "--keep")
      keep = argv[i + 1];
    else if (a == "--noise" && std::string(argv[i + 1]) == "defaults")
      o.study_noise = false;
    else if (a == "--set" && std::string(argv[i + 1]).find('=') != std::string::npos) {
      const std::string kv = argv[i + 1];
      o.filter_keys.emplace_back(kv.substr(0, kv.find('=')), kv.substr(kv.find('=') + 1));
    } else {
      return usage();
    }
  }
  o.seeds.resize(static_cast<std::size_t>(seeds));
  std::iota(o.seeds.begin(), o.seeds.end(), 1);
  // One folder per process: two studies at once must not delete each other's runs.
  const auto dir = keep.empty() ? std::filesystem::temp_directory_path() /
                                      ("spinpdr-pf-study-" + std::to_string(::getpid()))
                                : std::filesystem::path(keep);
  if (keep.empty()) std::filesystem::remove_all(dir);
  const auto runs = spinpdr::mapmatch::run_office_study(o, dir.string());
  std::cout << "scenario: " << std::filesystem::path(o.scenario).filename().string()
            << ", particles: " << o.particles_pose << " (known start), " << o.particles_uniform
            << " (uniform start)";
  if (o.algorithm != spinpdr::mapmatch::OfficeStudyOptions{}.algorithm)
    std::cout << ", heading " << o.algorithm;
  if (!o.study_noise) std::cout << ", the filter's default spreads and noise";
  for (const auto& [k, v] : o.filter_keys) std::cout << ", " << k << " = " << v;
  std::cout << "\n\n" << spinpdr::mapmatch::office_table(runs);
  std::cout << "\nThe filter's own judgement (track_" << o.algorithm
            << "_pf.confidence.txt, converged_step) against the truth's, and the uniform start "
               "with KLD-sampling (max_particles = "
            << o.particles_uniform << ") against the fixed count:\n\n"
            << spinpdr::mapmatch::confidence_table(runs, o.particles_uniform);
  std::cout << "\nThe PDR's errors as the filter learnt them (metrics.json pdr_step_scale, "
               "pdr_heading_bias_deg, ± the cloud's standard deviation; null unless converged at "
               "the end) against the truth's:\n\n"
            << spinpdr::mapmatch::calibration_table(runs);
  if (keep.empty()) std::filesystem::remove_all(dir);
  return 0;
} catch (const std::exception& e) {
  // A bad scenario or key: one line, not an abort (the working folder, when temporary, is left
  // in the system's temp folder under its process id).
  std::cerr << "pf_study: error: " << e.what() << "\n";
  return 1;
}
