#include "spinpdr/study/loo.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <utility>

#include "spinpdr/config/ini.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/pipeline/run.h"
#include "spinpdr/pipeline/step_fit.h"
#include "spinpdr/stats/order.h"

namespace spinpdr::study {
namespace {

// section, key, value: one override, as --set would give it.
using Override = std::array<std::string, 3>;

// Runs `body` on the imported `name`, with `overrides` applied.
pipeline::RunOutcome run_text(const std::string& dir, const std::string& name,
                              const std::string& body, const std::vector<Override>& overrides) {
  const std::string path = dir + "/" + name + ".ini";
  io::write_file_atomically(path, "[input]\nrawlog = " + name + ".rawlog\n" + body);
  auto ini = config::Ini::load(path);
  for (const auto& [section, key, value] : overrides) ini.set(section, key, value, "leave-one-out");
  return pipeline::run(pipeline::RunConfig::load(ini), dir + "/out");
}

std::string exact(double v) {
  std::ostringstream o;
  o << std::setprecision(6) << v;
  return o.str();
}

double median(std::vector<double> v) {
  return stats::median(std::move(v)).value_or(std::nan(""));
}

}  // namespace

LeaveOneOut ipin_leave_one_out(const std::vector<std::string>& trials,
                               const std::string& run_ini_body, const std::string& work_dir) {
  namespace fs = std::filesystem;
  fs::create_directories(work_dir);
  std::vector<std::string> names;
  std::vector<pipeline::StepFit> fits;
  for (const auto& t : trials) {
    names.push_back(fs::path(t).stem().string());
    io::run_import(io::ImportFormat::kIpin, t, work_dir + "/" + names.back() + ".rawlog", {});
    // Steps only: every other section applies.
    const auto steps =
        run_text(work_dir, names.back(), run_ini_body, {{"heading", "algorithms", ""}});
    std::string why;
    const auto fit = pipeline::fit_step_length(steps, why);
    if (!fit) throw std::runtime_error(why);
    fits.push_back(*fit);
  }
  LeaveOneOut loo;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    std::vector<pipeline::StepFit> others;
    for (std::size_t j = 0; j < fits.size(); ++j)
      if (j != i) others.push_back(fits[j]);
    const auto pooled = pipeline::pool(others);
    loo.k.push_back(pooled.k);
    loo.own_k.push_back(fits[i].k);
    loo.weinberg_k.push_back(pooled.weinberg_k);
    loo.own_weinberg_k.push_back(fits[i].weinberg_k);
    const std::vector<Override> constants = {
        {"step_length", "k", exact(pooled.k)},
        {"step_length", "weinberg_k", exact(pooled.weinberg_k)}};
    loo.runs.push_back({names[i], run_text(work_dir, names[i], run_ini_body, constants).metrics});
  }
  return loo;
}

std::string leave_one_out_table(const LeaveOneOut& loo) {
  std::ostringstream o;
  o << "| algorithm | median closure % | median waypoint p75 m | median aligned p75 m |\n"
       "|---|---:|---:|---:|\n";
  if (loo.runs.empty()) return o.str();
  auto fixed = [](double v) {
    std::ostringstream s;
    if (std::isnan(v)) return std::string("-");
    s << std::fixed << std::setprecision(2) << v;
    return s.str();
  };
  for (const auto& [name, unused] : loo.runs.front().metrics.algorithms) {
    (void)unused;
    std::vector<double> closure, p75, aligned;
    for (const auto& r : loo.runs) {
      const auto* a = eval::find(r.metrics.algorithms, name);
      if (!a) continue;
      if (a->closure_pct) closure.push_back(*a->closure_pct);
      if (a->waypoint_p75_m) p75.push_back(*a->waypoint_p75_m);
      if (a->waypoint_aligned_p75_m) aligned.push_back(*a->waypoint_aligned_p75_m);
    }
    o << "| " << name << " | " << fixed(median(closure)) << " | " << fixed(median(p75)) << " | "
      << fixed(median(aligned)) << " |\n";
  }
  o << "\n| recording | k (others) | k (own) | weinberg_k (others) | weinberg_k (own) |\n"
       "|---|---:|---:|---:|---:|\n";
  for (std::size_t i = 0; i < loo.runs.size(); ++i)
    o << "| " << loo.runs[i].name << " | " << std::fixed << std::setprecision(4) << loo.k[i]
      << " | " << loo.own_k[i] << " | " << loo.weinberg_k[i] << " | " << loo.own_weinberg_k[i]
      << " |\n";
  return o.str();
}

std::string leave_one_out_per_run(const LeaveOneOut& loo) {
  return waypoint_table(loo.runs, "recording", false);
}

}  // namespace spinpdr::study
