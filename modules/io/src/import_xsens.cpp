#include "spinpdr/io/import_xsens.h"

#include <array>
#include <sstream>

#include "spinpdr/config/section.h"
#include "spinpdr/config/shown_text.h"
#include "spinpdr/core/errors.h"

namespace spinpdr::io {
namespace {

struct XsensColumns {
  char delimiter = ',';
  std::size_t fields = 0;
  int packet = -1;
  int time = -1;
  std::array<std::array<int, 3>, 3> group{};  // Acc, Gyr, Mag: -1 when absent
};

char detect_delimiter(const std::string& header) {
  if (header.find('\t') != std::string::npos) return '\t';
  if (header.find(';') != std::string::npos) return ';';
  return ',';
}

XsensColumns find_columns(const std::string& header, const std::string& where) {
  XsensColumns c;
  c.delimiter = detect_delimiter(header);
  std::vector<std::string_view> f;
  split_fields(header, c.delimiter, false, f);
  c.fields = f.size();
  const auto index_of = [&](const std::string& name) {
    for (std::size_t i = 0; i < f.size(); ++i)
      if (trim_cell(f[i]) == name) return static_cast<int>(i);
    return -1;
  };
  c.packet = index_of("PacketCounter");
  c.time = index_of("SampleTimeFine");
  if (c.time < 0)
    throw core::IoError(where, "no SampleTimeFine column in the header (not an MTi export?)");
  const char* prefixes[3] = {"Acc_", "Gyr_", "Mag_"};
  bool any = false;
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < 3; ++i)
      c.group[k][i] = index_of(std::string(prefixes[k]) + static_cast<char>('X' + i));
    const bool all = c.group[k][0] >= 0 && c.group[k][1] >= 0 && c.group[k][2] >= 0;
    if (!all) c.group[k] = {-1, -1, -1};
    any = any || all;
  }
  if (!any)
    throw core::IoError(where, "no Acc_X/Y/Z, Gyr_X/Y/Z or Mag_X/Y/Z columns in the header");
  return c;
}

// Reads the sensor groups of a row; the problem (if any) goes to the report.
bool read_groups(const std::vector<std::string_view>& f, const XsensColumns& c,
                 const XsensImportOptions& o, core::ImuSample& s, const LineReader& in,
                 ImportReport& report) {
  Eigen::Vector3d* values[3] = {&s.acc_mps2, &s.gyr_radps, &s.mag_uT};
  bool* flags[3] = {&s.has_acc, &s.has_gyr, &s.has_mag};
  for (int k = 0; k < 3; ++k) {
    *flags[k] = c.group[k][0] >= 0;
    if (!*flags[k]) continue;
    for (int i = 0; i < 3; ++i) {
      const auto status = parse_number(f[c.group[k][i]], (*values[k])[i]);
      if (status == CellStatus::kNonFinite) {
        report.non_finite.add(in.line_number(),
                              "NaN or Inf in column " + std::to_string(c.group[k][i] + 1));
        return false;
      }
      if (status != CellStatus::kOk) {
        report.malformed.add(
            in.line_number(),
            line_problem(
                in, "'" + config::shown_text(trim_cell(f[c.group[k][i]])) + "' is not a number"));
        return false;
      }
    }
  }
  s.mag_uT *= o.mag_scale_uT;
  return true;
}

// Counts lost packets from the 16-bit PacketCounter.
struct PacketTracker {
  std::optional<long long> prev;
  std::uint64_t lost = 0;
  void next(long long counter) {
    if (prev) lost += static_cast<std::uint64_t>(((counter - *prev - 1) % 65536 + 65536) % 65536);
    prev = counter;
  }
};

}  // namespace

std::int64_t TickUnwrapper::next(std::uint32_t tick) {
  constexpr std::int64_t kRange = std::int64_t{1} << 32;
  if (prev_ && tick<*prev_&& * prev_ - tick> kRange / 2) offset_ += kRange;
  prev_ = tick;
  return offset_ + tick;
}

XsensImportOptions load_xsens_options(const config::Ini& ini) {
  XsensImportOptions o;
  config::Section s(ini, "xsens");
  s.get("mag_scale_uT", o.mag_scale_uT, 1e-3, 1e6);
  s.get("sensor_label", o.sensor_label);
  if (o.sensor_label.empty())
    throw config::ConfigError(ini.section_origin("xsens") + ": [xsens] sensor_label is empty");
  s.finish();
  return o;
}

void import_xsens(const std::string& path, const XsensImportOptions& o, SampleSink& sink,
                  ImportReport& report) {
  LineReader in(path);
  std::string line;
  std::optional<XsensColumns> c;
  std::vector<std::string_view> f;
  TickUnwrapper ticks;
  PacketTracker packets;
  std::optional<std::int64_t> first_tick;
  core::ImuSample s;
  while (in.next(line)) {
    const auto t = trim_cell(line);
    if (t.empty() || t.rfind("//", 0) == 0) continue;
    if (!c) {
      c = find_columns(line, path + ":" + std::to_string(in.line_number()));
      continue;
    }
    split_fields(line, c->delimiter, false, f);
    if (f.size() != c->fields) {
      report.malformed.add(in.line_number(),
                           line_problem(in, "expected " + std::to_string(c->fields) +
                                                " fields, found " + std::to_string(f.size())));
      continue;
    }
    long long tick = 0, packet = 0;
    if (parse_integer(f[c->time], tick) != CellStatus::kOk || tick < 0 || tick > 0xFFFFFFFFLL ||
        (c->packet >= 0 && parse_integer(f[c->packet], packet) != CellStatus::kOk)) {
      report.malformed.add(
          in.line_number(),
          line_problem(in, "SampleTimeFine or PacketCounter is not a 32-bit count"));
      continue;
    }
    if (!read_groups(f, *c, o, s, in, report)) continue;
    const std::int64_t unwrapped = ticks.next(static_cast<std::uint32_t>(tick));
    if (!first_tick) first_tick = unwrapped;
    s.t_s = static_cast<double>(unwrapped - *first_tick) * 1e-4;
    if (sink.push(s, in.line_number()) && c->packet >= 0) packets.next(packet);
  }
  report.lines = static_cast<std::uint64_t>(in.line_number());
  if (!c) throw core::IoError(path, "no header line (expected PacketCounter,SampleTimeFine,...)");
  std::ostringstream note;
  note << "time: SampleTimeFine (100 us ticks, unwrapped at 2^32) from 0 at the first sample; "
       << "magnetometer scaled by " << o.mag_scale_uT << " uT per normalised unit";
  report.notes.push_back(note.str());
  if (packets.lost)
    report.warnings.push_back(path + ": " + std::to_string(packets.lost) +
                              " packets missing according to PacketCounter");
}

}  // namespace spinpdr::io
