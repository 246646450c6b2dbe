#pragma once
#include <optional>
#include <string>
#include <vector>

#include "spinpdr/config/ini.h"
#include "spinpdr/io/import_common.h"
#include "spinpdr/io/import_csv.h"
#include "spinpdr/io/import_ipin.h"
#include "spinpdr/io/import_oxford.h"
#include "spinpdr/io/import_xsens.h"

namespace spinpdr::io {

enum class ImportFormat { kCsv, kIpin, kXsens, kOxford };

/// "csv", "ipin", "xsens", "oxford".
const std::vector<std::string>& import_format_names();
std::optional<ImportFormat> parse_import_format(const std::string& name);
const char* to_string(ImportFormat format);

/// The options of every importer, each from its own INI section.
struct ImportOptions {
  std::optional<CsvImportOptions> csv;  ///< only from a [csv] section: it has no defaults
  IpinImportOptions ipin;
  XsensImportOptions xsens;
  OxfordImportOptions oxford;
  int gzip_level = 6;  ///< of the rawlog written (1 fast .. 9 small)
};

/// Loads every section present ([csv], [ipin], [xsens], [oxford]), each strictly, so that one
/// INI file can describe several sources; any other section is an error.
ImportOptions load_import_options(const config::Ini& ini);

/// The file beside a rawlog that holds its ground truth: `dir/walk.rawlog` with suffix
/// "_waypoints.txt" gives `dir/walk_waypoints.txt`.
std::string side_file_path(const std::string& rawlog, const std::string& suffix);

/// Converts `input` to the rawlog `output`, plus `<name>_waypoints.txt` (ipin, when the file
/// has POSI records) or `<name>_steps.txt` (oxford) beside it. Nothing is written under the
/// final names unless the import succeeds: both files are complete under temporary names
/// before the rawlog is renamed into place, then the side file; if that last rename fails the
/// new rawlog is removed again, so a rawlog never stands without its ground truth.
///
/// Errors (IoError, config::ConfigError): missing or unreadable input, output equal to the
/// input, no inertial samples, a csv import without a [csv] section, bad column names.
ImportReport run_import(ImportFormat format, const std::string& input, const std::string& output,
                        const ImportOptions& options);

}  // namespace spinpdr::io
