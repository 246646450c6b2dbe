#include "spinpdr/pipeline/truth_heading.h"

#include <cmath>

#include "spinpdr/core/angles.h"

namespace spinpdr::pipeline {

TruthHeading::TruthHeading(core::Track truth) : truth_(std::move(truth)) {}

void TruthHeading::update(const pdr::BodySample& s) {
  State& st = state_;
  // Samples come in time order: a cursor keeps a long run linear rather than n log n.
  while (st.next < truth_.size() && truth_[st.next].t_s <= s.t_s) ++st.next;
  if (st.next == 0 || st.next == truth_.size()) {
    st.heading_rad.reset();  // outside the truth's time span
    return;
  }
  const auto& a = truth_[st.next - 1];
  const auto& b = truth_[st.next];
  const double span_s = b.t_s - a.t_s;
  const double f = span_s > 0.0 ? (s.t_s - a.t_s) / span_s : 0.0;
  const double psi_a = a.pose.phi();
  st.heading_rad = core::wrap_pi(psi_a + f * core::wrap_pi(b.pose.phi() - psi_a));
}

}  // namespace spinpdr::pipeline
