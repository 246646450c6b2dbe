#include "spinpdr/pdr/floor_detector.h"

#include <cmath>
#include <cstdint>

#include "spinpdr/config/section.h"
#include "spinpdr/pdr/turn_check.h"

namespace spinpdr::pdr {
namespace {

// Dry air: the gas constant over the molar mass, and standard gravity.
constexpr double kGasConstant_JpmolK = 8.314462618;
constexpr double kAirMolarMass_kgpmol = 0.0289644;
constexpr double kGravity_mps2 = 9.80665;
constexpr double kZeroCelsius_K = 273.15;

// Where the smoothed altitude crossed `mid` last before index `until`, searching back to
// `from`: the change's time, interpolated between the two samples around the crossing.
double crossing_time_s(const FloorDetection& d, std::size_t from, std::size_t until, double mid) {
  const auto side = [&](std::size_t k) { return d.altitude_m[k] >= mid; };
  for (std::size_t k = until; k > from; --k) {
    if (side(k) == side(k - 1)) continue;
    const double a = d.altitude_m[k - 1], b = d.altitude_m[k];
    const double w = (mid - a) / (b - a);
    return d.t_s[k - 1] + w * (d.t_s[k] - d.t_s[k - 1]);
  }
  return d.t_s[until];
}

// How fast the level follows a settled altitude near it, away from a change [s]: the weather
// moves it at most 1 hPa/h (2.4 mm/s), which lags 0.07 m behind; the first second or two of
// a climb, still within the settle band, pull it up by a few centimetres instead of 0.3 m.
constexpr double kLevelFollow_s = 30.0;

// A change of round(move / storey) floors, at least one; `floor` becomes its target.
void add_change(FloorDetection& d, const FloorParams& o, double t_s, double move_m, int& floor) {
  long storeys = std::lround(move_m / o.storey_height_m);
  if (storeys == 0) storeys = move_m > 0 ? 1 : -1;
  d.changes.push_back({t_s, floor, floor + static_cast<int>(storeys), move_m});
  floor += static_cast<int>(storeys);
}

// A recording ends soon after the walker stops, often before the altitude has been still for
// settle_s (the shared two-floor walk ends 4 s after its last flight): the mean of its last
// settle_s is where the walk ended, settled or not, and a move to it of change_fraction
// storeys is a change. A recording cut halfway up a flight counts it from 0.6 of a storey.
void close_last_move(FloorDetection& d, const FloorParams& o, double level_m, std::size_t on_level,
                     int floor) {
  const std::size_t n = d.t_s.size();
  std::size_t first = n;
  double sum = 0.0;
  while (first > 0 && d.t_s[n - 1] - d.t_s[first - 1] <= o.settle_s) sum += d.altitude_m[--first];
  if (first == n || first <= on_level) return;
  const double end_m = sum / static_cast<double>(n - first);
  const double move_m = end_m - level_m;
  if (std::abs(move_m) < o.change_fraction * o.storey_height_m) return;
  add_change(d, o, crossing_time_s(d, on_level, first, level_m + 0.5 * move_m), move_m, floor);
}

// The levels the smoothed altitude settles on, and the changes between them.
void find_changes(FloorDetection& d, const FloorParams& o) {
  double level_m = d.altitude_m.front();
  std::size_t on_level = 0;  // the last sample known to be on the current level
  int floor = 0;
  // Until then the level takes each settled altitude as it is: at the start, and after a
  // change, whose first settled window still holds the smoothed corner at the top.
  double fast_until_s = d.t_s.front() + 2.0 * o.settle_s;
  SlidingExtremes window;
  std::size_t first = 0;  // the oldest sample in the window
  for (std::size_t i = 0; i < d.t_s.size(); ++i) {
    window.push(d.altitude_m[i]);
    while (d.t_s[i] - d.t_s[first] > o.settle_s) ++first;
    window.drop_before(first);
    // The window must span settle_s (less one sample interval) to judge it settled.
    const double span_s = first > 0 ? d.t_s[i] - d.t_s[first - 1] : d.t_s[i] - d.t_s[0];
    if (span_s < o.settle_s || window.max() - window.min() > o.settle_band_m) continue;
    const double settled_m = 0.5 * (window.max() + window.min());
    const double move_m = settled_m - level_m;
    if (std::abs(move_m) >= o.change_fraction * o.storey_height_m) {
      const double mid_m = level_m + 0.5 * move_m;
      add_change(d, o, crossing_time_s(d, std::min(on_level, first), first, mid_m), move_m, floor);
      fast_until_s = d.t_s[i] + 2.0 * o.settle_s;
      level_m = settled_m;
    } else if (std::abs(move_m) > o.level_fraction * o.storey_height_m) {
      continue;  // a landing or a mezzanine: the level stays where it was
    } else if (d.t_s[i] <= fast_until_s) {
      if (!d.changes.empty()) d.changes.back().altitude_change_m += move_m;
      level_m = settled_m;
    } else {
      const double dt_s = i > 0 ? d.t_s[i] - d.t_s[i - 1] : 0.0;
      level_m += std::min(1.0, dt_s / kLevelFollow_s) * move_m;
    }
    on_level = i;
  }
  close_last_move(d, o, level_m, on_level, floor);
}

}  // namespace

FloorParams FloorParams::load(const config::Ini& ini) {
  FloorParams p;
  config::Section s(ini, "floors");
  s.get("storey_height_m", p.storey_height_m, 1.0, 20.0);
  s.get("change_fraction", p.change_fraction, 0.3, 0.95);
  s.get("level_fraction", p.level_fraction, 0.01, 0.9);
  s.get("smooth_s", p.smooth_s, 0.0, 120.0);
  s.get("settle_s", p.settle_s, 0.5, 600.0);
  s.get("settle_band_m", p.settle_band_m, 0.01, 20.0);
  s.get("air_temperature_c", p.air_temperature_c, -60.0, 60.0);
  s.finish();
  if (p.level_fraction >= p.change_fraction) {
    const auto* v = ini.find("floors", "level_fraction");
    throw config::ConfigError((v ? v->origin : ini.section_origin("floors")) +
                              ": [floors] level_fraction (" + std::to_string(p.level_fraction) +
                              ") must be below change_fraction (" +
                              std::to_string(p.change_fraction) + ")");
  }
  return p;
}

double altitude_above_m(double p_hpa, double p0_hpa, double air_temperature_c) {
  const double t_k = air_temperature_c + kZeroCelsius_K;
  return -(kGasConstant_JpmolK * t_k / (kGravity_mps2 * kAirMolarMass_kgpmol)) *
         std::log(p_hpa / p0_hpa);
}

std::vector<double> centred_mean(const std::vector<double>& t, const std::vector<double>& v,
                                 double window_s) {
  std::vector<double> out(v.size());
  const double half_s = 0.5 * window_s;
  std::size_t lo = 0, hi = 0;  // the window is [lo, hi)
  double sum = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    while (hi < v.size() && t[hi] <= t[i] + half_s) sum += v[hi++];
    while (t[lo] < t[i] - half_s) sum -= v[lo++];
    out[i] = sum / static_cast<double>(hi - lo);
  }
  return out;
}

FloorDetection detect_floors(const core::PressureSeries& pressure, const FloorParams& o) {
  FloorDetection d;
  if (pressure.empty()) return d;
  std::vector<double> raw;
  for (const auto& p : pressure) {
    d.t_s.push_back(p.t_s);
    raw.push_back(
        altitude_above_m(p.pressure_hpa, pressure.front().pressure_hpa, o.air_temperature_c));
  }
  d.altitude_m = centred_mean(d.t_s, raw, o.smooth_s);
  find_changes(d, o);
  std::size_t next = 0;
  int floor = 0;
  for (const double t : d.t_s) {
    while (next < d.changes.size() && d.changes[next].t_s <= t) floor = d.changes[next++].to;
    d.floor.push_back(floor);
  }
  return d;
}

int floor_at(const std::vector<FloorChange>& changes, double t_s) {
  int floor = 0;
  for (const auto& c : changes)
    if (c.t_s <= t_s) floor = c.to;
  return floor;
}

}  // namespace spinpdr::pdr
