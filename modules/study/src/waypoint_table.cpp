#include <algorithm>
#include <iomanip>
#include <optional>
#include <sstream>

#include "spinpdr/eval/metrics.h"
#include "spinpdr/stats/order.h"
#include "spinpdr/study/study.h"

namespace spinpdr::study {
namespace {

using eval::AlgorithmMetrics;
const eval::Figure kFigures[] = {&AlgorithmMetrics::closure_pct, &AlgorithmMetrics::waypoint_p75_m,
                                 &AlgorithmMetrics::waypoint_aligned_p75_m};

std::string fixed1(const std::optional<double>& v) {
  if (!v) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << *v;
  return o.str();
}

std::string cell(const AlgorithmMetrics& a) {
  std::string s;
  for (int i = 0; i < 3; ++i) s += (i ? " / " : "") + fixed1(a.*kFigures[i]);
  return s;
}

std::string median_cell(const std::vector<RecordingRun>& runs, const std::string& algorithm) {
  std::string s;
  for (int i = 0; i < 3; ++i) {
    std::vector<double> v;
    for (const auto& r : runs) {
      const auto* a = eval::find(r.metrics.algorithms, algorithm);
      if (a && a->*kFigures[i]) v.push_back(*(a->*kFigures[i]));
    }
    // A median over fewer runs than the table has would flatter the method: none then.
    const auto m = v.size() == runs.size() ? stats::quantile(v, 0.5) : std::nullopt;
    s += (i ? " / " : "") + (m ? fixed1(*m) : std::string("-"));
  }
  return s;
}

}  // namespace

std::string waypoint_table(const std::vector<RecordingRun>& runs, const std::string& run_column,
                           bool median_row) {
  std::vector<std::string> algos;
  for (const auto& r : runs)
    for (const auto& [name, a] : r.metrics.algorithms)
      if (std::find(algos.begin(), algos.end(), name) == algos.end()) algos.push_back(name);
  std::ostringstream o;
  o << "| " << run_column << " |";
  for (const auto& a : algos) o << ' ' << a << " |";
  o << "\n|---|";
  for (std::size_t i = 0; i < algos.size(); ++i) o << "---:|";
  o << '\n';
  for (const auto& r : runs) {
    o << "| " << r.name << " |";
    for (const auto& a : algos) {
      const auto* m = eval::find(r.metrics.algorithms, a);
      o << ' ' << (m ? cell(*m) : std::string("-")) << " |";
    }
    o << '\n';
  }
  if (median_row) {
    o << "| **median** |";
    for (const auto& a : algos) o << " **" << median_cell(runs, a) << "** |";
    o << '\n';
  }
  o << "\nEach cell: closure % / waypoint p75 m / aligned waypoint p75 m; '-': the method could "
       "not run (no spin found, ...).\n";
  return o.str();
}

}  // namespace spinpdr::study
