// SPDX-License-Identifier: MIT
#include "geometry/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <unordered_map>
#include <utility>

#include "core/error.hpp"

namespace chutewear {
namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string format_point(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", v.x, v.y, v.z);
  return buf;
}

std::string format_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

// Merges vertices closer than `tol` [m] with a uniform hash grid of cell size tol: a vertex's
// match, if any, lies in its own cell or one of the 26 around it. The first vertex of a cluster
// is the representative (greedy, in input order). Returns the new index of every input vertex.
std::vector<std::uint32_t> merge_vertices(const std::vector<Vec3>& in, double tol,
                                          std::vector<Vec3>& out) {
  struct CellHash {
    std::size_t operator()(const std::array<std::int64_t, 3>& c) const {
      std::uint64_t h = 1469598103934665603ull;
      for (std::int64_t v : c) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
      return static_cast<std::size_t>(h);
    }
  };
  std::vector<std::uint32_t> map(in.size());
  out.clear();
  if (tol <= 0.0) {
    // Exact duplicates only.
    struct PointHash {
      std::size_t operator()(const Vec3& p) const {
        const std::hash<double> h;
        return h(p.x) ^ (h(p.y) * 31) ^ (h(p.z) * 1031);
      }
    };
    std::unordered_map<Vec3, std::uint32_t, PointHash> seen;
    for (std::size_t i = 0; i < in.size(); ++i) {
      auto [it, inserted] = seen.try_emplace(in[i], static_cast<std::uint32_t>(out.size()));
      if (inserted) out.push_back(in[i]);
      map[i] = it->second;
    }
    return map;
  }
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<std::uint32_t>, CellHash> grid;
  const double tol2 = tol * tol;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Vec3& p = in[i];
    const std::array<std::int64_t, 3> cell{static_cast<std::int64_t>(std::floor(p.x / tol)),
                                           static_cast<std::int64_t>(std::floor(p.y / tol)),
                                           static_cast<std::int64_t>(std::floor(p.z / tol))};
    std::uint32_t found = std::numeric_limits<std::uint32_t>::max();
    double best = tol2;
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          auto it = grid.find({cell[0] + dx, cell[1] + dy, cell[2] + dz});
          if (it == grid.end()) continue;
          for (std::uint32_t j : it->second) {
            const double d2 = norm2(out[j] - p);
            if (d2 <= best) {
              best = d2;
              found = j;
            }
          }
        }
      }
    }
    if (found == std::numeric_limits<std::uint32_t>::max()) {
      found = static_cast<std::uint32_t>(out.size());
      out.push_back(p);
      grid[cell].push_back(found);
    }
    map[i] = found;
  }
  return map;
}

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

void check_option(const std::string& source, const char* name, double value) {
  if (!std::isfinite(value) || value < 0.0) {
    throw InputError(source + ": mesh option " + name + " must be a finite number >= 0, got " +
                     format_number(value));
  }
}

}  // namespace

