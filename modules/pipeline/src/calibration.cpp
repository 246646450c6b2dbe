#include "spinpdr/pipeline/calibration.h"

#include <iomanip>
#include <sstream>

#include "spinpdr/magcal/spin_calibration.h"

namespace spinpdr::pipeline {
namespace {

nlohmann::ordered_json matrix_json(const Eigen::Matrix2d& m) {
  return {{m(0, 0), m(0, 1)}, {m(1, 0), m(1, 1)}};
}

nlohmann::ordered_json report(const magcal::SpinCalibrationResult& r, double offset_s) {
  nlohmann::ordered_json j = {{"status", r.ok() ? "ok" : "error"},
                              {"components", {"forward", "left"}},
                              {"center", nullptr},
                              {"A", nullptr},
                              {"radius", nullptr},
                              {"residual_rms", nullptr},
                              {"turns", nullptr},
                              {"window_s", nullptr}};
  if (!r.error.empty()) j["error"] = r.error;
  if (r.spin) {
    j["window_s"] = {r.spin->start_s + offset_s, r.spin->end_s + offset_s};
    j["window_overridden"] = r.spin->overridden;
    if (r.spin->rate_known) {
      j["turns"] = r.spin->turns;
      j["direction"] = magcal::to_string(r.spin->direction);
      j["mean_rate_dps"] = r.spin->mean_rate_dps;
    }
  }
  if (r.fit) {
    const auto& f = *r.fit;
    j["center"] = {f.center_uT.x(), f.center_uT.y()};
    j["A"] = matrix_json(f.A_per_uT2);
    j["radius"] = f.radius_uT;
    j["residual_rms"] = f.residual_rms_uT;
    j["coverage_deg"] = f.coverage_deg;
    j["axis_ratio"] = f.axis_ratio;
    j["points"] = f.num_points;
    j["units"] = {{"center", "uT"},
                  {"A", "1/uT^2"},
                  {"radius", "uT"},
                  {"residual_rms", "uT"},
                  {"window_s", "s from the first sample"}};
  }
  return j;
}

}  // namespace

SpinCalibration calibrate_spin(const SpinData& data, double t0_s,
                               const magcal::SpinDetectionParams& params) {
  SpinCalibration out;
  if (data.t_s.size() < 2) {
    out.error = "no samples with both gyroscope and magnetometer for the spin calibration";
    out.report = {{"status", "error"}, {"error", out.error}};
    return out;
  }
  const auto r = magcal::calibrate_spin(data.t_s, data.yaw_rate_radps, data.mag_uT, params);
  // magcal counts from the first sample it was given; the run counts from the file's first.
  const double offset_s = data.t_s.front() - t0_s;
  if (r.spin) {
    out.start_s = r.spin->start_s + offset_s;
    out.end_s = r.spin->end_s + offset_s;
    out.turns = r.spin->turns;
  }
  if (r.fit) {
    out.fitted = true;
    out.horizontal.matrix = r.fit->soft_iron;
    out.horizontal.centre_uT = r.fit->center_uT;
    // A spin away from metal fits within a few per cent of its radius; above half the
    // rejection limit the ellipse holds as much disturbance as hard iron.
    const double residual_pct = 100.0 * r.fit->residual_rms_uT / r.fit->radius_uT;
    if (residual_pct > 0.5 * params.max_residual_pct) {
      std::ostringstream o;
      o << std::fixed << std::setprecision(1) << "the spin's ellipse fit is poor (residual "
        << residual_pct << " % of the radius; rejected above " << params.max_residual_pct
        << " %): spincal's heading may be off by degrees; spin away from metal and furniture";
      out.warning = o.str();
    }
  } else {
    out.error = r.error;
  }
  out.report = report(r, offset_s);
  return out;
}

}  // namespace spinpdr::pipeline
