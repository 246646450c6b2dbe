#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "report_data.h"
#include "spinpdr/core/angles.h"

namespace spinpdr::report::detail {
namespace {

const char* const kNone = "-";

std::string fixed(double v, int decimals) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(decimals) << v;
  return o.str();
}

// The algorithm's metrics in a run, or nullptr when the run has none for it.
const eval::AlgorithmMetrics* algorithm(const RunEntry& run, const std::string& name) {
  return run.metrics ? eval::find(run.metrics->algorithms, name) : nullptr;
}

// An open walk has no closure to judge; its final error and distance error, where known.
std::string open_walk_cell(const eval::AlgorithmMetrics* m) {
  std::string s = "n/a (not a loop)";
  if (m && m->final_error_m) s += "; final " + fixed(*m->final_error_m, 2) + " m";
  if (m && m->distance_error_pct)
    s += "; distance " + std::string(*m->distance_error_pct >= 0 ? "+" : "") +
         fixed(*m->distance_error_pct, 1) + " %";
  return s;
}

Table empty_table(const Batch& batch, const std::string& first) {
  Table t;
  t.header.push_back(first);
  for (const auto& a : batch.algorithms) t.header.push_back(a);
  return t;
}

}  // namespace

Table heading_table(const Batch& batch) {
  Table t = empty_table(batch, "run");
  std::vector<double> sum(batch.algorithms.size(), 0.0);
  std::vector<int> n(batch.algorithms.size(), 0);
  for (const auto& run : batch.runs) {
    std::vector<std::string> row = {run.name};
    for (std::size_t i = 0; i < batch.algorithms.size(); ++i) {
      const auto* m = algorithm(run, batch.algorithms[i]);
      const auto v = m ? m->heading_vs_reference_rad : std::nullopt;
      if (run.status != "ok") {
        row.push_back("error");
      } else if (!v) {
        row.push_back(m && !m->ok ? "error" : kNone);
      } else {
        row.push_back(fixed(*v * core::kRadToDeg, 2));
        sum[i] += *v * core::kRadToDeg;
        ++n[i];
      }
    }
    t.rows.push_back(row);
  }
  if (batch.runs.size() > 1) {
    std::vector<std::string> row = {"mean"};
    for (std::size_t i = 0; i < sum.size(); ++i)
      row.push_back(n[i] > 0 ? fixed(sum[i] / n[i], 2) : kNone);
    t.rows.push_back(row);
  }
  return t;
}

Table closure_table(const Batch& batch) {
  Table t = empty_table(batch, "run");
  t.header.insert(t.header.begin() + 1, "walked [m]");
  for (const auto& run : batch.runs) {
    std::vector<std::string> row = {run.name};
    const auto walked = run.metrics ? run.metrics->walked_distance_m : std::nullopt;
    row.push_back(walked ? fixed(*walked, 1) : kNone);
    for (const auto& name : batch.algorithms) {
      const auto* m = algorithm(run, name);
      if (run.status != "ok" || (m && !m->ok)) {
        row.push_back("error");
      } else if (run.metrics && !run.metrics->closed) {
        row.push_back(open_walk_cell(m));
      } else if (!m || !m->closure_error_m) {
        row.push_back(kNone);
      } else {
        row.push_back(fixed(*m->closure_error_m, 2) + " m (" +
                      (m->closure_pct ? fixed(*m->closure_pct, 2) : std::string("?")) + " %)");
      }
    }
    t.rows.push_back(row);
  }
  return t;
}

}  // namespace spinpdr::report::detail
