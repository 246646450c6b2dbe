#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "spinpdr/config/ini.h"
#include "spinpdr/io/import_common.h"

namespace spinpdr::io {

/// The [xsens] section: Xsens MT Manager CSV exports (MTi).
struct XsensImportOptions {
  /// Microtesla per Xsens normalised magnetometer unit (1.0 = the field magnitude at the
  /// sensor's calibration). 50 uT is a nominal mid-latitude field; the committed demo rawlog
  /// uses it.
  double mag_scale_uT = 50.0;
  std::string sensor_label = "XSENS";
};

/// Loads [xsens]; an absent section gives the defaults.
XsensImportOptions load_xsens_options(const config::Ini& ini);

/// Unwraps a 32-bit tick counter such as SampleTimeFine: a step back by more than half the
/// range is a wrap, a smaller one a genuine step back (left for the caller to reject).
class TickUnwrapper {
 public:
  std::int64_t next(std::uint32_t tick);

 private:
  std::optional<std::uint32_t> prev_;
  std::int64_t offset_ = 0;
};

/// Reads an MTi CSV export: a header naming the columns (PacketCounter, SampleTimeFine,
/// Acc_X.., Gyr_X.., Mag_X.., others ignored), comma, semicolon or tab separated, '//'
/// comment lines before it. SampleTimeFine counts 100 us ticks and wraps at 2^32; the export
/// has no absolute time, so t starts at 0 at the first sample. Acc [m/s^2], Gyr [rad/s] are
/// kept; Mag is multiplied by mag_scale_uT. A missing Acc/Gyr/Mag group gives samples without
/// it; SampleTimeFine is required.
void import_xsens(const std::string& path, const XsensImportOptions& options, SampleSink& sink,
                  ImportReport& report);

}  // namespace spinpdr::io
