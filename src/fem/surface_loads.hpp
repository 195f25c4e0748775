// SPDX-License-Identifier: MIT
// The coupling input: per-triangle wall forces from the DEM, mapped to FEM nodal forces.
#pragma once

#include "fem/mesh.hpp"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace chutewear::fem {

/// Forces on a triangulated surface, plain data so the DEM side can fill it without including
/// FEM headers: triangles[i] are the vertices (m) and force[i] the total force (N) that the
/// bulk material exerts on triangle i, taken as uniformly spread over it.
struct SurfaceTriangleLoads {
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;  ///< vertices, m
  std::vector<Eigen::Vector3d> force;                     ///< total force per triangle, N
};

/// What the mapping did.
struct TriangleMapReport {
  int triangles = 0;        ///< triangles mapped
  int points = 0;           ///< quadrature points used
  double max_distance = 0;  ///< largest distance from a triangle point to the FEM surface, m
};

/// Adds the consistent nodal forces of the triangle loads to f (size 3 n). Each triangle's force
/// becomes a uniform traction F / A; the triangle is split into k^2 sub-triangles (k so that a
/// sub-triangle is at most half an FEM face across) and each sub-triangle's 3-point rule
/// (exact for linear functions) puts its share at the closest point of the surface faces,
/// spread by the face shape functions: f_a += F w_q N_a(xi_q).
/// Because the shape functions sum to one and reproduce linear fields, the total force is
/// preserved exactly, and the total moment is preserved exactly when the triangles lie on the
/// FEM surface (their points project onto themselves); otherwise it shifts by the projection
/// distance, reported as max_distance.
/// Throws chutewear::InputError if the two arrays differ in length, a value is not finite, or
/// the face set is empty.
TriangleMapReport add_triangle_loads(const Mesh& mesh, const std::vector<FaceRef>& surface,
                                     const SurfaceTriangleLoads& loads, Eigen::VectorXd& f);

}  // namespace chutewear::fem
