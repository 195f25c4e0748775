// SPDX-License-Identifier: MIT
#include "dem/mesh_candidates.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "dem/parallel.hpp"
#include "geometry/closest_point.hpp"

namespace chutewear {
namespace {

// Triangles binned by their bounding boxes into cubic cells (body frame). A sphere's candidates
// come from the cells its inflated bounding box touches; the exact distance test follows.
class TriangleGrid {
 public:
  TriangleGrid(const TriangleMesh& mesh, double reach) {
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const Vec3& v : mesh.vertices())
      for (int d = 0; d < 3; ++d) {
        lo[d] = std::min(lo[d], v[d]);
        hi[d] = std::max(hi[d], v[d]);
      }
    // Cells of at least the query diameter (≤ 8 cells per query), grown until the grid has
    // no more than ~ 8 cells per triangle (at least 4096): the grid is rebuilt with the
    // candidates, every few steps in fast flow, so its size must follow the mesh, not the
    // space around it (a 2²²-cell floor cost a third of a transfer-chute run in memset).
    const double max_cells = std::max(8.0 * mesh.num_triangles(), 4096.0);
    cell_ = std::max(2.0 * reach, 1e-12);
    for (;;) {
      double cells = 1.0;
      for (int d = 0; d < 3; ++d) cells *= std::floor((hi[d] - lo[d]) / cell_) + 1.0;
      if (cells <= max_cells) break;
      cell_ *= 1.5;
    }
    origin_ = lo;
    for (int d = 0; d < 3; ++d) dims_[d] = static_cast<int>((hi[d] - lo[d]) / cell_) + 1;
    const std::size_t n_cells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
    // Counting sort of (cell, triangle) pairs.
    start_.assign(n_cells + 1, 0);
    auto for_cells = [&](std::size_t t, auto&& f) {
      const auto c = mesh.corners(TriangleId(t));
      int a[3], b[3];
      for (int d = 0; d < 3; ++d) {
        const double mn = std::min({c[0][d], c[1][d], c[2][d]});
        const double mx = std::max({c[0][d], c[1][d], c[2][d]});
        a[d] = clamp_cell(mn, d);
        b[d] = clamp_cell(mx, d);
      }
      for (int k = a[2]; k <= b[2]; ++k)
        for (int j = a[1]; j <= b[1]; ++j)
          for (int i = a[0]; i <= b[0]; ++i) f(cell_index(i, j, k));
    };
    for (std::size_t t = 0; t < mesh.num_triangles(); ++t)
      for_cells(t, [&](std::size_t c) { ++start_[c + 1]; });
    for (std::size_t c = 0; c < n_cells; ++c) start_[c + 1] += start_[c];
    triangles_.resize(start_[n_cells]);
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t t = 0; t < mesh.num_triangles(); ++t)
      for_cells(t, [&](std::size_t c) { triangles_[fill[c]++] = static_cast<std::uint32_t>(t); });
  }

  // Appends the triangles of the cells overlapping the cube [x − reach, x + reach] (with
  // repeats) to `out`.
  void gather(const Vec3& x, double reach, std::vector<std::uint32_t>& out) const {
    int a[3], b[3];
    for (int d = 0; d < 3; ++d) {
      const double lo = (x[d] - reach - origin_[d]) / cell_;
      const double hi = (x[d] + reach - origin_[d]) / cell_;
      if (hi < 0.0 || lo >= dims_[d]) return;
      a[d] = std::max(0, static_cast<int>(std::floor(lo)));
      b[d] = std::min(dims_[d] - 1, static_cast<int>(std::floor(hi)));
    }
    for (int k = a[2]; k <= b[2]; ++k)
      for (int j = a[1]; j <= b[1]; ++j)
        for (int i = a[0]; i <= b[0]; ++i) {
          const std::size_t c = cell_index(i, j, k);
          out.insert(out.end(), triangles_.begin() + start_[c], triangles_.begin() + start_[c + 1]);
        }
  }

 private:
  int clamp_cell(double v, int d) const {
    return std::clamp(static_cast<int>((v - origin_[d]) / cell_), 0, dims_[d] - 1);
  }
  std::size_t cell_index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * dims_[1] + j) * dims_[0] + i;
  }
  Vec3 origin_;
  double cell_ = 1.0;
  int dims_[3] = {1, 1, 1};
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> triangles_;
};

bool near(const TriangleMesh& mesh, std::uint32_t t, const Vec3& xb, double reach) {
  const auto c = mesh.corners(TriangleId(t));
  // A triangle is no nearer than its plane: most triangles of a cell are rejected by this one
  // dot product before the closest-point search.
  const double height = dot(xb - c[0], mesh.normal(TriangleId(t)));
  if (!(std::abs(height) < reach)) return false;
  return norm2(closest_point_on_triangle(xb, c[0], c[1], c[2]).point - xb) < reach * reach;
}

}  // namespace

// A mesh's grid with what it was built for.
struct MeshCandidateFinder::Grid {
  const TriangleMesh* mesh = nullptr;
  std::uint64_t revision = 0;
  double reach = 0.0;
  TriangleGrid grid;
};

MeshCandidateFinder::MeshCandidateFinder() = default;
MeshCandidateFinder::~MeshCandidateFinder() = default;
MeshCandidateFinder::MeshCandidateFinder(MeshCandidateFinder&&) noexcept = default;
MeshCandidateFinder& MeshCandidateFinder::operator=(MeshCandidateFinder&&) noexcept = default;

