#pragma once
#include <cstdint>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "spinpdr/core/imu_sample.h"

namespace spinpdr::io {

/// Lines of one kind of problem in an input file: how many, and the first one.
struct LineIssue {
  std::uint64_t count = 0;
  int first_line = 0;        ///< 1-based line number of the first occurrence, 0 if none
  std::string first_reason;  ///< what was wrong with that line

  void add(int line, const std::string& reason);
};

/// What an import did, for the user and for tests.
struct ImportReport {
  std::string format;     ///< csv, ipin, xsens, oxford
  std::string input;      ///< the recording read
  std::string output;     ///< the rawlog written
  std::string side_file;  ///< waypoints or true-step file written beside it, empty if none
  std::string sensor_label;
  std::uint64_t lines = 0;                  ///< lines read from the input
  std::uint64_t samples = 0;                ///< IMU observations written
  std::uint64_t acc = 0, gyr = 0, mag = 0;  ///< observations carrying each field
  std::optional<double> t_first_s, t_last_s;
  double max_step_s = 0.0;   ///< longest time step between written samples
  LineIssue malformed;       ///< lines that do not parse (skipped)
  LineIssue non_finite;      ///< lines with a NaN or Inf value (skipped)
  LineIssue non_increasing;  ///< samples whose time is not after the previous one (dropped)
  std::map<std::string, std::uint64_t> skipped_records;  ///< other record types, by type
  std::uint64_t waypoints = 0;                           ///< written to side_file (ipin)
  std::uint64_t true_steps = 0;                          ///< written to side_file (oxford)
  std::string pressure_file;  ///< the barometer's `_pressure.txt` beside it (ipin), or empty
  std::uint64_t pressure_samples = 0;  ///< written to pressure_file
  std::vector<std::string> notes;      ///< facts of the conversion (rates, offsets, choices)
  std::vector<std::string> warnings;   ///< things the user should look at

  std::optional<double> mean_rate_hz() const;
};

/// One-line warnings for the issues in a report ("file:line: N malformed lines skipped ...").
std::vector<std::string> issue_warnings(const ImportReport& report);
/// The summary printed after an import: what was written, rates, skipped records, notes.
std::string format_import_report(const ImportReport& report);

/// Where importers deliver samples, in time order. A sample whose time is not after the
/// previous accepted one is dropped and counted in report.non_increasing: downstream readers
/// and estimators assume time increases, and in the recordings seen so far such samples are
/// repeated lines (Oxford) or clock jitter, never data worth keeping.
class SampleSink {
 public:
  using Write = std::function<void(const core::ImuSample&)>;
  SampleSink(ImportReport& report, Write write);

  /// Writes the sample and updates the counts; false when it was dropped.
  bool push(const core::ImuSample& sample, int line);
  const std::optional<double>& last_time_s() const { return report_.t_last_s; }

 private:
  ImportReport& report_;
  Write write_;
};

/// How a text cell parsed.
enum class CellStatus { kOk, kMalformed, kNonFinite };

/// Parses the whole cell (surrounding blanks and one pair of double quotes ignored) as a
/// number, locale-independently; "nan" and "inf" give kNonFinite.
CellStatus parse_number(std::string_view cell, double& value);
/// Parses a whole cell as a signed decimal integer.
CellStatus parse_integer(std::string_view cell, long long& value);
/// A time cell in units of 10^-decimals seconds (0: s, 3: ms, 6: us, 9: ns) as seconds.
/// Integer cells are split into whole and fractional seconds before conversion, so that UNIX
/// nanoseconds (beyond 2^53) keep the best double precision.
CellStatus parse_time_s(std::string_view cell, int decimals, double& t_s);

/// Splits a line at `delimiter`; with `merge_blanks` (for white-space separated files) runs of
/// spaces and tabs are one separator and leading or trailing blanks are ignored.
void split_fields(std::string_view line, char delimiter, bool merge_blanks,
                  std::vector<std::string_view>& out);
/// The cell without surrounding blanks, carriage return and one pair of double quotes.
std::string_view trim_cell(std::string_view cell);

/// Reads a text file line by line with line numbers, carriage returns and a UTF-8 byte-order
/// mark at the start of the file stripped. unterminated() is true for a final line that has no
/// end-of-line (a truncated file ends like that).
class LineReader {
 public:
  /// Throws IoError for a missing, unreadable or directory path.
  explicit LineReader(const std::string& path);

  bool next(std::string& line);
  int line_number() const { return line_; }
  bool unterminated() const { return unterminated_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ifstream in_;
  int line_ = 0;
  bool unterminated_ = false;
};

/// The malformed-line reason with a hint when the line is the file's unterminated last one.
std::string line_problem(const LineReader& reader, const std::string& reason);

}  // namespace spinpdr::io
