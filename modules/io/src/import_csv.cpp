#include "spinpdr/io/import_csv.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "spinpdr/config/section.h"
#include "spinpdr/config/shown_text.h"
#include "spinpdr/core/angles.h"
#include "spinpdr/core/errors.h"
#include "spinpdr/core/units.h"

namespace spinpdr::io {
namespace {

using config::ConfigError;

struct Unit {
  const char* name;
  double scale;
};
const std::vector<Unit> kAccUnits = {{"m/s^2", 1.0}, {"g", core::kStandardGravity_mps2}};
const std::vector<Unit> kGyrUnits = {{"rad/s", 1.0}, {"deg/s", core::kDegToRad}};
const std::vector<Unit> kMagUnits = {{"T", 1e6}, {"uT", 1.0}, {"nT", 1e-3}, {"gauss", 100.0}};
const std::vector<Unit> kTimeUnits = {{"s", 0}, {"ms", 3}, {"us", 6}, {"ns", 9}};

std::string key_origin(const config::Ini& ini, const std::string& key) {
  const auto* v = ini.find("csv", key);
  return (v ? v->origin + ": " : std::string()) + "[csv] " + key;
}

const Unit& choose_unit(config::Section& s, const std::string& key, std::string& unit,
                        const std::vector<Unit>& units) {
  std::vector<std::string> names;
  for (const auto& u : units) names.push_back(u.name);
  s.get_choice(key, unit, names);
  for (const auto& u : units)
    if (unit == u.name) return u;
  throw std::logic_error("unit default '" + unit + "' not in the list");
}

void load_delimiter(config::Section& s, const config::Ini& ini, CsvImportOptions& o) {
  // The default, as the key reference shows it.
  std::string d = o.delimiter == ',' && !o.merge_blanks ? "comma" : std::string(1, o.delimiter);
  if (!s.get("delimiter", d)) return;
  o.merge_blanks = d == "whitespace";
  if (d == "tab" || d == "\\t") {
    o.delimiter = '\t';
  } else if (d == "space") {
    o.delimiter = ' ';
  } else if (d == "semicolon") {
    o.delimiter = ';';
  } else if (d == "comma") {
    o.delimiter = ',';
  } else if (d.size() == 1) {
    o.delimiter = d[0];
  } else if (!o.merge_blanks) {
    throw ConfigError(key_origin(ini, "delimiter") + ": '" + config::shown_text(d) +
                      "' is not one character, tab, space, semicolon, comma or whitespace "
                      "(an unquoted ';' starts a comment: write \";\" or semicolon)");
  }
}

void load_sensor(config::Section& s, const config::Ini& ini, const std::string& name,
                 const std::vector<Unit>& units, CsvSensor& sensor) {
  const std::string columns_key = name + "_columns";
  sensor.columns.origin = key_origin(ini, columns_key);
  s.get_list(columns_key, sensor.columns.refs);
  if (!sensor.columns.refs.empty() && sensor.columns.refs.size() != 3)
    throw ConfigError(sensor.columns.origin + ": expected three columns (x, y, z), found " +
                      std::to_string(sensor.columns.refs.size()));
  sensor.scale = choose_unit(s, name + "_unit", sensor.unit, units).scale;
  std::vector<std::string> axes;
  if (s.get_list(name + "_axes", axes)) {
    try {
      sensor.axes = parse_axis_map(axes);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(key_origin(ini, name + "_axes") + ": " + e.what());
    }
  }
}

// The value of `delimiter =` that means `c` (an unquoted ';' would start a comment).
std::string delimiter_value(char c) {
  switch (c) {
    case ';':
      return "semicolon";
    case '\t':
      return "tab";
    case ',':
      return "comma";
    case ' ':
      return "whitespace";
    default:
      return std::string(1, c);
  }
}

// For a first line that split into one field: the likely delimiter it holds, most frequent
// first, e.g. "; the header is one field; it holds ';' 7 times: set delimiter = semicolon".
std::string delimiter_hint(const std::string& line, const CsvImportOptions& o, const char* what) {
  char best = 0;
  std::size_t best_n = 0;
  for (const char c : {';', '\t', ',', '|', ' '}) {
    if ((c == o.delimiter && !o.merge_blanks) || (o.merge_blanks && (c == ' ' || c == '\t')))
      continue;
    const auto n = static_cast<std::size_t>(std::count(line.begin(), line.end(), c));
    if (n > best_n) best = c, best_n = n;
  }
  if (best_n == 0) return {};
  return std::string("; the ") + what + " is one field; it holds '" +
         config::shown_text(std::string(1, best)) + "' " + std::to_string(best_n) +
         (best_n == 1 ? " time" : " times") + ": set delimiter = " + delimiter_value(best);
}

// Header names (or indices) to field indices; -1 for none.
struct Columns {
  int time = -1;
  std::array<std::array<int, 3>, 3> sensor{};  // acc, gyr, mag
  int max_index = -1;
};

// `hint` ends the message when the header is one field (delimiter_hint).
int resolve(const std::string& ref, const std::string& origin,
            const std::vector<std::string>* header, const std::string& where,
            const std::string& hint) {
  if (!header) {
    long long i = -1;
    if (parse_integer(ref, i) != CellStatus::kOk || i < 0 || i > 100000)
      throw ConfigError(origin + ": '" + config::shown_text(ref) +
                        "' is not a 0-based column index (header = false)");
    return static_cast<int>(i);
  }
  for (std::size_t i = 0; i < header->size(); ++i)
    if ((*header)[i] == ref) return static_cast<int>(i);
  if (header->size() == 1 && !hint.empty())
    throw ConfigError(origin + ": no column '" + config::shown_text(ref) + "' in the header at " +
                      where + hint);
  const auto near = config::nearest_name(ref, *header);
  std::string all;
  for (const auto& h : *header) all += (all.empty() ? "" : ", ") + config::shown_text(h);
  throw ConfigError(origin + ": no column '" + config::shown_text(ref) + "' in the header at " +
                    where +
                    (near.empty() ? "" : " (did you mean '" + config::shown_text(near) + "'?)") +
                    "; it has " + all);
}

Columns resolve_all(const CsvImportOptions& o, const std::vector<std::string>* header,
                    const std::string& where, const std::string& hint) {
  Columns c;
  c.time = resolve(o.time_column.refs.at(0), o.time_column.origin, header, where, hint);
  c.max_index = c.time;
  const CsvSensor* sensors[3] = {&o.acc, &o.gyr, &o.mag};
  for (int k = 0; k < 3; ++k) {
    c.sensor[k] = {-1, -1, -1};
    if (sensors[k]->columns.empty()) continue;
    for (int i = 0; i < 3; ++i) {
      c.sensor[k][i] =
          resolve(sensors[k]->columns.refs[i], sensors[k]->columns.origin, header, where, hint);
      c.max_index = std::max(c.max_index, c.sensor[k][i]);
    }
  }
  return c;
}

// One sensor's three cells: all empty = absent, otherwise three numbers.
CellStatus read_sensor(const std::vector<std::string_view>& f, const std::array<int, 3>& idx,
                       const CsvSensor& sensor, Eigen::Vector3d& out, bool& present) {
  present = false;
  if (idx[0] < 0) return CellStatus::kOk;
  if (trim_cell(f[idx[0]]).empty() && trim_cell(f[idx[1]]).empty() && trim_cell(f[idx[2]]).empty())
    return CellStatus::kOk;
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const auto status = parse_number(f[idx[i]], v[i]);
    if (status != CellStatus::kOk) return status;
  }
  out = sensor.axes.apply(v * sensor.scale);
  present = true;
  return CellStatus::kOk;
}

// Parses one data row into a sample; records the problem and returns false for a bad row.
bool parse_row(const std::vector<std::string_view>& f, const Columns& c, const CsvImportOptions& o,
               core::ImuSample& s, const LineReader& in, ImportReport& report) {
  auto status = parse_time_s(f[c.time], o.time_decimals, s.t_s);
  const char* bad_field = "time";
  const CsvSensor* sensors[3] = {&o.acc, &o.gyr, &o.mag};
  Eigen::Vector3d* values[3] = {&s.acc_mps2, &s.gyr_radps, &s.mag_uT};
  bool* flags[3] = {&s.has_acc, &s.has_gyr, &s.has_mag};
  const char* names[3] = {"acc", "gyr", "mag"};
  for (int k = 0; k < 3 && status == CellStatus::kOk; ++k) {
    status = read_sensor(f, c.sensor[k], *sensors[k], *values[k], *flags[k]);
    bad_field = names[k];
  }
  if (status == CellStatus::kNonFinite) {
    report.non_finite.add(in.line_number(), std::string("NaN or Inf in ") + bad_field);
    return false;
  }
  if (status == CellStatus::kMalformed) {
    report.malformed.add(in.line_number(),
                         line_problem(in, std::string("not a number in ") + bad_field));
    return false;
  }
  if (!s.has_acc && !s.has_gyr && !s.has_mag) {
    report.malformed.add(in.line_number(), line_problem(in, "no sensor values"));
    return false;
  }
  return true;
}

bool is_comment(const std::string& line, const std::string& prefix) {
  const auto t = trim_cell(line);
  return t.empty() || (!prefix.empty() && t.substr(0, prefix.size()) == prefix);
}

}  // namespace

