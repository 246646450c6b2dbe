#pragma once
#include <optional>

#include "spinpdr/core/track.h"
#include "spinpdr/pdr/heading.h"

namespace spinpdr::pipeline {

/// `truth`: the ground truth's own heading, interpolated at each sample time. Not an
/// estimator but a yardstick: its track has the run's steps and step lengths with a perfect
/// heading, so its closure and ATE are the floor that step detection and step length alone
/// leave, below which no heading method can go.
class TruthHeading : public pdr::HeadingEstimator {
 public:
  explicit TruthHeading(core::Track truth);
  void reset() override { state_ = State{}; }
  void update(const pdr::BodySample& sample) override;
  std::optional<double> heading_rad() const override { return state_.heading_rad; }

 private:
  struct State {
    std::size_t next = 0;  ///< the first truth pose after the last sample time
    std::optional<double> heading_rad;
  };
  core::Track truth_;
  State state_;
};

}  // namespace spinpdr::pipeline
