#include "spinpdr/pdr/fused.h"

#include <algorithm>
#include <cmath>

#include "spinpdr/config/section.h"
#include "spinpdr/core/angles.h"

namespace spinpdr::pdr {
FusedParams FusedParams::load(const config::Ini& ini) {
  FusedParams p;
  config::Section s(ini, "fused");
  s.get("gravity_tau_s", p.gravity_tau_s, 0.01, 60.0);
  s.get("max_norm_deviation_pct", p.max_norm_deviation_pct, 0.0, 1000.0);
  s.get("max_dip_deviation_deg", p.max_dip_deviation_deg, 0.0, 180.0);
  s.get("mag_noise_deg", p.mag_noise_deg, 0.01, 180.0);
  s.get("heading_noise_deg_per_sqrt_s", p.heading_noise_deg_per_sqrt_s, 0.0, 100.0);
  s.get("rate_noise_pct", p.rate_noise_pct, 0.0, 100.0);
  s.get("innovation_gate_sigma", p.innovation_gate_sigma, 0.0, 100.0);
  s.get("reacquire_s", p.reacquire_s, 0.0, 3600.0);
  s.get("turn_window_s", p.turn_window_s, 0.0, 60.0);
  s.get("max_turn_mismatch_deg", p.max_turn_mismatch_deg, 0.0, 180.0);
  s.get("turn_smoothing_s", p.turn_smoothing_s, 0.0, 60.0);
  s.get("turn_holdoff_s", p.turn_holdoff_s, 0.0, 60.0);
  s.get("still_window_s", p.still_window_s, 0.05, 60.0);
  s.get("still_acc_std_mps2", p.still_acc_std_mps2, 0.0, 10.0);
  s.get("still_gyr_std_dps", p.still_gyr_std_dps, 0.0, 100.0);
  s.get("still_max_rate_dps", p.still_max_rate_dps, 0.0, 1000.0);
  s.get("bias_tau_s", p.bias_tau_s, 0.01, 3600.0);
  s.finish();
  return p;
}

bool field_undisturbed(double norm_uT, double dip_rad, const FieldReference& ref,
                       const FusedParams& p) {
  if (!(ref.norm_uT > 0.0)) return false;
  const bool norm_ok = std::abs(norm_uT / ref.norm_uT - 1.0) * 100.0 <= p.max_norm_deviation_pct;
  const bool dip_ok = std::abs(dip_rad - ref.dip_rad) <= p.max_dip_deviation_deg * core::kDegToRad;
  return norm_ok && dip_ok;
}

StillnessDetector::StillnessDetector(double window_s, double acc_std_mps2, double gyr_std_radps,
                                     double max_rate_radps)
    : window_s_(window_s),
      acc_std_mps2_(acc_std_mps2),
      gyr_std_radps_(gyr_std_radps),
      max_rate_radps_(max_rate_radps) {}

bool StillnessDetector::may_be_still() const {
  // Whatever the mean, the sample furthest from it lies at least half the range away; in
  // floating point at least half the computed range times (1 - 2^-52), hence the margin. So
  // a range above twice the allowed deviation proves the exact test below false, and the
  // answer does not change. Each front is a value in the window, so a range can only come
  // out too small (then the exact test decides).
  constexpr double kMargin = 1.0 + 1e-12;
  const auto& e = state_.extremes;
  if (e[0].max() - e[0].min() > 2.0 * (3.0 * acc_std_mps2_) * kMargin) return false;
  for (std::size_t k = 1; k < e.size(); ++k)
    if (e[k].max() - e[k].min() > 2.0 * (3.0 * gyr_std_radps_) * kMargin) return false;
  return true;
}

bool StillnessDetector::update(double t_s, const Eigen::Vector3d& acc, const Eigen::Vector3d& gyr) {
  auto& samples = state_.samples;
  samples.push_back({t_s, acc.norm(), gyr});
  state_.extremes[0].push(samples.back().acc_norm_mps2);
  for (int k = 0; k < 3; ++k) state_.extremes[static_cast<std::size_t>(k) + 1].push(gyr[k]);
  while (samples.front().t_s < t_s - window_s_) samples.pop_front();
  for (auto& e : state_.extremes) e.keep_last(samples.size());
  if (samples.size() < 3 || t_s - samples.front().t_s < 0.9 * window_s_) return false;
  if (!may_be_still()) return false;
  // Two passes over at most a window of samples: exact, and cheap at 100 Hz.
  double acc_mean = 0.0;
  Eigen::Vector3d gyr_mean = Eigen::Vector3d::Zero();
  for (const auto& s : samples) {
    acc_mean += s.acc_norm_mps2;
    gyr_mean += s.gyr_radps;
  }
  const double n = static_cast<double>(samples.size());
  acc_mean /= n;
  gyr_mean /= n;
  double acc_var = 0.0, acc_dev = 0.0, gyr_dev = 0.0;
  Eigen::Vector3d gyr_var = Eigen::Vector3d::Zero();
  for (const auto& s : samples) {
    acc_var += (s.acc_norm_mps2 - acc_mean) * (s.acc_norm_mps2 - acc_mean);
    gyr_var += (s.gyr_radps - gyr_mean).cwiseAbs2();
    acc_dev = std::max(acc_dev, std::abs(s.acc_norm_mps2 - acc_mean));
    gyr_dev = std::max(gyr_dev, (s.gyr_radps - gyr_mean).cwiseAbs().maxCoeff());
  }
  // The spread alone lets the first sample of a motion in (one sample among a hundred hardly
  // moves it), and a bias learnt from it would be wrong by a share of the whole rate: no
  // sample may lie further than 3 allowed deviations from the mean either.
  return acc_var / n <= acc_std_mps2_ * acc_std_mps2_ &&
         gyr_var.maxCoeff() / n <= gyr_std_radps_ * gyr_std_radps_ &&
         acc_dev <= 3.0 * acc_std_mps2_ && gyr_dev <= 3.0 * gyr_std_radps_ &&
         gyr_mean.norm() <= max_rate_radps_;
}

const Eigen::Vector3d& StillnessDetector::centre_gyr_radps() const {
  const auto& samples = state_.samples;
  const double t_centre_s = samples.back().t_s - 0.5 * window_s_;
  const auto it = std::lower_bound(samples.begin(), samples.end(), t_centre_s,
                                   [](const Sample& s, double t_s) { return s.t_s < t_s; });
  return it->gyr_radps;  // the newest sample at the latest: it lies at t_centre_s or after
}

void predict_heading(HeadingFilterState& s, double rate_radps, double dt_s, double q) {
  s.psi_rad = core::wrap_pi(s.psi_rad + rate_radps * dt_s);
  s.variance_rad2 += q * dt_s;
}

bool within_gate(const HeadingFilterState& s, double measured_rad, double r, double gate_sigma) {
  const double innovation = core::wrap_pi(measured_rad - s.psi_rad);
  return gate_sigma <= 0.0 ||
         innovation * innovation <= gate_sigma * gate_sigma * (s.variance_rad2 + r);
}

bool correct_heading(HeadingFilterState& s, double measured_rad, double r, double gate_sigma) {
  if (!within_gate(s, measured_rad, r, gate_sigma)) return false;
  const double innovation = core::wrap_pi(measured_rad - s.psi_rad);
  const double total = s.variance_rad2 + r;
  const double gain = s.variance_rad2 / total;
  s.psi_rad = core::wrap_pi(s.psi_rad + gain * innovation);
  s.variance_rad2 *= 1.0 - gain;
  return true;
}

FusedHeading::FusedHeading(const FusedParams& params, const FieldCalibration& calibration,
                           const FieldReference& reference, double declination_rad)
    : params_(params),
      calibration_(calibration),
      reference_(reference),
      declination_rad_(declination_rad),
      state_(initial_state()) {}

FusedHeading::State FusedHeading::initial_state() const {
  // The rest of the state starts from its member initialisers.
  return State(GravityFilter(params_.gravity_tau_s),
               StillnessDetector(params_.still_window_s, params_.still_acc_std_mps2,
                                 params_.still_gyr_std_dps * core::kDegToRad,
                                 params_.still_max_rate_dps * core::kDegToRad),
               TurnConsistency(params_.turn_window_s, params_.turn_smoothing_s));
}

void FusedHeading::reset() {
  state_ = initial_state();
}

void FusedHeading::update(const BodySample& s) {
  State& st = state_;
  if (s.has_acc) st.gravity.update(s.t_s, s.acc_mps2);
  const auto up = st.gravity.up();
  if (s.has_gyr) {
    const double dt = st.have_t ? s.t_s - st.last_t_s : 0.0;
    st.last_t_s = s.t_s;
    st.have_t = true;
    const bool still =
        s.has_acc && st.stillness.update(s.t_s, s.acc_mps2, s.gyr_radps) && !st.bias_held;
    // Standing still the true rate is zero: what the gyro reads is its bias, and the heading
    // does not change (a zero-rate update).
    if (still) {
      // From the window's middle, not this sample: see centre_gyr_radps.
      const Eigen::Vector3d& g = st.stillness.centre_gyr_radps();
      st.still_s += dt;
      // The mean of all still samples until they span bias_tau_s, then the low-pass: a
      // low-pass started from zero would still hold exp(-still/tau) of the bias after a short
      // stand (10 % after 4.6 s with tau 2 s), an error the heading integrates.
      const double w = std::max(lowpass_weight(dt, params_.bias_tau_s),
                                st.still_s > 0.0 ? dt / st.still_s : 1.0);
      st.bias_radps += w * (g - st.bias_radps);
    }
    if (up) {
      const Eigen::Vector3d w = s.gyr_radps - st.bias_radps;
      const double rate = still ? 0.0 : w.dot(*up);
      st.gyro_psi_rad += rate * dt;  // the turn gate's reference, filter or not
      if (st.filter) {
        const double sigma_rw = params_.heading_noise_deg_per_sqrt_s * core::kDegToRad;
        const double sigma_rate = params_.rate_noise_pct / 100.0 * w.norm();
        predict_heading(*st.filter, rate, dt, sigma_rw * sigma_rw + sigma_rate * sigma_rate);
      }
    }
  }
  if (s.has_mag && up) correct(s, *up);
}

void FusedHeading::correct(const BodySample& s, const Eigen::Vector3d& up) {
  State& st = state_;
  const Eigen::Vector3d h = calibration_.apply(s.mag_uT);
  const auto psi = calibrated_heading_rad(calibration_, h, up, declination_rad_);
  st.last_used = false;
  st.last_undisturbed = field_undisturbed(h.norm(), dip_angle_rad(h, up), reference_, params_);
  if (!psi) return;
  ++st.mag_samples;
  st.last_magnetic_rad = *psi;
  if (!st.filter) st.filter = HeadingFilterState{*psi, M_PI * M_PI};
  st.mag_undisturbed += st.last_undisturbed;
  if (params_.turn_window_s > 0.0 && st.turn.update(s.t_s, *psi, st.gyro_psi_rad) >
                                         params_.max_turn_mismatch_deg * core::kDegToRad)
    st.last_mismatch_t_s = s.t_s;
  else
    ++st.mag_turn_ok;
  st.pending.push_back({s.t_s, *psi, st.gyro_psi_rad, st.last_undisturbed});
  while (!st.pending.empty() && st.pending.front().t_s <= s.t_s - params_.turn_holdoff_s) {
    process(st.pending.front());
    st.pending.pop_front();
  }
}

void FusedHeading::process(const Pending& p) {
  State& st = state_;
  const double dt = st.last_processed_t_s > 0.0 ? p.t_s - st.last_processed_t_s : 0.0;
  st.last_processed_t_s = p.t_s;
  if (!p.undisturbed) return;
  // No mismatch from turn_holdoff_s before this field to now, turn_holdoff_s after it.
  const bool turn_ok = st.last_mismatch_t_s < p.t_s - params_.turn_holdoff_s;
  // The field of then, turned on by what the gyro turned since: a heading of now.
  const double psi = core::wrap_pi(p.psi_rad + (st.gyro_psi_rad - p.gyro_psi_rad));
  const double r = params_.mag_noise_deg * core::kDegToRad;
  const double gate = params_.innovation_gate_sigma;
  if (turn_ok && correct_heading(*st.filter, psi, r * r, gate)) {
    st.last_used = true;
    ++st.mag_used;
    st.rejected_s = 0.0;
    return;
  }
  if (within_gate(*st.filter, psi, r * r, gate)) return;  // agrees, but its turn did not
  // The filter and a field of the right norm and dip disagree: if that lasts (and the field
  // turns with the gyro when it ends), the gyro heading went wrong.
  st.rejected_s += dt;
  if (turn_ok && st.rejected_s >= params_.reacquire_s) {
    st.filter = HeadingFilterState{psi, r * r};
    st.rejected_s = 0.0;
    st.last_used = true;
    ++st.mag_used;
  }
}

std::optional<double> FusedHeading::heading_rad() const {
  if (!state_.filter) return std::nullopt;
  return state_.filter->psi_rad;
}

double FusedHeading::heading_std_rad() const {
  return state_.filter ? std::sqrt(state_.filter->variance_rad2) : M_PI;
}

}  // namespace spinpdr::pdr

namespace spinpdr::pdr {

std::vector<std::pair<std::string, double>> FusedHeading::diagnostics() const {
  const State& st = state_;
  const double n = static_cast<double>(std::max<std::uint64_t>(st.mag_samples, 1));
  return {{"mag_samples", static_cast<double>(st.mag_samples)},
          {"mag_undisturbed_pct", 100.0 * static_cast<double>(st.mag_undisturbed) / n},
          {"mag_turn_ok_pct", 100.0 * static_cast<double>(st.mag_turn_ok) / n},
          {"mag_used_pct", 100.0 * static_cast<double>(st.mag_used) / n},
          {"still_s", st.still_s},
          {"gyro_bias_dps", st.bias_radps.norm() / core::kDegToRad}};
}

}  // namespace spinpdr::pdr
