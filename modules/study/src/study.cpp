#include "spinpdr/study/study.h"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <sstream>
#include <utility>

#include "spinpdr/config/ini.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/pipeline/run.h"

namespace spinpdr::study {

RecordingRun import_and_run(io::ImportFormat format, const std::string& input,
                            const std::string& run_ini_body, const std::string& work_dir,
                            const io::ImportOptions& import_options) {
  namespace fs = std::filesystem;
  fs::create_directories(work_dir);
  const std::string name = fs::path(input).stem().string();
  const std::string rawlog = (fs::path(work_dir) / (name + ".rawlog")).string();
  io::run_import(format, input, rawlog, import_options);
  const std::string ini_path = (fs::path(work_dir) / (name + ".ini")).string();
  io::write_file_atomically(ini_path, "[input]\nrawlog = " + name + ".rawlog\n" + run_ini_body);
  const auto cfg = pipeline::RunConfig::load(config::Ini::load(ini_path));
  const auto outcome = pipeline::run(cfg, (fs::path(work_dir) / "out").string());
  std::string why;
  auto fit = pipeline::fit_step_length(outcome, why);
  return {name, outcome.metrics, outcome.steps, std::move(fit)};
}

std::vector<std::string> files_in(const std::string& dir, const std::string& suffix) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const auto p = e.path().string();
    if (e.is_regular_file() && p.size() >= suffix.size() &&
        p.compare(p.size() - suffix.size(), suffix.size(), suffix) == 0)
      out.push_back(p);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string step_count_table(const std::vector<RecordingRun>& runs) {
  std::ostringstream o;
  o << "| recording | true steps | detected | error | error % |\n|---|---:|---:|---:|---:|\n";
  for (const auto& r : runs) {
    const auto& s = r.metrics.steps;
    o << "| " << r.name << " | " << (s.true_steps ? std::to_string(*s.true_steps) : "-") << " | "
      << s.detected << " | ";
    if (!s.true_steps || !s.error) {
      o << "- | - |\n";
      continue;
    }
    const double truth = static_cast<double>(*s.true_steps);
    const double err = static_cast<double>(*s.error);
    o << std::showpos << err << std::noshowpos << " | " << std::fixed << std::setprecision(1)
      << std::showpos << (truth > 0 ? 100.0 * err / truth : 0.0) << std::noshowpos
      << std::defaultfloat << " |\n";
  }
  return o.str();
}

std::string fused_gate_table(const std::vector<RecordingRun>& runs) {
  std::ostringstream o;
  o << "| recording | norm and dip pass % | turn agrees % | used % |\n|---|---:|---:|---:|\n"
    << std::fixed << std::setprecision(1);
  for (const auto& r : runs) {
    o << "| " << r.name;
    const auto* fused = eval::find(r.metrics.algorithms, "fused");
    for (const char* key : {"mag_undisturbed_pct", "mag_turn_ok_pct", "mag_used_pct"}) {
      std::optional<double> v;
      if (fused && fused->ok)
        for (const auto& [name, value] : fused->diagnostics)
          if (name == key) v = value;
      if (v)
        o << " | " << *v;
      else
        o << " | -";
    }
    o << " |\n";
  }
  return o.str();
}

std::string shared_run_sections(const std::string& batch_ini) {
  const auto ini = config::Ini::load(batch_ini);
  std::ostringstream o;
  for (const auto& section : ini.sections()) {
    if (section == "batch" || section == "input" || section.rfind("run.", 0) == 0) continue;
    o << '[' << section << "]\n";
    for (const auto& key : ini.keys(section)) {
      const std::string& v = ini.find(section, key)->text;
      // Quoted where a ';' or '#' would otherwise start a comment when parsed again.
      const bool quote = v.find_first_of(";#") != std::string::npos;
      o << key << " = " << (quote ? "\"" + v + "\"" : v) << '\n';
    }
  }
  return o.str();
}

int ClosureTable::best_count(const std::vector<std::string>& names) const {
  return static_cast<int>(std::count_if(best.begin(), best.end(), [&](const std::string& b) {
    return std::find(names.begin(), names.end(), b) != names.end();
  }));
}

ClosureTable closure_table(const std::vector<RecordingRun>& runs,
                           const std::vector<std::string>& except) {
  ClosureTable t;
  for (const auto& r : runs)
    for (const auto& [name, m] : r.metrics.algorithms)
      if (std::find(t.algorithms.begin(), t.algorithms.end(), name) == t.algorithms.end() &&
          std::find(except.begin(), except.end(), name) == except.end())
        t.algorithms.push_back(name);
  for (const auto& r : runs) {
    t.runs.push_back(r.name);
    std::vector<std::optional<double>> row;
    std::string best;
    double best_pct = 0.0;
    for (const auto& a : t.algorithms) {
      const auto* m = eval::find(r.metrics.algorithms, a);
      const std::optional<double> v = m ? m->closure_pct : std::nullopt;
      if (v && (best.empty() || *v < best_pct)) {
        best = a;
        best_pct = *v;
      }
      row.push_back(v);
    }
    t.closure_pct.push_back(row);
    t.best.push_back(best);
  }
  return t;
}

std::string to_markdown(const ClosureTable& t) {
  std::ostringstream o;
  o << "| run |";
  for (const auto& a : t.algorithms) o << ' ' << a << " |";
  o << " best |\n|---|";
  for (std::size_t i = 0; i < t.algorithms.size(); ++i) o << "---:|";
  o << "---|\n" << std::fixed << std::setprecision(1);
  for (std::size_t r = 0; r < t.runs.size(); ++r) {
    o << "| " << t.runs[r] << " |";
    for (std::size_t a = 0; a < t.algorithms.size(); ++a) {
      const auto& v = t.closure_pct[r][a];
      if (!v) {
        o << " - |";
      } else if (t.algorithms[a] == t.best[r]) {
        o << " **" << *v << "** |";
      } else {
        o << ' ' << *v << " |";
      }
    }
    o << ' ' << t.best[r] << " |\n";
  }
  return o.str();
}

}  // namespace spinpdr::study
