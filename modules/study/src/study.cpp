#include "spinpdr/study/study.h"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <sstream>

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
  return {name, outcome.metrics};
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
    const auto& s = r.metrics["steps"];
    o << "| " << r.name << " | " << (s["true"].is_null() ? "-" : s["true"].dump()) << " | "
      << s["detected"].dump() << " | ";
    if (s["true"].is_null()) {
      o << "- | - |\n";
      continue;
    }
    const double truth = s["true"].get<double>();
    const double err = s["error"].get<double>();
    o << std::showpos << err << std::noshowpos << " | " << std::fixed << std::setprecision(1)
      << std::showpos << (truth > 0 ? 100.0 * err / truth : 0.0) << std::noshowpos
      << std::defaultfloat << " |\n";
  }
  return o.str();
}

}  // namespace spinpdr::study
