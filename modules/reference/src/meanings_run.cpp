// What each key of a run INI (`spinpdr run`, and its batches) does, from the options structs'
// comments, their loaders and config_ini/demo.ini. One short line each: docs/ini-reference.md
// shows it beside the key's default, range and unit.
#include <utility>

#include "meanings_table.h"

namespace spinpdr::reference::detail {
namespace {

using Entry = std::pair<const char*, const char*>;

const Entry kInput[] = {
    {"batch.runs",
     "the runs of a batch, each defined by its [run.NAME] section (output folder OUT/NAME); "
     "exactly one of runs and rawlogs"},
    {"batch.rawlogs",
     "a glob (relative to the INI): one run per matching file, sorted, named after its stem; "
     "exactly one of runs and rawlogs"},
    {"batch.skip_missing",
     "true: a run whose input file does not exist is listed with status \"skipped\" instead of "
     "failing"},
    {"input.rawlog",
     "the MRPT rawlog (gzip or plain) with CObservationIMU to read; required unless source is "
     "given"},
    {"input.source",
     "a recording in another format, converted by importer into OUT/NAME/NAME.rawlog first; "
     "excludes rawlog"},
    {"input.importer", "the format of source: csv, ipin, xsens or oxford; required with source"},
    {"input.import_config",
     "the importer's INI (as `spinpdr import --config`); empty: the importer's defaults (csv "
     "needs one); only with source"},
    {"input.ground_truth",
     "`t x y phi` track to judge against; empty: `<rawlog stem>_gt.txt` beside the rawlog when "
     "it exists, else none"},
    {"input.true_steps",
     "`t_s [length_m]` true steps (from the walk's start) the detected count is compared with; "
     "empty: `<rawlog stem>_steps.txt` beside the rawlog when it exists"},
    {"input.waypoints",
     "`t x y floor` waypoints for waypoint errors; empty: `<rawlog stem>_waypoints.txt` beside "
     "the rawlog when it exists"},
    {"input.sensor_label", "the IMU label to read; empty: the first IMU label in the rawlog"},
    {"input.pressure",
     "barometer file (t_s pressure_hpa) for the floor detector; empty: <rawlog stem>_pressure.txt "
     "beside the rawlog when it exists"},
    {"input.true_distance_m",
     "the distance walked, when measured and there is no truth: distances are judged against "
     "it; 0: unknown. Does not make the walk a loop"},
    {"sensor.up_axis",
     "the signed sensor axis pointing up on the body (the paper's chest mount: +x)"},
    {"sensor.forward_axis",
     "the signed sensor axis pointing forward; must be perpendicular to up_axis (the paper's "
     "chest mount: +z)"},
    {"sensor.declination_deg",
     "magnetic declination, east of north positive: turns every magnetic heading to true north "
     "(matters against a true-north reference)"},
    {"step_detection.method",
     "paper: fixed threshold min_peak_mps2; adaptive: running mean plus adaptive_sigmas standard "
     "deviations, for hand-held phones"},
    {"step_detection.lowpass_hz", "low-pass cut-off applied to |a| before peak detection"},
    {"step_detection.min_peak_mps2",
     "paper method: a step is a local maximum of the low-passed |a| above this"},
    {"step_detection.min_interval_s", "a step comes at least this long after the previous one"},
    {"step_detection.adaptive_window_s",
     "adaptive method: time constant of the running mean and deviation of the low-passed |a|"},
    {"step_detection.adaptive_sigmas",
     "adaptive method: the threshold is the running mean plus this many running standard "
     "deviations"},
    {"step_detection.min_prominence_mps2",
     "adaptive method: a peak must rise this far above the valley before it"},
    {"step_length.model",
     "linear: the paper's eq. 5, L = k (|a|max - |a|min); weinberg: L = weinberg_k (|a|max - "
     "|a|min)^(1/4)"},
    {"step_length.k",
     "linear model's constant [m per m/s^2]; the paper's 0.052 fits its own sensor and "
     "filtering, fit k for yours"},
    {"step_length.weinberg_k", "Weinberg model's constant K [m / (m/s^2)^(1/4)]"},
    {"step_length.edge_steps",
     "bounded: the first and last step of each walking bout are capped at the median of their "
     "three nearest steps; raw: as modelled"},
    {"heading.algorithms",
     "heading algorithms to run in one pass: spincal, magnetic, rotvec, heuristic, madgwick, "
     "mahony, spincal3d, fused, smoothed, gridded, live, truth"},
    {"heading.reference",
     "the algorithm the others' heading differences (the paper's Table 2) are measured from; "
     "counts only when listed in algorithms; not smoothed or gridded"},
};

const Entry kCalibration[] = {
    {"spin_calibration.start_s",
     "start of the spin window, seconds from the first sample, overriding the detection; with "
     "end_s. Not set: the spin is detected"},
    {"spin_calibration.end_s",
     "end of the spin window, seconds from the first sample, after start_s; with start_s. Not "
     "set: the spin is detected"},
    {"spin_calibration.min_rate_dps", "a spin's smoothed rate about the up axis stays above this"},
    {"spin_calibration.edge_rate_dps",
     "the spin window is widened to where the rate falls below this, so the ramps count; "
     "at most min_rate_dps"},
    {"spin_calibration.min_turns", "a spin turns at least this many times 360 deg over its window"},
    {"spin_calibration.min_duration_s",
     "a spin's rate stays above min_rate_dps at least this long"},
    {"spin_calibration.smoothing_s",
     "length of the centred moving average of the rate used for detection; 0: none"},
    {"spin_calibration.min_coverage_deg",
     "the ellipse fit needs the field to cover this many degrees around its centre"},
    {"spin_calibration.max_residual_pct",
     "an ellipse fit whose radial residual exceeds this share of the radius is rejected"},
    {"spin_calibration.fallback",
     "without a spin or its fit, auto: spincal takes the horizontal part of the 3-D calibration "
     "(or the sensor's own) with a warning; none: spincal fails"},
    {"walk_start.min_steps",
     "walking starts with the first bout of at least this many steps after the calibration"},
    {"walk_start.max_gap_s",
     "steps of a bout are at most this far apart (a missed step doubles a gap)"},
    {"walk_start.lead_s", "the walk starts this long before the bout's first step"},
    {"heuristic.directions",
     "dominant directions of the building: 4 (every 90 deg) or 8 (every 45 deg)"},
    {"heuristic.grid_deg",
     "orientation of the dominant directions, CCW from east [deg]; auto: the heading of the first "
     "straight stretch"},
    {"heuristic.block_s", "the heading is averaged over blocks this long (about a stride)"},
    {"heuristic.straight_threshold_deg",
     "walking is straight while consecutive block means differ by less than this"},
    {"heuristic.max_error_deg",
     "farther than this from every dominant direction is a real diagonal: no correction"},
    {"heuristic.gain", "share of the heading error removed per straight block"},
    {"heuristic.rate_gain",
     "share of the heading error fed into the drift-rate estimate per block"},
    {"madgwick.beta", "Madgwick's gradient-descent gain [rad/s]; 0.005 is the paper's value"},
    {"madgwick.initial",
     "levelled: start from the first accelerometer and magnetometer samples; identity: from the "
     "identity quaternion"},
    {"mahony.kp", "Mahony's proportional gain [rad/s]; 0.03 is the paper's value"},
    {"mahony.ki", "Mahony's integral gain [rad/s^2]; 0: no integral term"},
    {"mahony.initial",
     "levelled: start from the first accelerometer and magnetometer samples; identity: from the "
     "identity quaternion"},
    {"spincal3d.gravity_tau_s",
     "time constant of the accelerometer low-pass that gives gravity for tilt compensation"},
    {"spincal3d.window",
     "samples the 3-D calibration fits: auto (start_s/end_s, else the spin, else the calibration "
     "motion, else before walking), spin, motion or before_walk"},
    {"spincal3d.motion_rate_dps",
     "the calibration motion is the first stretch where the smoothed |w| exceeds this"},
    {"spincal3d.motion_smoothing_s", "length of the centred moving average of |w| for the motion"},
    {"spincal3d.motion_gap_s", "the calibration motion ends after this long below motion_rate_dps"},
    {"spincal3d.motion_min_duration_s",
     "shorter stretches above motion_rate_dps are walking turns, not a calibration motion"},
    {"spincal3d.jump_uT",
     "a field change between samples not explained by the rotation by more than this is a "
     "re-calibration: the fit uses samples after the last one"},
    {"spincal3d.jump_skip_s", "the fit also skips this long after such a jump"},
    {"spincal3d.max_residual_pct",
     "an ellipsoid fit whose radial residual exceeds this share of the radius is rejected"},
    {"spincal3d.min_thickness_ratio", "flatter point sets are planar: no 3-D fit"},
    {"spincal3d.fallback",
     "with no or a rejected fit, auto: the sensor's own calibration or the fit, whichever keeps "
     "|h| steadier; factory: the sensor's own; none: fail"},
};

const Entry kFused[] = {
    {"fused.gravity_tau_s",
     "time constant of the accelerometer low-pass that gives gravity, as [spincal3d]"},
    {"fused.max_norm_deviation_pct",
     "disturbance gate: the field's norm must stay within this share of the calibration's"},
    {"fused.max_dip_deviation_deg",
     "disturbance gate: the field's dip must stay within this of its value"},
    {"fused.mag_noise_deg", "standard deviation of one magnetic heading in the Kalman filter"},
    {"fused.heading_noise_deg_per_sqrt_s",
     "heading random walk of the bias-corrected gyro: what remains of the bias "
     "between still periods"},
    {"fused.rate_noise_pct",
     "further heading variance per rotation: gyro scale, axis and tilt errors as this share of "
     "the rotation rate"},
    {"fused.innovation_gate_sigma",
     "an accepted field must agree with the prediction within this many standard deviations; 0: "
     "no innovation gate"},
    {"fused.reacquire_s",
     "a field passing norm and dip but failing the innovation gate this long restarts the "
     "filter from it"},
    {"fused.turn_window_s",
     "turn gate: the magnetic heading's turn is compared with the gyro's over this window; 0: no "
     "turn gate"},
    {"fused.max_turn_mismatch_deg",
     "turn gate: the field is disturbed where the two turns differ by more than this"},
    {"fused.turn_smoothing_s", "turn gate: time constant of the low-pass of the turn difference"},
    {"fused.turn_holdoff_s",
     "a field corrects only with no turn mismatch this long before and after it, so corrections "
     "come this late"},
    {"fused.still_window_s", "stillness, when the gyro bias is learnt, is judged over this long"},
    {"fused.still_acc_std_mps2", "still: the standard deviation of |a| is below this"},
    {"fused.still_gyr_std_dps", "still: the standard deviation of every gyro axis is below this"},
    {"fused.still_max_rate_dps",
     "still: the mean rate is below this too (a steady turn has no spread)"},
    {"fused.bias_tau_s",
     "the gyro bias is the mean of the still samples until they span this long, then a low-pass of "
     "this time constant"},
    {"smoothed.huber_deg",
     "residuals beyond this get Huber weights, so disturbed stretches pull the offset line less"},
    {"smoothed.drift", "fit a constant drift rate too (the gyro bias left after standing)"},
    {"smoothed.max_rate_hz",
     "magnetic headings kept for the fit at most this often: the memory grows with the walk at "
     "this rate"},
    {"smoothed.standing_ratio",
     "its track leaves out steps whose local median peak-to-valley is under this times the "
     "walk's median; 0: keeps every step"},
    {"smoothed.standing_window_s", "the window of that local median (standing_ratio)"},
    {"smoothed.learn_bias_while_walking",
     "false: from the walk's start the gyro keeps the bias learnt before it, so the bias left is "
     "the line's one drift"},
    {"gridded.directions",
     "dominant directions of the building: 4 (every 90 deg) or 8 (every 45 deg)"},
    {"gridded.straight_steps",
     "a step is straight when the steps up to this many before and after it head within "
     "straight_deg of it"},
    {"gridded.straight_deg", "the heading spread of a straight stretch (straight_steps)"},
    {"gridded.max_error_deg",
     "straight steps farther than this from every dominant direction are off the grid: not "
     "snapped"},
    {"live.snap",
     "true: live also snaps straight stretches to the grid it learns from the walk so far "
     "([gridded] keys); false: its line only"},
    {"live.refit_s", "live fits its line to the field seen so far again this often"},
    {"live.drift_after_s",
     "live fits the line's drift once the walk's field spans this long; before, its offset "
     "only"},
    {"output.sample_rate_hz",
     "rows per second in `heading_<algo>.txt` and `attitude_<algo>.txt`; 0: every sample. The "
     "estimators see every sample anyway"},
    {"output.step_signal_walk_s",
     "step_signal.txt holds every sample from the start up to this long after walking starts"},
    {"evaluation.closed",
     "whether the walk ends where it began, so closure is judged: auto (truth or waypoints end "
     "within 2 m of the start), true, false"},
};

const Entry kFilter[] = {
    {"particle_filter.enabled", "run the map-constrained particle filter after dead reckoning"},
    {"particle_filter.map",
     "the floor plan: .gridmap(.gz), .simplemap(.gz), ROS .yaml or an image .ini; required when "
     "enabled"},
    {"particle_filter.algorithms",
     "heading algorithms whose tracks are filtered, each in [heading] algorithms; empty: the "
     "[heading] reference. Near steel, smoothed or fused: the field's own headings turn with it"},
    {"particle_filter.particles", "number of particles"},
    {"particle_filter.seed", "seed of the filter's random numbers"},
    {"particle_filter.init",
     "pose: particles start around start_x_m, start_y_m; uniform: anywhere in free space"},
    {"particle_filter.start_x_m",
     "map x of the start of walking; with start_y_m, required for init = pose"},
    {"particle_filter.start_y_m",
     "map y of the start of walking; with start_x_m, required for init = pose"},
    {"particle_filter.start_spread_m",
     "standard deviation of the initial positions around the start (init = pose)"},
    {"particle_filter.heading_offset_deg",
     "map frame heading minus the PDR (ENU) heading, for a map not drawn east-up"},
    {"particle_filter.bias_spread_deg",
     "standard deviation of the particles' initial heading bias; a cloud needing more than twice "
     "this is not called converged"},
    {"particle_filter.scale_spread",
     "standard deviation of the particles' initial step-length scale around 1; a cloud needing "
     "more than twice this is not called converged"},
    {"particle_filter.scale_min", "lower bound of a particle's step-length scale"},
    {"particle_filter.scale_max", "upper bound of a particle's step-length scale"},
    {"particle_filter.length_sigma", "relative step-length noise per step"},
    {"particle_filter.heading_sigma_deg", "white heading noise per step"},
    {"particle_filter.bias_walk_deg", "random walk of the heading bias per step"},
    {"particle_filter.scale_walk", "random walk of the step-length scale per step"},
    {"particle_filter.max_step_m",
     "longer PDR steps are the step-length model failing: each particle moves a length drawn "
     "uniformly from 0 to this instead (walkers' steps reach about 1 m); 0: no bound"},
    {"particle_filter.free_threshold",
     "a cell is free when MRPT's probability of free space is above this (0.5: unknown is wall)"},
    {"particle_filter.resample_ess",
     "resample (systematic) when the effective sample size drops below this share of particles"},
    {"particle_filter.mag_algorithm",
     "weigh particles by agreement with this algorithm's heading (Gaussian, mag_sigma_deg), one "
     "in [heading] algorithms; empty: none"},
    {"particle_filter.mag_sigma_deg",
     "standard deviation of that heading agreement (mag_algorithm)"},
    {"particle_filter.reseed_spread_m",
     "when every particle hits a wall: re-seed around the last estimate with this spread, times "
     "reseed_growth per re-seed in a row"},
    {"particle_filter.reseed_growth",
     "factor by which the re-seed spread grows for each re-seed in a row"},
    {"particle_filter.reseed_max_spread_m", "largest re-seed spread"},
    {"particle_filter.reseed_reset_steps",
     "a row of re-seeds ends after this many steps without one"},
    {"particle_filter.snapshots", "particle clouds written for the report, first step to last"},
    {"particle_filter.kld",
     "adapt the particle count by KLD-sampling (Fox 2003, as ROS AMCL) between min_particles "
     "and max_particles; particles is then unused"},
    {"particle_filter.kld_err",
     "KLD-sampling: bound on the Kullback-Leibler divergence between the particles' histogram "
     "and the cloud's (smaller: more particles)"},
    {"particle_filter.kld_z",
     "KLD-sampling: the standard normal quantile z(1-delta) of the bound's confidence (AMCL's "
     "default 0.99)"},
    {"particle_filter.min_particles", "KLD-sampling: fewest particles"},
    {"particle_filter.max_particles",
     "KLD-sampling: most particles, and the count at the start and after a re-seed"},
    {"particle_filter.kld_bin_m", "KLD-sampling: x and y size of a histogram bin"},
    {"particle_filter.kld_bin_deg", "KLD-sampling: heading size of a histogram bin"},
    {"particle_filter.converged_weight",
     "the filter calls itself converged when its main mode holds at least this share of the "
     "weight (and spread_m is within converged_spread_m, its errors within the priors)"},
    {"particle_filter.converged_spread_m",
     "the filter calls itself converged when its cloud's weighted RMS distance from the mean is "
     "at most this (and its main mode holds converged_weight, its errors within the priors)"},
    {"perturb.heading_bias_deg",
     "added to every heading, for robustness studies: unconstrained tracks and filter input alike"},
    {"perturb.step_scale",
     "multiplies every step length, for robustness studies: unconstrained tracks and filter input "
     "alike"},
    {"render.width_px", "width of every report figure"},
    {"render.height_px", "height of every report figure"},
    {"render.figures",
     "figures the report draws: map, heading, steps (|a| with peaks), spin (the calibration "
     "ellipse), particles"},
    {"render.step_window_s",
     "the step figure shows this long from the start of walking, so single steps can be told "
     "apart; 0: the whole run"},
    {"render.particle_snapshots",
     "particle clouds drawn, evenly spaced over those the filter wrote ([particle_filter] "
     "snapshots)"},
    {"render.algorithms",
     "which algorithms' tracks and headings the figures draw: all, or a list of names"},
    {"render.map_algorithms",
     "the tracks the map figure is fitted to; empty: the reference and the two best by waypoint "
     "p75, else ATE"},
    {"floors.storey_height_m",
     "floor-to-floor height for the barometer's floor changes; set it to the building's when "
     "known"},
    {"floors.change_fraction",
     "a settled altitude move of at least this many storeys is a floor change (0.6 ignores "
     "landings)"},
    {"floors.level_fraction",
     "a settled altitude within this many storeys of the current level is that level, which "
     "follows it (weather drift)"},
    {"floors.smooth_s", "the altitude is the mean over this centred window"},
    {"floors.settle_s",
     "settled: the smoothed altitude spans at most settle_band_m over this long"},
    {"floors.settle_band_m", "the altitude band that counts as settled over settle_s"},
    {"floors.air_temperature_c",
     "indoor air temperature in the hypsometric formula (10 K off: altitudes 3.4 % off)"},
};

}  // namespace

void add_run_meanings(Meanings& all) {
  for (const auto& [key, meaning] : kInput) add_meaning(all, IniKind::run, key, meaning);
  for (const auto& [key, meaning] : kCalibration) add_meaning(all, IniKind::run, key, meaning);
  for (const auto& [key, meaning] : kFused) add_meaning(all, IniKind::run, key, meaning);
  for (const auto& [key, meaning] : kFilter) add_meaning(all, IniKind::run, key, meaning);
}

}  // namespace spinpdr::reference::detail
