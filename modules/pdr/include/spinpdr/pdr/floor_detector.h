#pragma once
// Floor changes from a barometer: the altitude the pressure gives, smoothed, and the moves of
// it by about a storey that end on a level. Pure functions over a whole recording.
#include <vector>

#include "spinpdr/config/ini.h"
#include "spinpdr/core/pressure.h"

namespace spinpdr::pdr {

/// [floors]: how a walk's barometer is read as floors.
struct FloorParams {
  /// Floor to floor [m]. Homes have 2.7-3 m, offices 3.5-4.5 m; 3.5 m counts a move of one
  /// storey right from 2.1 to 5.2 m and a move of two from 5.3 to 8.7 m (two storeys of
  /// 2.7-4.3 m). Set it to the building's when known.
  double storey_height_m = 3.5;
  /// A settled move of at least this many storeys from the current level is a floor change
  /// (of round(move / storey) floors, at least one). Half a storey apart would be a landing;
  /// 0.6 keeps a landing halfway up a flight from counting.
  double change_fraction = 0.6;
  /// A settled altitude within this many storeys of the current level is that level, which
  /// then follows it: the weather moves the pressure by up to 1 hPa an hour (9 m), slowly.
  double level_fraction = 0.25;
  /// The altitude is the mean over this centred window [s]: 0.1 hPa of sensor noise (0.9 m)
  /// becomes 0.15 m at 10 Hz, and a flight of stairs (10-30 s) keeps its shape.
  double smooth_s = 4.0;
  /// Settled: the smoothed altitude spans at most settle_band_m over settle_s, i.e. it climbs
  /// at under 0.1 m/s; on stairs it climbs 0.2-0.4 m/s, in a lift about 1 m/s.
  double settle_s = 5.0;       ///< [s]
  double settle_band_m = 0.5;  ///< [m]
  /// The air's temperature in the hypsometric formula [deg C]: indoors. 10 K off makes the
  /// altitude 3.4 % off, far inside change_fraction.
  double air_temperature_c = 20.0;

  static FloorParams load(const config::Ini& ini);  ///< [floors]
};

/// The height of pressure p above pressure p0 [m], by the hypsometric formula
/// dh = -(R T / (g M)) ln(p / p0) for dry air at temperature T. The standard atmosphere's
/// 8.43 m/hPa holds only at sea level at 15 deg C; a building at 300 m, heated to 20 deg C,
/// has 8.8 m/hPa, and the formula costs nothing more.
double altitude_above_m(double p_hpa, double p0_hpa, double air_temperature_c);

/// The mean of the values within window_s / 2 of each one's time (t increasing); window 0
/// returns the values.
std::vector<double> centred_mean(const std::vector<double>& t_s, const std::vector<double>& v,
                                 double window_s);

/// One floor change: the walker moved `to - from` floors, the altitude by altitude_change_m.
struct FloorChange {
  double t_s = 0.0;      ///< when the smoothed altitude crossed halfway between the two levels
  int from = 0, to = 0;  ///< floors relative to the start floor
  /// From one settled level to the next, as the new level settles over 2 settle_s [m].
  double altitude_change_m = 0.0;
};

/// What the barometer says of a walk, one entry per pressure sample.
struct FloorDetection {
  std::vector<double> t_s;
  std::vector<double> altitude_m;  ///< smoothed, above the first sample [m]
  std::vector<int> floor;          ///< relative to the start floor (0, +1, -1, ...)
  std::vector<FloorChange> changes;
};

/// Reads `pressure` as floors: the altitude of each sample above the first, smoothed; a level
/// whenever it settles; a change whenever it settles at least change_fraction storeys from the
/// current level. The current level follows every settled altitude within level_fraction
/// storeys of it (drift); between the two fractions (a landing, a mezzanine) it stays put.
/// A climb slower than settle_band_m per settle_s (a long ramp) is taken as drift. The
/// recording's end is a level whether or not it settled: the mean of its last settle_s.
FloorDetection detect_floors(const core::PressureSeries& pressure, const FloorParams& params);

/// The floor at t_s (relative to the start floor; 0 before the first change).
int floor_at(const std::vector<FloorChange>& changes, double t_s);

}  // namespace spinpdr::pdr
