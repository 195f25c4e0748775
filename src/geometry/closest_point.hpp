// SPDX-License-Identifier: MIT
// Closest point of a triangle to a point, with the Voronoi region it lies in (face, edge, vertex).
// Method: Ericson, Real-Time Collision Detection (2005), §5.1.5, written here from the region
// tests.
#pragma once

#include <array>
#include <cstdint>

#include "core/vec3.hpp"

namespace chutewear {

/// Where on a triangle (a, b, c) a closest point lies. Edge k joins vertex k and vertex (k+1) mod
/// 3: edge0 = ab, edge1 = bc, edge2 = ca; vertex0 = a, vertex1 = b, vertex2 = c.
enum class TriangleRegion : std::uint8_t { face, edge0, edge1, edge2, vertex0, vertex1, vertex2 };

/// Edge region of local edge k (0, 1, 2).
constexpr TriangleRegion edge_region(int k) {
  return static_cast<TriangleRegion>(1 + k);
}
/// Vertex region of local vertex j (0, 1, 2).
constexpr TriangleRegion vertex_region(int j) {
  return static_cast<TriangleRegion>(4 + j);
}

/// Result of closest_point_on_triangle.
struct ClosestPoint {
  Vec3 point;                           ///< the closest point of the (filled) triangle [m]
  TriangleRegion region{};              ///< the feature the point lies on
  std::array<double, 3> barycentric{};  ///< point = Σ bary_k · vertex_k, each in [0, 1], sum 1
};

/// Closest point of the triangle (a, b, c) to p. Pure; the triangle must not be degenerate.
/// Ties between regions go to the lower-dimensional feature (a point exactly on the boundary
/// between a vertex and an edge region is reported as the vertex).
inline ClosestPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                              const Vec3& c) {
  // The tests below are the signs of dot products that bound each Voronoi region
  // (Ericson §5.1.5): vertex regions first, then edges, the face last.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, TriangleRegion::vertex0, {1.0, 0.0, 0.0}};

  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, TriangleRegion::vertex1, {0.0, 1.0, 0.0}};

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {a + v * ab, TriangleRegion::edge0, {1.0 - v, v, 0.0}};
  }

  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, TriangleRegion::vertex2, {0.0, 0.0, 1.0}};

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {a + w * ac, TriangleRegion::edge2, {1.0 - w, 0.0, w}};
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), TriangleRegion::edge1, {0.0, 1.0 - w, w}};
  }

  // Inside the face: va, vb, vc are proportional to the barycentric coordinates.
  const double inv = 1.0 / (va + vb + vc);
  const double v = vb * inv, w = vc * inv;
  return {a + v * ab + w * ac, TriangleRegion::face, {1.0 - v - w, v, w}};
}

}  // namespace chutewear
