#pragma once
#include <mrpt/poses/CPose2D.h>

#include <deque>
#include <optional>
#include <vector>

#include "lane.h"
#include "spinpdr/pdr/edge_steps.h"

namespace spinpdr::pipeline {

/// Holds the walking steps between their detection and the moment their lengths are final
/// (pdr::EdgeStepBounder: a bout's first step waits for three more, any other for the next
/// one, and the last for the bout gap of 2 s without a step), so that the lanes, the track
/// files, steps.csv and the metrics all see the bounded lengths while the run stays one
/// causal pass. The lanes take each step's heading when it is detected (Lane::begin_step), so
/// the delay moves no pose in time: only when it is written. With `bounded` false every step is
/// final at once.
class StepDelay {
 public:
  explicit StepDelay(bool bounded) : bounded_(bounded) {}
  /// The next walking step (times increasing) with its model length and the truth at its
  /// time; returns the steps that became final, in order, with their final lengths (index
  /// counts the steps added, from 0).
  std::vector<StepView> add(double t_s, double raw_length_m,
                            const std::optional<mrpt::poses::CPose2D>& truth);
  /// A sample at t_s: a bout whose gap has passed ends here.
  std::vector<StepView> advance(double t_s);
  /// The end of the recording: every step still waiting.
  std::vector<StepView> flush();

 private:
  std::vector<StepView> release(const std::vector<pdr::EdgeStepBounder::Final>& finals);

  struct State {
    pdr::EdgeStepBounder bounder;
    std::deque<StepView> waiting;  ///< detected, length not yet final, oldest first
    std::size_t added = 0;
  };
  bool bounded_;
  State state_;
};

}  // namespace spinpdr::pipeline
