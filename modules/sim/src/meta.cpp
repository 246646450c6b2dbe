#include "meta.h"

#include <cmath>
#include <filesystem>

#include "spinpdr/core/angles.h"
#include "spinpdr/core/units.h"

namespace spinpdr::sim {
namespace {

using nlohmann::json;

json vec(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}
json vec(const Eigen::Vector2d& v) {
  return json::array({v.x(), v.y()});
}
json row_major(const Eigen::Matrix3d& m) {
  json a = json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a.push_back(m(r, c));
  return a;
}
std::string base(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

json noise_json(const Scenario& sc, const ImuErrorModel& errors) {
  const auto& n = sc.noise;
  return {{"profile", n.profile},
          {"acc_noise_mps2", n.acc_noise_mps2},
          {"acc_bias_mps2", vec(errors.acc_bias_mps2())},
          {"gyro_noise_degps", n.gyro_noise_degps},
          {"gyro_bias_radps", vec(errors.initial_gyro_bias_radps())},
          {"gyro_bias_walk_degps_per_sqrt_s", n.gyro_bias_walk_degps_per_sqrt_s},
          {"mag_noise_uT", n.mag_noise_uT}};
}

json mounting_json(const Scenario& sc, const Walker& w) {
  const auto& s = sc.sensor;
  return {
      {"up_axis", s.up_axis},
      {"forward_axis", s.forward_axis},
      {"mounting_yaw_deg", s.mounting_yaw_deg},
      {"lever_arm_m", vec(s.lever_arm_m)},
      {"height_m", s.height_m},
      {"lean_deg", sc.walker.lean_deg},
      // The mounting yaw turns about the leaning torso's up axis; seen from above (what a
      // tilt-compensated heading of the sensor's forward axis shows) it is a little larger.
      {"forward_axis_yaw_offset_deg", std::atan(std::tan(s.mounting_yaw_deg * core::kDegToRad) /
                                                std::cos(sc.walker.lean_deg * core::kDegToRad)) /
                                          core::kDegToRad},
      {"sensor_to_torso", row_major(w.sensor_to_torso_rotation())}};
}

json route_json(const Scenario& sc, const Walker& w) {
  const auto& r = sc.route;
  json out = {{"source", r.map_path.empty() ? "waypoints" : base(r.map_path)},
              {"closed", r.closed},
              {"laps", r.laps},
              {"start_m", vec(w.path().at(0.0).p_m)},
              {"end_m", vec(w.path().at(w.path().length_m()).p_m)},
              {"vertices_m", json::array()}};
  for (const auto& v : w.path().vertices()) out["vertices_m"].push_back(vec(v));
  return out;
}

json anomalies_json(const MagneticWorld& field) {
  json out = json::array();
  for (const auto& d : field.dipoles)
    out.push_back({{"position_m", vec(d.position_m)}, {"moment_Am2", vec(d.moment_Am2)}});
  return out;
}

}  // namespace

json make_meta(const Scenario& sc, const World& world, const ImuErrorModel& errors,
               std::uint64_t samples, std::uint64_t dropped, const SimFiles& files) {
  const Walker& w = *world.walker;
  const auto& m = sc.magnetic;
  json meta = {
      {"generator", "spinpdr sim"},
      {"scenario", base(sc.file)},
      {"seed", sc.seed},
      {"rate_hz", sc.rate_hz},
      {"samples", samples},
      {"dropped_samples", dropped},
      {"start_time_s", w.start_s()},
      {"end_time_s", w.end_s()},
      {"distance_m", w.walk_distance_m()},
      {"steps", w.steps().size()},
      {"turns", sc.spin.turns},
      {"spin_direction", sc.spin.counter_clockwise ? "ccw" : "cw"},
      {"spin_window_s", json::array({w.spin_start_s(), w.spin_end_s()})},
      {"walk_start_s", w.walk_start_s()},
      {"walk_end_s", w.walk_end_s()},
      {"hard_iron", vec(m.iron.hard_iron_uT)},
      {"soft_iron", row_major(m.iron.soft_iron)},
      {"earth_field",
       {{"intensity_uT", m.intensity_uT},
        {"inclination_deg", m.inclination_deg},
        {"declination_deg", m.declination_deg},
        {"enu_uT", vec(world.field.earth_uT)}}},
      {"gyro_bias_radps", vec(errors.initial_gyro_bias_radps())},
      {"noise_profile", sc.noise.profile},
      {"noise", noise_json(sc, errors)},
      {"mounting", mounting_json(sc, w)},
      {"route", route_json(sc, w)},
      {"anomalies", anomalies_json(world.field)},
      {"timing",
       {{"jitter_sd_s", sc.timing.jitter_sd_s}, {"drop_fraction", sc.timing.drop_fraction}}},
      {"gravity_mps2", core::kStandardGravity_mps2},
      {"units", "hard_iron uT in sensor axes; soft_iron row-major, m = S (R^T B) + h"},
      {"step_event",
       "heel strike: the torso's lowest point, where its vertical acceleration peaks"},
      {"files",
       {{"rawlog", base(files.rawlog)},
        {"ground_truth", base(files.ground_truth)},
        {"steps", base(files.steps)}}}};
  return meta;
}

}  // namespace spinpdr::sim
