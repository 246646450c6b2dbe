// live_loo [BATCH_INI]
//
// The constants of `live` chosen leave-one-out on the runs of a batch (default the six IPIN
// phone trials of config_ini/real/ipin2023.ini, with its step-length constant): every
// candidate ([live] snap x drift_after_s) is run on every trial; for each trial, the
// candidate with the lowest median closure on the other trials is taken, and that trial's
// figures with it are what the table reports. Prints the candidates' medians over all trials
// too, so that the sensitivity to each constant shows.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <vector>

#include "spinpdr/batch/batch_config.h"
#include "spinpdr/pipeline/run.h"
#include "spinpdr/stats/order.h"

namespace {

using namespace spinpdr;

struct Figures {
  double closure_pct = NAN, p75_m = NAN, aligned_m = NAN;
};

struct Candidate {
  std::string snap, drift_after_s;
  std::vector<Figures> runs;  // in batch order
};

double median(std::vector<double> v) {
  return stats::median(std::move(v)).value_or(NAN);
}

double value(const std::optional<double>& v) {
  return v ? *v : NAN;
}

// Every run of the batch with `sets`; the rawlogs imported in `work` are reused.
std::vector<Figures> run_all(const std::string& batch, const std::vector<batch::SetOverride>& sets,
                             const std::string& work, std::vector<std::string>& names) {
  const auto spec = batch::load_batch(batch, sets);
  std::vector<Figures> out;
  names.clear();
  for (const auto& r : spec.runs) {
    const auto outcome = pipeline::run(r.config, work);
    const auto* m = eval::find(outcome.metrics.algorithms, "live");
    Figures f;
    if (m && m->ok) {
      f.closure_pct = value(m->closure_pct);
      f.p75_m = value(m->waypoint_p75_m);
      f.aligned_m = value(m->waypoint_aligned_p75_m);
    }
    out.push_back(f);
    names.push_back(r.name);
  }
  return out;
}

batch::SetOverride set(const std::string& section, const std::string& key, const std::string& v) {
  return {section, key, v, "--set " + section + "." + key + "=" + v};
}

}  // namespace

int main(int argc, char** argv) try {
  namespace fs = std::filesystem;
  const std::string batch_ini =
      argc > 1 ? argv[1] : std::string(SPINPDR_SOURCE_DIR) + "/config_ini/real/ipin2023.ini";
  const auto work = fs::temp_directory_path() / ("spinpdr-live-loo-" + std::to_string(::getpid()));
  std::vector<Candidate> candidates;
  for (const std::string snap : {"true", "false"})
    for (const std::string drift : {"0", "60", "120", "240", "1000000"})
      candidates.push_back({snap, drift, {}});
  std::vector<std::string> names;
  for (auto& c : candidates)
    c.runs = run_all(batch_ini,
                     {set("heading", "algorithms", "live"), set("live", "snap", c.snap),
                      set("live", "drift_after_s", c.drift_after_s)},
                     work.string(), names);
  fs::remove_all(work);
  const auto closure_median = [](const Candidate& c, std::size_t left_out) {
    std::vector<double> v;
    for (std::size_t i = 0; i < c.runs.size(); ++i)
      if (i != left_out) v.push_back(c.runs[i].closure_pct);
    return median(v);
  };
  std::cout << "live on " << batch_ini << ", every candidate on every run (medians):\n\n"
            << "| snap | drift_after_s | closure % | waypoint p75 m | aligned p75 m |\n"
            << "|---|---:|---:|---:|---:|\n";
  for (const auto& c : candidates) {
    std::vector<double> cl, p, a;
    for (const auto& f : c.runs)
      cl.push_back(f.closure_pct), p.push_back(f.p75_m), a.push_back(f.aligned_m);
    std::printf("| %s | %s | %.2f | %.2f | %.2f |\n", c.snap.c_str(), c.drift_after_s.c_str(),
                median(cl), median(p), median(a));
  }
  std::cout << "\nLeave one out: each run with the candidate best (median closure) on the "
               "others:\n\n| run | snap | drift_after_s | closure % | waypoint p75 m | aligned "
               "p75 m |\n|---|---|---:|---:|---:|---:|\n";
  std::vector<double> cl, p, a;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const Candidate* best = &candidates.front();
    for (const auto& c : candidates)
      if (closure_median(c, i) < closure_median(*best, i)) best = &c;
    const Figures& f = best->runs[i];
    cl.push_back(f.closure_pct), p.push_back(f.p75_m), a.push_back(f.aligned_m);
    std::printf("| %s | %s | %s | %.2f | %.2f | %.2f |\n", names[i].c_str(), best->snap.c_str(),
                best->drift_after_s.c_str(), f.closure_pct, f.p75_m, f.aligned_m);
  }
  std::printf("| median | | | %.2f | %.2f | %.2f |\n", median(cl), median(p), median(a));
  return 0;
} catch (const std::exception& e) {
  std::cerr << "live_loo: " << e.what() << "\n";
  return 1;
}
