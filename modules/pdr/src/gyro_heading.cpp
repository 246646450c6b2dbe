#include "spinpdr/pdr/gyro_heading.h"

#include "spinpdr/core/angles.h"
#include "spinpdr/pdr/attitude.h"

namespace spinpdr::pdr {

void RotationVectorHeading::update(const BodySample& s) {
  State& st = state_;
  if (!st.initialised) {
    if (!s.has_acc || !s.has_gyr) return;
    st.q = levelled_attitude(s.acc_mps2);
    st.last_t_s = s.t_s;
    st.initialised = true;
    return;
  }
  if (!s.has_gyr) return;
  const double dt = s.t_s - st.last_t_s;
  st.last_t_s = s.t_s;
  const Eigen::Vector3d increment = s.gyr_radps * dt;
  const Eigen::Vector3d phi = coning_rotation_vector(st.previous_increment_rad, increment);
  st.previous_increment_rad = increment;
  st.q = (st.q * quaternion_from_rotation_vector(phi)).normalized();
}

std::optional<double> RotationVectorHeading::heading_rad() const {
  if (!state_.initialised) return std::nullopt;
  return core::wrap_pi(heading_of(state_.q, Eigen::Vector3d::UnitX()) + state_.yaw_offset_rad);
}

std::optional<Eigen::Quaterniond> RotationVectorHeading::attitude() const {
  if (!state_.initialised) return std::nullopt;
  return Eigen::Quaterniond(Eigen::AngleAxisd(state_.yaw_offset_rad, Eigen::Vector3d::UnitZ())) *
         state_.q;
}

void RotationVectorHeading::align_heading(double psi_rad) {
  if (const auto now = heading_rad()) state_.yaw_offset_rad += core::wrap_pi(psi_rad - *now);
}

}  // namespace spinpdr::pdr
