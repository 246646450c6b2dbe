#include "spinpdr/pipeline/diagnostics.h"

#include <iomanip>

namespace spinpdr::pipeline {

RunDiagnostics::RunDiagnostics(const std::string& out_dir, const Calibrations& calibrations,
                               const pdr::StepDetectionParams& step_detection,
                               double step_signal_walk_s)
    : calibrations_(calibrations),
      step_detection_(step_detection),
      step_signal_end_s_(calibrations.walk.walk_start_s + step_signal_walk_s),
      step_signal_(out_dir + "/step_signal.txt"),
      spin_field_(out_dir + "/spin_field.txt") {
  step_signal_.stream() << "# t_s acc_lp_mps2 threshold_mps2\n" << std::setprecision(15);
  spin_field_.stream() << "# t_s mx_uT my_uT (body frame: forward, left)\n"
                       << std::setprecision(15);
}

void RunDiagnostics::add(const pdr::BodySample& s, const pdr::StepDetector& detector) {
  // The first pass counts the spin window from its first accepted sample; this pass accepts
  // the same samples, so its first one is the same clock.
  if (!t0_s_) t0_s_ = s.t_s;
  if (s.has_acc && s.t_s <= step_signal_end_s_) {
    step_signal_.stream() << s.t_s << ' ' << detector.filtered_mps2() << ' '
                          << detector.threshold_mps2() << '\n';
    ++step_signal_rows_;
  }
  const auto& spin = calibrations_.spin;
  const double rel_s = s.t_s - *t0_s_;
  // The same samples the first pass fitted: gyroscope and magnetometer both present.
  if (spin.end_s > spin.start_s && s.has_gyr && s.has_mag && rel_s >= spin.start_s &&
      rel_s <= spin.end_s) {
    spin_field_.stream() << s.t_s << ' ' << s.mag_uT.x() << ' ' << s.mag_uT.y() << '\n';
    ++spin_field_rows_;
  }
}

nlohmann::ordered_json RunDiagnostics::finish() {
  step_signal_.commit();
  spin_field_.commit();
  const auto& m = calibrations_.spin.horizontal.matrix;
  nlohmann::ordered_json d = {{"step_signal", "step_signal.txt"},
                              {"step_signal_rows", step_signal_rows_},
                              {"step_threshold",
                               {{"method", pdr::to_string(step_detection_.method)},
                                {"min_peak_mps2", step_detection_.min_peak_mps2}}},
                              {"spin_field", "spin_field.txt"},
                              {"spin_field_rows", spin_field_rows_},
                              {"spin_soft_iron", nullptr}};
  // h = soft_iron (raw - center): with metrics' calibration.center and radius, all the spin
  // figure needs.
  if (calibrations_.spin.fitted) d["spin_soft_iron"] = {{m(0, 0), m(0, 1)}, {m(1, 0), m(1, 1)}};
  return d;
}

}  // namespace spinpdr::pipeline
