// What each key of an import INI (`spinpdr import --config`), a scenario INI (`spinpdr sim`)
// and a floor plan's image INI does, from the options structs' comments, their loaders,
// config_ini/import/*.ini and config_ini/scenarios/paper_loop150.ini (which documents every
// scenario key).
#include <string>
#include <utility>

#include "meanings_table.h"

namespace spinpdr::reference::detail {
namespace {

using Entry = std::pair<const char*, const char*>;

const Entry kImport[] = {
    {"ipin.timeline",
     "whose sample times the output uses: auto (the inertial stream with most samples, GYRO on a "
     "tie), ACCE, GYRO or MAGN; others are interpolated"},
    {"ipin.max_gap_s",
     "a stream is not interpolated across a gap longer than this: such samples lack its field"},
    {"ipin.sensor_label", "the IMU label written into the rawlog; must not be empty"},
    {"xsens.mag_scale_uT",
     "microtesla per Xsens normalised magnetometer unit (1.0 = the field at the sensor's "
     "calibration)"},
    {"xsens.sensor_label", "the IMU label written into the rawlog; must not be empty"},
    {"oxford.sensor_label", "the IMU label written into the rawlog; must not be empty"},
    {"csv.delimiter",
     "one character, tab, space, semicolon, comma or whitespace (runs of blanks); not set: comma"},
    {"csv.header",
     "true: the first line read (after skip_lines) names the columns; false: columns "
     "are 0-based indices"},
    {"csv.skip_lines", "lines before the header (or the data) to ignore"},
    {"csv.comment", "lines starting with this are ignored; empty: none"},
    {"csv.time_column", "the time column, by header name or 0-based index; required"},
    {"csv.time_unit", "unit of the time column: s, ms, us or ns"},
    {"csv.acc_columns",
     "the accelerometer's x, y, z columns (names or indices); empty: no accelerometer. One "
     "sensor's columns are required"},
    {"csv.acc_unit", "unit of the accelerometer columns: m/s^2 or g"},
    {"csv.acc_axes",
     "output axes from the columns' axes, e.g. -y, x, z (output x = minus column y); empty: x, "
     "y, z"},
    {"csv.gyr_columns", "the gyroscope's x, y, z columns (names or indices); empty: no gyroscope"},
    {"csv.gyr_unit", "unit of the gyroscope columns: rad/s or deg/s"},
    {"csv.gyr_axes",
     "output axes from the columns' axes, e.g. -y, x, z (output x = minus column y); empty: x, "
     "y, z"},
    {"csv.mag_columns",
     "the magnetometer's x, y, z columns (names or indices); empty: no magnetometer"},
    {"csv.mag_unit", "unit of the magnetometer columns: T, uT, nT or gauss"},
    {"csv.mag_axes",
     "output axes from the columns' axes, e.g. -y, x, z (output x = minus column y); empty: x, "
     "y, z"},
    {"csv.sensor_label", "the IMU label written into the rawlog; must not be empty"},
};

const Entry kScenario[] = {
    {"scenario.description", "free text describing the scenario; not used by the simulation"},
    {"scenario.seed",
     "random seed of the gait, sensor noise, anomalies and timing defects (each its own stream); "
     "--seed overrides it"},
    {"scenario.start_time_s", "UNIX time of the first sample"},
    {"scenario.rate_hz", "IMU sampling rate"},
    {"scenario.stand_before_spin_s", "standing still before the spin"},
    {"scenario.stand_after_spin_s", "standing still between the spin and the walk"},
    {"scenario.stand_after_walk_s", "standing still after the walk"},
    {"scenario.walking_bouts",
     "start-stop walking: the route in this many bouts of equal length, each with its own "
     "starting and closing step"},
    {"scenario.stand_between_bouts_s", "standing still between walking bouts"},
    {"sensor.up_axis", "the sensor axis along the torso's up (the paper's chest mount: +x)"},
    {"sensor.forward_axis",
     "the sensor axis along the torso's forward, perpendicular to up_axis (the paper's chest "
     "mount: +z)"},
    {"sensor.mounting_yaw_deg",
     "yaw of the sensor on the torso: its forward axis points this far left (CCW) of the "
     "torso's; the ground truth excludes it"},
    {"sensor.lever_arm_m",
     "sensor position from the torso pivot, torso axes forward, left, up; not set: 0.12, 0, 0.35 "
     "(a chest sensor)"},
    {"sensor.height_m", "sensor height above the floor when standing (matters for anomalies)"},
    {"walker.step_length_m",
     "mean step length; the walk is scaled so that its steps add up to "
     "the route length exactly"},
    {"walker.step_length_sd_m", "step-to-step standard deviation of the step length"},
    {"walker.step_period_s",
     "mean time from heel strike to heel strike (the starting and closing steps take 1.3 times "
     "as long)"},
    {"walker.step_period_sd_s", "step-to-step standard deviation of the step period"},
    {"walker.bounce_mps2_per_m",
     "vertical acceleration amplitude per metre of step length: |a| peak-to-valley "
     "grows with step length"},
    {"walker.bounce_harmonic2",
     "second harmonic of the vertical displacement relative to the first: sharper heel-strike "
     "peak, flatter valley"},
    {"walker.speed_swing",
     "forward speed oscillation within a step, as a fraction of the mean speed"},
    {"walker.lateral_sway_m", "side-to-side torso sway, once per stride"},
    {"walker.yaw_sway_deg",
     "torso counter-rotation once per stride, for the mean step (grows with "
     "the step)"},
    {"walker.pitch_sway_deg",
     "forward-back rocking once per step, for the mean step (grows with "
     "the step)"},
    {"walker.roll_sway_deg", "side-to-side rocking of the torso, once per stride"},
    {"walker.lean_deg", "constant forward lean of the torso, also when standing"},
    {"walker.max_turn_rate_dps",
     "the fastest the torso turns while walking: sharper curves are walked in shorter (and "
     "more) steps, down to turning on the spot; 0: no bound"},
    {"spin.turns", "full turns in place before walking; 0: no spin"},
    {"spin.direction", "ccw (heading increasing) or cw"},
    {"spin.turn_period_s", "time per turn at the sustained rate"},
    {"spin.ramp_s", "time from rest to the sustained rate, and back"},
    {"spin.rate_wobble", "rate irregularity, as a fraction of the sustained rate, once per turn"},
    {"spin.tilt_wobble_deg", "amplitude of the torso's conical tilt wandering while turning"},
    {"spin.tilt_wobble_hz", "frequency of the tilt wandering while turning"},
    {"spin.bob_m", "amplitude of the vertical bobbing from shuffling the feet"},
    {"spin.bob_hz", "frequency of the vertical bobbing"},
    {"route.waypoints_m",
     "x1, y1, x2, y2, ... (ENU): the walk's polyline, starting at the first; exactly one of "
     "waypoints_m and map"},
    {"route.map",
     "occupancy grid (MRPT .gridmap/.gridmap.gz or ROS .yaml) to plan through with stops_m; "
     "exactly one of waypoints_m and map"},
    {"route.stops_m",
     "with map: x, y pairs, the start then places to visit, joined by A* through free space; "
     "required with map"},
    {"route.closed", "return to the first point at the end"},
    {"route.laps", "times round a closed route; above 1 needs closed = true"},
    {"route.corner_radius_m",
     "corners are rounded with curves of this radius; with a map, the largest, reduced near "
     "walls"},
    {"route.length_m",
     "scale the waypoints about the first so that the walk (all laps, rounded) is this long; not "
     "set: no scaling. Waypoints only"},
    {"route.clearance_m",
     "map routes: the planned path keeps at least this from non-free cells (half on rounded "
     "corners)"},
    {"route.preferred_clearance_m",
     "map routes: cells closer than this to a wall cost more, so the path stays central"},
    {"route.free_threshold",
     "map routes: a cell is free when its probability of being free exceeds this"},
    {"noise.profile",
     "ellipse_n: the paper's SBG Ellipse-N; phone_mems: consumer MEMS; none: ideal. The noise "
     "keys override it; their defaults are ellipse_n's"},
    {"noise.acc_noise_mps2", "accelerometer white noise, standard deviation per sample and axis"},
    {"noise.acc_bias_sd_mps2",
     "standard deviation of the accelerometer bias drawn per axis (unless acc_bias_mps2 is given)"},
    {"noise.acc_bias_mps2",
     "the accelerometer bias as x, y, z; not set: drawn per axis with acc_bias_sd_mps2"},
    {"noise.gyro_noise_degps", "gyroscope white noise, standard deviation per sample and axis"},
    {"noise.gyro_bias_sd_degps",
     "standard deviation of the gyro bias drawn per axis (unless gyro_bias_degps is given)"},
    {"noise.gyro_bias_degps",
     "the gyro bias as x, y, z; not set: drawn per axis with gyro_bias_sd_degps"},
    {"noise.gyro_bias_walk_degps_per_sqrt_s", "random walk of the gyro bias"},
    {"noise.mag_noise_uT", "magnetometer white noise, standard deviation per sample and axis"},
    {"magnetic.intensity_uT", "total intensity of the Earth's field"},
    {"magnetic.inclination_deg", "inclination of the Earth's field, positive down"},
    {"magnetic.declination_deg", "declination of the Earth's field, positive east of north"},
    {"magnetic.hard_iron_uT", "the sensor's hard-iron offset h in sensor axes; not set: 0, 0, 0"},
    {"magnetic.soft_iron",
     "the sensor's soft-iron matrix S, 9 numbers row-major (it reads m = S B + h, sensor axes); "
     "not set: the identity"},
    {"anomalies.random_count",
     "random dipoles placed beside the path (random direction), none within "
     "keep_clear_of_start_m of the start"},
    {"anomalies.random_moment_Am2",
     "typical moment of a random dipole; each is 0.5 to 1.5 times this"},
    {"anomalies.random_offset_m",
     "min, max distance of a random dipole from the path (0.1 <= min <= max); not set: 0.8, 2.5"},
    {"anomalies.random_height_m",
     "min, max height of a random dipole above the floor; not set: 0, 2.5"},
    {"anomalies.keep_clear_of_start_m", "no random dipole nearer the start (the spin) than this"},
    {"timing.jitter_sd_s",
     "timestamp noise: the sample is taken on time, its stamp is off (clipped to 0.45 of a sample "
     "period)"},
    {"timing.drop_fraction", "share of samples never written"},
};

const Entry kMap[] = {
    {"map.image",
     "the floor plan image, relative to the INI: white is free, black is wall; required"},
    {"map.resolution_m", "size of one image pixel; required"},
    {"map.origin_x_m", "world x of the image's lower-left corner (the ROS convention)"},
    {"map.origin_y_m", "world y of the image's lower-left corner (the ROS convention)"},
};

// The scenario loader reads dipole_1 .. dipole_32: one meaning for all of them.
constexpr int kDipoles = 32;

}  // namespace

void add_other_meanings(Meanings& all) {
  for (const auto& [key, meaning] : kImport) add_meaning(all, IniKind::import, key, meaning);
  for (const auto& [key, meaning] : kScenario) add_meaning(all, IniKind::scenario, key, meaning);
  for (int k = 1; k <= kDipoles; ++k)
    add_meaning(all, IniKind::scenario, "anomalies.dipole_" + std::to_string(k),
                "a point dipole (steel, a radiator): x_m, y_m, z_m, moment east, north, up [A "
                "m^2]; not set: none");
  for (const auto& [key, meaning] : kMap) add_meaning(all, IniKind::map, key, meaning);
}

}  // namespace spinpdr::reference::detail
