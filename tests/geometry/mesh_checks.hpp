// SPDX-License-Identifier: MIT
// Helpers shared by the geometry tests: all contacts of a sphere with a mesh, the ownership
// invariants, and InputError message checks.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "geometry/sphere_triangle.hpp"
#include "geometry/triangle_mesh.hpp"

namespace chutewear::test {

/// Every contact the mesh reports for the sphere (brute force over all triangles).
inline std::vector<std::pair<TriangleId, SphereTriangleContact>> all_contacts(
    const TriangleMesh& mesh, const Vec3& centre, double radius) {
  std::vector<std::pair<TriangleId, SphereTriangleContact>> out;
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
    const TriangleId id{static_cast<std::uint32_t>(t)};
    if (auto c = sphere_triangle_contact(centre, radius, mesh, id)) out.emplace_back(id, *c);
  }
  return out;
}

/// PHYSICS.md A7 ownership: a coplanar edge is active nowhere, every other edge on exactly one
/// of its triangles; a vertex inside a flat region nowhere, every other vertex on exactly one.
inline void expect_ownership_invariants(const TriangleMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<int, EdgeKind>> edges;
  std::vector<int> vertex_active(mesh.num_vertices(), 0);
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
    const TriangleId id{static_cast<std::uint32_t>(t)};
    for (int k = 0; k < 3; ++k) {
      auto& e = edges[{mesh.edge_origin(id, k), mesh.edge_end(id, k)}];
      e.first += mesh.edge_active(id, k) ? 1 : 0;
      e.second = mesh.edge_kind(id, k);
      if (mesh.vertex_active(id, k)) ++vertex_active[mesh.triangle(id)[k]];
    }
  }
  for (const auto& [key, e] : edges) {
    EXPECT_EQ(e.first, e.second == EdgeKind::coplanar ? 0 : 1)
        << "edge " << key.first << "-" << key.second;
  }
  for (std::uint32_t v = 0; v < mesh.num_vertices(); ++v) {
    bool interior_flat = mesh.vertex_flat(v);
    for (TriangleId t : mesh.vertex_triangles(v)) {
      for (int k = 0; k < 3; ++k) {
        const bool touches = mesh.edge_origin(t, k) == v || mesh.edge_end(t, k) == v;
        if (touches && mesh.edge_kind(t, k) == EdgeKind::boundary) interior_flat = false;
      }
    }
    EXPECT_EQ(vertex_active[v], interior_flat ? 0 : 1) << "vertex " << v;
  }
}

/// Runs f, expects an InputError whose message contains every one of `parts`.
template <class F>
void expect_input_error(F&& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const auto& p : parts)
      EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  }
}

}  // namespace chutewear::test
