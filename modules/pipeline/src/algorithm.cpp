#include "spinpdr/pipeline/algorithm.h"

#include <stdexcept>

namespace spinpdr::pipeline {

const std::vector<AlgorithmInfo>& algorithm_table() {
  // spincal, then magnetic, give the gyro-only methods their frame: the calibrated field
  // where the spin fit succeeded, else the raw one.
  static const std::vector<AlgorithmInfo> all = {
      {Algorithm::spincal, "spincal", false, 1, false, true, false, true, true},
      {Algorithm::magnetic, "magnetic", false, 2, false, true, false, true, true},
      {Algorithm::rotvec, "rotvec", false, 0, false, false, false, true, false},
      {Algorithm::heuristic, "heuristic", false, 0, false, false, false, true, false},
      {Algorithm::madgwick, "madgwick", true, 0, false, false, true, true, false},
      {Algorithm::mahony, "mahony", true, 0, false, false, true, true, false},
      {Algorithm::spincal3d, "spincal3d", false, 0, false, false, true, true, true},
      {Algorithm::fused, "fused", false, 0, false, false, true, true, false},
      {Algorithm::smoothed, "smoothed", false, 0, true, false, true, false, false},
      {Algorithm::gridded, "gridded", false, 0, true, false, true, false, false},
      {Algorithm::live, "live", false, 0, false, false, true, true, false},
      {Algorithm::truth, "truth", false, 0, false, false, false, false, false},
  };
  return all;
}

const AlgorithmInfo& info(Algorithm a) {
  for (const auto& i : algorithm_table())
    if (i.id == a) return i;
  throw std::logic_error("pipeline::info: an algorithm missing from the table");
}

}  // namespace spinpdr::pipeline
