#include "spinpdr/batch/summary.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "spinpdr/config/shown_text.h"
#include "spinpdr/core/errors.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/mapmatch/map_file.h"
#include "spinpdr/report/report.h"

namespace spinpdr::batch {
namespace {

const char* kCsvHeader =
    "run,algorithm,steps,distance_m,distance_error_pct,closed,closure_error_m,closure_pct,"
    "ate_rmse_m,final_error_m,waypoint_p75_m,status\n";

// RFC 4180: quote a cell holding a comma, a quote or a line break.
std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// Six decimals: micrometres and millionths of a percent, more than any metric here is worth,
// and the same text whether the value comes from memory or from metrics.json.
std::string number_cell(const std::optional<double>& v) {
  if (!v) return "";
  std::ostringstream o;
  o << std::fixed << std::setprecision(6) << *v;
  return o.str();
}

// Ordered: summary.csv lists the algorithms in the order metrics.json has them.
nlohmann::ordered_json read_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::IoError(path, "cannot be read");
  try {
    return nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw core::IoError(path, std::string("not valid JSON: ") + e.what());
  }
}

// metrics.json as the run wrote it; a file that does not have its schema is an IoError.
eval::RunMetrics read_run_metrics(const std::string& path) {
  return eval::run_metrics_from_json(read_json(path), path);
}

template <typename T>
T field(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key))
    throw core::IoError(where, std::string("no \"") + key + "\"");
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw core::IoError(where, std::string("\"") + key + "\" has the wrong type");
  }
}

}  // namespace

Summary make_summary(const std::string& config_path, const BatchResult& result,
                     const std::optional<Shard>& shard) {
  Summary s;
  s.config = config_path;
  s.runs_total = result.total;
  s.runs_done = result.results.size();
  s.runs_failed = result.failed();
  s.runs_skipped = result.skipped();
  s.interrupted = result.interrupted;
  s.shard = shard;
  for (const auto& r : result.results) s.runs.push_back({r.name, r.ok, r.skipped, r.error, r.name});
  return s;
}

nlohmann::ordered_json to_json(const Summary& s) {
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (const auto& r : s.runs)
    runs.push_back(
        {{"name", r.name},
         {"status", r.ok        ? "ok"
                    : r.skipped ? "skipped"
                                : "error"},
         {"error", r.ok ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.error)},
         {"dir", r.dir}});
  return {{"batch",
           {{"config", s.config},
            {"runs_total", s.runs_total},
            {"runs_done", s.runs_done},
            {"runs_failed", s.runs_failed},
            {"runs_skipped", s.runs_skipped},
            {"interrupted", s.interrupted},
            {"shard", s.shard ? nlohmann::ordered_json(s.shard->text()) : nullptr}}},
          {"runs", runs}};
}

Summary summary_from_json(const nlohmann::json& j, const std::string& where) {
  Summary s;
  const auto b = field<nlohmann::json>(j, "batch", where);
  s.config = field<std::string>(b, "config", where);
  s.runs_total = field<std::size_t>(b, "runs_total", where);
  s.runs_done = field<std::size_t>(b, "runs_done", where);
  s.runs_failed = field<std::size_t>(b, "runs_failed", where);
  if (b.contains("runs_skipped")) s.runs_skipped = field<std::size_t>(b, "runs_skipped", where);
  s.interrupted = field<bool>(b, "interrupted", where);
  const auto shard = field<nlohmann::json>(b, "shard", where);
  if (!shard.is_null()) {
    try {
      s.shard = parse_shard(shard.get<std::string>());
    } catch (const std::exception&) {
      throw core::IoError(where, "\"shard\" is not null or \"K/N\"");
    }
  }
  for (const auto& r : field<nlohmann::json>(j, "runs", where)) {
    SummaryRun run;
    run.name = field<std::string>(r, "name", where);
    const auto status = field<std::string>(r, "status", where);
    if (status != "ok" && status != "error" && status != "skipped")
      throw core::IoError(where, "run '" + run.name + "': status must be ok, error or skipped");
    run.ok = status == "ok";
    run.skipped = status == "skipped";
    if (!run.ok) run.error = field<std::string>(r, "error", where);
    run.dir = field<std::string>(r, "dir", where);
    s.runs.push_back(std::move(run));
  }
  return s;
}

Summary read_summary(const std::string& out_dir) {
  const std::string path = out_dir + "/summary.json";
  return summary_from_json(read_json(path), path);
}

std::string summary_csv(const Summary& s, const std::string& out_dir) {
  std::ostringstream csv;
  csv << kCsvHeader;
  for (const auto& r : s.runs) {
    if (!r.ok) {
      csv << csv_cell(r.name) << ",,,,,,,,,,," << (r.skipped ? "skipped" : "error") << '\n';
      continue;
    }
    const std::string path = out_dir + "/" + r.dir + "/metrics.json";
    const auto m = read_run_metrics(path);
    for (const auto& [algo, a] : m.algorithms) {
      csv << csv_cell(r.name) << ',' << csv_cell(algo) << ',' << a.steps << ','
          << number_cell(a.distance_m) << ',' << number_cell(a.distance_error_pct) << ','
          << (m.closed ? "true" : "false");
      for (const auto& v :
           {a.closure_error_m, a.closure_pct, a.ate_rmse_m, a.final_error_m, a.waypoint_p75_m})
        csv << ',' << number_cell(v);
      csv << ',' << (a.ok ? "ok" : "error") << '\n';
    }
  }
  return csv.str();
}

void write_summary(const std::string& out_dir, const Summary& s) {
  const std::string csv = summary_csv(s, out_dir);  // reads the runs first: fails before writing
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);  // a shard may have no run at all
  if (ec) throw core::IoError(out_dir, "cannot create the output folder: " + ec.message());
  io::write_file_atomically(out_dir + "/summary.json", to_json(s).dump(2) + "\n");
  io::write_file_atomically(out_dir + "/summary.csv", csv);
}

std::vector<std::string> earlier_run_folders(const std::string& out_dir,
                                             const std::vector<std::string>& run_names) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::directory_iterator it(out_dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!it->is_directory(ec) || !fs::exists(it->path() / "metrics.json", ec)) continue;
    if (std::find(run_names.begin(), run_names.end(), name) == run_names.end()) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string earlier_runs_warning(const std::string& out_dir,
                                 const std::vector<std::string>& folders) {
  if (folders.empty()) return {};
  std::vector<std::string> shown(folders.begin(),
                                 folders.begin() + std::min<std::ptrdiff_t>(folders.size(), 5));
  if (folders.size() > 5) shown.push_back("...");
  const std::string names = config::joined(shown);
  return out_dir + " holds " + std::to_string(folders.size()) + " run folder" +
         (folders.size() == 1 ? "" : "s") + " of an earlier batch (" + names +
         "): kept, but summary.csv, summary.json and the report list only this batch's runs; "
         "give each batch its own --out to keep them apart";
}

std::vector<std::string> finish_batch(const std::string& out_dir,
                                      const render::RenderOptions& render) {
  report::ReportOptions options;
  options.render = render;
  options.map_loader = [](const std::string& path) {
    return std::optional<mrpt::maps::COccupancyGridMap2D>(mapmatch::load_map(path));
  };
  return report::write_report(out_dir, options).warnings;
}

}  // namespace spinpdr::batch
