#include "spinpdr/io/text_files.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <sstream>

#include "spinpdr/config/shown_text.h"
#include "spinpdr/core/atomic_file.h"
#include "spinpdr/core/errors.h"

namespace spinpdr::io {
namespace {

std::string comment_block(const std::string& comment) {
  std::string out;
  std::istringstream in(comment);
  std::string line;
  while (std::getline(in, line)) out += "# " + line + "\n";
  return out;
}

std::string place(const std::string& path, int line_no) {
  return path + ":" + std::to_string(line_no);
}

// Opens a text file to read; throws IoError naming it.
void open_text(std::ifstream& in, const std::string& path) {
  if (!std::filesystem::exists(path)) throw core::IoError(path, "no such file");
  in.open(path);
  if (!in) throw core::IoError(path, std::string("cannot be opened: ") + std::strerror(errno));
}

// Reads the numbers of the next data line of `in` into `v` ('#' comment lines and blank lines
// are skipped); false at the end. Throws "file:line: ..." for a word that is not a finite
// number.
bool next_row(std::istream& in, const std::string& path, int& line_no, std::string& line,
              std::vector<double>& v) {
  while (std::getline(in, line)) {
    ++line_no;
    // A byte-order mark (Windows editors) only at the start of the file; elsewhere it is a
    // word that is not a number, and the message shows it.
    if (line_no == 1 && line.rfind(config::kUtf8Bom, 0) == 0)
      line.erase(0, config::kUtf8Bom.size());
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    v.clear();
    const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
    for (const char* p = line.c_str();;) {
      while (space(*p)) ++p;
      if (*p == '\0') break;
      const char* word = p;
      while (*p != '\0' && !space(*p)) ++p;
      // from_chars (fast_float in GCC 12), not strtod: it was a tenth of a run with a 100 Hz
      // truth. It takes no leading '+', which strtod did: skipped here.
      double x = 0.0;
      const auto r = std::from_chars(word + (*word == '+' ? 1 : 0), p, x);
      if (r.ptr != p || r.ec != std::errc() || !std::isfinite(x))
        throw core::IoError(place(path, line_no),
                            "'" + config::shown_text(std::string_view(word, p - word)) +
                                "' is not a finite number");
      v.push_back(x);
    }
    return true;
  }
  return false;
}

void check_count(const std::vector<double>& v, std::size_t expected, bool optional_last,
                 const std::string& where) {
  if (v.size() != expected && !(optional_last && v.size() + 1 == expected))
    throw core::IoError(where, "expected " + std::to_string(expected) + " numbers, found " +
                                   std::to_string(v.size()));
}

// Calls `row` with the numbers of every data line; throws "file:line: ..." for a line that is
// not `expected` (or, when optional_last, one fewer) finite numbers.
void read_rows(const std::string& path, std::size_t expected, bool optional_last,
               const std::function<void(const std::vector<double>&, const std::string&)>& row) {
  std::ifstream in;
  open_text(in, path);
  std::string line;
  std::vector<double> v;
  for (int n = 0; next_row(in, path, n, line, v);) {
    const std::string where = place(path, n);
    check_count(v, expected, optional_last, where);
    row(v, where);
  }
}

}  // namespace

void write_numbers(std::ostream& out, std::initializer_list<double> values, int precision) {
  char line[512];
  char* p = line;
  char* const end = line + sizeof line;
  for (const double v : values) {
    if (p != line) *p++ = ' ';
    p = std::to_chars(p, end - 1, v, std::chars_format::general, precision).ptr;
  }
  *p++ = '\n';
  out.write(line, p - line);
}

AtomicTextFile::AtomicTextFile(const std::string& path)
    : path_(path), tmp_(core::temp_path_for(path)) {
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw core::IoError(path_, std::string("cannot be written: ") + std::strerror(errno));
}

AtomicTextFile::~AtomicTextFile() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void AtomicTextFile::commit() {
  out_.close();
  if (!out_) {
    std::error_code ignored;
    std::filesystem::remove(tmp_, ignored);
    throw core::IoError(path_, "write failed");
  }
  core::move_into_place(tmp_, path_);
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  core::write_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw core::IoError(path, std::string("cannot be written: ") + std::strerror(errno));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) throw core::IoError(path, "write failed");
  });
}

TrackWriter::TrackWriter(const std::string& path, Format format, const std::string& comment)
    : file_(path), format_(format) {
  auto& o = file_.stream();
  if (format_ == Format::txt)
    o << comment_block(comment) << "# t x y phi\n";
  else
    o << "# t x y z qx qy qz qw\n";
}

