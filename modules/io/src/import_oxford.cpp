#include "spinpdr/io/import_oxford.h"

#include <algorithm>

#include "spinpdr/config/section.h"
#include "spinpdr/core/errors.h"

namespace spinpdr::io {
namespace {

constexpr std::size_t kFields = 7;
constexpr int kGroundTruthColumn = 5;
// A walker makes at most a few steps a second: a count that rises by more than this many
// steps, plus 5 a second of the time since the last row, is a damaged line, not a walk
// (fuzz_import_oxford: a count of a billion made a billion true steps, out of memory).
constexpr long long kMaxStepJump = 10;
constexpr double kMaxSteps_per_s = 5.0;
constexpr long long kMaxStepJumpCap = 100000;  // whatever the time says

// Parses a row; false (with the problem recorded) for a bad one.
bool parse_row(const std::vector<std::string_view>& f, core::ImuSample& s, long long& truth,
               const LineReader& in, ImportReport& report) {
  if (f.size() != kFields) {
    report.malformed.add(in.line_number(),
                         line_problem(in, "expected 7 fields, found " + std::to_string(f.size())));
    return false;
  }
  auto status = parse_time_s(f[0], 9, s.t_s);
  for (int i = 0; i < 3 && status == CellStatus::kOk; ++i)
    status = parse_number(f[1 + i], s.acc_mps2[i]);
  if (status == CellStatus::kNonFinite) {
    report.non_finite.add(in.line_number(), "NaN or Inf in the time or acceleration");
    return false;
  }
  long long other = 0;
  if (status != CellStatus::kOk || parse_integer(f[4], other) != CellStatus::kOk ||
      parse_integer(f[kGroundTruthColumn], truth) != CellStatus::kOk ||
      parse_integer(f[6], other) != CellStatus::kOk) {
    report.malformed.add(in.line_number(),
                         line_problem(in, "not a number (time, ax, ay, az) or a step count"));
    return false;
  }
  s.has_acc = true;
  return true;
}

}  // namespace

OxfordImportOptions load_oxford_options(const config::Ini& ini) {
  OxfordImportOptions o;
  config::Section s(ini, "oxford");
  s.get("sensor_label", o.sensor_label);
  if (o.sensor_label.empty())
    throw config::ConfigError(ini.section_origin("oxford") + ": [oxford] sensor_label is empty");
  s.finish();
  return o;
}

std::vector<core::TrueStep> import_oxford(const std::string& path, const OxfordImportOptions&,
                                          SampleSink& sink, ImportReport& report) {
  LineReader in(path);
  std::string line;
  std::vector<std::string_view> f;
  std::vector<core::TrueStep> steps;
  std::optional<long long> counted;  // ground-truth count at the previous accepted sample
  double last_t_s = 0.0;             // that sample's time
  LineIssue backwards;
  core::ImuSample s;
  while (in.next(line)) {
    if (trim_cell(line).empty()) continue;
    split_fields(line, ',', false, f);
    long long truth = 0;
    if (!parse_row(f, s, truth, in, report)) continue;
    if (counted && truth > *counted) {
      // In doubles: a damaged time or count must not overflow an integer.
      const double dt_s = std::max(0.0, s.t_s - last_t_s);
      const double allowed = std::min(static_cast<double>(kMaxStepJumpCap),
                                      static_cast<double>(kMaxStepJump) + kMaxSteps_per_s * dt_s);
      if (static_cast<double>(truth) - static_cast<double>(*counted) > allowed) {
        report.malformed.add(
            in.line_number(),
            line_problem(in, "the step count jumps from " + std::to_string(*counted) + " to " +
                                 std::to_string(truth)));
        continue;
      }
    }
    if (!sink.push(s, in.line_number())) continue;
    last_t_s = s.t_s;
    if (counted && truth < *counted)
      backwards.add(in.line_number(), "ground-truth count " + std::to_string(truth) + " after " +
                                          std::to_string(*counted));
    for (long long n = counted.value_or(truth); n < truth; ++n) steps.push_back({s.t_s, {}});
    counted = truth;
  }
  report.lines = static_cast<std::uint64_t>(in.line_number());
  report.notes.push_back(
      "time: seconds since the phone booted (timestamp_ns_since_boot); "
      "accelerometer only");
  if (backwards.count)
    report.warnings.push_back(
        path + ":" + std::to_string(backwards.first_line) +
        ": the ground-truth step count went down " + std::to_string(backwards.count) +
        (backwards.count == 1 ? " time" : " times") + " (first: " + backwards.first_reason +
        "); counting resumed from there");
  return steps;
}

}  // namespace spinpdr::io
