// SPDX-License-Identifier: MIT
#include "dem/rigid_body.hpp"

#include <cmath>

#include "core/sin_cos.hpp"

namespace chutewear {
namespace {

// The exact flow of the one-axis free rotor H_k = L_k² / (2 I_k) over τ (Miller et al. 2002,
// NO_SQUISH): the body turns about its own axis k by φ = τ L_k / I_k = τ ω_k, so
// q ← q ⊗ (cos φ/2, sin φ/2 e_k), and the body-frame momentum turns the other way,
// L_body ← R_k(−φ) L_body, which keeps L_world = R(q) L_body fixed. L_k itself is unchanged.
void rotate_about_body_axis(int k, double tau, const Vec3& inv_inertia, Quaternion& q, Vec3& l) {
  const double phi = tau * l[k] * inv_inertia[k];
  // One sine and cosine, of φ/2; those of φ from the double-angle formulas (1 − 2 sin² keeps
  // the small angle's cosine to the last bit).
  const SinCos half = sin_cos(0.5 * phi);
  const double ch = half.cos, sh = half.sin;
  const double c = 1.0 - 2.0 * sh * sh, s = 2.0 * sh * ch;
  const int i = (k + 1) % 3, j = (k + 2) % 3;  // (i, j, k) cyclic: R_k turns i towards j
  const double li = l[i], lj = l[j];
  l[i] = c * li + s * lj;
  l[j] = -s * li + c * lj;
  // q ⊗ (ch, sh e_k) = (w ch − sh q_k, ch v + sh (w e_k + v × e_k)), v = vec(q): the Hamilton
  // product without its eight terms that multiply a zero.
  const Quaternion a = q;
  switch (k) {
    case 0:
      q = {a.w * ch - a.x * sh, a.w * sh + a.x * ch, a.y * ch + a.z * sh, a.z * ch - a.y * sh};
      break;
    case 1:
      q = {a.w * ch - a.y * sh, a.x * ch - a.z * sh, a.w * sh + a.y * ch, a.x * sh + a.z * ch};
      break;
    default:
      q = {a.w * ch - a.z * sh, a.x * ch + a.y * sh, a.y * ch - a.x * sh, a.w * sh + a.z * ch};
      break;
  }
}

}  // namespace

Quaternion drift_orientation(const Quaternion& orientation, const Vec3& angular_momentum,
                             const Vec3& inv_inertia, double dt) {
  if (inv_inertia.x == inv_inertia.y && inv_inertia.y == inv_inertia.z) {
    // Isotropic: ω = L / I is constant in the world frame, the exact flow is one rotation
    // about ω by |ω| dt, applied on the world side.
    const Vec3 omega = inv_inertia.x * angular_momentum;
    return normalized(from_axis_angle(omega, norm(omega) * dt) * orientation);
  }
  Quaternion q = orientation;
  Vec3 l = rotate_inverse(q, angular_momentum);
  // Symmetric composition R3(dt/2) R2(dt/2) R1(dt) R2(dt/2) R3(dt/2) (Miller et al. 2002):
  // second order and time-reversible because it is palindromic.
  rotate_about_body_axis(2, 0.5 * dt, inv_inertia, q, l);
  rotate_about_body_axis(1, 0.5 * dt, inv_inertia, q, l);
  rotate_about_body_axis(0, dt, inv_inertia, q, l);
  rotate_about_body_axis(1, 0.5 * dt, inv_inertia, q, l);
  rotate_about_body_axis(2, 0.5 * dt, inv_inertia, q, l);
  return normalized(q);
}

}  // namespace chutewear
