#pragma once
#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "spinpdr/config/ini.h"
#include "spinpdr/core/pressure.h"
#include "spinpdr/core/track.h"
#include "spinpdr/io/import_common.h"

namespace spinpdr::io {

/// The [ipin] section: GetSensorData logfiles of the IPIN competition.
struct IpinImportOptions {
  /// Whose timestamps the output uses: auto (the inertial stream with the most samples, GYRO
  /// on a tie), ACCE, GYRO or MAGN. The other streams are interpolated onto it.
  std::string timeline = "auto";
  /// A stream is not interpolated across a gap longer than this: such output samples lack its
  /// field. 0.1 s bridges the A5 phone's 40 ms acc/mag dropouts.
  double max_gap_s = 0.1;
  std::string sensor_label = "PHONE";
};

/// Loads [ipin]; an absent section gives the defaults.
IpinImportOptions load_ipin_options(const config::Ini& ini);

/// One ACCE/GYRO/MAGN record.
struct IpinRecord {
  double app_t_s = 0.0;     ///< AppTimestamp: when the app read it, common to all streams
  double sensor_t_s = 0.0;  ///< SensorTimestamp: when the sensor sampled it, its own clock
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
};
using IpinStream = std::vector<IpinRecord>;  ///< strictly increasing sensor_t_s

/// The constant that maps a stream's sensor clock to the app clock: min(app - sensor). The app
/// reads a sample some time after it was taken, never before, so the smallest difference is
/// the least delayed delivery; the mean would carry the average delivery delay (about 5 ms on
/// the shared logs, with outliers of 60 ms).
double sensor_to_app_offset_s(const IpinStream& stream);

/// Linear interpolation of a stream at sensor time `t_s`. false before its first or after its
/// last sample, or when the two samples around t_s are more than max_gap_s apart. `cursor` is
/// a search hint for increasing t_s (start at 0).
bool interpolate_stream(const IpinStream& stream, double t_s, double max_gap_s, std::size_t& cursor,
                        Eigen::Vector3d& out);

/// UNIX time of a Java Date.toString() text as GetSensorData writes it in "% Date of creation:",
/// e.g. "Wed Jun 14 10:00:58 GMT+02:00 2023". Only GMT/UTC zones with an optional +hh:mm
/// offset are understood (a zone name such as CEST is ambiguous): nullopt otherwise.
std::optional<double> parse_java_date(const std::string& text);

/// What a logfile holds besides the IMU samples.
struct IpinSideData {
  std::vector<core::Waypoint> waypoints;  ///< from POSI
  core::PressureSeries pressure;          ///< from PRES; empty for a phone without a barometer
};

/// Reads a logfile: ACCE, GYRO and MAGN (m/s^2, rad/s, uT) merged onto the timeline stream's
/// sensor timestamps, shifted to the app clock and to UNIX time by the header's creation date
/// (AppTimestamp 0 = that moment; without one, t is seconds since the log started and a warning
/// says so). Output samples cover only the time all present streams span. POSI records become
/// waypoints in metres east/north of the first POSI (GeographicLib::LocalCartesian at height
/// 0) at their AppTimestamp on the same clock. PRES records become pressure samples [hPa] at
/// their SensorTimestamp shifted to that clock as the inertial streams are (their own even
/// spacing, not the app's delivery jitter); a pressure outside 250-1200 hPa is a malformed
/// line. Other records are counted in report.skipped_records. A stream (PRES too) with a
/// non-increasing SensorTimestamp loses that sample.
IpinSideData import_ipin(const std::string& path, const IpinImportOptions& options,
                         SampleSink& sink, ImportReport& report);

}  // namespace spinpdr::io
