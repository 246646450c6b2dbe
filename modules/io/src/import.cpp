#include "spinpdr/io/import.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <functional>

#include "spinpdr/core/errors.h"
#include "spinpdr/io/rawlog_writer.h"
#include "spinpdr/io/text_files.h"

namespace spinpdr::io {
namespace {

namespace fs = std::filesystem;

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

std::string no_samples_message(const ImportReport& r) {
  std::string m = "no inertial records";
  if (r.format == "ipin") m += " (ACCE, GYRO, MAGN)";
  m += " in " + std::to_string(r.lines) + (r.lines == 1 ? " line" : " lines");
  if (r.malformed.count)
    m += "; " + std::to_string(r.malformed.count) + " malformed, the first at line " +
         std::to_string(r.malformed.first_line) + ": " + r.malformed.first_reason;
  if (r.non_finite.count) m += "; " + std::to_string(r.non_finite.count) + " with NaN or Inf";
  return m;
}

// The ground-truth file a format writes, prepared under a temporary name and moved into place
// after the rawlog.
struct SideFile {
  std::string path;
  std::string tmp;
  std::function<void(const std::string&)> write;  // writes the content to the given path
};

// Writes every side file under its temporary name, commits the rawlog, then moves them into
// place: a rawlog never appears without its side files, nor they without it.
void commit_all(RawlogWriter& writer, const std::vector<SideFile>& sides) {
  const auto remove_tmps = [&] {
    std::error_code ec;
    for (const auto& side : sides) fs::remove(side.tmp, ec);
  };
  try {
    for (const auto& side : sides) side.write(side.tmp);
    writer.commit();
  } catch (...) {
    remove_tmps();
    throw;
  }
  for (const auto& side : sides) {
    std::error_code ec;
    fs::rename(side.tmp, side.path, ec);
    if (!ec) continue;
    std::error_code ignored;
    remove_tmps();
    fs::remove(writer.path(), ignored);
    throw core::IoError(side.path, "cannot be moved into place (" + ec.message() + "); removed " +
                                       writer.path() + " rather than leave it without it");
  }
}

std::string frame_note(const ImportReport& r) {
  for (const auto& n : r.notes)
    if (n.rfind("waypoints:", 0) == 0) return n;
  return {};
}

constexpr std::array<const char*, 3> kSideSuffixes = {"_waypoints.txt", "_steps.txt",
                                                      "_pressure.txt"};

void warn_stale(const std::string& output, const std::vector<SideFile>& sides, ImportReport& r) {
  for (const char* suffix : kSideSuffixes) {
    const auto p = side_file_path(output, suffix);
    std::error_code ec;
    const bool written = std::any_of(sides.begin(), sides.end(),
                                     [&](const SideFile& side) { return side.path == p; });
    if (!written && fs::exists(p, ec))
      r.warnings.push_back(p +
                           ": exists beside the output but this import did not write it "
                           "(left as it is; delete it if it belongs to an older rawlog)");
  }
}

void check_paths(const std::string& input, const std::string& output) {
  std::error_code ec;
  if (!fs::exists(input, ec)) throw core::IoError(input, "no such file");
  if (fs::is_directory(input, ec)) throw core::IoError(input, "is a directory");
  if (same_file(input, output))
    throw core::IoError(output, "is the input file: refusing to overwrite it");
  for (const char* suffix : kSideSuffixes) {
    const auto p = side_file_path(output, suffix);
    if (same_file(input, p)) throw core::IoError(p, "is the input file: refusing to overwrite it");
  }
}

struct GroundTruth {
  std::vector<core::Waypoint> waypoints;
  std::vector<core::TrueStep> steps;
  core::PressureSeries pressure;
};

// The side files of an import, those its format has; the data is copied into the writers so
// that each SideFile stands on its own.
std::vector<SideFile> side_files(ImportFormat format, const GroundTruth& truth, ImportReport& r) {
  const std::string tmp_suffix = ".tmp-" + std::to_string(::getpid());
  const std::string input = r.input;
  std::vector<SideFile> out;
  if (format == ImportFormat::kIpin && truth.waypoints.empty())
    r.warnings.push_back(input + ": no POSI records: no waypoints file written");
  if (format == ImportFormat::kIpin && !truth.waypoints.empty()) {
    const auto p = side_file_path(r.output, "_waypoints.txt");
    r.waypoints = truth.waypoints.size();
    r.side_file = p;
    const std::string comment = "IPIN POSI waypoints of " + input + "\n" + frame_note(r) +
                                "; t on the clock of the rawlog's samples";
    out.push_back({p, p + tmp_suffix, [w = truth.waypoints, comment](const std::string& path) {
                     write_waypoints(path, w, comment);
                   }});
  }
  if (format == ImportFormat::kIpin && !truth.pressure.empty()) {
    const auto p = side_file_path(r.output, "_pressure.txt");
    r.pressure_samples = truth.pressure.size();
    r.pressure_file = p;
    const std::string comment = "IPIN PRES barometer of " + input +
                                " in hPa; t at the SensorTimestamp, on the clock of the "
                                "rawlog's samples";
    out.push_back({p, p + tmp_suffix, [ps = truth.pressure, comment](const std::string& path) {
                     write_pressure(path, ps, comment);
                   }});
  }
  if (format == ImportFormat::kOxford) {
    const auto p = side_file_path(r.output, "_steps.txt");
    r.true_steps = truth.steps.size();
    r.side_file = p;
    const std::string comment = "true steps of " + input +
                                " (where steps_ground_truth increments); t in seconds since "
                                "boot, the clock of the rawlog's samples";
    out.push_back({p, p + tmp_suffix, [st = truth.steps, comment](const std::string& path) {
                     write_steps(path, st, comment);
                   }});
  }
  return out;
}

}  // namespace

const std::vector<std::string>& import_format_names() {
  static const std::vector<std::string> names = {"csv", "ipin", "xsens", "oxford"};
  return names;
}

std::optional<ImportFormat> parse_import_format(const std::string& name) {
  if (name == "csv") return ImportFormat::kCsv;
  if (name == "ipin") return ImportFormat::kIpin;
  if (name == "xsens") return ImportFormat::kXsens;
  if (name == "oxford") return ImportFormat::kOxford;
  return std::nullopt;
}

const char* to_string(ImportFormat format) {
  switch (format) {
    case ImportFormat::kCsv:
      return "csv";
    case ImportFormat::kIpin:
      return "ipin";
    case ImportFormat::kXsens:
      return "xsens";
    case ImportFormat::kOxford:
      return "oxford";
  }
  return "?";
}

ImportOptions load_import_options(const config::Ini& ini) {
  ini.check_sections(import_format_names());
  ImportOptions o;
  if (ini.has_section("csv")) o.csv = load_csv_options(ini);
  o.ipin = load_ipin_options(ini);
  o.xsens = load_xsens_options(ini);
  o.oxford = load_oxford_options(ini);
  return o;
}

std::string side_file_path(const std::string& rawlog, const std::string& suffix) {
  const fs::path p(rawlog);
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}

ImportReport run_import(ImportFormat format, const std::string& input, const std::string& output,
                        const ImportOptions& o) {
  ImportReport r;
  r.format = to_string(format);
  r.input = input;
  r.output = output;
  if (format == ImportFormat::kCsv && !o.csv)
    throw config::ConfigError(
        "the csv importer needs --config FILE with a [csv] section naming "
        "the time and sensor columns and their units");
  check_paths(input, output);
  const std::string labels[] = {o.csv ? o.csv->sensor_label : "IMU", o.ipin.sensor_label,
                                o.xsens.sensor_label, o.oxford.sensor_label};
  r.sensor_label = labels[static_cast<int>(format)];
  RawlogWriter writer(output, {true, o.gzip_level, r.sensor_label});
  SampleSink sink(r, [&](const core::ImuSample& s) { writer.write(s); });
  GroundTruth truth;
  switch (format) {
    case ImportFormat::kCsv:
      import_csv(input, *o.csv, sink, r);
      break;
    case ImportFormat::kIpin: {
      auto side = import_ipin(input, o.ipin, sink, r);
      truth.waypoints = std::move(side.waypoints);
      truth.pressure = std::move(side.pressure);
      break;
    }
    case ImportFormat::kXsens:
      import_xsens(input, o.xsens, sink, r);
      break;
    case ImportFormat::kOxford:
      truth.steps = import_oxford(input, o.oxford, sink, r);
      break;
  }
  if (r.samples == 0) throw core::IoError(input, no_samples_message(r));
  const auto sides = side_files(format, truth, r);
  try {
    commit_all(writer, sides);
  } catch (...) {
    r.side_file.clear();
    r.pressure_file.clear();
    throw;
  }
  warn_stale(output, sides, r);
  return r;
}

}  // namespace spinpdr::io
