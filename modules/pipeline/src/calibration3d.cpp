// The first pass's 3-D calibration for spincal3d and fused, and the walk start.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "spinpdr/core/angles.h"
#include "spinpdr/magcal/ellipsoid_fit.h"
#include "spinpdr/magcal/motion_window.h"
#include "spinpdr/magcal/spin_detection.h"
#include "spinpdr/pdr/walk_start.h"
#include "spinpdr/pipeline/calibration.h"
#include "spinpdr/stats/order.h"

namespace spinpdr::pipeline {
namespace {

constexpr double kGravity_mps2 = 9.81;
// Quasi-static samples, where the accelerometer reads gravity alone: the dip reference.
constexpr double kStaticRate_radps = 0.5;
constexpr double kStaticAcc_mps2 = 0.5;
// The dip reference may also use the start of the walk, where the phone is held as it will be.
constexpr double kDipIntoWalk_s = 10.0;

std::size_t index_at(const std::vector<double>& t, double time_s) {
  return std::lower_bound(t.begin(), t.end(), time_s - 1e-9) - t.begin();
}

nlohmann::ordered_json matrix_json(const Eigen::Matrix3d& m) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (int r = 0; r < 3; ++r) j.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return j;
}

// A flat spin cannot fit an ellipsoid: its ellipse calibrates the two horizontal body axes,
// and the heading then comes from them as in the paper (FieldCalibration::horizontal_only).
// Tilt compensation would need the vertical axis: with a chest sensor's constant lean the
// vertical field's projection sits in the ellipse's centre, and compensating it again from a
// walking gravity estimate costs more than it gains (1 % closure against 0.3 % on the
// simulated paper loop). The up axis is passed through, for the disturbance gate's norm.
pdr::FieldCalibration from_spin_2d(const SpinCalibration& spin) {
  pdr::FieldCalibration c;
  c.soft_iron.topLeftCorner<2, 2>() = spin.horizontal.matrix;
  c.centre_uT.head<2>() = spin.horizontal.centre_uT;
  c.horizontal_only = true;
  return c;
}

std::optional<pdr::FieldReference> field_reference(const MotionData& d,
                                                   const pdr::FieldCalibration& cal,
                                                   std::size_t first, double until_s,
                                                   double gravity_tau_s) {
  std::vector<double> dips, norms;
  pdr::GravityFilter gravity(gravity_tau_s);
  for (std::size_t i = 0; i < d.t_s.size() && d.t_s[i] <= until_s; ++i) {
    gravity.update(d.t_s[i], d.acc_mps2[i]);
    if (i < first) continue;
    const Eigen::Vector3d h = cal.apply(d.mag_uT[i]);
    norms.push_back(h.norm());
    if (d.gyr_radps[i].norm() > kStaticRate_radps ||
        std::abs(d.acc_mps2[i].norm() - kGravity_mps2) > kStaticAcc_mps2)
      continue;
    dips.push_back(pdr::dip_angle_rad(h, *gravity.up()));
  }
  if (dips.empty()) return std::nullopt;
  // norms holds every sample that dips holds, and more.
  return pdr::FieldReference{*stats::median(norms), *stats::median(dips)};
}

// How much the calibrated field's norm swings while walking, as a share of its median [%]: a
// calibrated field keeps its norm as the sensor turns, a hard iron left in it makes it swing
// by twice its size. The 10th to the 90th percentile, so that a passing disturbance does not
// decide. From the walk's start (or from the first sample when the walk starts after them).
std::optional<double> norm_spread_pct(const MotionData& d, const pdr::FieldCalibration& cal,
                                      double from_s) {
  std::vector<double> norms;
  for (std::size_t i = index_at(d.t_s, from_s); i < d.t_s.size(); ++i)
    norms.push_back(cal.apply(d.mag_uT[i]).norm());
  if (norms.size() < 2)
    for (const auto& h : d.mag_uT) norms.push_back(cal.apply(h).norm());
  const auto lo = stats::quantile(norms, 0.1), mid = stats::quantile(norms, 0.5),
             hi = stats::quantile(norms, 0.9);
  if (!lo || !mid || !hi || !(*mid > 0.0)) return std::nullopt;
  return 100.0 * (*hi - *lo) / *mid;
}

std::string pct_text(const std::optional<double>& v) {
  if (!v) return "unknown";
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << *v << " %";
  return o.str();
}

// [spincal3d] fallback = auto when the fit failed: the sensor's own calibration or the
// rejected fit, whichever keeps the field's norm steadier while walking. Never fails: the
// sensor's own calibration is always there. Returns its figures, for the fit's report.
nlohmann::ordered_json fall_back(FieldCalibration3d& f, std::optional<magcal::EllipsoidFit>& fit,
                                 const MotionData& d, const WalkWindows& walk,
                                 const magcal::EllipsoidFitResult& r) {
  const auto factory = norm_spread_pct(d, pdr::FieldCalibration{}, walk.walk_start_s);
  std::optional<double> rejected;
  if (r.rejected)
    rejected =
        norm_spread_pct(d, {r.rejected->soft_iron, r.rejected->center_uT}, walk.walk_start_s);
  const bool use_fit = rejected && (!factory || *rejected < *factory);
  const std::string failed = f.source + " window: " + r.error;
  f.fitted = true;
  if (use_fit) {
    fit = r.rejected;
    f.calibration = {fit->soft_iron, fit->center_uT};
  } else {
    f.calibration = pdr::FieldCalibration{};
  }
  const nlohmann::ordered_json figures = {
      {"fallback_from", failed},
      {"norm_spread_pct",
       {{"factory", factory ? nlohmann::ordered_json(*factory) : nlohmann::ordered_json(nullptr)},
        {"rejected_fit",
         rejected ? nlohmann::ordered_json(*rejected) : nlohmann::ordered_json(nullptr)}}}};
  f.source = use_fit ? "rejected_fit" : "factory";
  std::string compared =
      "the field's norm swings " + pct_text(use_fit ? rejected : factory) + " while walking";
  if (rejected)
    compared += ", against " + pct_text(use_fit ? factory : rejected) + " with " +
                (use_fit ? "the sensor's own" : "the rejected fit");
  else
    compared += "; no fit to compare";
  f.warning = "3-D calibration: " + failed + "; spincal3d, fused, smoothed and gridded use " +
              (use_fit ? "that fit anyway" : "the sensor's own calibration") + " (" + compared +
              "); [spincal3d] fallback = none turns this off";
  return figures;
}

struct Window {
  std::string source;
  double from_s = 0.0, to_s = 0.0;  // absolute
};

// The samples the [spincal3d] window asks for, or an error.
std::optional<Window> choose_window(const pdr::Spincal3dParams& p, const SpinCalibration& spin,
                                    const WalkWindows& w, double t0_s, std::string& error) {
  const bool overridden = spin.report.value("window_overridden", false);
  const bool have_spin = spin.end_s > spin.start_s;
  if ((p.window == pdr::FieldWindow::automatic || p.window == pdr::FieldWindow::spin) && overridden)
    return Window{"spin_override", t0_s + spin.start_s, t0_s + spin.end_s};
  if (p.window == pdr::FieldWindow::spin) {
    if (have_spin) return Window{"spin", t0_s + spin.start_s, t0_s + spin.end_s};
    error = "[spincal3d] window = spin: " + (spin.error.empty() ? "no spin" : spin.error);
    return std::nullopt;
  }
  // A spin is a rotation too: the motion window holds it when there is one.
  if ((p.window == pdr::FieldWindow::automatic || p.window == pdr::FieldWindow::motion) &&
      w.motion_s)
    return Window{"motion", t0_s + w.motion_s->first, t0_s + w.motion_s->second};
  if (p.window == pdr::FieldWindow::motion) {
    error = "[spincal3d] window = motion: no calibration motion (rate above " +
            std::to_string(p.motion_rate_dps) + " deg/s for " +
            std::to_string(p.motion_min_duration_s) + " s)";
    return std::nullopt;
  }
  return Window{"before_walk", t0_s, w.walk_start_s};
}

nlohmann::ordered_json fit_report(const FieldCalibration3d& f, const magcal::EllipsoidFit* fit) {
  nlohmann::ordered_json j = {
      {"status", f.fitted ? "ok" : "error"},
      {"source", f.source.empty() ? nullptr : nlohmann::ordered_json(f.source)},
      {"window_s", {f.start_s, f.end_s}},
      {"jump_s", f.jump_s ? nlohmann::ordered_json(*f.jump_s) : nullptr}};
  if (!f.error.empty()) j["error"] = f.error;
  if (f.fitted) {
    j["center"] = {f.calibration.centre_uT.x(), f.calibration.centre_uT.y(),
                   f.calibration.centre_uT.z()};
    j["W"] = matrix_json(f.calibration.soft_iron);
  }
  if (fit) {
    j["radius"] = fit->radius_uT;
    j["residual_rms"] = fit->residual_rms_uT;
    j["thickness_ratio"] = fit->thickness_ratio;
    j["points"] = fit->num_points;
  }
  if (f.reference)
    j["reference"] = {{"norm_uT", f.reference->norm_uT},
                      {"dip_deg", f.reference->dip_rad / core::kDegToRad}};
  j["units"] = {{"center", "uT"}, {"W", "-"}, {"window_s", "s from the first sample"}};
  return j;
}

}  // namespace