namespace {
// Particles are taken in chunks, dynamically (those near a mesh cost far more than those away
// from it); each chunk lists its rows in particle order, so placing the chunks in order gives
// the rows in particle order, whatever the thread count.
constexpr std::size_t kChunk = 128;
}  // namespace

void MeshCandidateFinder::prepare(const std::vector<MeshWall>& meshes, double time,
                                  const std::vector<double>& radius, double skin) {
  poses_.clear();
  if (meshes.empty() || radius.empty()) return;
  const double r_max = *std::max_element(radius.begin(), radius.end());
  const double grid_reach = r_max + skin;
  grids_.resize(meshes.size());
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const TriangleMesh& mesh = meshes[m].mesh();
    std::unique_ptr<Grid>& g = grids_[m];
    if (!g || g->mesh != &mesh || g->revision != mesh.revision() || g->reach != grid_reach)
      g = std::make_unique<Grid>(
          Grid{&mesh, mesh.revision(), grid_reach, TriangleGrid(mesh, grid_reach)});
    poses_.push_back(meshes[m].pose(time));
  }
  chunk_refs_.resize((radius.size() + kChunk - 1) / kChunk);
  row_count_.resize(radius.size());
}

void MeshCandidateFinder::build_in_region(
    const std::vector<MeshWall>& meshes, const std::vector<Vec3>& x,
    const std::vector<double>& radius, double skin, MeshCandidates& out,
    const std::function<void(std::size_t)>& allocate,
    const std::function<void(std::size_t, std::uint32_t, std::uint32_t)>& row_done) {
  const std::size_t n = x.size();
  const bool empty = meshes.empty() || n == 0;
  const std::ptrdiff_t n_chunks = empty ? 0 : static_cast<std::ptrdiff_t>(chunk_refs_.size());
  std::vector<std::uint32_t> found;
#pragma omp for schedule(dynamic, 1)
  for (std::ptrdiff_t c = 0; c < n_chunks; ++c) {
    std::vector<MeshTriangleRef>& mine = chunk_refs_[c];
    mine.clear();
    const std::size_t first = static_cast<std::size_t>(c) * kChunk;
    for (std::size_t i = first; i < std::min(n, first + kChunk); ++i) {
      const double reach = radius[i] + skin;
      const std::size_t before = mine.size();
      for (std::size_t m = 0; m < meshes.size(); ++m) {
        const Vec3 xb = poses_[m].to_body(x[i]);
        found.clear();
        grids_[m]->grid.gather(xb, reach, found);
        std::sort(found.begin(), found.end());
        found.erase(std::unique(found.begin(), found.end()), found.end());
        for (std::uint32_t t : found)
          if (near(meshes[m].mesh(), t, xb, reach))
            mine.push_back({static_cast<std::uint32_t>(m), t});
      }
      row_count_[i] = static_cast<std::uint32_t>(mine.size() - before);
    }
  }
#pragma omp single
  {
    chunk_start_.assign(static_cast<std::size_t>(n_chunks) + 1, 0);
    for (std::ptrdiff_t c = 0; c < n_chunks; ++c)
      chunk_start_[c + 1] = chunk_start_[c] + static_cast<std::uint32_t>(chunk_refs_[c].size());
    out.row_start.assign(n + 1, 0);
    out.ref.resize(chunk_start_.back());
    allocate(out.ref.size());
  }
#pragma omp for schedule(static) nowait
  for (std::ptrdiff_t c = 0; c < n_chunks; ++c) {
    const std::vector<MeshTriangleRef>& mine = chunk_refs_[c];
    std::copy(mine.begin(), mine.end(), out.ref.begin() + chunk_start_[c]);
    const std::size_t first = static_cast<std::size_t>(c) * kChunk;
    std::uint32_t end = chunk_start_[c];
    for (std::size_t i = first; i < std::min(n, first + kChunk); ++i) {
      const std::uint32_t begin = end;
      end += row_count_[i];
      out.row_start[i + 1] = end;
      row_done(i, begin, end);
    }
  }
}

void MeshCandidateFinder::build(const std::vector<MeshWall>& meshes, double time,
                                const std::vector<Vec3>& x, const std::vector<double>& radius,
                                double skin, MeshCandidates& out) {
  prepare(meshes, time, radius, skin);
#pragma omp parallel if (x.size() > static_cast <std::size_t>(kMinParallel))
  build_in_region(
      meshes, x, radius, skin, out, [](std::size_t) {},
      [](std::size_t, std::uint32_t, std::uint32_t) {});
}

void build_mesh_candidates(const std::vector<MeshWall>& meshes, double time,
                           const std::vector<Vec3>& x, const std::vector<double>& radius,
                           double skin, MeshCandidates& out) {
  MeshCandidateFinder().build(meshes, time, x, radius, skin, out);
}

MeshCandidates brute_force_mesh_candidates(const std::vector<MeshWall>& meshes, double time,
                                           const std::vector<Vec3>& x,
                                           const std::vector<double>& radius, double skin) {
  MeshCandidates out;
  out.row_start.push_back(0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      const Vec3 xb = meshes[m].pose(time).to_body(x[i]);
      for (std::uint32_t t = 0; t < meshes[m].mesh().num_triangles(); ++t)
        if (near(meshes[m].mesh(), t, xb, radius[i] + skin))
          out.ref.push_back({static_cast<std::uint32_t>(m), t});
    }
    out.row_start.push_back(static_cast<std::uint32_t>(out.ref.size()));
  }
  return out;
}

}  // namespace chutewear
