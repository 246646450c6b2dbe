#include <cmath>
#include <filesystem>
#include <functional>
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

std::string or_none(const std::optional<double>& v, int decimals) {
  return v ? fixed(*v, decimals) : kNone;
}

// "ground truth, waypoints", what a run's errors are measured against.
std::string truth_cell(const eval::RunMetrics& m) {
  std::string s;
  if (m.ground_truth) s = "ground truth";
  if (m.waypoints) s += std::string(s.empty() ? "" : ", ") + "waypoints";
  return s.empty() ? "none" : s;
}

std::string walked_cell(const eval::RunMetrics& m) {
  if (!m.walked_distance_m) return kNone;
  std::string source = m.walked_distance_source.value_or("");
  for (auto& c : source)
    if (c == '_') c = ' ';
  return fixed(*m.walked_distance_m, 1) + (source.empty() ? "" : " (" + source + ")");
}

// The closure cell of one algorithm: the closure of a loop, the open walk's figures otherwise.
std::string closure_cell(const eval::RunMetrics& run, const eval::AlgorithmMetrics& m) {
  if (!m.ok) return "error";
  if (!run.closed) return open_walk_cell(&m);
  if (!m.closure_error_m) return kNone;
  return fixed(*m.closure_error_m, 2) + " m (" +
         (m.closure_pct ? fixed(*m.closure_pct, 2) : std::string("?")) + " %)";
}

Table empty_table(const Batch& batch, const std::string& first) {
  Table t;
  t.header.push_back(first);
  for (const auto& a : batch.algorithms) t.header.push_back(a);
  return t;
}

// Why a run that ran has no heading differences: its reference did not run or gave no track.
std::optional<std::string> missing_reference(const RunEntry& run) {
  if (run.status != "ok" || !run.metrics) return std::nullopt;
  const auto& ref = run.metrics->heading_reference;
  if (!ref) return "the reference algorithm ([heading] reference) was not run";
  const auto* m = eval::find(run.metrics->algorithms, *ref);
  if (m && !m->ok)
    return "the reference, " + *ref + ", gave no track (" + m->error.value_or("no reason") + ")";
  return std::nullopt;
}

}  // namespace

Table heading_table(const Batch& batch) {
  Table t = empty_table(batch, "run");
  t.caption =
      "Table 2 (the paper's Table 2): mean heading difference from the reference algorithm "
      "over the walk [deg]";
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
    if (const auto why = missing_reference(run)) t.notes.push_back(run.name + ": " + *why);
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
  t.caption =
      "Table 3 (the paper's Table 3): closure error (start-to-end distance) [m] and as a share "
      "of the distance walked [%]; for a walk that is not a loop, its final error and distance "
      "error";
  t.header.insert(t.header.begin() + 1, "walked [m]");
  for (const auto& run : batch.runs) {
    std::vector<std::string> row = {run.name};
    const auto walked = run.metrics ? run.metrics->walked_distance_m : std::nullopt;
    row.push_back(walked ? fixed(*walked, 1) : kNone);
    for (const auto& name : batch.algorithms) {
      const auto* m = algorithm(run, name);
      if (run.status != "ok") {
        row.push_back("error");
      } else if (!m) {
        row.push_back(run.metrics && !run.metrics->closed ? open_walk_cell(nullptr) : kNone);
      } else {
        row.push_back(closure_cell(*run.metrics, *m));
      }
    }
    t.rows.push_back(row);
  }
  return t;
}

Table overview_table(const Batch& batch) {
  Table t;
  t.caption = "Table 1: the runs, what they recorded and what they are judged against";
  t.header = {"run",  "status", "recording", "duration [s]", "walked [m]",
              "loop", "truth",  "reference", "warnings"};
  for (const auto& run : batch.runs) {
    if (!run.metrics) {
      t.rows.push_back({run.name, run.status, kNone, kNone, kNone, kNone, kNone, kNone, kNone});
      continue;
    }
    const auto& m = *run.metrics;
    t.rows.push_back({run.name, run.status, std::filesystem::path(m.rawlog).filename().string(),
                      fixed(m.duration_s, 1), walked_cell(m), m.closed ? "yes" : "no",
                      truth_cell(m), m.heading_reference.value_or(kNone),
                      std::to_string(m.warnings.size())});
  }
  return t;
}

namespace {

struct RunColumn {
  const char* header;
  std::function<std::string(const eval::RunMetrics&, const eval::AlgorithmMetrics&)> cell;
};

std::vector<RunColumn> run_columns(bool closed) {
  const auto value = [](eval::Figure f, int decimals) {
    return [f, decimals](const eval::RunMetrics&, const eval::AlgorithmMetrics& m) {
      return or_none(m.*f, decimals);
    };
  };
  return {
      {"status", [](const auto&, const auto& m) { return m.ok ? "ok" : "error"; }},
      {"steps", [](const auto&, const auto& m) { return std::to_string(m.steps); }},
      {"distance [m]", value(&eval::AlgorithmMetrics::distance_m, 1)},
      {closed ? "closure" : "closure (not a loop)", closure_cell},
      {"ATE [m]", value(&eval::AlgorithmMetrics::ate_rmse_m, 2)},
      {"final error [m]", value(&eval::AlgorithmMetrics::final_error_m, 2)},
      {"waypoint p75 [m]", value(&eval::AlgorithmMetrics::waypoint_p75_m, 2)},
      {"aligned p75 [m]", value(&eval::AlgorithmMetrics::waypoint_aligned_p75_m, 2)},
      {"calibration",
       [](const auto&, const auto& m) { return m.calibration.value_or(std::string(kNone)); }},
  };
}

}  // namespace

Table run_table(const RunEntry& run) {
  Table t;
  if (!run.metrics) return t;
  const auto& m = *run.metrics;
  t.caption = run.name + ": every algorithm";
  const auto columns = run_columns(m.closed);
  t.header.push_back("algorithm");
  std::vector<bool> used(columns.size(), false);
  std::vector<std::vector<std::string>> cells;
  for (const auto& [name, a] : m.algorithms) {
    cells.push_back({name});
    for (std::size_t c = 0; c < columns.size(); ++c) {
      cells.back().push_back(columns[c].cell(m, a));
      used[c] = used[c] || (cells.back().back() != kNone && cells.back().back() != "error");
    }
  }
  // A column no algorithm has a figure in (ATE without a ground truth) says nothing.
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (used[c]) t.header.push_back(columns[c].header);
  for (const auto& row : cells) {
    std::vector<std::string> kept = {row[0]};
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (used[c]) kept.push_back(row[c + 1]);
    t.rows.push_back(kept);
  }
  return t;
}

Tables report_tables(const Batch& batch) {
  Tables t{overview_table(batch), heading_table(batch), closure_table(batch), {}};
  for (const auto& run : batch.runs) t.runs.push_back(run_table(run));
  return t;
}

}  // namespace spinpdr::report::detail
