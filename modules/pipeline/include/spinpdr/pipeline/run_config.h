#pragma once
#include <optional>
#include <string>
#include <vector>

#include "spinpdr/config/ini.h"
#include "spinpdr/io/import.h"
#include "spinpdr/magcal/spin_detection.h"
#include "spinpdr/mapmatch/params.h"
#include "spinpdr/pdr/floor_detector.h"
#include "spinpdr/pdr/fused.h"
#include "spinpdr/pdr/grid.h"
#include "spinpdr/pdr/heuristic.h"
#include "spinpdr/pdr/live.h"
#include "spinpdr/pdr/marg.h"
#include "spinpdr/pdr/mounting.h"
#include "spinpdr/pdr/smoothed.h"
#include "spinpdr/pdr/spincal3d.h"
#include "spinpdr/pdr/step_detector.h"
#include "spinpdr/pdr/step_length.h"
#include "spinpdr/pdr/walk_start.h"
#include "spinpdr/pipeline/algorithm.h"

namespace spinpdr::pipeline {

/// [input]: what to read. Paths are relative to the INI file. Ground truth, true steps,
/// waypoints and pressure default to `<rawlog stem>_gt.txt`, `_steps.txt`, `_waypoints.txt`,
/// `_pressure.txt` beside the rawlog when those files exist.
struct InputParams {
  std::string rawlog;  ///< the rawlog; or empty when `source` is given
  std::string source;  ///< a recording in another format, converted by `importer`
  std::optional<io::ImportFormat> importer;  ///< csv | ipin | xsens | oxford (with `source`)
  std::string import_config;         ///< the importer's INI (`spinpdr import --config`), optional
  io::ImportOptions import_options;  ///< loaded from import_config at load, else defaults
  std::string ground_truth;          ///< `t x y phi` track; empty: none
  std::string true_steps;            ///< `t_s [length_m]`; empty: none
  std::string waypoints;             ///< `t x y floor`; empty: none
  std::string pressure;              ///< `t_s pressure_hpa` (a barometer); empty: none
  std::string sensor_label;          ///< IMU label to read; empty: the first one in the file
  /// The distance walked, when the user knows it (a measured route) and there is no truth:
  /// the distance and its error are then judged against it. 0: not known.
  double true_distance_m = 0.0;  ///< [m]

  static InputParams load(const config::Ini& ini);
  /// Fills ground_truth, true_steps, waypoints and pressure that were not given from the
  /// files beside the rawlog.
  void find_side_files();
};

/// [heading]: which heading algorithms run, all in one pass.
struct HeadingParams {
  std::vector<Algorithm> algorithms = {Algorithm::spincal, Algorithm::magnetic};
  Algorithm reference = Algorithm::spincal;  ///< for the paper's Table 2 (heading differences)

  static HeadingParams load(const config::Ini& ini);
};

/// [output]: how much per-sample state a run writes besides its tracks and metrics. The
/// estimators run on every sample whatever these say; only the rows written thin out.
struct OutputParams {
  /// Rows per second in heading_<algo>.txt and attitude_<algo>.txt (every k-th sample, k the
  /// sample rate over this, rounded); 0 writes every sample. At 100 Hz every sample costs about
  /// 11 MB an hour per algorithm.
  double sample_rate_hz = 10.0;  ///< [Hz]
  /// step_signal.txt holds every sample from the start of the recording to this long after
  /// the start of walking (the report's step figure shows the first [render] step_window_s).
  double step_signal_walk_s = 60.0;  ///< [s]

  static OutputParams load(const config::Ini& ini);
};

/// [evaluation] closed: whether the walk ends where it started, so that its closure error
/// means something. auto: when its ground truth (or else its waypoints) ends within
/// kClosedWithin_m of its start; without either, a walk is not taken as closed.
enum class ClosedWalk { automatic, yes, no };

/// [evaluation]: how a run's tracks are judged.
struct EvaluationParams {
  /// A loop ends where it began up to where the person stopped; the sensor's own place on
  /// the body moves 0.5 m at most. 2 m also keeps a walk that only comes back near its start
  /// (the next room) out of the closed ones.
  static constexpr double kClosedWithin_m = 2.0;
  ClosedWalk closed = ClosedWalk::automatic;

  static EvaluationParams load(const config::Ini& ini);
};

/// Everything one run needs, from one INI file, typed and checked once at load: every
/// section is read whether or not its algorithm runs, so that a typo fails before anything is
/// written. Unknown sections and keys are errors. ([render] belongs to the report and is read
/// by render::RenderOptions.)
struct RunConfig {
  std::string name;  ///< the run's name: the rawlog's file name without extension
  InputParams input;
  pdr::SensorParams sensor;
  pdr::StepDetectionParams step_detection;
  pdr::StepLengthParams step_length;
  HeadingParams heading;
  magcal::SpinDetectionParams spin_calibration;  ///< [spin_calibration]
  pdr::WalkStartParams walk_start;               ///< [walk_start]
  pdr::HeuristicParams heuristic;                ///< [heuristic]
  pdr::MadgwickParams madgwick;                  ///< [madgwick]
  pdr::MahonyParams mahony;                      ///< [mahony]
  pdr::Spincal3dParams spincal3d;                ///< [spincal3d]
  pdr::FusedParams fused;                        ///< [fused]
  pdr::SmoothedParams smoothed;                  ///< [smoothed]
  pdr::GridParams gridded;                       ///< [gridded]
  pdr::LiveParams live;                          ///< [live]
  OutputParams output;                           ///< [output]
  EvaluationParams evaluation;                   ///< [evaluation]
  pdr::FloorParams floors;                       ///< [floors]
  mapmatch::FilterParams particle_filter;        ///< [particle_filter]
  mapmatch::PerturbParams perturb;               ///< [perturb]

  /// Throws config::ConfigError "file:line: ..." for the first problem in any section.
  static RunConfig load(const config::Ini& ini);
};

/// The sections a run INI may have.
const std::vector<std::string>& known_sections();

}  // namespace spinpdr::pipeline
