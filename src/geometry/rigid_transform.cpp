// SPDX-License-Identifier: MIT
#include "geometry/rigid_transform.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace chutewear {
namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

Vec3 RigidTransform::rotate(const Vec3& v) const {
  if (!std::isfinite(angle_deg) || !finite(axis) || !finite(translation)) {
    throw InputError("transform: translation, axis and angle must be finite numbers");
  }
  if (angle_deg == 0.0) return v;
  const double len = norm(axis);
  if (len == 0.0) throw InputError("transform: rotation axis is the zero vector");
  const Vec3 k = axis / len;
  const double theta = angle_deg * std::numbers::pi / 180.0;
  const double c = std::cos(theta), s = std::sin(theta);
  // Rodrigues' rotation formula: v cosθ + (k × v) sinθ + k (k·v)(1 − cosθ).
  return c * v + s * cross(k, v) + ((1.0 - c) * dot(k, v)) * k;
}

Vec3 RigidTransform::apply(const Vec3& x) const {
  return rotate(x) + translation;
}

}  // namespace chutewear
