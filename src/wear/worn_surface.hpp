// SPDX-License-Identifier: MIT
// The worn surface of a flat liner (docs/liner-life.md): per-triangle worn depths turned into
// vertex displacements along the plate's inward normal, with the volume removed from the mesh
// equal to the Archard volume Σ A_t h_t exactly.
#pragma once

#include <span>
#include <vector>

#include "core/vec3.hpp"
#include "geometry/triangle_mesh.hpp"

namespace chutewear {

/// The depth of each vertex from the worn depths h_t of the triangles around it, area-weighted:
/// d_v = Σ_{t∋v} A_t h_t / Σ_{t∋v} A_t (A_t the rest areas). Moving every vertex by d_v along
/// the plate's inward normal removes the volume Σ_t A_t (d_a + d_b + d_c) / 3 (the prism under
/// a linear height field), and Σ_t A_t/3 Σ_{v∈t} d_v = Σ_v d_v Σ_{t∋v} A_t / 3 = Σ_t A_t h_t:
/// the Archard volume, exactly. Linear in h, so increments add. Throws RunError when the count
/// differs from the mesh's triangles.
std::vector<double> vertex_wear_depths(const TriangleMesh& rest, std::span<const double> depth);

/// Σ_t A_t (d_a + d_b + d_c) / 3: the volume between the rest surface and the surface with its
/// vertices moved by d_v along the plate's normal [m³].
double removed_volume(const TriangleMesh& rest, std::span<const double> vertex_depth);

/// Σ_t A_t h_t [m³].
double archard_volume(const TriangleMesh& rest, std::span<const double> depth);

/// The unit normal of a flat mesh, area-weighted (Σ A_t n_t normalised): towards the bulk.
Vec3 plate_normal(const TriangleMesh& rest);

}  // namespace chutewear
