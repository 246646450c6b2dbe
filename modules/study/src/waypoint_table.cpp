#include <algorithm>
#include <iomanip>
#include <optional>
#include <sstream>

#include "spinpdr/eval/metrics.h"
#include "spinpdr/stats/order.h"
#include "spinpdr/study/study.h"

namespace spinpdr::study {
namespace {

const char* const kKeys[] = {"closure_pct", "waypoint_p75_m", "waypoint_aligned_p75_m"};

std::string fixed1(const nlohmann::ordered_json& v) {
  if (!v.is_number()) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << v.get<double>();
  return o.str();
}

std::string cell(const nlohmann::ordered_json& a) {
  std::string s;
  for (int i = 0; i < 3; ++i)
    s += (i ? " / " : "") + fixed1(a.contains(kKeys[i]) ? a[kKeys[i]] : nullptr);
  return s;
}

std::string median_cell(const std::vector<RecordingRun>& runs, const std::string& algorithm) {
  std::string s;
  for (int i = 0; i < 3; ++i) {
    std::vector<double> v;
    for (const auto& r : runs) {
      const auto& all = r.metrics["algorithms"];
      if (all.contains(algorithm) && all[algorithm].contains(kKeys[i]) &&
          all[algorithm][kKeys[i]].is_number())
        v.push_back(all[algorithm][kKeys[i]].get<double>());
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
    for (const auto& [name, a] : r.metrics["algorithms"].items())
      if (std::find(algos.begin(), algos.end(), name) == algos.end()) algos.push_back(name);
  std::ostringstream o;
  o << "| " << run_column << " |";
  for (const auto& a : algos) o << ' ' << a << " |";
  o << "\n|---|";
  for (std::size_t i = 0; i < algos.size(); ++i) o << "---:|";
  o << '\n';
  for (const auto& r : runs) {
    o << "| " << r.name << " |";
    const auto& all = r.metrics["algorithms"];
    for (const auto& a : algos)
      o << ' ' << (all.contains(a) ? cell(all[a]) : std::string("-")) << " |";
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
