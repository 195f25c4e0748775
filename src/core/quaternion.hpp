// SPDX-License-Identifier: MIT
// Unit quaternion for rigid-body orientation (value type). Convention: q = (w, x, y, z) with w
// the scalar part; q maps body-frame vectors to world-frame vectors, v_world = q v_body q*.
#pragma once

#include <cmath>

#include "core/mat3.hpp"
#include "core/sin_cos.hpp"
#include "core/vec3.hpp"

namespace chutewear {

/// A quaternion w + x i + y j + z k. Orientations are unit quaternions; the identity by default.
struct Quaternion {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;

  constexpr Quaternion() = default;
  constexpr Quaternion(double w_, double x_, double y_, double z_) : w(w_), x(x_), y(y_), z(z_) {}
  /// The vector (imaginary) part.
  constexpr Vec3 vec() const { return {x, y, z}; }
};

/// The Hamilton product a b: rotating by b first, then by a.
constexpr Quaternion operator*(const Quaternion& a, const Quaternion& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
constexpr bool operator==(const Quaternion& a, const Quaternion& b) {
  return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z;
}

/// The conjugate w − x i − y j − z k (the inverse rotation for a unit quaternion).
constexpr Quaternion conjugate(const Quaternion& q) {
  return {q.w, -q.x, -q.y, -q.z};
}
/// |q|².
constexpr double norm2(const Quaternion& q) {
  return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
}
/// |q|.
inline double norm(const Quaternion& q) {
  return std::sqrt(norm2(q));
}
/// q / |q|; q must not be zero.
inline Quaternion normalized(const Quaternion& q) {
  const double s = 1.0 / norm(q);
  return {q.w * s, q.x * s, q.y * s, q.z * s};
}

/// The rotation of v by the unit quaternion q: q v q* (body → world for an orientation).
/// Uses v + 2 u × (u × v + w v), u = vec(q), which equals q (0, v) q* for |q| = 1.
constexpr Vec3 rotate(const Quaternion& q, const Vec3& v) {
  const Vec3 u = q.vec();
  const Vec3 t = cross(u, v) + q.w * v;
  return v + 2.0 * cross(u, t);
}
/// The inverse rotation q* v q (world → body for an orientation).
constexpr Vec3 rotate_inverse(const Quaternion& q, const Vec3& v) {
  return rotate(conjugate(q), v);
}

/// The rotation by `angle` [rad], right-handed about `axis` (any non-zero length; it is
/// normalised). A zero axis gives the identity.
inline Quaternion from_axis_angle(const Vec3& axis, double angle) {
  const double n = norm(axis);
  if (n == 0.0) return {};
  const SinCos half = sin_cos(0.5 * angle);
  const double s = half.sin / n;
  return {half.cos, axis.x * s, axis.y * s, axis.z * s};
}

/// The rotation matrix R of a unit quaternion: R v = rotate(q, v).
constexpr Mat3 to_matrix(const Quaternion& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  Mat3 r;
  r.m[0][0] = 1.0 - 2.0 * (y * y + z * z);
  r.m[0][1] = 2.0 * (x * y - w * z);
  r.m[0][2] = 2.0 * (x * z + w * y);
  r.m[1][0] = 2.0 * (x * y + w * z);
  r.m[1][1] = 1.0 - 2.0 * (x * x + z * z);
  r.m[1][2] = 2.0 * (y * z - w * x);
  r.m[2][0] = 2.0 * (x * z - w * y);
  r.m[2][1] = 2.0 * (y * z + w * x);
  r.m[2][2] = 1.0 - 2.0 * (x * x + y * y);
  return r;
}

/// The unit quaternion of a proper rotation matrix (orthonormal, det +1), with w ≥ 0. Shepperd's
/// method (J. Guidance Control 1, 1978): take the root of the largest of 1 + trace and the
/// diagonal terms, so no division by a small number.
inline Quaternion from_matrix(const Mat3& r) {
  const double t = r.m[0][0] + r.m[1][1] + r.m[2][2];
  Quaternion q;
  if (t >= r.m[0][0] && t >= r.m[1][1] && t >= r.m[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 + t);  // s = 4 w
    q = {0.25 * s, (r.m[2][1] - r.m[1][2]) / s, (r.m[0][2] - r.m[2][0]) / s,
         (r.m[1][0] - r.m[0][1]) / s};
  } else if (r.m[0][0] >= r.m[1][1] && r.m[0][0] >= r.m[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 + r.m[0][0] - r.m[1][1] - r.m[2][2]);  // s = 4 x
    q = {(r.m[2][1] - r.m[1][2]) / s, 0.25 * s, (r.m[0][1] + r.m[1][0]) / s,
         (r.m[0][2] + r.m[2][0]) / s};
  } else if (r.m[1][1] >= r.m[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 - r.m[0][0] + r.m[1][1] - r.m[2][2]);  // s = 4 y
    q = {(r.m[0][2] - r.m[2][0]) / s, (r.m[0][1] + r.m[1][0]) / s, 0.25 * s,
         (r.m[1][2] + r.m[2][1]) / s};
  } else {
    const double s = 2.0 * std::sqrt(1.0 - r.m[0][0] - r.m[1][1] + r.m[2][2]);  // s = 4 z
    q = {(r.m[1][0] - r.m[0][1]) / s, (r.m[0][2] + r.m[2][0]) / s, (r.m[1][2] + r.m[2][1]) / s,
         0.25 * s};
  }
  if (q.w < 0.0) q = {-q.w, -q.x, -q.y, -q.z};
  return normalized(q);
}

}  // namespace chutewear
