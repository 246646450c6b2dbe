#pragma once
// The issue-8 study on config_ini/scenarios/office_floorplan.ini (a walk through the real
// Malaga campus map), shared by tests/mapmatch/test_office_floorplan.cpp and bench/pf_study.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "spinpdr/core/track.h"

namespace spinpdr::mapmatch {

struct OfficeStudyOptions {
  /// The simulator scenario: a walk on a map, started at the route's first stop.
  std::string scenario =
      std::string(SPINPDR_SOURCE_DIR) + "/config_ini/scenarios/office_floorplan.ini";
  std::vector<std::uint64_t> seeds;
  /// The heading algorithm whose track the filter constrains (the paper's by default).
  std::string algorithm = "spincal";
  int particles_pose = 2000;      ///< known start
  int particles_uniform = 20000;  ///< global localisation
  double heading_bias_deg = 5.0;  ///< [perturb]
  double step_scale = 1.08;
  /// The study's start spread, error spreads and process noise (chosen on seeds 1-3 of the
  /// campus study); false: the filter's defaults, as a new user would run it (issue 24).
  bool study_noise = true;
  /// [particle_filter] keys set after the study's own (e.g. {"heading_sigma_deg", "1"}).
  std::vector<std::pair<std::string, std::string>> filter_keys;
  double converged_m = 2.0;  ///< the uniform-start estimate is converged once it stays this close
  double false_m = 5.0;      ///< "converged" by the filter's own judgement while this far off
  /// Also run the uniform start with KLD-sampling (max_particles = particles_uniform).
  bool kld = false;
};

/// What the filter said of itself in one run (track_<algorithm>_pf.confidence.txt), against
/// the truth.
struct OwnJudgement {
  long converged_step = -1;            ///< metrics.json converged_step; -1: null
  long false_steps = 0;                ///< steps it called converged with its mean over false_m off
  double cpu_s = 0.0;                  ///< process CPU time of the whole run (PDR included)
  std::vector<std::size_t> particles;  ///< per step, the start first
};

struct OfficeSeed {
  std::uint64_t seed = 0;
  std::string algorithm;               ///< OfficeStudyOptions::algorithm
  nlohmann::ordered_json pose_run;     ///< metrics.json with the known start
  nlohmann::ordered_json uniform_run;  ///< metrics.json with the uniform start
  core::Track pose_smooth;             ///< the smoothed track of the known-start run
  std::size_t steps = 0;
  /// First step after which the uniform-start weighted mean stays within converged_m of the
  /// truth for the rest of the walk (20 steps at least); -1 if it never does.
  long converged_step = -1;
  /// The same for the known-start weighted mean: how soon the filter's mean can settle at all
  /// on this walk when the start is known (a floor for converged_step).
  long pose_settled_step = -1;
  /// The uniform-start cloud at the snapshot nearest step 60 (the goal's deadline): its step
  /// and the share of its weight within converged_m of the truth (NaN without a snapshot).
  long early_step = -1;
  double early_weight_near = std::numeric_limits<double>::quiet_NaN();
  /// The share of the last uniform-start cloud within 5 m of the truth: whether the filter found
  /// the walk by the end even where its weighted mean, pulled by a small far-away mode, did not
  /// stay within converged_m.
  double final_weight_near = std::numeric_limits<double>::quiet_NaN();
  OwnJudgement pose_own, uniform_own, kld_own;
  nlohmann::ordered_json kld_run;  ///< metrics.json of the uniform start with KLD-sampling
  long kld_converged_step = -1;    ///< as converged_step, for that run
  double pdr_cpu_s = 0.0;          ///< the run without the filter (with kld)
  /// The errors of the track the filter was given, from it and the truth, in [perturb]'s terms:
  /// its distance over the true one, and the circular mean of its step headings minus the
  /// truth's [deg] (what the filter's pdr_step_scale and pdr_heading_bias_deg estimate).
  double truth_step_scale = std::numeric_limits<double>::quiet_NaN();
  double truth_heading_bias_deg = std::numeric_limits<double>::quiet_NaN();
  /// Of the pose run, for algorithm + suffix ("", "_pf", "_pf_smooth"): ate_rmse_m (NaN if
  /// absent) and wall_crossings (-1 if absent).
  double ate(const std::string& suffix = "") const;
  long wall_crossings(const std::string& suffix = "") const;
};

/// Simulates every seed into work_dir and runs it twice through the pipeline (options.algorithm's
/// heading, [perturb] as given, the filter with a known start and with a uniform one).
std::vector<OfficeSeed> run_office_study(const OfficeStudyOptions& options,
                                         const std::string& work_dir);

/// The per-seed Markdown table and a summary line per goal.
std::string office_table(const std::vector<OfficeSeed>& seeds);
/// The filter's own convergence against the truth's, and KLD-sampling against the fixed count.
/// The PDR's errors that the filter learnt (metrics.json pdr_step_scale, pdr_heading_bias_deg
/// and their spreads, known and uniform start) against the truth's, and how many fall within
/// two of the filter's own standard deviations.
std::string calibration_table(const std::vector<OfficeSeed>& seeds);

std::string confidence_table(const std::vector<OfficeSeed>& seeds, int max_particles);

}  // namespace spinpdr::mapmatch
