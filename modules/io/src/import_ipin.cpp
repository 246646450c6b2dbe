#include "spinpdr/io/import_ipin.h"

#include <GeographicLib/LocalCartesian.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <sstream>

#include "spinpdr/config/section.h"
#include "spinpdr/core/errors.h"

namespace spinpdr::io {
namespace {

constexpr std::array<const char*, 3> kStreamNames = {"ACCE", "GYRO", "MAGN"};
constexpr int kAcc = 0, kGyr = 1, kMag = 2;
constexpr double kTimeEpsilon_s = 1e-9;  // rounding slack when mapping between clocks

struct Posi {
  double app_t_s = 0.0;
  double lat_deg = 0.0, lon_deg = 0.0;
  int floor = 0;
};

struct IpinLog {
  std::array<IpinStream, 3> streams;
  IpinStream pressure;  // PRES records, the pressure in value.x() [hPa]
  std::vector<Posi> posi;
  std::optional<double> origin_unix_s;
};

bool is_record_type(std::string_view t) {
  return t.size() == 4 && std::all_of(t.begin(), t.end(), [](char c) {
           return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
         });
}

// Records the worse of the statuses; true when all were fine.
bool check(CellStatus status, const std::string& what, const LineReader& in, ImportReport& r) {
  if (status == CellStatus::kOk) return true;
  if (status == CellStatus::kNonFinite)
    r.non_finite.add(in.line_number(), "NaN or Inf in " + what);
  else
    r.malformed.add(in.line_number(), line_problem(in, "not a number in " + what));
  return false;
}

void read_inertial(std::vector<std::string_view>& f, int k, IpinLog& log, const LineReader& in,
                   ImportReport& r) {
  // The header documents MAGN with an empty field after Mag_X; the data lines have none.
  if (k == kMag && f.size() == 8 && trim_cell(f[4]).empty()) f.erase(f.begin() + 4);
  if (f.size() != 7) {
    r.malformed.add(
        in.line_number(),
        line_problem(in, std::string("expected 7 fields ") + kStreamNames[k] +
                             ";AppTs;SensorTs;x;y;z;accuracy, found " + std::to_string(f.size())));
    return;
  }
  IpinRecord rec;
  CellStatus status = parse_number(f[1], rec.app_t_s);
  if (status == CellStatus::kOk) status = parse_number(f[2], rec.sensor_t_s);
  for (int i = 0; i < 3 && status == CellStatus::kOk; ++i)
    status = parse_number(f[3 + i], rec.value[i]);
  long long accuracy = 0;
  if (status == CellStatus::kOk) status = parse_integer(f[6], accuracy);
  if (!check(status, std::string(kStreamNames[k]) + " fields", in, r)) return;
  auto& stream = log.streams[k];
  if (!stream.empty() && !(rec.sensor_t_s > stream.back().sensor_t_s)) {
    std::ostringstream why;
    why << std::setprecision(15) << kStreamNames[k] << " SensorTimestamp " << rec.sensor_t_s
        << " s after " << stream.back().sensor_t_s << " s";
    r.non_increasing.add(in.line_number(), why.str());
    return;
  }
  stream.push_back(rec);
}

// A barometer reads 300-1100 hPa from the top of Everest to the Dead Sea; 0 or 2000 is a broken
// record, not a place.
constexpr double kMinPressure_hpa = 250.0, kMaxPressure_hpa = 1200.0;

void read_pressure(std::vector<std::string_view>& f, IpinLog& log, const LineReader& in,
                   ImportReport& r) {
  if (f.size() == 6 && trim_cell(f[5]).empty()) f.pop_back();  // a trailing ';'
  if (f.size() != 5) {
    r.malformed.add(in.line_number(),
                    line_problem(in,
                                 "expected 5 fields PRES;AppTs;SensorTs;pressure;accuracy, "
                                 "found " +
                                     std::to_string(f.size())));
    return;
  }
  IpinRecord rec;
  long long accuracy = 0;
  CellStatus status = parse_number(f[1], rec.app_t_s);
  if (status == CellStatus::kOk) status = parse_number(f[2], rec.sensor_t_s);
  if (status == CellStatus::kOk) status = parse_number(f[3], rec.value.x());
  if (status == CellStatus::kOk) status = parse_integer(f[4], accuracy);
  if (!check(status, "PRES fields", in, r)) return;
  if (rec.value.x() < kMinPressure_hpa || rec.value.x() > kMaxPressure_hpa) {
    r.malformed.add(in.line_number(), "PRES pressure out of range 250-1200 hPa");
    return;
  }
  if (!log.pressure.empty() && !(rec.sensor_t_s > log.pressure.back().sensor_t_s)) {
    std::ostringstream why;
    why << std::setprecision(15) << "PRES SensorTimestamp " << rec.sensor_t_s << " s after "
        << log.pressure.back().sensor_t_s << " s";
    r.non_increasing.add(in.line_number(), why.str());
    return;
  }
  log.pressure.push_back(rec);
}

void read_posi(std::vector<std::string_view>& f, IpinLog& log, const LineReader& in,
               ImportReport& r) {
  if (f.size() == 8 && trim_cell(f[7]).empty()) f.pop_back();  // trailing ';' as in the header
  if (f.size() != 7) {
    r.malformed.add(in.line_number(),
                    line_problem(in,
                                 "expected 7 fields POSI;AppTs;counter;lat;lon;floor;"
                                 "building, found " +
                                     std::to_string(f.size())));
    return;
  }
  Posi p;
  long long counter = 0, floor = 0, building = 0;
  CellStatus status = parse_number(f[1], p.app_t_s);
  if (status == CellStatus::kOk) status = parse_integer(f[2], counter);
  if (status == CellStatus::kOk) status = parse_number(f[3], p.lat_deg);
  if (status == CellStatus::kOk) status = parse_number(f[4], p.lon_deg);
  if (status == CellStatus::kOk) status = parse_integer(f[5], floor);
  if (status == CellStatus::kOk) status = parse_integer(f[6], building);
  if (!check(status, "POSI fields", in, r)) return;
  if (std::abs(p.lat_deg) > 90.0 || std::abs(p.lon_deg) > 180.0 || std::abs(floor) > 1000) {
    r.malformed.add(in.line_number(), "POSI latitude, longitude or floor out of range");
    return;
  }
  p.floor = static_cast<int>(floor);
  log.posi.push_back(p);
}

void read_comment(const std::string& line, IpinLog& log) {
  static const std::string kDate = "Date of creation:";
  const auto at = line.find(kDate);
  if (at != std::string::npos && !log.origin_unix_s)
    log.origin_unix_s = parse_java_date(std::string(trim_cell(line.substr(at + kDate.size()))));
}

IpinLog read_log(LineReader& in, ImportReport& r) {
  IpinLog log;
  std::string line;
  std::vector<std::string_view> f;
  while (in.next(line)) {
    const auto t = trim_cell(line);
    if (t.empty()) continue;
    if (t[0] == '%') {
      read_comment(line, log);
      continue;
    }
    split_fields(line, ';', false, f);
    const auto type = trim_cell(f[0]);
    const auto* it = std::find(kStreamNames.begin(), kStreamNames.end(), type);
    if (it != kStreamNames.end()) {
      read_inertial(f, static_cast<int>(it - kStreamNames.begin()), log, in, r);
    } else if (type == "POSI") {
      read_posi(f, log, in, r);
    } else if (type == "PRES") {
      read_pressure(f, log, in, r);
    } else if (is_record_type(type)) {
      ++r.skipped_records[std::string(type)];
    } else {
      r.malformed.add(in.line_number(), line_problem(in, "not a GetSensorData record"));
    }
  }
  r.lines = static_cast<std::uint64_t>(in.line_number());
  return log;
}

std::string stream_note(int k, const IpinStream& s, double offset_s) {
  std::vector<double> steps;
  for (std::size_t i = 1; i < s.size(); ++i) steps.push_back(s[i].sensor_t_s - s[i - 1].sensor_t_s);
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const double median_s = steps[steps.size() / 2];
  const auto gaps =
      std::count_if(steps.begin(), steps.end(), [&](double d) { return d > 1.5 * median_s; });
  const double span_s = s.back().sensor_t_s - s.front().sensor_t_s;
  std::ostringstream o;
  o << std::fixed << kStreamNames[k] << ": " << s.size() << " samples, " << std::setprecision(2)
    << static_cast<double>(s.size() - 1) / span_s << " Hz (median step " << std::setprecision(1)
    << median_s * 1e3 << " ms), " << gaps << (gaps == 1 ? " gap > " : " gaps > ")
    << 1.5 * median_s * 1e3 << " ms (longest "
    << *std::max_element(steps.begin(), steps.end()) * 1e3 << " ms), app time = sensor time "
    << std::showpos << std::setprecision(4) << offset_s << " s";
  return o.str();
}

int choose_timeline(const IpinImportOptions& o, const std::array<IpinStream, 3>& s,
                    const std::string& path) {
  for (int k = 0; k < 3; ++k) {
    if (o.timeline != kStreamNames[k]) continue;
    if (s[k].size() < 2)
      throw core::IoError(path, std::string("[ipin] timeline = ") + kStreamNames[k] +
                                    " but the file has " + std::to_string(s[k].size()) +
                                    " such records");
    return k;
  }
  int best = kGyr;
  for (int k : {kAcc, kMag})
    if (s[k].size() > s[best].size()) best = k;
  return best;
}

// Merges the streams onto the timeline stream's sample times; returns the note describing it.
std::string merge(const IpinLog& log, const IpinImportOptions& o, double origin_s, int ref,
                  SampleSink& sink) {
  std::array<double, 3> offset{};
  double lo = -INFINITY, hi = INFINITY;
  for (int k = 0; k < 3; ++k) {
    if (log.streams[k].size() < 2) continue;
    offset[k] = sensor_to_app_offset_s(log.streams[k]);
    lo = std::max(lo, log.streams[k].front().sensor_t_s + offset[k]);
    hi = std::min(hi, log.streams[k].back().sensor_t_s + offset[k]);
  }
  std::array<std::size_t, 3> cursor{}, missing{};
  std::size_t outside = 0;
  for (const auto& rec : log.streams[ref]) {
    const double t_app = rec.sensor_t_s + offset[ref];
    if (t_app < lo - kTimeEpsilon_s || t_app > hi + kTimeEpsilon_s) {
      ++outside;
      continue;
    }
    core::ImuSample s;
    s.t_s = origin_s + t_app;
    Eigen::Vector3d* values[3] = {&s.acc_mps2, &s.gyr_radps, &s.mag_uT};
    bool* flags[3] = {&s.has_acc, &s.has_gyr, &s.has_mag};
    for (int k = 0; k < 3; ++k) {
      if (log.streams[k].size() < 2) continue;
      *flags[k] = k == ref || interpolate_stream(log.streams[k], t_app - offset[k], o.max_gap_s,
                                                 cursor[k], *values[k]);
      if (k == ref) *values[k] = rec.value;
      if (!*flags[k]) ++missing[k];
    }
    sink.push(s, 0);
  }
  std::ostringstream note;
  note << "timeline: " << kStreamNames[ref] << " sample times; the other streams interpolated "
       << "linearly (not across gaps > " << o.max_gap_s << " s); " << outside
       << " timeline sample(s) outside the span of all streams left out";
  for (int k = 0; k < 3; ++k)
    if (missing[k]) note << "; " << missing[k] << " without " << kStreamNames[k] << " (gaps)";
  return note.str();
}

std::vector<core::Waypoint> to_waypoints(const std::vector<Posi>& posi, double origin_s) {
  std::vector<core::Waypoint> out;
  if (posi.empty()) return out;
  const GeographicLib::LocalCartesian enu(posi.front().lat_deg, posi.front().lon_deg, 0.0);
  for (const auto& p : posi) {
    double x = 0, y = 0, z = 0;
    enu.Forward(p.lat_deg, p.lon_deg, 0.0, x, y, z);
    out.push_back({origin_s + p.app_t_s, x, y, p.floor});
  }
  return out;
}

// The barometer on the clock of the inertial samples: its own sensor timestamps (even spacing),
// shifted to the app clock as the inertial streams are.
core::PressureSeries to_pressure(const IpinStream& pres, double origin_s) {
  core::PressureSeries out;
  if (pres.empty()) return out;
  const double offset_s = sensor_to_app_offset_s(pres);
  for (const auto& r : pres) out.push_back({origin_s + r.sensor_t_s + offset_s, r.value.x()});
  return out;
}

std::string pressure_note(const IpinStream& pres) {
  std::ostringstream o;
  o << std::fixed << "PRES: " << pres.size() << " samples";
  if (pres.size() >= 2)
    o << ", " << std::setprecision(2)
      << static_cast<double>(pres.size() - 1) / (pres.back().sensor_t_s - pres.front().sensor_t_s)
      << " Hz, " << std::setprecision(2) << pres.front().value.x() << " hPa at the start";
  return o.str();
}

}  // namespace

IpinImportOptions load_ipin_options(const config::Ini& ini) {
  IpinImportOptions o;
  config::Section s(ini, "ipin");
  s.get_choice("timeline", o.timeline, {"auto", "ACCE", "GYRO", "MAGN"});
  s.get("max_gap_s", o.max_gap_s, 0.0, 10.0);
  s.get("sensor_label", o.sensor_label);
  if (o.sensor_label.empty())
    throw config::ConfigError(ini.section_origin("ipin") + ": [ipin] sensor_label is empty");
  s.finish();
  return o;
}

double sensor_to_app_offset_s(const IpinStream& stream) {
  double best = INFINITY;
  for (const auto& r : stream) best = std::min(best, r.app_t_s - r.sensor_t_s);
  return best;
}

bool interpolate_stream(const IpinStream& s, double t_s, double max_gap_s, std::size_t& cursor,
                        Eigen::Vector3d& out) {
  if (s.empty() || t_s < s.front().sensor_t_s - kTimeEpsilon_s ||
      t_s > s.back().sensor_t_s + kTimeEpsilon_s)
    return false;
  if (s.size() == 1) {
    out = s.front().value;
    return true;
  }
  if (cursor + 1 >= s.size() || s[cursor].sensor_t_s > t_s) {
    const auto it = std::upper_bound(
        s.begin(), s.end(), t_s, [](double t, const IpinRecord& r) { return t < r.sensor_t_s; });
    cursor = it == s.begin() ? 0 : static_cast<std::size_t>(it - s.begin()) - 1;
  }
  while (cursor + 2 < s.size() && s[cursor + 1].sensor_t_s <= t_s) ++cursor;
  cursor = std::min(cursor, s.size() - 2);
  const auto& a = s[cursor];
  const auto& b = s[cursor + 1];
  if (std::abs(t_s - a.sensor_t_s) <= kTimeEpsilon_s) {
    out = a.value;
  } else if (std::abs(t_s - b.sensor_t_s) <= kTimeEpsilon_s) {
    out = b.value;
  } else if (b.sensor_t_s - a.sensor_t_s > max_gap_s) {
    return false;
  } else {
    const double w = std::clamp((t_s - a.sensor_t_s) / (b.sensor_t_s - a.sensor_t_s), 0.0, 1.0);
    out = a.value + w * (b.value - a.value);
  }
  return true;
}

std::optional<double> parse_java_date(const std::string& text) {
  static const std::array<const char*, 12> kMonths = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                                      "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
  std::istringstream in(text);
  std::string dow, mon, hms, zone;
  int day = 0, year = 0;
  if (!(in >> dow >> mon >> day >> hms >> zone >> year)) return std::nullopt;
  std::tm tm{};
  const auto m = std::find(kMonths.begin(), kMonths.end(), mon);
  if (m == kMonths.end() ||
      std::sscanf(hms.c_str(), "%d:%d:%d", &tm.tm_hour, &tm.tm_min, &tm.tm_sec) != 3)
    return std::nullopt;
  tm.tm_mon = static_cast<int>(m - kMonths.begin());
  tm.tm_mday = day;
  tm.tm_year = year - 1900;
  if (zone.rfind("GMT", 0) != 0 && zone.rfind("UTC", 0) != 0) return std::nullopt;
  int offset_min = 0;
  if (zone.size() > 3) {
    int hh = 0, mm = 0;
    char sign = 0;
    if (std::sscanf(zone.c_str() + 3, "%c%d:%d", &sign, &hh, &mm) < 2 ||
        (sign != '+' && sign != '-'))
      return std::nullopt;
    offset_min = (sign == '-' ? -1 : 1) * (hh * 60 + mm);
  }
  return static_cast<double>(timegm(&tm)) - 60.0 * offset_min;
}

IpinSideData import_ipin(const std::string& path, const IpinImportOptions& o, SampleSink& sink,
                         ImportReport& report) {
  LineReader in(path);
  const IpinLog log = read_log(in, report);
  const auto& s = log.streams;
  if (s[kAcc].size() + s[kGyr].size() + s[kMag].size() == 0) return {};
  if (s[kAcc].size() < 2 && s[kGyr].size() < 2 && s[kMag].size() < 2)
    throw core::IoError(path, "fewer than two records in every inertial stream (ACCE, GYRO, MAGN)");
  const double origin_s = log.origin_unix_s.value_or(0.0);
  if (!log.origin_unix_s)
    report.warnings.push_back(path +
                              ": no '% Date of creation: ... GMT+hh:mm yyyy' header: t is "
                              "seconds since the log started, not UNIX time");
  for (int k = 0; k < 3; ++k)
    if (s[k].size() >= 2)
      report.notes.push_back(stream_note(k, s[k], sensor_to_app_offset_s(s[k])));
  report.notes.push_back(merge(log, o, origin_s, choose_timeline(o, s, path), sink));
  if (!log.posi.empty()) {
    std::ostringstream note;
    note << std::setprecision(12) << "waypoints: metres east/north of the first POSI (lat "
         << log.posi.front().lat_deg << ", lon " << log.posi.front().lon_deg << ")";
    report.notes.push_back(note.str());
  }
  if (!log.pressure.empty()) report.notes.push_back(pressure_note(log.pressure));
  return {to_waypoints(log.posi, origin_s), to_pressure(log.pressure, origin_s)};
}

}  // namespace spinpdr::io