WalkWindows find_walk_windows(const MotionData& d, const SpinCalibration& spin,
                              const std::vector<double>& steps, double t0_s,
                              const pdr::Spincal3dParams& p, const pdr::WalkStartParams& walk) {
  WalkWindows w;
  std::vector<double> rate(d.t_s.size());
  for (std::size_t i = 0; i < rate.size(); ++i) rate[i] = d.gyr_radps[i].norm();
  if (const auto m = magcal::detect_motion_window(d.t_s, rate, p.motion_rate_dps * core::kDegToRad,
                                                  p.motion_smoothing_s, p.motion_gap_s,
                                                  p.motion_min_duration_s))
    w.motion_s = std::make_pair(m->start_s - t0_s, m->end_s - t0_s);
  double calibration_end_s = spin.end_s > spin.start_s ? spin.end_s : 0.0;
  if (w.motion_s) calibration_end_s = std::max(calibration_end_s, w.motion_s->second);
  w.calibration_end_s = t0_s + calibration_end_s;
  if (const auto bout = pdr::walking_bout_start_s(steps, w.calibration_end_s, walk)) {
    w.walk_start_s = *bout;
    w.walk_start_source = "walking_bout";
  } else {
    w.walk_start_s = w.calibration_end_s;
    w.walk_start_source = calibration_end_s > 0.0 ? "calibration_end" : "first_sample";
  }
  return w;
}

