#pragma once
#include <string>
#include <vector>

namespace spinpdr::pipeline {

/// The heading algorithms a run can run (`[heading] algorithms`).
enum class Algorithm {
  spincal,    ///< the paper's: the horizontal field calibrated by the spin's ellipse
  magnetic,   ///< the same formula on the raw field
  rotvec,     ///< gyro attitude by the rotation-vector update
  heuristic,  ///< rotvec with heuristic drift elimination
  madgwick,
  mahony,
  spincal3d,  ///< 3-D ellipsoid calibration and tilt compensation
  fused,      ///< gyro and calibrated field in a Kalman filter with disturbance gates
  smoothed,   ///< offline: fused's gyro plus a line fitted to the field over the walk
  gridded,    ///< offline: smoothed, snapped to the walk's dominant directions
  live,       ///< smoothed's causal twin: the line from the walk so far (a grid snap optional)
  truth,      ///< the ground truth's heading, as a yardstick
};

/// What the run treats differently from one algorithm to another, so that its loop names none.
struct AlgorithmInfo {
  Algorithm id;
  std::string name;  ///< as INI files, file names and metrics.json spell it
  bool attitude;     ///< writes attitude_<name>.txt, the filter's own quaternion
  /// Gyro-only estimators start in the frame of the first algorithm of the run, in this rank
  /// (1 first), that has a heading at the start of walking; 0: never a frame for them.
  int frame_rank;
  bool batch;  ///< its heading is known only at the end of the walk: never the reference
  /// Takes the sensor's two horizontal axes as level (no tilt compensation): a tilted sensor
  /// biases it.
  bool assumes_level;
  /// Its heading comes from a field turned into the horizontal by gravity (3-D calibration and
  /// tilt compensation, or a MARG filter's attitude): a tilted sensor does not bias it.
  bool compensates_tilt;
  /// Its heading at a sample needs only the samples up to it, final at once (metrics.json
  /// `causal`, `delay_s` = 0): every streaming estimator. The batch methods need the whole
  /// walk; `truth` is read from a file.
  bool causal;
  /// Its heading at a sample is the field's at that sample, with no gyro to hold it: steel
  /// beside the path turns it as far as it turns the field (field_check.h).
  bool follows_field;
};

/// Every algorithm, in the order of the enum.
const std::vector<AlgorithmInfo>& algorithm_table();
const AlgorithmInfo& info(Algorithm a);
inline const std::string& name(Algorithm a) {
  return info(a).name;
}

}  // namespace spinpdr::pipeline
