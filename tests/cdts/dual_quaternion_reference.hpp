#pragma once
// An independent dual-quaternion CDTS (Adorno's x_r = x2* x1, x_a = x2 x_r^{1/2}) written with
// plain Eigen quaternion arithmetic, for cross-checking the CGA CDTS. It shares no code with
// conga: the motor ↔ dual-quaternion map is written out again here from the convention of the
// team brief (e23 ↔ −i, e31 ↔ −j, e12 ↔ −k, e123∞ ↔ −ε).
#include <Eigen/Geometry>
#include <array>
#include <cmath>

namespace conga::test::dq {

struct DualQuaternion {
  Eigen::Quaterniond primary;  // r
  Eigen::Quaterniond dual;     // d, x = r + ε d
};

inline Eigen::Quaterniond scaled(const Eigen::Quaterniond& q, double s) {
  return Eigen::Quaterniond(q.coeffs() * s);  // coeffs() is (x, y, z, w)
}
inline Eigen::Quaterniond added(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return Eigen::Quaterniond(a.coeffs() + b.coeffs());
}

inline DualQuaternion multiply(const DualQuaternion& a, const DualQuaternion& b) {
  return {a.primary * b.primary, added(a.primary * b.dual, a.dual * b.primary)};
}
inline DualQuaternion conjugate(const DualQuaternion& a) {
  return {a.primary.conjugate(), a.dual.conjugate()};
}
inline DualQuaternion negated(const DualQuaternion& a) {
  return {scaled(a.primary, -1), scaled(a.dual, -1)};
}

/// Translation t of x = r + ε ½ t r: t = 2 d r*.
inline Eigen::Vector3d translation(const DualQuaternion& x) {
  return (scaled(x.dual, 2.0) * x.primary.conjugate()).vec();
}

/// DQ Robotics' logarithm of a unit dual quaternion: log x = ½(θ n) + ε ½ t, a pure dual
/// quaternion (returned as (primary vector part, dual vector part)), for r.w ≥ 0 (hemisphere).
inline std::array<Eigen::Vector3d, 2> log(const DualQuaternion& x_in) {
  const DualQuaternion x = x_in.primary.w() < 0 ? negated(x_in) : x_in;
  const Eigen::Vector3d v = x.primary.vec();
  const double s = v.norm();
  const double half_angle = std::atan2(s, x.primary.w());
  const Eigen::Vector3d primary =
      s > 0 ? Eigen::Vector3d(v * (half_angle / s)) : Eigen::Vector3d::Zero();
  return {primary, 0.5 * translation(x)};
}

/// exp of a pure dual quaternion h = h_p + ε h_d: exp(h_p) + ε h_d exp(h_p).
inline DualQuaternion exp(const std::array<Eigen::Vector3d, 2>& h) {
  const double phi = h[0].norm();
  Eigen::Quaterniond prim;
  prim.w() = std::cos(phi);
  prim.vec() = phi > 0 ? Eigen::Vector3d(h[0] * (std::sin(phi) / phi)) : Eigen::Vector3d::Zero();
  const Eigen::Quaterniond hd(0, h[1].x(), h[1].y(), h[1].z());
  return {prim, hd * prim};
}

/// x^{1/2} = exp(½ log x).
inline DualQuaternion sqrt(const DualQuaternion& x) {
  auto h = log(x);
  h[0] *= 0.5;
  h[1] *= 0.5;
  return exp(h);
}

/// Motor coefficients {1, e23, e31, e12, e1∞, e2∞, e3∞, e123∞} <-> (r, d).
inline DualQuaternion from_motor_coefficients(const std::array<double, 8>& m) {
  return {Eigen::Quaterniond(m[0], -m[1], -m[2], -m[3]),
          Eigen::Quaterniond(-m[7], -m[4], -m[5], -m[6])};
}
inline std::array<double, 8> to_motor_coefficients(const DualQuaternion& x) {
  return {x.primary.w(), -x.primary.x(), -x.primary.y(), -x.primary.z(),
          -x.dual.x(),   -x.dual.y(),    -x.dual.z(),    -x.dual.w()};
}

}  // namespace conga::test::dq