void TrackWriter::add(const core::TimedPose& p) {
  auto& o = file_.stream();
  if (format_ == Format::txt) {
    write_numbers(o, {p.t_s, p.pose.x(), p.pose.y(), p.pose.phi()}, 17);
    return;
  }
  const double h = 0.5 * p.pose.phi();
  write_numbers(o, {p.t_s, p.pose.x(), p.pose.y(), 0.0, 0.0, 0.0, std::sin(h), std::cos(h)}, 17);
}

void write_track(const std::string& path, const core::Track& track, const std::string& comment) {
  TrackWriter w(path, TrackWriter::Format::txt, comment);
  for (const auto& p : track) w.add(p);
  w.commit();
}

void write_track_tum(const std::string& path, const core::Track& track) {
  TrackWriter w(path, TrackWriter::Format::tum);
  for (const auto& p : track) w.add(p);
  w.commit();
}

TrackReader::TrackReader(const std::string& path) : path_(path) {
  open_text(in_, path_);
}

bool TrackReader::next(core::TimedPose& pose) {
  if (!next_row(in_, path_, line_no_, line_, row_)) return false;
  // The place only for an error: building it for every row was a fifth of reading a 100 Hz
  // ground truth.
  if (row_.size() != 4) check_count(row_, 4, false, place(path_, line_no_));
  if (last_t_s_ && row_[0] <= *last_t_s_)
    throw core::IoError(place(path_, line_no_), "time does not increase");
  last_t_s_ = row_[0];
  pose = {row_[0], mrpt::poses::CPose2D(row_[1], row_[2], row_[3])};
  return true;
}

core::Track read_track(const std::string& path) {
  core::Track track;
  TrackReader reader(path);
  for (core::TimedPose p; reader.next(p);) track.push_back(p);
  return track;
}

void write_steps(const std::string& path, const std::vector<core::TrueStep>& steps,
                 const std::string& comment) {
  std::ostringstream o;
  o << comment_block(comment) << "# t_s length_m\n" << std::setprecision(17);
  for (const auto& s : steps) {
    o << s.t_s;
    if (s.length_m) o << ' ' << *s.length_m;
    o << '\n';
  }
  write_file_atomically(path, o.str());
}

std::vector<core::TrueStep> read_steps(const std::string& path) {
  std::vector<core::TrueStep> steps;
  read_rows(path, 2, true, [&](const std::vector<double>& v, const std::string&) {
    steps.push_back({v[0], v.size() > 1 ? std::optional<double>(v[1]) : std::nullopt});
  });
  return steps;
}

void write_waypoints(const std::string& path, const std::vector<core::Waypoint>& waypoints,
                     const std::string& comment) {
  std::ostringstream o;
  o << comment_block(comment) << "# t x y floor\n" << std::setprecision(17);
  for (const auto& w : waypoints)
    o << w.t_s << ' ' << w.x_m << ' ' << w.y_m << ' ' << w.floor << '\n';
  write_file_atomically(path, o.str());
}

std::vector<core::Waypoint> read_waypoints(const std::string& path) {
  std::vector<core::Waypoint> out;
  read_rows(path, 4, false, [&](const std::vector<double>& v, const std::string& where) {
    if (v[3] != std::floor(v[3])) throw core::IoError(where, "floor must be a whole number");
    // Each user of the file walks it in time order (the path, the fit, the errors); one time
    // twice is allowed.
    if (!out.empty() && v[0] < out.back().t_s)
      throw core::IoError(where, "time goes back from the waypoint before");
    out.push_back({v[0], v[1], v[2], static_cast<int>(v[3])});
  });
  return out;
}

void write_pressure(const std::string& path, const core::PressureSeries& samples,
                    const std::string& comment) {
  std::ostringstream o;
  o << comment_block(comment) << "# t_s pressure_hpa\n" << std::setprecision(17);
  for (const auto& p : samples) o << p.t_s << ' ' << p.pressure_hpa << '\n';
  write_file_atomically(path, o.str());
}

core::PressureSeries read_pressure(const std::string& path) {
  core::PressureSeries out;
  read_rows(path, 2, false, [&](const std::vector<double>& v, const std::string& where) {
    // The floor detector smooths over time windows and looks back for crossings.
    if (!out.empty() && !(v[0] > out.back().t_s))
      throw core::IoError(where, "time does not increase from the sample before");
    if (!(v[1] > 0.0)) throw core::IoError(where, "pressure must be positive (hPa)");
    out.push_back({v[0], v[1]});
  });
  return out;
}

}  // namespace spinpdr::io
