#include "spinpdr/pdr/marg.h"

#include <Eigen/Dense>
#include <cmath>

#include "spinpdr/config/section.h"
#include "spinpdr/core/angles.h"

namespace spinpdr::pdr {
namespace {

Eigen::Quaterniond pure(const Eigen::Vector3d& v) {
  return {0.0, v.x(), v.y(), v.z()};
}

Eigen::Vector4d coeffs_wxyz(const Eigen::Quaterniond& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}

Eigen::Quaterniond from_wxyz(const Eigen::Vector4d& v) {
  return {v[0], v[1], v[2], v[3]};
}

// Madgwick's earth field reference (bx, bz): the field seen in the earth frame, folded onto
// x-z. The published reference code assigns |h_xy| and h_z to its "_2bx" and "_2bz", so its
// reference field is half the measured field's length, unlike the report's eq. 46; we keep
// the code's factor, since reproducing it is the point of this implementation.
Eigen::Vector2d field_reference(const Eigen::Quaterniond& q, const Eigen::Vector3d& m) {
  const Eigen::Vector3d h = q * m;
  return {0.5 * std::hypot(h.x(), h.y()), 0.5 * h.z()};
}

}  // namespace

Eigen::Quaterniond marg_levelled_attitude(const Eigen::Vector3d& acc, const Eigen::Vector3d& mag) {
  if (acc.norm() < 1e-12 || mag.norm() < 1e-12) return Eigen::Quaterniond::Identity();
  const Eigen::Vector3d z = acc.normalized();
  const Eigen::Vector3d x_raw = mag - mag.dot(z) * z;
  if (x_raw.norm() < 1e-9 * mag.norm()) return Eigen::Quaterniond::Identity();
  const Eigen::Vector3d x = x_raw.normalized();
  Eigen::Matrix3d earth_from_sensor;
  earth_from_sensor.row(0) = x.transpose();
  earth_from_sensor.row(1) = z.cross(x).transpose();
  earth_from_sensor.row(2) = z.transpose();
  return Eigen::Quaterniond(earth_from_sensor).normalized();
}

double marg_heading_rad(const Eigen::Quaterniond& q, const Eigen::Vector3d& dir,
                        double declination_rad) {
  const Eigen::Vector3d w = q * dir;  // north, west, up
  return core::wrap_pi(std::atan2(w.x(), -w.y()) - declination_rad);
}

Eigen::Quaterniond madgwick_step(const Eigen::Quaterniond& q_in, const Eigen::Vector3d& gyr,
                                 const Eigen::Vector3d& acc, const Eigen::Vector3d& mag,
                                 double beta, double dt) {
  const Eigen::Quaterniond q_dot_gyro = q_in * pure(gyr);
  Eigen::Vector4d q_dot = 0.5 * coeffs_wxyz(q_dot_gyro);
  if (acc.norm() > 0.0) {
    const Eigen::Vector3d a = acc.normalized();
    const Eigen::Vector4d q = coeffs_wxyz(q_in);
    const double q1 = q[0], q2 = q[1], q3 = q[2], q4 = q[3];
    Eigen::Matrix<double, 6, 1> f = Eigen::Matrix<double, 6, 1>::Zero();
    Eigen::Matrix<double, 6, 4> j = Eigen::Matrix<double, 6, 4>::Zero();
    f.head<3>() << 2 * (q2 * q4 - q1 * q3) - a.x(), 2 * (q1 * q2 + q3 * q4) - a.y(),
        2 * (0.5 - q2 * q2 - q3 * q3) - a.z();
    j.topRows<3>() << -2 * q3, 2 * q4, -2 * q1, 2 * q2, 2 * q2, 2 * q1, 2 * q4, 2 * q3, 0, -4 * q2,
        -4 * q3, 0;
    const bool use_mag = mag.norm() > 0.0;
    if (use_mag) {
      const Eigen::Vector3d m = mag.normalized();
      const Eigen::Vector2d b = field_reference(q_in, m);
      const double bx = b.x(), bz = b.y();
      f.tail<3>() << 2 * bx * (0.5 - q3 * q3 - q4 * q4) + 2 * bz * (q2 * q4 - q1 * q3) - m.x(),
          2 * bx * (q2 * q3 - q1 * q4) + 2 * bz * (q1 * q2 + q3 * q4) - m.y(),
          2 * bx * (q1 * q3 + q2 * q4) + 2 * bz * (0.5 - q2 * q2 - q3 * q3) - m.z();
      j.bottomRows<3>() << -2 * bz * q3, 2 * bz * q4, -4 * bx * q3 - 2 * bz * q1,
          -4 * bx * q4 + 2 * bz * q2, -2 * bx * q4 + 2 * bz * q2, 2 * bx * q3 + 2 * bz * q1,
          2 * bx * q2 + 2 * bz * q4, -2 * bx * q1 + 2 * bz * q3, 2 * bx * q3,
          2 * bx * q4 - 4 * bz * q2, 2 * bx * q1 - 4 * bz * q3, 2 * bx * q2;
    }
    const Eigen::Vector4d grad = j.transpose() * f;
    if (grad.norm() > 0.0) q_dot -= beta * grad.normalized();
  }
  return from_wxyz(coeffs_wxyz(q_in) + q_dot * dt).normalized();
}

Eigen::Quaterniond mahony_step(const Eigen::Quaterniond& q, const Eigen::Vector3d& gyr,
                               const Eigen::Vector3d& acc, const Eigen::Vector3d& mag, double kp,
                               double ki, double dt, Eigen::Vector3d& integral) {
  Eigen::Vector3d w = gyr;
  if (acc.norm() > 0.0) {
    const Eigen::Vector3d a = acc.normalized();
    const Eigen::Matrix3d r = q.toRotationMatrix();  // sensor to earth
    const Eigen::Vector3d v = r.transpose() * Eigen::Vector3d::UnitZ();
    Eigen::Vector3d e = a.cross(v);
    if (mag.norm() > 0.0) {
      const Eigen::Vector3d m = mag.normalized();
      const Eigen::Vector3d h = r * m;
      const Eigen::Vector3d b(std::hypot(h.x(), h.y()), 0.0, h.z());
      e += m.cross(r.transpose() * b);
    }
    if (ki > 0.0) {
      integral += ki * e * dt;
      w += integral;
    } else {
      integral.setZero();
    }
    w += kp * e;
  }
  const Eigen::Vector4d q_dot = 0.5 * coeffs_wxyz(q * pure(w));
  return from_wxyz(coeffs_wxyz(q) + q_dot * dt).normalized();
}

namespace {
const config::Choices<MargStart> kStarts = {{"levelled", MargStart::levelled},
                                            {"identity", MargStart::identity}};
}  // namespace

const std::string& to_string(MargStart start) {
  return config::choice_name(kStarts, start);
}

MadgwickParams MadgwickParams::load(const config::Ini& ini) {
  MadgwickParams p;
  config::Section s(ini, "madgwick");
  s.get("beta", p.beta, 0.0, 10.0);
  s.get_choice("initial", p.initial, kStarts);
  s.finish();
  return p;
}

MahonyParams MahonyParams::load(const config::Ini& ini) {
  MahonyParams p;
  config::Section s(ini, "mahony");
  s.get("kp", p.kp, 0.0, 100.0);
  s.get("ki", p.ki, 0.0, 100.0);
  s.get_choice("initial", p.initial, kStarts);
  s.finish();
  return p;
}

MargHeading::MargHeading(Kind kind, double gain1, double gain2, bool levelled,
                         const Eigen::Matrix3d& body_from_sensor, double declination_rad)
    : kind_(kind),
      gain1_(gain1),
      gain2_(gain2),
      levelled_(levelled),
      sensor_from_body_(body_from_sensor.transpose()),
      forward_sensor_(sensor_from_body_ * Eigen::Vector3d::UnitX()),
      declination_rad_(declination_rad) {}

void MargHeading::update(const BodySample& s) {
  if (!s.has_gyr || !s.has_acc) return;
  // The mounting matrix only permutes and flips axes: mapping back is exact.
  const Eigen::Vector3d gyr = sensor_from_body_ * s.gyr_radps;
  const Eigen::Vector3d acc = sensor_from_body_ * s.acc_mps2;
  const Eigen::Vector3d mag =
      s.has_mag ? Eigen::Vector3d(sensor_from_body_ * s.mag_uT) : Eigen::Vector3d::Zero();
  State& st = state_;
  if (!st.initialised) {
    st.q = levelled_ ? marg_levelled_attitude(acc, mag) : Eigen::Quaterniond::Identity();
    st.last_t_s = s.t_s;
    st.initialised = true;
    return;
  }
  const double dt = s.t_s - st.last_t_s;
  st.last_t_s = s.t_s;
  st.q = kind_ == Kind::kMadgwick
             ? madgwick_step(st.q, gyr, acc, mag, gain1_, dt)
             : mahony_step(st.q, gyr, acc, mag, gain1_, gain2_, dt, st.integral);
}

std::optional<double> MargHeading::heading_rad() const {
  if (!state_.initialised) return std::nullopt;
  return marg_heading_rad(state_.q, forward_sensor_, declination_rad_);
}

std::optional<Eigen::Quaterniond> MargHeading::attitude() const {
  if (!state_.initialised) return std::nullopt;
  return state_.q;
}

}  // namespace spinpdr::pdr
