#pragma once
#include <fstream>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "spinpdr/core/pressure.h"
#include "spinpdr/core/track.h"

namespace spinpdr::io {

/// Writes `content` to a temporary file beside `path` and renames it into place, so that
/// `path` is either the old file or the complete new one. Throws IoError.
void write_file_atomically(const std::string& path, const std::string& content);

/// Writes one line of numbers separated by spaces, each as `<< std::setprecision(precision)`
/// writes it ("%.<precision>g"), through std::to_chars: the ostream path goes through the
/// locale and vsnprintf, and with a line per IMU sample it was over half of a run (callgrind).
void write_numbers(std::ostream& out, std::initializer_list<double> values, int precision);

/// A text file written through a temporary name beside `path` and renamed into place by
/// commit(); destroyed without commit(), it leaves nothing behind. For outputs too large to
/// build in memory first.
class AtomicTextFile {
 public:
  explicit AtomicTextFile(const std::string& path);
  ~AtomicTextFile();
  AtomicTextFile(const AtomicTextFile&) = delete;
  AtomicTextFile& operator=(const AtomicTextFile&) = delete;
  std::ostream& stream() { return out_; }
  void commit();  ///< throws IoError

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Track text file: one pose a line, `t x y phi` (the format of MRPT's
/// CPose2DInterpolator::saveToTextFile), '#' comment lines first. Written atomically.
void write_track(const std::string& path, const core::Track& track,
                 const std::string& comment = "");
/// The same poses as TUM (`t x y z qx qy qz qw`, z = 0) for evo and other trajectory tools.
void write_track_tum(const std::string& path, const core::Track& track);

/// A track file written pose by pose, as write_track (`txt`) or write_track_tum (`tum`) write
/// it, for tracks that are not kept in memory: it appears complete at commit() or not at all.
class TrackWriter {
 public:
  enum class Format { txt, tum };
  TrackWriter(const std::string& path, Format format, const std::string& comment = "");
  void add(const core::TimedPose& p);
  void commit() { file_.commit(); }  ///< throws IoError

 private:
  AtomicTextFile file_;
  Format format_;
};
/// Reads a `t x y phi` file; '#' comments and blank lines allowed, anything else malformed is
/// an IoError naming "file:line". Times must increase.
core::Track read_track(const std::string& path);

/// read_track pose by pose, for tracks too long to load whole (a 100 Hz ground truth of a
/// long walk), with the same checks.
class TrackReader {
 public:
  explicit TrackReader(const std::string& path);  ///< throws IoError
  /// The next pose; false at the end of the file. Throws IoError "file:line: ...".
  bool next(core::TimedPose& pose);

 private:
  std::string path_;
  std::ifstream in_;
  std::string line_;
  std::vector<double> row_;
  int line_no_ = 0;
  std::optional<double> last_t_s_;
};

/// Steps file: one step a line, `t_s [length_m]`, '#' comments.
void write_steps(const std::string& path, const std::vector<core::TrueStep>& steps,
                 const std::string& comment = "");
std::vector<core::TrueStep> read_steps(const std::string& path);

/// Waypoints file: one a line, `t x y floor`, '#' comments.
void write_waypoints(const std::string& path, const std::vector<core::Waypoint>& waypoints,
                     const std::string& comment = "");
/// Times must not decrease (IoError at the first line that goes back).
std::vector<core::Waypoint> read_waypoints(const std::string& path);

/// Pressure file: one barometer sample a line, `t_s pressure_hpa`, '#' comments.
void write_pressure(const std::string& path, const core::PressureSeries& samples,
                    const std::string& comment = "");
/// Times must increase and pressures be positive (IoError "file:line: ..." otherwise).
core::PressureSeries read_pressure(const std::string& path);

}  // namespace spinpdr::io
