#include "spinpdr/pipeline/first_pass.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "spinpdr/core/errors.h"
#include "spinpdr/io/imu_reader.h"
#include "spinpdr/pdr/step_detector.h"
#include "spinpdr/pipeline/sample_checks.h"

namespace spinpdr::pipeline {
namespace {

// The step detector over the first pass's accelerometer, for the walk start.
std::vector<double> first_pass_steps(const RunConfig& cfg, double rate_hz,
                                     const std::vector<std::pair<double, double>>& acc_norms) {
  pdr::StepDetector detector(cfg.step_detection, rate_hz);
  std::vector<double> steps;
  for (const auto& [t, a] : acc_norms)
    if (const auto e = detector.update(t, a)) steps.push_back(e->t_s);
  return steps;
}

}  // namespace

FirstPass first_pass(const RunConfig& cfg, const Eigen::Matrix3d& body_from_sensor) {
  io::ImuReader reader(cfg.input.rawlog, {cfg.input.sensor_label});
  FirstPass fp;
  SpinData data;
  MotionData motion;
  std::vector<std::pair<double, double>> acc_norms;
  SampleChecks checks(cfg.input.rawlog);
  pdr::GravityAxisCheck gravity(first_pass_gravity_params());
  core::ImuSample s;
  std::vector<double> dts;
  double last_t = 0.0;
  while (reader.next(s)) {
    if (!checks.accept(s)) continue;
    if (fp.samples == 0) fp.t0_s = s.t_s;
    if (fp.samples > 0 && dts.size() < 500) dts.push_back(s.t_s - last_t);
    last_t = s.t_s;
    ++fp.samples;
    if (s.t_s - fp.t0_s > kSpinSearch_s) break;
    gravity.update(s);
    const auto b = pdr::to_body(s, body_from_sensor);
    if (b.has_acc) acc_norms.emplace_back(b.t_s, b.acc_mps2.norm());
    if (!b.has_gyr || !b.has_mag) continue;
    data.t_s.push_back(b.t_s);
    data.yaw_rate_radps.push_back(b.gyr_radps.z());
    data.mag_uT.emplace_back(b.mag_uT.x(), b.mag_uT.y());
    if (!b.has_acc) continue;
    motion.t_s.push_back(b.t_s);
    motion.gyr_radps.push_back(b.gyr_radps);
    motion.acc_mps2.push_back(b.acc_mps2);
    motion.mag_uT.push_back(b.mag_uT);
  }
  if (fp.samples == 0) throw core::IoError(cfg.input.rawlog, reader.no_imu_problem());
  if (dts.empty()) throw core::IoError(cfg.input.rawlog, "only one usable IMU sample");
  std::nth_element(dts.begin(), dts.begin() + dts.size() / 2, dts.end());
  fp.rate_hz = 1.0 / dts[dts.size() / 2];
  fp.gravity = gravity.result();
  Calibrations& c = fp.calibrations;
  c.spin = calibrate_spin(data, fp.t0_s, cfg.spin_calibration);
  c.walk = find_walk_windows(motion, c.spin, first_pass_steps(cfg, fp.rate_hz, acc_norms), fp.t0_s,
                             cfg.spincal3d, cfg.walk_start);
  c.field = calibrate_field_3d(motion, c.spin, c.walk, fp.t0_s, cfg.spincal3d);
  return fp;
}

}  // namespace spinpdr::pipeline
