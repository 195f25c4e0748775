// SPDX-License-Identifier: MIT
// Triangle-mesh walls: vertices, triangles, normals and areas, adjacency, and the edge/vertex
// ownership that makes a sphere touching a shared edge or vertex produce one contact
// (PHYSICS.md A7). A mesh is an immutable value built once by build_mesh().
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace chutewear {

/// Index of a triangle in its mesh (0-based, the order of build_mesh's input).
enum class TriangleId : std::uint32_t {};

/// The storage index of a triangle id.
constexpr std::size_t index(TriangleId id) {
  return static_cast<std::size_t>(id);
}

/// Three vertex indices, counter-clockwise seen from the side the normal points to.
using Triangle = std::array<std::uint32_t, 3>;

/// How the two sides of an edge meet (PHYSICS.md A7).
enum class EdgeKind : std::uint8_t {
  boundary,  ///< one triangle only (an open border)
  coplanar,  ///< two triangles in one plane, on opposite sides of the edge: the faces cover it
  crease,    ///< two non-coplanar triangles, or three or more (non-manifold)
};

/// Options of build_mesh. Tolerances are relative, so they do not depend on the unit of length.
struct MeshOptions {
  /// Vertices closer than merge_tolerance × (bounding-box diagonal) are merged into one.
  double merge_tolerance = 1e-6;
  /// Two triangles are coplanar when |n_i · n_j| ≥ 1 − coplanar_tolerance (LIGGGHTS'
  /// EPSILON_CURVATURE, PHYSICS.md A7).
  double coplanar_tolerance = 1e-5;
  /// A triangle is degenerate when twice its area ≤ degenerate_tolerance × (longest edge)²,
  /// i.e. its height is below that fraction of its longest edge.
  double degenerate_tolerance = 1e-10;
  /// Where the data came from (a file name), for error messages; the mesh name if empty.
  std::string source;
};

class TriangleMesh;

/// Builds a mesh: merges duplicate vertices (see MeshOptions), drops unreferenced vertices,
/// computes normals (right-hand rule on the vertex order) and areas, adjacency and ownership.
/// Throws InputError naming the source for: no triangles, an index out of range, a non-finite
/// coordinate, a degenerate triangle (also one collapsed by the merge), two triangles with the
/// same three vertices, or a non-finite or negative option.
TriangleMesh build_mesh(std::string name, std::vector<Vec3> vertices,
                        std::vector<Triangle> triangles, const MeshOptions& options = {});

/// As build_mesh, from a triangle soup (three corner points per triangle, as in an STL file).
TriangleMesh build_mesh_from_facets(std::string name,
                                    const std::vector<std::array<Vec3, 3>>& facets,
                                    const MeshOptions& options = {});

/// An immutable triangle mesh with topology. Vertex indices are std::uint32_t; local edge k of a
/// triangle joins its local vertices k and (k+1) mod 3.
class TriangleMesh {
 public:
  /// The mesh name (for outputs and messages).
  const std::string& name() const { return name_; }
  /// All vertices [m], merged.
  std::span<const Vec3> vertices() const { return vertices_; }
  /// All triangles, in input order (TriangleId i is triangles()[i]).
  std::span<const Triangle> triangles() const { return triangles_; }
  /// Number of (merged) vertices.
  std::size_t num_vertices() const { return vertices_.size(); }
  /// Number of triangles.
  std::size_t num_triangles() const { return triangles_.size(); }

  /// Vertex indices of triangle t.
  const Triangle& triangle(TriangleId t) const { return triangles_[index(t)]; }
  /// Corner points of triangle t [m].
  std::array<Vec3, 3> corners(TriangleId t) const {
    const Triangle& tri = triangles_[index(t)];
    return {vertices_[tri[0]], vertices_[tri[1]], vertices_[tri[2]]};
  }
  /// Unit normal of triangle t, (v1 − v0) × (v2 − v0) normalised: the side particles are on.
  const Vec3& normal(TriangleId t) const { return normals_[index(t)]; }
  /// Area of triangle t [m²].
  double area(TriangleId t) const { return areas_[index(t)]; }
  /// Sum of all triangle areas [m²].
  double total_area() const;

  /// The other triangles sharing local edge k of t (none on a boundary edge).
  std::span<const TriangleId> edge_neighbours(TriangleId t, int k) const;
  /// All triangles using vertex v.
  std::span<const TriangleId> vertex_triangles(std::uint32_t v) const;
  /// The vertices joined to v by an edge.
  std::span<const std::uint32_t> vertex_neighbours(std::uint32_t v) const;

  /// Kind of local edge k of t.
  EdgeKind edge_kind(TriangleId t, int k) const { return edges_[edge_of(t, k)].kind; }
  /// Whether t owns local edge k: a contact whose closest feature is that edge counts only on
  /// its owner. Coplanar edges are owned by no triangle (the neighbouring faces cover them);
  /// a crease edge by exactly one (the largest id); a boundary edge by its only triangle.
  bool edge_active(TriangleId t, int k) const;
  /// Whether t owns local vertex j: exactly one triangle (the largest id) among those sharing
  /// it, and none when the vertex is inside a flat region (all its edges coplanar).
  bool vertex_active(TriangleId t, int j) const;
  /// Whether t1 and t2 share a vertex and are coplanar (|n1·n2| ≥ 1 − coplanar tolerance): a
  /// sliding contact's tangential history may be handed from one to the other (PHYSICS.md A7.3).
  bool is_coplanar_neighbour(TriangleId t1, TriangleId t2) const;

  /// Number of boundary edges (0 for a closed surface).
  std::size_t num_boundary_edges() const;
  /// Total length of the boundary edges [m].
  double boundary_length() const;
  /// True when the two triangles of every two-triangle edge traverse it in opposite directions,
  /// i.e. the normals of each connected manifold piece all point to the same side.
  bool is_consistently_oriented() const;
  /// The coplanarity threshold this mesh was built with.
  double coplanar_tolerance() const { return coplanar_tolerance_; }

  // Data of the contact kernel (sphere_triangle.cpp); see docs/geometry.md "Ownership".

  /// The canonical reference point of local edge k of t: its endpoint of lower vertex index.
  std::uint32_t edge_origin(TriangleId t, int k) const { return edges_[edge_of(t, k)].lo; }
  /// The other endpoint of local edge k of t (higher vertex index).
  std::uint32_t edge_end(TriangleId t, int k) const { return edges_[edge_of(t, k)].hi; }
  /// Unit vector in the plane of t, normal to local edge k, pointing into t. On a coplanar edge
  /// the two triangles store exact negatives, so both classify a point identically.
  const Vec3& edge_inward_normal(TriangleId t, int k) const {
    return edge_normals_[3 * index(t) + static_cast<std::size_t>(k)];
  }
  /// The triangle that breaks ties on local edge k of t (a point exactly on a coplanar edge
  /// belongs to it; a crease or boundary edge contact counts on it).
  TriangleId edge_owner(TriangleId t, int k) const { return edges_[edge_of(t, k)].owner; }
  /// Local index of the edge of t2 that t2 shares with local edge k of t (t2 must be a neighbour).
  int local_edge_in(TriangleId t2, TriangleId t, int k) const;
  /// True when no crease edge meets v and all its triangles are coplanar with its owner.
  bool vertex_flat(std::uint32_t v) const { return vertex_flat_[v] != 0; }
  /// The triangle owning vertex v (largest id among its triangles).
  TriangleId vertex_owner(std::uint32_t v) const { return vertex_owner_[v]; }
  /// Radius [m] of the tie discs at v (1e-7 × shortest edge at v): a sphere centre that projects
  /// this close to v onto a coplanar group's plane belongs to that group's owner alone.
  double vertex_tie_radius(std::uint32_t v) const { return vertex_tie_radius_[v]; }
  /// Owner (largest id) of the coplanar group of local vertex j of t: the triangles at that
  /// vertex reachable from t across coplanar edges meeting the vertex.
  TriangleId corner_group_owner(TriangleId t, int j) const {
    return corner_group_owner_[3 * index(t) + static_cast<std::size_t>(j)];
  }
  /// The owners of all coplanar groups at vertex v (one per distinct plane, or fold, at v).
  std::span<const TriangleId> vertex_groups(std::uint32_t v) const;

  /// Moves every vertex to `positions` (same count and order) and recomputes normals, areas
  /// and edge normals. The topology and the feature classification (coplanar edges, flat
  /// vertices, owners) of the built shape are kept: meant for small elastic deformations
  /// (the FEM's, a fraction of a degree), not for a change of shape. Throws RunError when the
  /// count differs.
  void move_vertices(std::span<const Vec3> positions);
  /// How many times the vertices moved (move_vertices): what is built on the positions (a
  /// search grid) is current while this is unchanged.
  std::uint64_t revision() const { return revision_; }

 private:
  TriangleMesh() = default;
  void compute_normals_and_areas();
  void compute_edge_normals();

  struct Edge {
    std::uint32_t lo = 0, hi = 0;  // vertex indices, lo < hi
    EdgeKind kind = EdgeKind::boundary;
    TriangleId owner{};
  };

  std::size_t edge_of(TriangleId t, int k) const {
    return triangle_edges_[3 * index(t) + static_cast<std::size_t>(k)];
  }

  friend TriangleMesh build_mesh(std::string, std::vector<Vec3>, std::vector<Triangle>,
                                 const MeshOptions&);

  std::string name_;
  std::vector<Vec3> vertices_;
  std::uint64_t revision_ = 0;
  std::vector<Triangle> triangles_;
  std::vector<Vec3> normals_;
  std::vector<double> areas_;
  std::vector<std::uint32_t> triangle_edges_;  // 3 per triangle: index into edges_
  std::vector<Vec3> edge_normals_;             // 3 per triangle: inward in-plane edge normal
  std::vector<Edge> edges_;
  std::vector<std::uint32_t> neighbour_slot_offsets_;  // CSR per (triangle, edge) slot, 3n + 1
  std::vector<TriangleId> edge_neighbours_;
  std::vector<std::uint32_t> vertex_offsets_;  // CSR into vertex_triangles_, size n_vertices + 1
  std::vector<TriangleId> vertex_triangles_;
  std::vector<std::uint32_t> neighbour_offsets_;  // CSR into vertex_neighbours_
  std::vector<std::uint32_t> vertex_neighbours_;
  std::vector<std::uint8_t> vertex_flat_;
  std::vector<std::uint8_t> vertex_interior_;  // no boundary edge meets the vertex
  std::vector<TriangleId> vertex_owner_;
  std::vector<double> vertex_tie_radius_;
  std::vector<TriangleId> corner_group_owner_;  // 3 per triangle
  std::vector<std::uint32_t> group_offsets_;    // CSR into vertex_group_owners_
  std::vector<TriangleId> vertex_group_owners_;
  double coplanar_tolerance_ = 1e-5;
};

}  // namespace chutewear