TriangleMesh build_mesh(std::string name, std::vector<Vec3> vertices,
                        std::vector<Triangle> triangles, const MeshOptions& options) {
  const std::string source = options.source.empty() ? "mesh '" + name + "'" : options.source;
  auto fail = [&](const std::string& what) { throw InputError(source + ": " + what); };
  check_option(source, "merge_tolerance", options.merge_tolerance);
  check_option(source, "coplanar_tolerance", options.coplanar_tolerance);
  check_option(source, "degenerate_tolerance", options.degenerate_tolerance);
  if (triangles.empty()) fail("mesh has no triangles");
  if (triangles.size() >= std::numeric_limits<std::uint32_t>::max()) fail("too many triangles");

  // 1. Validate the input: indices in range, coordinates finite.
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (!finite(vertices[i])) {
      fail("vertex " + std::to_string(i) + " has a non-finite coordinate " +
           format_point(vertices[i]));
    }
  }
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (std::uint32_t v : triangles[t]) {
      if (v >= vertices.size()) {
        fail("triangle " + std::to_string(t) + " refers to vertex " + std::to_string(v) +
             ", but there are only " + std::to_string(vertices.size()) + " vertices");
      }
    }
  }

  // 2. Reject degenerate triangles before merging, so the message points at the input.
  auto degenerate = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const double twice_area = norm(cross(b - a, c - a));
    const double longest2 = std::max({norm2(b - a), norm2(c - b), norm2(a - c)});
    return !(twice_area > options.degenerate_tolerance * longest2);
  };
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    const Vec3 &a = vertices[tri[0]], &b = vertices[tri[1]], &c = vertices[tri[2]];
    if (degenerate(a, b, c)) {
      fail("triangle " + std::to_string(t) + " is degenerate (zero area): corners " +
           format_point(a) + ", " + format_point(b) + ", " + format_point(c));
    }
  }

  // 3. Merge duplicate vertices; the tolerance scales with the mesh size.
  Vec3 lo = vertices[triangles[0][0]], hi = lo;
  for (const auto& tri : triangles) {
    for (std::uint32_t v : tri) {
      const Vec3& p = vertices[v];
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  }
  const double tol = options.merge_tolerance * norm(hi - lo);
  std::vector<Vec3> used;
  {
    // Only referenced vertices take part (and survive).
    std::vector<std::uint32_t> compact(vertices.size(), std::numeric_limits<std::uint32_t>::max());
    for (auto& tri : triangles) {
      for (std::uint32_t& v : tri) {
        if (compact[v] == std::numeric_limits<std::uint32_t>::max()) {
          compact[v] = static_cast<std::uint32_t>(used.size());
          used.push_back(vertices[v]);
        }
        v = compact[v];
      }
    }
  }
  TriangleMesh m;
  m.name_ = std::move(name);
  m.coplanar_tolerance_ = options.coplanar_tolerance;
  const std::vector<std::uint32_t> merged = merge_vertices(used, tol, m.vertices_);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    Triangle tri = triangles[t];
    for (std::uint32_t& v : tri) v = merged[v];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0] ||
        degenerate(m.vertices_[tri[0]], m.vertices_[tri[1]], m.vertices_[tri[2]])) {
      fail("triangle " + std::to_string(t) + " collapses when vertices closer than " +
           format_number(tol) + " m are merged (merge_tolerance " +
           format_number(options.merge_tolerance) +
           " x bounding-box diagonal); lower merge_tolerance or fix the mesh");
    }
    m.triangles_.push_back(tri);
  }
  const std::size_t nt = m.triangles_.size(), nv = m.vertices_.size();

  // 4. Normals and areas (right-hand rule on the vertex order).
  m.compute_normals_and_areas();

  // 5. Edges: one record per vertex pair, with the triangles using it.
  std::unordered_map<std::uint64_t, std::uint32_t> edge_index;
  edge_index.reserve(3 * nt);
  m.triangle_edges_.resize(3 * nt);
  std::vector<std::vector<TriangleId>> edge_tris;
  for (std::size_t t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = m.triangles_[t][k], b = m.triangles_[t][(k + 1) % 3];
      auto [it, inserted] =
          edge_index.try_emplace(edge_key(a, b), static_cast<std::uint32_t>(m.edges_.size()));
      if (inserted) {
        m.edges_.push_back({std::min(a, b), std::max(a, b), EdgeKind::boundary, TriangleId{}});
        edge_tris.emplace_back();
      }
      edge_tris[it->second].push_back(TriangleId(static_cast<std::uint32_t>(t)));
      m.triangle_edges_[3 * t + k] = it->second;
    }
  }
  // Two triangles with the same three vertices would count every contact twice.
  {
    for (std::size_t e = 0; e < edge_tris.size(); ++e) {
      const auto& ts = edge_tris[e];
      for (std::size_t i = 0; i < ts.size(); ++i) {
        for (std::size_t j = i + 1; j < ts.size(); ++j) {
          Triangle a = m.triangles_[index(ts[i])], b = m.triangles_[index(ts[j])];
          std::sort(a.begin(), a.end());
          std::sort(b.begin(), b.end());
          if (a == b) {
            fail("triangles " + std::to_string(index(ts[i])) + " and " +
                 std::to_string(index(ts[j])) + " have the same three vertices");
          }
        }
      }
    }
  }

  // 6. In-plane inward edge normals m = n × (v_{k+1} − v_k) / |...| (points into the triangle
  //    for a counter-clockwise vertex order).
  m.compute_edge_normals();

  // 7. Edge kinds and owners (PHYSICS.md A7.2). Coplanar: the normals agree to the tolerance
  //    (either sign, so an inconsistent winding does not matter) and the triangles lie on
  //    opposite sides of the edge (inward normals opposite; a fold back onto itself is a
  //    crease). The tie owner of a coplanar edge gets the exact negative of the other
  //    triangle's inward normal, so both sides classify a point with the same arithmetic.
  auto local_edge = [&](TriangleId t, std::size_t e) {
    for (int k = 0; k < 3; ++k) {
      if (m.triangle_edges_[3 * index(t) + k] == e) return k;
    }
    return -1;
  };
  for (std::size_t e = 0; e < m.edges_.size(); ++e) {
    const auto& ts = edge_tris[e];
    auto& edge = m.edges_[e];
    edge.owner = *std::max_element(ts.begin(), ts.end());
    if (ts.size() == 1) {
      edge.kind = EdgeKind::boundary;
    } else if (ts.size() == 2) {
      const TriangleId a = std::min(ts[0], ts[1]), b = std::max(ts[0], ts[1]);
      const int ka = local_edge(a, e), kb = local_edge(b, e);
      const Vec3& ma = m.edge_normals_[3 * index(a) + ka];
      Vec3& mb = m.edge_normals_[3 * index(b) + kb];
      const bool parallel = std::abs(dot(m.normals_[index(a)], m.normals_[index(b)])) >=
                            1.0 - options.coplanar_tolerance;
      if (parallel && dot(ma, mb) < 0.0) {
        edge.kind = EdgeKind::coplanar;
        mb = -ma;
      } else {
        edge.kind = EdgeKind::crease;
      }
    } else {
      edge.kind = EdgeKind::crease;
    }
  }
  // Per (triangle, edge) slot, the other triangles on that edge.
  m.neighbour_slot_offsets_.assign(3 * nt + 1, 0);
  for (std::size_t s = 0; s < 3 * nt; ++s) {
    m.neighbour_slot_offsets_[s + 1] =
        m.neighbour_slot_offsets_[s] +
        static_cast<std::uint32_t>(edge_tris[m.triangle_edges_[s]].size() - 1);
  }
  m.edge_neighbours_.reserve(m.neighbour_slot_offsets_.back());
  for (std::size_t s = 0; s < 3 * nt; ++s) {
    for (TriangleId other : edge_tris[m.triangle_edges_[s]]) {
      if (index(other) != s / 3) m.edge_neighbours_.push_back(other);
    }
  }

  // 8. Vertex → triangles and vertex → vertices (CSR), flatness and owners.
  m.vertex_offsets_.assign(nv + 1, 0);
  for (const auto& tri : m.triangles_) {
    for (std::uint32_t v : tri) ++m.vertex_offsets_[v + 1];
  }
  std::partial_sum(m.vertex_offsets_.begin(), m.vertex_offsets_.end(), m.vertex_offsets_.begin());
  m.vertex_triangles_.resize(m.vertex_offsets_.back());
  {
    std::vector<std::uint32_t> fill(m.vertex_offsets_.begin(), m.vertex_offsets_.end() - 1);
    for (std::size_t t = 0; t < nt; ++t) {
      for (std::uint32_t v : m.triangles_[t]) {
        m.vertex_triangles_[fill[v]++] = TriangleId(static_cast<std::uint32_t>(t));
      }
    }
  }
  m.vertex_flat_.assign(nv, 1);
  m.vertex_interior_.assign(nv, 1);
  m.vertex_owner_.assign(nv, TriangleId{});
  m.vertex_tie_radius_.assign(nv, std::numeric_limits<double>::infinity());
  m.neighbour_offsets_.assign(nv + 1, 0);
  std::vector<std::uint32_t> nbrs;
  for (std::uint32_t v = 0; v < nv; ++v) {
    nbrs.clear();
    for (TriangleId t : m.vertex_triangles(v)) {
      m.vertex_owner_[v] = std::max(m.vertex_owner_[v], t);
      const auto& tri = m.triangles_[index(t)];
      for (int k = 0; k < 3; ++k) {
        if (tri[k] != v && tri[(k + 1) % 3] != v) continue;
        const auto& e = m.edges_[m.triangle_edges_[3 * index(t) + k]];
        if (e.kind == EdgeKind::crease) m.vertex_flat_[v] = 0;
        if (e.kind == EdgeKind::boundary) m.vertex_interior_[v] = 0;
        const std::uint32_t w = e.lo == v ? e.hi : e.lo;
        nbrs.push_back(w);
        m.vertex_tie_radius_[v] =
            std::min(m.vertex_tie_radius_[v], 1e-7 * norm(m.vertices_[w] - m.vertices_[v]));
      }
    }
    // Flat also needs every triangle in the owner's plane (two sheets may touch at a point).
    for (TriangleId t : m.vertex_triangles(v)) {
      if (std::abs(dot(m.normals_[index(t)], m.normals_[index(m.vertex_owner_[v])])) <
          1.0 - options.coplanar_tolerance) {
        m.vertex_flat_[v] = 0;
      }
    }
    std::sort(nbrs.begin(), nbrs.end());
    nbrs.erase(std::unique(nbrs.begin(), nbrs.end()), nbrs.end());
    m.vertex_neighbours_.insert(m.vertex_neighbours_.end(), nbrs.begin(), nbrs.end());
    m.neighbour_offsets_[v + 1] = static_cast<std::uint32_t>(m.vertex_neighbours_.size());
  }

  // 9. Coplanar groups at each vertex: its triangles joined across coplanar edges meeting the
  //    vertex (flood fill over the few triangles of the fan); each group's owner is its largest id.
  m.corner_group_owner_.assign(3 * nt, TriangleId{});
  m.group_offsets_.assign(nv + 1, 0);
  std::vector<TriangleId> fan;
  std::vector<std::uint8_t> seen;
  for (std::uint32_t v = 0; v < nv; ++v) {
    const auto tris = m.vertex_triangles(v);
    fan.assign(tris.begin(), tris.end());
    seen.assign(fan.size(), 0);
    auto corner_of = [&](TriangleId t) {
      const auto& tri = m.triangles_[index(t)];
      return static_cast<int>(std::find(tri.begin(), tri.end(), v) - tri.begin());
    };
    for (std::size_t start = 0; start < fan.size(); ++start) {
      if (seen[start]) continue;
      std::vector<std::size_t> members;
      std::vector<std::size_t> todo{start};
      seen[start] = 1;
      while (!todo.empty()) {
        const std::size_t i = todo.back();
        todo.pop_back();
        members.push_back(i);
        const TriangleId t = fan[i];
        const int j = corner_of(t);
        for (int k : {j, (j + 2) % 3}) {  // the two edges of t that meet v
          if (m.edges_[m.triangle_edges_[3 * index(t) + k]].kind != EdgeKind::coplanar) continue;
          for (TriangleId x : m.edge_neighbours(t, k)) {
            const auto it = std::find(fan.begin(), fan.end(), x);
            const std::size_t xi = static_cast<std::size_t>(it - fan.begin());
            if (it != fan.end() && !seen[xi]) {
              seen[xi] = 1;
              todo.push_back(xi);
            }
          }
        }
      }
      TriangleId owner = fan[members[0]];
      for (std::size_t i : members) owner = std::max(owner, fan[i]);
      for (std::size_t i : members) {
        m.corner_group_owner_[3 * index(fan[i]) + corner_of(fan[i])] = owner;
      }
      m.vertex_group_owners_.push_back(owner);
    }
    m.group_offsets_[v + 1] = static_cast<std::uint32_t>(m.vertex_group_owners_.size());
  }
  return m;
}

