#include "spinpdr/pipeline/floors.h"

#include <iomanip>
#include <sstream>

#include "spinpdr/io/text_files.h"

namespace spinpdr::pipeline {
namespace {

void write_floors_txt(const std::string& path, const pdr::FloorDetection& d,
                      const std::string& comment) {
  std::ostringstream o;
  // 0.1 ms and 1 mm: finer than the barometer's 10 Hz and its noise.
  o << comment << "# t_s floor altitude_m\n" << std::fixed;
  for (std::size_t i = 0; i < d.t_s.size(); ++i)
    o << std::setprecision(4) << d.t_s[i] << ' ' << d.floor[i] << ' ' << std::setprecision(3)
      << d.altitude_m[i] << '\n';
  io::write_file_atomically(path, o.str());
}

}  // namespace

std::optional<bool> floors_agree(const std::vector<pdr::FloorChange>& changes,
                                 const std::vector<core::Waypoint>& waypoints) {
  if (waypoints.empty()) return std::nullopt;
  const auto& w0 = waypoints.front();
  const int base = pdr::floor_at(changes, w0.t_s);
  std::size_t waypoint_changes = 0, barometer_changes = 0;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const auto& w = waypoints[i];
    if (pdr::floor_at(changes, w.t_s) - base != w.floor - w0.floor) return false;
    if (i > 0 && w.floor != waypoints[i - 1].floor) ++waypoint_changes;
  }
  for (const auto& c : changes)
    barometer_changes += c.t_s > w0.t_s && c.t_s <= waypoints.back().t_s;
  return waypoint_changes == barometer_changes;
}

RunFloors detect_run_floors(const RunConfig& config, const core::PressureSeries& pressure,
                            const std::string& out_dir,
                            const std::vector<core::Waypoint>* waypoints) {
  const std::string& file = config.input.pressure;
  RunFloors r;
  r.detection = pdr::detect_floors(pressure, config.floors);
  auto& m = r.metrics;
  m.pressure = file;
  m.samples = pressure.size();
  m.storey_height_m = config.floors.storey_height_m;
  for (const auto& c : r.detection.changes)
    m.changes.push_back({c.t_s, c.from, c.to, c.altitude_change_m});
  if (waypoints) m.waypoints_agree = floors_agree(r.detection.changes, *waypoints);
  std::ostringstream comment;
  comment << "# spinpdr floors of run " << config.name << " from the barometer in " << file
          << "\n# floor: relative to the start floor ([floors] storey_height_m = "
          << config.floors.storey_height_m << " m); altitude_m: smoothed, above the first sample\n";
  write_floors_txt(out_dir + "/floors.txt", r.detection, comment.str());
  return r;
}

}  // namespace spinpdr::pipeline
