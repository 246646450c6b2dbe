#include "spinpdr/sim/scenario.h"

#include <Eigen/LU>

#include <cmath>
#include <stdexcept>

#include "spinpdr/config/section.h"

namespace spinpdr::sim {
namespace {

using config::ConfigError;
using config::Ini;
using config::Section;
constexpr double kInf = std::numeric_limits<double>::infinity();

[[noreturn]] void fail(const Ini& ini, const std::string& section, const std::string& key,
                       const std::string& why) {
  const auto* v = ini.find(section, key);
  const std::string where = v ? v->origin : ini.section_origin(section);
  throw ConfigError(where + ": [" + section + "] " + key + ": " + why);
}

// A list of exactly `n` numbers (n = 0: any even count, read as x, y pairs elsewhere).
bool get_numbers(Section& s, const Ini& ini, const std::string& key, std::size_t n,
                 std::vector<double>& out) {
  if (!s.get_list(key, out)) return false;
  if (n > 0 && out.size() != n)
    fail(ini, s.name(), key,
         "expected " + std::to_string(n) + " numbers, found " + std::to_string(out.size()));
  return true;
}

// `out` holds the default, which the key reference shows, unless it only stands for "not
// given" (`shown` false).
bool get_vector3(Section& s, const Ini& ini, const std::string& key, Eigen::Vector3d& out,
                 bool shown = true) {
  std::vector<double> v;
  if (shown) v = {out.x(), out.y(), out.z()};
  if (!get_numbers(s, ini, key, 3, v)) return false;
  out = Eigen::Vector3d(v[0], v[1], v[2]);
  return true;
}

bool get_points(Section& s, const Ini& ini, const std::string& key, std::size_t min_points,
                std::vector<Eigen::Vector2d>& out) {
  std::vector<double> v;
  if (!s.get_list(key, v)) return false;
  if (v.size() % 2 != 0 || v.size() < 2 * min_points)
    fail(ini, s.name(), key,
         "expected at least " + std::to_string(min_points) + " x, y pairs, found " +
             std::to_string(v.size()) + " numbers");
  out.clear();
  for (std::size_t k = 0; k < v.size(); k += 2) out.emplace_back(v[k], v[k + 1]);
  return true;
}

void load_scenario_section(const Ini& ini, Scenario& sc) {
  Section s(ini, "scenario");
  s.get("description", sc.description);
  int seed = static_cast<int>(sc.seed);
  if (s.get("seed", seed, 0)) sc.seed = static_cast<std::uint64_t>(seed);
  s.get("start_time_s", sc.timeline.start_time_s, 0.0, 4102444800.0);
  s.get("rate_hz", sc.rate_hz, 10.0, 2000.0);
  s.get("stand_before_spin_s", sc.timeline.stand_before_spin_s, 0.0, 600.0);
  s.get("stand_after_spin_s", sc.timeline.stand_after_spin_s, 0.0, 600.0);
  s.get("stand_after_walk_s", sc.timeline.stand_after_walk_s, 0.0, 600.0);
  s.get("walking_bouts", sc.timeline.walking_bouts, 1, 100);
  s.get("stand_between_bouts_s", sc.timeline.stand_between_bouts_s, 0.0, 600.0);
  s.finish();
}

void load_sensor(const Ini& ini, SensorParams& p) {
  Section s(ini, "sensor");
  const std::vector<std::string> axes{"+x", "-x", "+y", "-y", "+z", "-z"};
  s.get_choice("up_axis", p.up_axis, axes);
  s.get_choice("forward_axis", p.forward_axis, axes);
  s.get("mounting_yaw_deg", p.mounting_yaw_deg, -180.0, 180.0);
  get_vector3(s, ini, "lever_arm_m", p.lever_arm_m);
  if (p.lever_arm_m.norm() > 1.0) fail(ini, "sensor", "lever_arm_m", "longer than 1 m");
  s.get("height_m", p.height_m, 0.3, 2.5);
  s.finish();
  try {
    sensor_to_torso(p);
  } catch (const std::invalid_argument& e) {
    fail(ini, "sensor", "forward_axis", e.what());
  }
}

void load_walker(const Ini& ini, WalkerParams& p) {
  Section s(ini, "walker");
  s.get("step_length_m", p.step_length_m, 0.2, 1.5);
  s.get("step_length_sd_m", p.step_length_sd_m, 0.0, 0.3);
  s.get("step_period_s", p.step_period_s, 0.3, 1.5);
  s.get("step_period_sd_s", p.step_period_sd_s, 0.0, 0.2);
  s.get("bounce_mps2_per_m", p.bounce_mps2_per_m, 0.0, 20.0);
  s.get("bounce_harmonic2", p.bounce_harmonic2, 0.0, 0.2);
  s.get("speed_swing", p.speed_swing, 0.0, 0.5);
  s.get("lateral_sway_m", p.lateral_sway_m, 0.0, 0.15);
  s.get("yaw_sway_deg", p.yaw_sway_deg, 0.0, 20.0);
  s.get("pitch_sway_deg", p.pitch_sway_deg, 0.0, 15.0);
  s.get("roll_sway_deg", p.roll_sway_deg, 0.0, 15.0);
  s.get("lean_deg", p.lean_deg, -20.0, 30.0);
  s.get("max_turn_rate_dps", p.max_turn_rate_dps, 0.0, 1000.0);
  s.finish();
}

void load_spin(const Ini& ini, SpinParams& p) {
  Section s(ini, "spin");
  s.get("turns", p.turns, 0, 20);
  std::string direction = p.counter_clockwise ? "ccw" : "cw";
  s.get_choice("direction", direction, {"ccw", "cw"});
  p.counter_clockwise = direction == "ccw";
  s.get("turn_period_s", p.turn_period_s, 0.5, 20.0);
  s.get("ramp_s", p.ramp_s, 0.1, 10.0);
  s.get("rate_wobble", p.rate_wobble, 0.0, 0.5);
  s.get("tilt_wobble_deg", p.tilt_wobble_deg, 0.0, 15.0);
  s.get("tilt_wobble_hz", p.tilt_wobble_hz, 0.0, 5.0);
  s.get("bob_m", p.bob_m, 0.0, 0.05);
  s.get("bob_hz", p.bob_hz, 0.0, 5.0);
  s.finish();
  if (p.turns > 0 && p.turns * p.turn_period_s < p.ramp_s)
    fail(ini, "spin", "ramp_s", "longer than the turns take at the sustained rate");
}

void load_timing(const Ini& ini, TimingParams& p) {
  Section s(ini, "timing");
  s.get("jitter_sd_s", p.jitter_sd_s, 0.0, 0.1);
  s.get("drop_fraction", p.drop_fraction, 0.0, 0.5);
  s.finish();
}

void load_route(const Ini& ini, RouteParams& p) {
  Section s(ini, "route");
  const bool has_waypoints = get_points(s, ini, "waypoints_m", 2, p.waypoints_m);
  const bool has_map = s.get_path("map", p.map_path);
  const bool has_stops = get_points(s, ini, "stops_m", 2, p.stops_m);
  s.get("closed", p.closed);
  s.get("laps", p.laps, 1, 1000);
  s.get("corner_radius_m", p.corner_radius_m, 0.0, 50.0);
  double length = 0.0;
  if (s.get("length_m", length, 1.0, 1e6)) p.length_m = length;
  s.get("clearance_m", p.planner.clearance_m, 0.05, 5.0);
  s.get("preferred_clearance_m", p.planner.preferred_clearance_m, 0.0, 10.0);
  s.get("free_threshold", p.planner.free_threshold, 0.5, 0.99);
  s.finish();
  p.planner.corner_radius_m = p.corner_radius_m;
  if (has_waypoints == has_map)
    fail(ini, "route", has_map ? "map" : "waypoints_m",
         "give either waypoints_m or map (with stops_m), not both or neither");
  if (has_map && !has_stops) fail(ini, "route", "map", "a map route needs stops_m");
  if (!has_map && has_stops) fail(ini, "route", "stops_m", "stops_m needs a map");
  if (p.laps > 1 && !p.closed) fail(ini, "route", "laps", "laps > 1 needs closed = true");
  if (has_map && p.length_m) fail(ini, "route", "length_m", "cannot scale a floor-plan route");
}

void load_noise(const Ini& ini, NoiseParams& p) {
  Section s(ini, "noise");
  std::string profile = p.profile;
  s.get_choice("profile", profile, {"ellipse_n", "phone_mems", "none"});
  p = noise_profile(profile);
  s.get("acc_noise_mps2", p.acc_noise_mps2, 0.0, 5.0);
  s.get("acc_bias_sd_mps2", p.acc_bias_sd_mps2, 0.0, 5.0);
  p.acc_bias_given = get_vector3(s, ini, "acc_bias_mps2", p.acc_bias_mps2, false);
  s.get("gyro_noise_degps", p.gyro_noise_degps, 0.0, 50.0);
  s.get("gyro_bias_sd_degps", p.gyro_bias_sd_degps, 0.0, 50.0);
  p.gyro_bias_given = get_vector3(s, ini, "gyro_bias_degps", p.gyro_bias_degps, false);
  s.get("gyro_bias_walk_degps_per_sqrt_s", p.gyro_bias_walk_degps_per_sqrt_s, 0.0, 5.0);
  s.get("mag_noise_uT", p.mag_noise_uT, 0.0, 50.0);
  s.finish();
}

void load_magnetic(const Ini& ini, MagneticParams& p) {
  Section s(ini, "magnetic");
  s.get("intensity_uT", p.intensity_uT, 1.0, 100.0);
  s.get("inclination_deg", p.inclination_deg, -90.0, 90.0);
  s.get("declination_deg", p.declination_deg, -180.0, 180.0);
  get_vector3(s, ini, "hard_iron_uT", p.iron.hard_iron_uT);
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> shown = p.iron.soft_iron;
  std::vector<double> m(shown.data(), shown.data() + 9);  // the default, for the key reference
  if (get_numbers(s, ini, "soft_iron", 9, m)) {
    p.iron.soft_iron = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.data());
    if (std::abs(p.iron.soft_iron.determinant()) < 1e-3)
      fail(ini, "magnetic", "soft_iron", "the matrix is (nearly) singular");
  }
  s.finish();
}

void load_anomalies(const Ini& ini, AnomalyParams& p) {
  Section s(ini, "anomalies");
  for (int k = 1; k <= 32; ++k) {
    std::vector<double> v;
    if (!get_numbers(s, ini, "dipole_" + std::to_string(k), 6, v)) continue;
    p.dipoles.push_back({{v[0], v[1], v[2]}, {v[3], v[4], v[5]}});
  }
  s.get("random_count", p.random_count, 0, 1000);
  s.get("random_moment_Am2", p.random_moment_Am2, 0.0, 1e4);
  std::vector<double> range;
  if (get_numbers(s, ini, "random_offset_m", 2, range)) {
    if (!(0.1 <= range[0] && range[0] <= range[1]))
      fail(ini, "anomalies", "random_offset_m", "needs 0.1 <= min <= max");
    p.random_offset_min_m = range[0], p.random_offset_max_m = range[1];
  }
  if (get_numbers(s, ini, "random_height_m", 2, range)) {
    if (!(range[0] <= range[1])) fail(ini, "anomalies", "random_height_m", "needs min <= max");
    p.random_height_min_m = range[0], p.random_height_max_m = range[1];
  }
  s.get("keep_clear_of_start_m", p.keep_clear_of_start_m, 0.0, 1e4);
  s.finish();
}

}  // namespace

Scenario load_scenario(const Ini& ini) {
  ini.check_sections({"scenario", "sensor", "walker", "spin", "route", "noise", "magnetic",
                      "anomalies", "timing"});
  if (!ini.has_section("route")) throw ConfigError(ini.name() + ": no [route] section");
  Scenario sc;
  sc.file = ini.name();
  load_scenario_section(ini, sc);
  load_sensor(ini, sc.sensor);
  load_walker(ini, sc.walker);
  load_spin(ini, sc.spin);
  load_route(ini, sc.route);
  load_noise(ini, sc.noise);
  load_magnetic(ini, sc.magnetic);
  load_anomalies(ini, sc.anomalies);
  load_timing(ini, sc.timing);
  return sc;
}

Scenario load_scenario_file(const std::string& path) {
  return load_scenario(Ini::load(path));
}

}  // namespace spinpdr::sim
