// SPDX-License-Identifier: MIT
// Multi-sphere (clump) templates: a rigid union of sub-spheres, its volume, centre of mass and
// inertia with overlaps counted once, and the template stored in its principal frame
// (PHYSICS.md A8; docs/materials.md "Mass and inertia of a clump").
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/mat3.hpp"
#include "core/quaternion.hpp"
#include "core/vec3.hpp"

namespace chutewear {

/// One sphere of a clump template.
struct SubSphere {
  Vec3 centre;          ///< m, in the template's frame
  double radius = 0.0;  ///< m, > 0
};

/// How the moments of overlapping sub-spheres are integrated.
struct InertiaOptions {
  /// Quadrature columns across the longest side of the bounding box (each column is integrated
  /// exactly along z, see union_moments). The default 800 gives relative errors below 1e-5 in
  /// volume and principal moments (measured ≤ 4e-6 on the tests' shapes and the presets; about
  /// 20 ms per 9-sphere template). In [8, 20000]; the cost grows with resolution².
  int resolution = 800;
};

/// Volume and moments of a union of spheres per unit density, in the frame of its input.
struct UnionMoments {
  double volume = 0.0;  ///< m³, overlaps counted once
  Vec3 centroid;        ///< m (= centre of mass for a uniform density)
  /// Inertia tensor about the centroid per unit density [m⁵]: I = ∫ (|r|² 1 − r rᵀ) dV.
  Mat3 inertia;
  /// True when the result is analytic: no two kept spheres overlap (spheres lying wholly inside
  /// another are dropped first, exactly). False when it came from the column quadrature.
  bool exact = false;
};

/// Checks a template's sub-spheres: at least one, finite centres, finite radii > 0. Throws
/// InputError naming the template and the (1-based) sub-sphere.
void validate_sub_spheres(std::string_view template_name, std::span<const SubSphere> spheres);

/// The volume, centroid and inertia of the union of `spheres` (validated as above; errors name
/// `template_name`). Analytic sum of spheres plus parallel-axis terms when no two overlap;
/// otherwise the column quadrature described in docs/materials.md. Throws InputError for an
/// out-of-range resolution.
UnionMoments union_moments(std::span<const SubSphere> spheres, const InertiaOptions& options = {},
                           std::string_view template_name = "clump");

/// A clump template in its principal frame: centre of mass at the origin, inertia diagonal with
/// principal moments ascending (axis x the smallest, z the largest). Geometry only; mass and
/// inertia follow from a density.
struct ClumpTemplate {
  std::string name;
  std::vector<SubSphere> spheres;  ///< sub-spheres in the principal frame, input order kept
  double volume = 0.0;             ///< m³, overlaps counted once
  /// Principal moments per unit density [m⁵], ascending: I = density · principal_moments.
  Vec3 principal_moments;
  /// Where the centre of mass lies in the input frame [m].
  Vec3 centre_of_mass_input;
  /// The principal frame as seen from the input frame: x_input = centre_of_mass_input +
  /// rotate(principal_to_input, x_principal). Proper rotation (no reflection).
  Quaternion principal_to_input;
  double equivalent_diameter = 0.0;  ///< volume-equivalent sphere diameter (6 V / π)^(1/3) [m]
  double bounding_radius = 0.0;      ///< max |centre| + radius about the centre of mass [m]
  double max_length = 0.0;  ///< largest extent (Feret), max over i, j of |ci − cj| + ri + rj [m]
  double min_sub_radius = 0.0;  ///< smallest sub-sphere radius [m] (Rayleigh time step, A8)
  bool exact = false;           ///< moments analytic (see UnionMoments::exact)

  /// Mass [kg] for a density [kg/m³].
  double mass(double density) const { return density * volume; }
  /// Principal moments of inertia [kg·m²] for a density [kg/m³].
  Vec3 principal_inertia(double density) const { return density * principal_moments; }
};

/// Builds a template from sub-spheres given in any frame: validates them (InputError naming
/// `name`), integrates the moments (union_moments) and rotates the spheres into the principal
/// frame. The principal axes' signs are fixed deterministically (the largest component of the
/// first two axes is positive, the third is their cross product).
ClumpTemplate make_clump_template(std::string name, std::span<const SubSphere> spheres,
                                  const InertiaOptions& options = {});

/// The template enlarged uniformly by `factor` about its centre of mass: sub-sphere centres,
/// radii and every length × factor, volume × factor³, principal moments × factor⁵ (so mass
/// ∝ s³ and inertia ∝ s⁵ at one density), principal frame and name unchanged. Exact: no
/// quadrature is redone. Throws InputError naming the template for a factor not finite and > 0.
ClumpTemplate scaled_clump_template(const ClumpTemplate& tmpl, double factor);

}  // namespace chutewear
