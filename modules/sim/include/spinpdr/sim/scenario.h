#pragma once
#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "spinpdr/config/ini.h"
#include "spinpdr/sim/floorplan.h"
#include "spinpdr/sim/gait.h"
#include "spinpdr/sim/imu_errors.h"
#include "spinpdr/sim/magnetic.h"
#include "spinpdr/sim/spin.h"
#include "spinpdr/sim/walker.h"

namespace spinpdr::sim {

/// Where the walker goes ([route]): a polyline of waypoints, or stops on a floor plan.
struct RouteParams {
  std::vector<Eigen::Vector2d> waypoints_m;  ///< world ENU [m]
  std::string map_path;                      ///< occupancy grid (absolute); empty: waypoints
  std::vector<Eigen::Vector2d> stops_m;      ///< with a map: start, then places to visit
  bool closed = false;                       ///< return to the first point
  int laps = 1;                              ///< closed routes only: times round
  double corner_radius_m = 1.0;
  std::optional<double> length_m;  ///< scale the waypoints so the walk is this long
  PlannerParams planner;
};

/// Local magnetic anomalies ([anomalies]): explicit dipoles and randomly placed ones.
struct AnomalyParams {
  std::vector<Dipole> dipoles;
  int random_count = 0;
  double random_moment_Am2 = 80.0;  ///< typical moment; each is 0.5 to 1.5 times this
  double random_offset_min_m = 0.8, random_offset_max_m = 2.5;  ///< beside the path
  double random_height_min_m = 0.0, random_height_max_m = 2.5;  ///< above the floor
  double keep_clear_of_start_m = 6.0;  ///< no random dipole nearer the spin than this
};

/// The Earth's field and the sensor's iron ([magnetic]).
struct MagneticParams {
  double intensity_uT = 48.0;
  double inclination_deg = 60.0;
  double declination_deg = 0.0;
  MagnetometerParams iron;
};

/// Timestamp defects ([timing]).
struct TimingParams {
  double jitter_sd_s = 0.0;    ///< stamp noise (the sample itself is taken on time)
  double drop_fraction = 0.0;  ///< share of samples never written
};

/// A complete simulation setup, as read from a scenario INI file.
struct Scenario {
  std::string file;  ///< the INI it came from (for messages)
  std::string description;
  std::uint64_t seed = 1;
  double rate_hz = 100.0;
  TimelineParams timeline;
  SensorParams sensor;
  WalkerParams walker;
  SpinParams spin;
  RouteParams route;
  NoiseParams noise = noise_profile("ellipse_n");
  MagneticParams magnetic;
  AnomalyParams anomalies;
  TimingParams timing;
};

/// Reads every section strictly (unknown sections and keys are errors, with suggestions).
/// Throws config::ConfigError "file:line: [section] key: ...".
Scenario load_scenario(const config::Ini& ini);
Scenario load_scenario_file(const std::string& path);

}  // namespace spinpdr::sim
