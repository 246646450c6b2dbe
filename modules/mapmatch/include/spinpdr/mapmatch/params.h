#pragma once
#include <string>
#include <vector>

#include "spinpdr/config/ini.h"

namespace spinpdr::mapmatch {

/// Where the particles start: pose (around start_x_m, start_y_m) or uniform (all free space).
enum class FilterStart { pose, uniform };
const std::string& to_string(FilterStart start);  ///< "pose" | "uniform"

/// `[particle_filter]` of a run INI: the map-constrained particle filter. Every key is
/// documented at the end of config_ini/demo.ini.
///
/// Model. Each particle is a walker hypothesis (x, y, heading) in the map frame plus the two
/// errors PDR makes slowly: a heading bias (the PDR heading's offset from the map frame,
/// e.g. a soft-iron residue or declination) and a step-length scale (a wrong k). Per detected
/// step of length L and PDR heading psi:
///   bias  += N(0, bias_walk_deg)              scale += N(0, scale_walk), kept in scale_min..max
///   dir    = psi + heading_offset + bias + N(0, heading_sigma_deg)
///   (x, y) += L * scale * (1 + N(0, length_sigma)) * (cos dir, sin dir)
/// A step longer than max_step_m has an unknown length: each particle draws it uniformly from
/// 0 to max_step_m (no scale, no length noise).
/// A particle whose step segment touches a wall cell gets weight 0 (exact grid traversal,
/// not the end point only); with `mag_algorithm` each weight is also multiplied by a Gaussian
/// in the difference between the particle's heading and that algorithm's heading. Resampling
/// is systematic, when the effective sample size drops below `resample_ess` * particles.
/// When every particle dies the cloud is re-seeded around the last estimate (moved by the
/// step) with spread reseed_spread_m * reseed_growth^(n-1) for the n-th re-seed in a row
/// (capped at reseed_max_spread_m; "in a row" ends after reseed_reset_steps quiet steps).
///
/// KLD-sampling (Fox 2003, as ROS AMCL): with `kld`, the cloud starts with max_particles and
/// after each step the count is Fox's bound for the k bins of the (x, y, phi) histogram
/// (kld_bin_m, kld_bin_deg) that its live particles fill, n = (k-1)/(2 kld_err)
/// (1 - 2/(9(k-1)) + sqrt(2/(9(k-1))) kld_z)^3 (the histogram within kld_err, as KL
/// divergence, of the cloud's with the confidence of the normal quantile kld_z), kept in
/// min..max_particles. The cloud is resampled to that count when it is more than a quarter
/// off, or when the ESS rule /// resamples anyway. A re-seed restarts at max_particles (a lost
/// walker needs the cover).
///
/// Confidence: the filter judges itself converged at a step when its main mode (particles in
/// 8-connected 1 m cells) holds at least converged_weight of the weight and the whole cloud's
/// spread (weighted RMS distance from the mean) is at most converged_spread_m, and its heading
/// bias and step scale are within twice bias_spread_deg and scale_spread of the priors' centres
/// (within_priors: a cloud that needs more may have settled on the wrong place).
struct FilterParams {
  bool enabled = false;
  std::string map;                      ///< occupancy grid (see load_map); required when enabled
  std::vector<std::string> algorithms;  ///< heading algorithms to filter; empty: the reference
  int particles = 2000;
  int seed = 1;
  FilterStart init = FilterStart::pose;
  bool has_start = false;  ///< start_x_m and start_y_m were given
  double start_x_m = 0.0;  ///< map position of the start of walking
  double start_y_m = 0.0;
  double start_spread_m = 0.5;      ///< std of the initial position around the start (init = pose)
  double heading_offset_deg = 0.0;  ///< map frame minus PDR (ENU) frame, when the map is rotated
  double bias_spread_deg = 5.0;     ///< std of the initial heading bias
  double scale_spread = 0.1;        ///< std of the initial step-length scale around 1
  double scale_min = 0.5, scale_max = 1.5;
  // The heading bias and the step scale are near-constants of a walk (a calibration residue, a
  // wrong k): random walks of 0.05 deg and 0.1 % per step let them drift 1 deg and 2 % over 400
  // steps. With 2 deg white heading noise, 5 % length noise and walks four times larger (the
  // defaults until issue 24), the campus study's smoothed ATE was 0.5 m or less on 1 seed of 10.
  double length_sigma = 0.03;      ///< relative step-length noise per step
  double heading_sigma_deg = 1.0;  ///< heading noise per step (white)
  double bias_walk_deg = 0.05;     ///< heading bias random walk per step
  double scale_walk = 0.001;       ///< step-scale random walk per step
  // The longest step a walker makes, about 1 m, with room for a brisk or running step. A PDR
  // step longer than this is the step-length model failing (an acceleration spike at a sharp
  // turn gave 5-18 m steps on building_walk.ini while the simulated walker took its turns at
  // full speed; docs/particle-filter.md, issue 24 item 2): each particle moves by a length
  // drawn uniformly from 0 to this instead. 0: no bound.
  double max_step_m = 1.5;
  double free_threshold = 0.5;  ///< a cell is free when MRPT's P(free) is above this
  double resample_ess = 0.5;    ///< resample when ESS < resample_ess * particles
  std::string mag_algorithm;    ///< heading algorithm used as magnetometer evidence; empty: none
  double mag_sigma_deg = 20.0;
  double reseed_spread_m = 1.0;
  double reseed_growth = 2.0;
  double reseed_max_spread_m = 20.0;
  int reseed_reset_steps = 20;
  int snapshots = 4;      ///< particle clouds written for the report (first step to last)
  bool kld = false;       ///< adapt the count by KLD-sampling (`particles` is then unused)
  double kld_err = 0.01;  ///< AMCL's default: the bound on the histogram's KL divergence
  double kld_z = 0.99;    ///< AMCL's default; the normal quantile z_(1-delta) in Fox's bound
  int min_particles = 500;
  int max_particles = 20000;
  double kld_bin_m = 0.5;     ///< AMCL's x, y bin
  double kld_bin_deg = 10.0;  ///< AMCL's heading bin
  double converged_weight = 0.95;
  double converged_spread_m = 2.0;

  static FilterParams load(const config::Ini& ini);
};

/// `[perturb]`: known errors injected into the PDR input for robustness studies, applied to
/// the unconstrained tracks and to the filter's input alike.
struct PerturbParams {
  double heading_bias_deg = 0.0;  ///< added to every heading
  double step_scale = 1.0;        ///< multiplies every step length

  static PerturbParams load(const config::Ini& ini);
  bool active() const { return heading_bias_deg != 0.0 || step_scale != 1.0; }
};

}  // namespace spinpdr::mapmatch