TriangleMesh build_mesh_from_facets(std::string name,
                                    const std::vector<std::array<Vec3, 3>>& facets,
                                    const MeshOptions& options) {
  std::vector<Vec3> vertices;
  std::vector<Triangle> triangles;
  vertices.reserve(3 * facets.size());
  triangles.reserve(facets.size());
  for (const auto& f : facets) {
    const auto i = static_cast<std::uint32_t>(vertices.size());
    vertices.insert(vertices.end(), f.begin(), f.end());
    triangles.push_back({i, i + 1, i + 2});
  }
  return build_mesh(std::move(name), std::move(vertices), std::move(triangles), options);
}

double TriangleMesh::total_area() const {
  return std::accumulate(areas_.begin(), areas_.end(), 0.0);
}

std::span<const TriangleId> TriangleMesh::edge_neighbours(TriangleId t, int k) const {
  const std::size_t s = 3 * index(t) + static_cast<std::size_t>(k);
  return std::span<const TriangleId>(edge_neighbours_)
      .subspan(neighbour_slot_offsets_[s],
               neighbour_slot_offsets_[s + 1] - neighbour_slot_offsets_[s]);
}

std::span<const TriangleId> TriangleMesh::vertex_triangles(std::uint32_t v) const {
  return std::span<const TriangleId>(vertex_triangles_)
      .subspan(vertex_offsets_[v], vertex_offsets_[v + 1] - vertex_offsets_[v]);
}

