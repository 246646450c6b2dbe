#include "spinpdr/io/import_common.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "spinpdr/config/shown_text.h"
#include "spinpdr/core/errors.h"

namespace spinpdr::io {
namespace {

std::string plural(std::uint64_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string issue_line(const std::string& input, const LineIssue& issue, const std::string& what) {
  return input + ":" + std::to_string(issue.first_line) + ": " + what +
         " (first: " + issue.first_reason + ")";
}

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

}  // namespace

void LineIssue::add(int line, const std::string& reason) {
  if (count++ == 0) {
    first_line = line;
    first_reason = reason;
  }
}

std::optional<double> ImportReport::mean_rate_hz() const {
  if (samples < 2 || !t_first_s || !t_last_s || *t_last_s <= *t_first_s) return std::nullopt;
  return static_cast<double>(samples - 1) / (*t_last_s - *t_first_s);
}

std::vector<std::string> issue_warnings(const ImportReport& r) {
  std::vector<std::string> out;
  if (r.malformed.count)
    out.push_back(
        issue_line(r.input, r.malformed,
                   plural(r.malformed.count, "malformed line", "malformed lines") + " skipped"));
  if (r.non_finite.count)
    out.push_back(
        issue_line(r.input, r.non_finite,
                   plural(r.non_finite.count, "line", "lines") + " with NaN or Inf skipped"));
  if (r.non_increasing.count)
    out.push_back(issue_line(r.input, r.non_increasing,
                             plural(r.non_increasing.count, "sample", "samples") +
                                 " dropped because time does not increase"));
  out.insert(out.end(), r.warnings.begin(), r.warnings.end());
  return out;
}

std::string format_import_report(const ImportReport& r) {
  std::ostringstream o;
  o << std::fixed;
  o << r.format << " " << r.input << " -> " << r.output << "\n";
  o << "  " << plural(r.samples, "IMU sample", "IMU samples") << " labelled '" << r.sensor_label
    << "' (acc " << r.acc << ", gyr " << r.gyr << ", mag " << r.mag << ")";
  if (r.t_first_s && r.t_last_s)
    o << ", " << std::setprecision(3) << (*r.t_last_s - *r.t_first_s) << " s";
  if (const auto rate = r.mean_rate_hz()) o << " at " << std::setprecision(2) << *rate << " Hz";
  o << ", longest step " << std::setprecision(4) << r.max_step_s << " s\n";
  o << "  t from " << std::setprecision(4) << r.t_first_s.value_or(0.0) << " to "
    << r.t_last_s.value_or(0.0) << " s; " << r.lines << " lines read\n";
  if (!r.side_file.empty()) {
    if (r.format == "ipin") o << "  " << plural(r.waypoints, "waypoint", "waypoints");
    if (r.format == "oxford") o << "  " << plural(r.true_steps, "true step", "true steps");
    o << " -> " << r.side_file << "\n";
  }
  if (!r.pressure_file.empty())
    o << "  " << plural(r.pressure_samples, "pressure sample", "pressure samples") << " -> "
      << r.pressure_file << "\n";
  if (!r.skipped_records.empty()) {
    o << "  skipped records:";
    for (const auto& [type, n] : r.skipped_records) o << " " << type << " " << n;
    o << "\n";
  }
  o << "  malformed " << r.malformed.count << ", NaN/Inf " << r.non_finite.count
    << ", non-increasing time " << r.non_increasing.count << "\n";
  for (const auto& note : r.notes) o << "  " << note << "\n";
  return o.str();
}

SampleSink::SampleSink(ImportReport& report, Write write)
    : report_(report), write_(std::move(write)) {}

bool SampleSink::push(const core::ImuSample& s, int line) {
  if (report_.t_last_s && !(s.t_s > *report_.t_last_s)) {
    std::ostringstream why;
    why << std::setprecision(15) << "t = " << s.t_s << " s after " << *report_.t_last_s << " s";
    report_.non_increasing.add(line, why.str());
    return false;
  }
  write_(s);
  if (report_.t_last_s)
    report_.max_step_s = std::max(report_.max_step_s, s.t_s - *report_.t_last_s);
  if (!report_.t_first_s) report_.t_first_s = s.t_s;
  report_.t_last_s = s.t_s;
  ++report_.samples;
  report_.acc += s.has_acc ? 1 : 0;
  report_.gyr += s.has_gyr ? 1 : 0;
  report_.mag += s.has_mag ? 1 : 0;
  return true;
}

std::string_view trim_cell(std::string_view cell) {
  while (!cell.empty() && is_blank(cell.front())) cell.remove_prefix(1);
  while (!cell.empty() && is_blank(cell.back())) cell.remove_suffix(1);
  if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"')
    cell = cell.substr(1, cell.size() - 2);
  return cell;
}

CellStatus parse_number(std::string_view cell, double& value) {
  cell = trim_cell(cell);
  if (!cell.empty() && cell.front() == '+') cell.remove_prefix(1);
  if (cell.empty()) return CellStatus::kMalformed;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (ec != std::errc() || end != cell.data() + cell.size()) return CellStatus::kMalformed;
  return std::isfinite(value) ? CellStatus::kOk : CellStatus::kNonFinite;
}

CellStatus parse_integer(std::string_view cell, long long& value) {
  cell = trim_cell(cell);
  if (!cell.empty() && cell.front() == '+') cell.remove_prefix(1);
  if (cell.empty()) return CellStatus::kMalformed;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (ec != std::errc() || end != cell.data() + cell.size()) return CellStatus::kMalformed;
  return CellStatus::kOk;
}

CellStatus parse_time_s(std::string_view cell, int decimals, double& t_s) {
  static constexpr long long kPow10[] = {1,      10,      100,      1000,      10000,
                                         100000, 1000000, 10000000, 100000000, 1000000000};
  const long long per_s = kPow10[std::clamp(decimals, 0, 9)];
  long long ticks = 0;
  if (parse_integer(cell, ticks) == CellStatus::kOk) {
    const long long whole = ticks / per_s;
    const long long frac = ticks % per_s;
    t_s = static_cast<double>(whole) + static_cast<double>(frac) / static_cast<double>(per_s);
    return CellStatus::kOk;
  }
  double v = 0.0;
  const auto status = parse_number(cell, v);
  if (status == CellStatus::kOk) t_s = v / static_cast<double>(per_s);
  return status;
}

void split_fields(std::string_view line, char delimiter, bool merge_blanks,
                  std::vector<std::string_view>& out) {
  out.clear();
  if (merge_blanks) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && is_blank(line[i])) ++i;
      if (i == line.size()) break;
      const std::size_t start = i;
      while (i < line.size() && !is_blank(line[i])) ++i;
      out.push_back(line.substr(start, i - start));
    }
    return;
  }
  std::size_t start = 0;
  while (true) {
    const auto pos = line.find(delimiter, start);
    if (pos == std::string_view::npos) {
      out.push_back(line.substr(start));
      return;
    }
    out.push_back(line.substr(start, pos - start));
    start = pos + 1;
  }
}

LineReader::LineReader(const std::string& path) : path_(path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw core::IoError(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) throw core::IoError(path, "is a directory");
  in_.open(path, std::ios::binary);
  if (!in_) throw core::IoError(path, std::string("cannot be opened: ") + std::strerror(errno));
}

bool LineReader::next(std::string& line) {
  if (!std::getline(in_, line)) {
    if (in_.bad()) throw core::IoError(path_, "read error after line " + std::to_string(line_));
    return false;
  }
  ++line_;
  unterminated_ = in_.eof();
  if (!line.empty() && line.back() == '\r') line.pop_back();
  // Windows editors start UTF-8 files with a byte-order mark; on a later line it is data (and
  // shown as \ufeff in the message about it).
  if (line_ == 1 && line.rfind(config::kUtf8Bom, 0) == 0) line.erase(0, config::kUtf8Bom.size());
  return true;
}

std::string line_problem(const LineReader& reader, const std::string& reason) {
  return reader.unterminated() ? reason + "; the file ends inside this line (truncated?)" : reason;
}

}  // namespace spinpdr::io
