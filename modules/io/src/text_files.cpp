#include "spinpdr/io/text_files.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <sstream>

#include "spinpdr/io/errors.h"

namespace spinpdr::io {
namespace {

std::string comment_block(const std::string& comment) {
  std::string out;
  std::istringstream in(comment);
  std::string line;
  while (std::getline(in, line)) out += "# " + line + "\n";
  return out;
}

// Calls `row` with the numbers of every data line; throws "file:line: ..." for a line that is
// not `expected` (or, when optional_last, one fewer) finite numbers.
void read_rows(const std::string& path, std::size_t expected, bool optional_last,
               const std::function<void(const std::vector<double>&, const std::string&)>& row) {
  std::ifstream in(path);
  if (!std::filesystem::exists(path)) throw IoError(path, "no such file");
  if (!in) throw IoError(path, std::string("cannot be opened: ") + std::strerror(errno));
  std::string line;
  std::vector<double> v;
  for (int n = 1; std::getline(in, line); ++n) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream ss(line);
    v.clear();
    std::string word;
    const std::string where = path + ":" + std::to_string(n);
    while (ss >> word) {
      char* end = nullptr;
      const double x = std::strtod(word.c_str(), &end);
      if (*end != '\0' || !std::isfinite(x))
        throw IoError(where, "'" + word + "' is not a finite number");
      v.push_back(x);
    }
    if (v.size() != expected && !(optional_last && v.size() + 1 == expected))
      throw IoError(where, "expected " + std::to_string(expected) + " numbers, found " +
                               std::to_string(v.size()));
    row(v, where);
  }
}

}  // namespace

AtomicTextFile::AtomicTextFile(const std::string& path)
    : path_(path), tmp_(path + ".tmp-" + std::to_string(::getpid())) {
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw IoError(path_, std::string("cannot be written: ") + std::strerror(errno));
}

AtomicTextFile::~AtomicTextFile() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void AtomicTextFile::commit() {
  out_.close();
  std::error_code ec;
  if (!out_) {
    std::filesystem::remove(tmp_, ec);
    throw IoError(path_, "write failed");
  }
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) {
    std::filesystem::remove(tmp_, ec);
    throw IoError(path_, "cannot be moved into place: " + ec.message());
  }
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(path, std::string("cannot be written: ") + std::strerror(errno));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw IoError(path, "write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw IoError(path, "cannot be moved into place: " + ec.message());
  }
}

void write_track(const std::string& path, const Track& track, const std::string& comment) {
  std::ostringstream o;
  o << comment_block(comment) << "# t x y phi\n" << std::setprecision(17);
  for (const auto& p : track)
    o << p.t_s << ' ' << p.pose.x() << ' ' << p.pose.y() << ' ' << p.pose.phi() << '\n';
  write_file_atomically(path, o.str());
}

void write_track_tum(const std::string& path, const Track& track) {
  std::ostringstream o;
  o << "# t x y z qx qy qz qw\n" << std::setprecision(17);
  for (const auto& p : track) {
    const double h = 0.5 * p.pose.phi();
    o << p.t_s << ' ' << p.pose.x() << ' ' << p.pose.y() << " 0 0 0 " << std::sin(h) << ' '
      << std::cos(h) << '\n';
  }
  write_file_atomically(path, o.str());
}

Track read_track(const std::string& path) {
  Track track;
  read_rows(path, 4, false, [&](const std::vector<double>& v, const std::string& where) {
    if (!track.empty() && v[0] <= track.back().t_s) throw IoError(where, "time does not increase");
    track.push_back({v[0], mrpt::poses::CPose2D(v[1], v[2], v[3])});
  });
  return track;
}

void write_steps(const std::string& path, const std::vector<TrueStep>& steps,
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

std::vector<TrueStep> read_steps(const std::string& path) {
  std::vector<TrueStep> steps;
  read_rows(path, 2, true, [&](const std::vector<double>& v, const std::string&) {
    steps.push_back({v[0], v.size() > 1 ? std::optional<double>(v[1]) : std::nullopt});
  });
  return steps;
}

void write_waypoints(const std::string& path, const std::vector<Waypoint>& waypoints,
                     const std::string& comment) {
  std::ostringstream o;
  o << comment_block(comment) << "# t x y floor\n" << std::setprecision(17);
  for (const auto& w : waypoints)
    o << w.t_s << ' ' << w.x_m << ' ' << w.y_m << ' ' << w.floor << '\n';
  write_file_atomically(path, o.str());
}

std::vector<Waypoint> read_waypoints(const std::string& path) {
  std::vector<Waypoint> out;
  read_rows(path, 4, false, [&](const std::vector<double>& v, const std::string& where) {
    if (v[3] != std::floor(v[3])) throw IoError(where, "floor must be a whole number");
    out.push_back({v[0], v[1], v[2], static_cast<int>(v[3])});
  });
  return out;
}

}  // namespace spinpdr::io
