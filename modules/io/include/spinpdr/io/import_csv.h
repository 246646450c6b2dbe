#pragma once
#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

#include "spinpdr/config/ini.h"
#include "spinpdr/io/import_common.h"

namespace spinpdr::io {

/// Columns named by one INI key, with the key's origin for messages.
struct ColumnRefs {
  std::vector<std::string> refs;  ///< header names, or 0-based indices when header = false
  std::string origin;             ///< "import.ini:7: [csv] acc_columns" (or just the key)
  bool empty() const { return refs.empty(); }
};

/// How a sensor's three output axes come from its three columns:
/// out[i] = sign[i] * column[index[i]]. Written in INI as e.g. `-y, x, z`.
struct AxisMap {
  std::array<int, 3> index{0, 1, 2};
  std::array<double, 3> sign{1.0, 1.0, 1.0};

  Eigen::Vector3d apply(const Eigen::Vector3d& v) const;
  bool is_identity() const;
};
/// Parses three items, each x, y or z with an optional sign, every axis once. Throws
/// std::invalid_argument with the reason.
AxisMap parse_axis_map(const std::vector<std::string>& items);

/// One sensor's columns (none: the sensor is absent), the factor to SI / microtesla, axes.
struct CsvSensor {
  ColumnRefs columns;
  std::string unit;    ///< as written in the INI
  double scale = 1.0;  ///< multiplies the column values into m/s^2, rad/s or uT
  AxisMap axes;
};

/// The [csv] section: any delimited IMU log.
struct CsvImportOptions {
  char delimiter = ',';
  bool merge_blanks = false;         ///< `delimiter = whitespace`: runs of spaces and tabs
  bool header = true;                ///< the first line read (after skip_lines) names the columns
  int skip_lines = 0;                ///< lines before the header (or the data) to ignore
  std::string comment_prefix = "#";  ///< lines starting with it are ignored; empty: none
  ColumnRefs time_column;
  std::string time_unit = "s";
  int time_decimals = 0;  ///< 0 s, 3 ms, 6 us, 9 ns
  CsvSensor acc{{}, "m/s^2", 1.0, {}};
  CsvSensor gyr{{}, "rad/s", 1.0, {}};
  CsvSensor mag{{}, "uT", 1.0, {}};
  std::string sensor_label = "IMU";
};

/// Loads [csv]. Required: time_column and at least one of acc/gyr/mag_columns (three each).
/// Errors are config::ConfigError with "file:line".
CsvImportOptions load_csv_options(const config::Ini& ini);

/// Reads a delimited log into `sink`. Column names not in the header and indices beyond the
/// first row are config::ConfigError naming the INI line; a missing file is IoError. A row
/// whose three cells of a sensor are all empty gives a sample without that sensor.
void import_csv(const std::string& path, const CsvImportOptions& options, SampleSink& sink,
                ImportReport& report);

}  // namespace spinpdr::io