FieldCalibration3d calibrate_field_3d(const MotionData& d, const SpinCalibration& spin,
                                      const WalkWindows& walk, double t0_s,
                                      const pdr::Spincal3dParams& p) {
  FieldCalibration3d f;
  const auto window = choose_window(p, spin, walk, t0_s, f.error);
  std::optional<magcal::EllipsoidFit> fit;
  nlohmann::ordered_json fallback;  // the fallback's figures, when it was taken
  if (window) {
    f.source = window->source;
    std::size_t first = index_at(d.t_s, window->from_s);
    const std::size_t end = index_at(d.t_s, window->to_s + 1e-6);
    if (const auto jump =
            magcal::last_field_jump(d.t_s, d.gyr_radps, d.mag_uT, first, end, p.jump_uT)) {
      f.jump_s = d.t_s[*jump] - t0_s;
      first = index_at(d.t_s, d.t_s[*jump] + p.jump_skip_s);
    }
    if (first < end) {
      f.start_s = d.t_s[first] - t0_s;
      f.end_s = d.t_s[end - 1] - t0_s;
    }
    const std::vector<Eigen::Vector3d> points(d.mag_uT.begin() + std::min(first, end),
                                              d.mag_uT.begin() + end);
    auto r = magcal::fit_ellipsoid(points, {p.min_thickness_ratio, p.max_residual_pct});
    if (r.ok()) {
      fit = r.fit;
      f.fitted = true;
      f.calibration = {fit->soft_iron, fit->center_uT};
    } else if (spin.fitted && p.window != pdr::FieldWindow::motion &&
               p.window != pdr::FieldWindow::before_walk) {
      f.source = "spin_2d";
      f.start_s = spin.start_s;
      f.end_s = spin.end_s;
      f.fitted = true;
      f.calibration = from_spin_2d(spin);
    } else if (p.fallback == pdr::FieldFallback::factory) {
      f.source = "factory";
      f.fitted = true;
      f.calibration = pdr::FieldCalibration{};
    } else if (p.fallback == pdr::FieldFallback::automatic && d.mag_uT.size() >= 10) {
      fallback = fall_back(f, fit, d, walk, r);
    } else {
      f.error = f.source + " window " + std::to_string(f.start_s) + "-" + std::to_string(f.end_s) +
                " s: " + r.error;
    }
    if (f.fitted)
      f.reference = field_reference(d, f.calibration, index_at(d.t_s, t0_s + f.start_s),
                                    walk.walk_start_s + kDipIntoWalk_s, p.gravity_tau_s);
    // The sphere's radius is the calibration's own norm; a flat spin's has none.
    if (f.reference && fit) f.reference->norm_uT = fit->radius_uT;
  }
  f.report = fit_report(f, fit ? &*fit : nullptr);
  for (const auto& [key, value] : fallback.items()) f.report[key] = value;
  f.report["motion_window_s"] =
      walk.motion_s ? nlohmann::ordered_json({walk.motion_s->first, walk.motion_s->second})
                    : nlohmann::ordered_json(nullptr);
  return f;
}

}  // namespace spinpdr::pipeline