Eigen::Vector3d AxisMap::apply(const Eigen::Vector3d& v) const {
  return {sign[0] * v[index[0]], sign[1] * v[index[1]], sign[2] * v[index[2]]};
}

bool AxisMap::is_identity() const {
  return index == std::array<int, 3>{0, 1, 2} && sign == std::array<double, 3>{1.0, 1.0, 1.0};
}

AxisMap parse_axis_map(const std::vector<std::string>& items) {
  if (items.size() != 3)
    throw std::invalid_argument("expected three axes such as 'x, -z, y', found " +
                                std::to_string(items.size()));
  AxisMap m;
  std::array<bool, 3> used{false, false, false};
  for (int i = 0; i < 3; ++i) {
    std::string a = items[i];
    m.sign[i] = 1.0;
    if (!a.empty() && (a[0] == '-' || a[0] == '+')) {
      m.sign[i] = a[0] == '-' ? -1.0 : 1.0;
      a = a.substr(1);
    }
    if (a.size() != 1 || a[0] < 'x' || a[0] > 'z')
      throw std::invalid_argument("'" + config::shown_text(items[i]) +
                                  "' is not x, y or z with an optional sign");
    m.index[i] = a[0] - 'x';
    if (used[m.index[i]]) throw std::invalid_argument("axis " + a + " appears twice");
    used[m.index[i]] = true;
  }
  return m;
}