std::span<const TriangleId> TriangleMesh::vertex_groups(std::uint32_t v) const {
  return std::span<const TriangleId>(vertex_group_owners_)
      .subspan(group_offsets_[v], group_offsets_[v + 1] - group_offsets_[v]);
}

std::span<const std::uint32_t> TriangleMesh::vertex_neighbours(std::uint32_t v) const {
  return std::span<const std::uint32_t>(vertex_neighbours_)
      .subspan(neighbour_offsets_[v], neighbour_offsets_[v + 1] - neighbour_offsets_[v]);
}

bool TriangleMesh::edge_active(TriangleId t, int k) const {
  const Edge& e = edges_[edge_of(t, k)];
  return e.kind != EdgeKind::coplanar && e.owner == t;
}

bool TriangleMesh::vertex_active(TriangleId t, int j) const {
  const std::uint32_t v = triangles_[index(t)][static_cast<std::size_t>(j)];
  const bool flat_interior = vertex_flat_[v] != 0 && vertex_interior_[v] != 0;
  return !flat_interior && vertex_owner_[v] == t;
}

void TriangleMesh::compute_normals_and_areas() {
  const std::size_t nt = triangles_.size();
  normals_.resize(nt);
  areas_.resize(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto [a, b, c] = corners(TriangleId(static_cast<std::uint32_t>(t)));
    const Vec3 n = cross(b - a, c - a);
    const double len = norm(n);
    normals_[t] = n / len;
    areas_[t] = 0.5 * len;
  }
}

