// SPDX-License-Identifier: MIT
// A rigid placement (rotation about an axis through the origin, then a translation), used to put
// STL meshes and primitives where a case wants them.
#pragma once

#include "core/vec3.hpp"

namespace chutewear {

/// x ↦ R(axis, angle) x + translation. The rotation is right-handed about `axis` (any length > 0;
/// it is normalised). The identity by default.
struct RigidTransform {
  Vec3 translation;          ///< m
  Vec3 axis{0.0, 0.0, 1.0};  ///< rotation axis (through the origin), need not be unit
  double angle_deg = 0.0;    ///< rotation angle [degrees], right-handed about axis

  /// The transformed point. Throws InputError if the angle is non-zero and the axis is zero or
  /// not finite, or if any value is not finite.
  Vec3 apply(const Vec3& x) const;
  /// The rotated direction (no translation), same checks as apply().
  Vec3 rotate(const Vec3& v) const;
};

}  // namespace chutewear
