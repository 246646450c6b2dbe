#pragma once
#include <string>
#include <vector>

#include "spinpdr/config/ini.h"
#include "spinpdr/core/track.h"
#include "spinpdr/io/import_common.h"

namespace spinpdr::io {

/// The [oxford] section: the Oxford step-counter data set's CSV files.
struct OxfordImportOptions {
  std::string sensor_label = "PHONE";
};

/// Loads [oxford]; an absent section gives the defaults.
OxfordImportOptions load_oxford_options(const config::Ini& ini);

/// Reads `timestamp_ns_since_boot, ax, ay, az, steps_by_app_algorithm, steps_ground_truth,
/// steps_hardware_counter` (no header; acc in m/s^2) into accelerometer-only samples with t in
/// seconds since the phone booted (the file's own clock), and returns the true steps: one at
/// the time of every sample whose ground-truth count is above the previous sample's (n steps
/// for an increase by n). Steps counted before the first sample are not included.
std::vector<core::TrueStep> import_oxford(const std::string& path,
                                          const OxfordImportOptions& options, SampleSink& sink,
                                          ImportReport& report);

}  // namespace spinpdr::io
