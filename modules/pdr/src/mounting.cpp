#include "spinpdr/pdr/mounting.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "spinpdr/config/section.h"

namespace spinpdr::pdr {

Eigen::Vector3d parse_axis(const std::string& axis) {
  if (axis.size() != 2 || (axis[0] != '+' && axis[0] != '-') || axis[1] < 'x' || axis[1] > 'z')
    throw std::invalid_argument("'" + axis + "' is not a signed axis (+x, -x, +y, -y, +z, -z)");
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[axis[1] - 'x'] = axis[0] == '+' ? 1.0 : -1.0;
  return v;
}

Eigen::Matrix3d body_from_sensor(const std::string& up_axis, const std::string& forward_axis) {
  const Eigen::Vector3d up = parse_axis(up_axis);
  const Eigen::Vector3d fwd = parse_axis(forward_axis);
  if (std::abs(up.dot(fwd)) > 0.5)
    throw std::invalid_argument("forward_axis " + forward_axis +
                                " is not perpendicular to up_axis " + up_axis);
  Eigen::Matrix3d r;
  // Rows: the sensor-frame directions of body x (forward), y (left = up x forward), z (up).
  r.row(0) = fwd.transpose();
  r.row(1) = up.cross(fwd).transpose();
  r.row(2) = up.transpose();
  return r;
}

SensorParams SensorParams::load(const config::Ini& ini) {
  SensorParams p;
  config::Section s(ini, "sensor");
  const std::vector<std::string> axes = {"+x", "-x", "+y", "-y", "+z", "-z"};
  s.get_choice("up_axis", p.up_axis, axes);
  s.get_choice("forward_axis", p.forward_axis, axes);
  s.get("declination_deg", p.declination_deg, -180.0, 180.0);
  s.finish();
  try {
    body_from_sensor(p.up_axis, p.forward_axis);
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(ini.section_origin("sensor") + ": [sensor] " + e.what());
  }
  return p;
}

BodySample to_body(const core::ImuSample& s, const Eigen::Matrix3d& r) {
  BodySample b;
  b.t_s = s.t_s;
  b.has_acc = s.has_acc;
  b.has_gyr = s.has_gyr;
  b.has_mag = s.has_mag;
  b.acc_mps2 = r * s.acc_mps2;
  b.gyr_radps = r * s.gyr_radps;
  b.mag_uT = r * s.mag_uT;
  return b;
}

}  // namespace spinpdr::pdr