void TriangleMesh::compute_edge_normals() {
  const std::size_t nt = triangles_.size();
  edge_normals_.resize(3 * nt);
  for (std::size_t t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = vertices_[triangles_[t][(k + 1) % 3]] - vertices_[triangles_[t][k]];
      const Vec3 in = cross(normals_[t], e);
      edge_normals_[3 * t + k] = in / norm(in);
    }
  }
}

void TriangleMesh::move_vertices(std::span<const Vec3> positions) {
  if (positions.size() != vertices_.size())
    throw RunError("mesh " + name_ + ": " + std::to_string(positions.size()) +
                   " vertex positions given for " + std::to_string(vertices_.size()) + " vertices");
  vertices_.assign(positions.begin(), positions.end());
  ++revision_;
  compute_normals_and_areas();
  compute_edge_normals();
  // The tie of each coplanar edge (step 7 of build_mesh): the higher triangle takes the exact
  // negative of the lower one's inward normal.
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    const auto id = TriangleId(static_cast<std::uint32_t>(t));
    for (int k = 0; k < 3; ++k) {
      if (edge_kind(id, k) != EdgeKind::coplanar) continue;
      const TriangleId other = edge_neighbours(id, k).front();
      if (other < id)
        edge_normals_[3 * t + static_cast<std::size_t>(k)] =
            -edge_inward_normal(other, local_edge_in(other, id, k));
    }
  }
}

bool TriangleMesh::is_coplanar_neighbour(TriangleId t1, TriangleId t2) const {
  if (t1 == t2) return false;
  const Triangle& a = triangles_[index(t1)];
  const Triangle& b = triangles_[index(t2)];
  const bool share = std::any_of(a.begin(), a.end(), [&](std::uint32_t v) {
    return std::find(b.begin(), b.end(), v) != b.end();
  });
  return share &&
         std::abs(dot(normals_[index(t1)], normals_[index(t2)])) >= 1.0 - coplanar_tolerance_;
}

int TriangleMesh::local_edge_in(TriangleId t2, TriangleId t, int k) const {
  const std::size_t e = edge_of(t, k);
  for (int k2 = 0; k2 < 3; ++k2) {
    if (edge_of(t2, k2) == e) return k2;
  }
  return -1;
}

std::size_t TriangleMesh::num_boundary_edges() const {
  return static_cast<std::size_t>(std::count_if(
      edges_.begin(), edges_.end(), [](const Edge& e) { return e.kind == EdgeKind::boundary; }));
}

double TriangleMesh::boundary_length() const {
  double sum = 0.0;
  for (const Edge& e : edges_) {
    if (e.kind == EdgeKind::boundary) sum += norm(vertices_[e.hi] - vertices_[e.lo]);
  }
  return sum;
}

bool TriangleMesh::is_consistently_oriented() const {
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const TriangleId id{static_cast<std::uint32_t>(t)};
      const auto nbrs = edge_neighbours(id, k);
      if (nbrs.size() != 1) continue;
      // The neighbour must traverse the shared edge the other way round.
      const std::uint32_t a = triangles_[t][k], b = triangles_[t][(k + 1) % 3];
      const Triangle& o = triangles_[index(nbrs[0])];
      for (int k2 = 0; k2 < 3; ++k2) {
        if (o[k2] == a && o[(k2 + 1) % 3] == b) return false;
      }
    }
  }
  return true;
}

}  // namespace chutewear