CsvImportOptions load_csv_options(const config::Ini& ini) {
  CsvImportOptions o;
  config::Section s(ini, "csv");
  if (!s.present())
    throw ConfigError(ini.name() +
                      ": no [csv] section (the csv importer needs one naming the "
                      "time and sensor columns and their units)");
  load_delimiter(s, ini, o);
  s.get("header", o.header);
  s.get("skip_lines", o.skip_lines, 0, 1000000);
  s.get("comment", o.comment_prefix);
  o.time_column.origin = key_origin(ini, "time_column");
  std::string time;
  if (!s.get("time_column", time) || time.empty())
    throw ConfigError(ini.section_origin("csv") + ": [csv] time_column is required");
  o.time_column.refs = {time};
  o.time_decimals = static_cast<int>(choose_unit(s, "time_unit", o.time_unit, kTimeUnits).scale);
  load_sensor(s, ini, "acc", kAccUnits, o.acc);
  load_sensor(s, ini, "gyr", kGyrUnits, o.gyr);
  load_sensor(s, ini, "mag", kMagUnits, o.mag);
  if (o.acc.columns.empty() && o.gyr.columns.empty() && o.mag.columns.empty())
    throw ConfigError(ini.section_origin("csv") +
                      ": [csv] names no sensor columns (acc_columns, gyr_columns, mag_columns)");
  s.get("sensor_label", o.sensor_label);
  if (o.sensor_label.empty()) throw ConfigError(key_origin(ini, "sensor_label") + ": empty label");
  s.finish();
  return o;
}

void import_csv(const std::string& path, const CsvImportOptions& o, SampleSink& sink,
                ImportReport& report) {
  LineReader in(path);
  std::string line;
  for (int i = 0; i < o.skip_lines && in.next(line); ++i) {
  }
  std::vector<std::string_view> f;
  std::vector<std::string> header;
  bool have_columns = false;
  Columns c;
  std::size_t expected = 0;
  core::ImuSample s;
  while (in.next(line)) {
    if (is_comment(line, o.comment_prefix)) continue;
    split_fields(line, o.delimiter, o.merge_blanks, f);
    const std::string where = path + ":" + std::to_string(in.line_number());
    if (!have_columns) {
      if (o.header)
        for (const auto& cell : f) header.emplace_back(trim_cell(cell));
      const std::string hint =
          f.size() == 1 ? delimiter_hint(line, o, o.header ? "header" : "first line") : "";
      c = resolve_all(o, o.header ? &header : nullptr, where, hint);
      expected = o.header ? header.size() : f.size();
      if (c.max_index >= static_cast<int>(expected))
        throw ConfigError(where + ": has " + std::to_string(expected) +
                          " fields, but [csv] uses column " + std::to_string(c.max_index) + hint);
      have_columns = true;
      if (o.header) continue;
    }
    if (f.size() != expected) {
      report.malformed.add(in.line_number(),
                           line_problem(in, "expected " + std::to_string(expected) +
                                                " fields, found " + std::to_string(f.size())));
      continue;
    }
    if (parse_row(f, c, o, s, in, report)) sink.push(s, in.line_number());
  }
  report.lines = static_cast<std::uint64_t>(in.line_number());
  std::string units = "units: time " + o.time_unit;
  if (!o.acc.columns.empty()) units += ", acc " + o.acc.unit;
  if (!o.gyr.columns.empty()) units += ", gyr " + o.gyr.unit;
  if (!o.mag.columns.empty()) units += ", mag " + o.mag.unit;
  report.notes.push_back(units + " (converted to s, m/s^2, rad/s, uT)");
}

}  // namespace spinpdr::io
