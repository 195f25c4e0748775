// SPDX-License-Identifier: MIT
// Which triangle reports a contact is decided with quantities every triangle around a feature
// computes with the same arithmetic on the same stored numbers (the edge's reference vertex and
// inward normals, the vertex and its owner's normal). A point on the border between two
// triangles' regions is therefore assigned to exactly one of them, even in floating point.
#include "geometry/sphere_triangle.hpp"

#include <cmath>
#include <limits>

namespace chutewear {
namespace {

// Signed distance of c from the line of local edge k of t, in the plane of t, > 0 towards t.
double side(const TriangleMesh& m, const Vec3& c, TriangleId t, int k) {
  return dot(c - m.vertices()[m.edge_origin(t, k)], m.edge_inward_normal(t, k));
}

// dot(c − from, to − from): > 0 when c projects beyond `from` towards `to`.
double along(const Vec3& c, const Vec3& from, const Vec3& to) {
  return dot(c - from, to - from);
}

// Whether c projects onto t's side of local edge k. Exactly on the line: a coplanar edge belongs
// to its owner only; a face is closed on boundary and crease edges (a face beats an edge).
bool inside_edge(const TriangleMesh& m, const Vec3& c, TriangleId t, int k) {
  const double s = side(m, c, t, k);
  if (s != 0.0) return s > 0.0;
  return m.edge_kind(t, k) != EdgeKind::coplanar || m.edge_owner(t, k) == t;
}

bool face_covers(const TriangleMesh& m, const Vec3& c, TriangleId t) {
  return inside_edge(m, c, t, 0) && inside_edge(m, c, t, 1) && inside_edge(m, c, t, 2);
}

// Whether c projects onto the plane of group owner g within the tie disc of vertex v. Every
// triangle at v evaluates this with the same numbers (v, g's normal), so all agree.
bool in_tie_disc(const TriangleMesh& m, const Vec3& c, std::uint32_t v, TriangleId g) {
  const Vec3 d = c - m.vertices()[v];
  const double h = dot(d, m.normal(g));
  const double rho = m.vertex_tie_radius(v);
  return norm2(d) - h * h <= rho * rho;
}

// Whether a coplanar group at v claims c through its tie disc (edges and the vertex then defer).
bool claimed_by_a_group(const TriangleMesh& m, const Vec3& c, std::uint32_t v) {
  for (TriangleId g : m.vertex_groups(v)) {
    if (in_tie_disc(m, c, v, g)) return true;
  }
  return false;
}

std::optional<SphereTriangleContact> contact_at(const Vec3& c, double r, const Vec3& q,
                                                const Vec3& face_normal, TriangleRegion region) {
  const Vec3 d = c - q;
  const double dist = norm(d);
  if (dist >= r) return std::nullopt;
  return SphereTriangleContact{r - dist, dist > 0.0 ? d / dist : face_normal, q, region};
}

}  // namespace

std::optional<SphereTriangleContact> sphere_triangle_contact(const Vec3& c, double r,
                                                             const TriangleMesh& m, TriangleId t) {
  const auto [a, b, cc] = m.corners(t);
  const Vec3& n = m.normal(t);
  const Triangle& tri = m.triangle(t);
  const auto vertices = m.vertices();

  // 0. The plane distance bounds the distance to the triangle from below.
  const double h = dot(c - a, n);
  if (!(std::abs(h) < r)) return std::nullopt;

  // 1. A centre over a vertex (within the tie disc of t's coplanar group there) belongs to the
  //    group's owner alone: several edge lines meet at the vertex, and their side tests cannot
  //    all be consistent at once.
  for (int j = 0; j < 3; ++j) {
    const TriangleId owner = m.corner_group_owner(t, j);
    if (in_tie_disc(m, c, tri[j], owner)) {
      if (owner != t) return std::nullopt;
      const ClosestPoint cp = closest_point_on_triangle(c, a, b, cc);
      return contact_at(c, r, cp.point, h >= 0.0 ? n : -n, cp.region);
    }
  }

  // 2. Face: the centre projects into the triangle (borders assigned as in inside_edge).
  const bool in[3] = {inside_edge(m, c, t, 0), inside_edge(m, c, t, 1), inside_edge(m, c, t, 2)};
  if (in[0] && in[1] && in[2]) {
    return SphereTriangleContact{r - std::abs(h), h >= 0.0 ? n : -n, c - h * n,
                                 TriangleRegion::face};
  }

  // 3. Edge: the centre projects outside across edge k and between its end planes.
  for (int k = 0; k < 3; ++k) {
    if (in[k]) continue;
    const Vec3& p = vertices[m.edge_origin(t, k)];
    const Vec3& q = vertices[m.edge_end(t, k)];
    const double s = along(c, p, q);
    if (!(s > 0.0 && along(c, q, p) > 0.0)) continue;
    // A coplanar edge is covered by the neighbour's face; a crease counts once, on its owner,
    // and only where no face on it covers the centre (those report a face contact instead).
    if (m.edge_kind(t, k) == EdgeKind::coplanar || m.edge_owner(t, k) != t) return std::nullopt;
    for (TriangleId x : m.edge_neighbours(t, k)) {
      if (side(m, c, x, m.local_edge_in(x, t, k)) >= 0.0) return std::nullopt;
    }
    if (claimed_by_a_group(m, c, m.edge_origin(t, k)) ||
        claimed_by_a_group(m, c, m.edge_end(t, k))) {
      return std::nullopt;
    }
    const Vec3 pq = q - p;
    return contact_at(c, r, p + (s / norm2(pq)) * pq, n, edge_region(k));
  }

  // 4. Vertex: the nearest corner on an edge the centre is outside of.
  int j = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (in[k]) continue;
    for (int e : {k, (k + 1) % 3}) {
      const double d2 = norm2(c - vertices[tri[e]]);
      if (d2 < best) {
        best = d2;
        j = e;
      }
    }
  }
  if (j < 0 || !m.vertex_active(t, j)) return std::nullopt;
  // The vertex counts where the centre is behind it along every edge that meets it (edges claim
  // the open strips between their end planes) and no face at the vertex covers the centre.
  const std::uint32_t v = tri[j];
  for (std::uint32_t w : m.vertex_neighbours(v)) {
    if (along(c, vertices[v], vertices[w]) > 0.0) return std::nullopt;
  }
  for (TriangleId x : m.vertex_triangles(v)) {
    if (face_covers(m, c, x)) return std::nullopt;
  }
  if (claimed_by_a_group(m, c, v)) return std::nullopt;
  return contact_at(c, r, vertices[v], h >= 0.0 ? n : -n, vertex_region(j));
}

}  // namespace chutewear
