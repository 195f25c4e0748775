// SPDX-License-Identifier: MIT
#include "dem/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dem/parallel.hpp"

namespace chutewear {
namespace {

struct Grid {
  Vec3 lo;
  double inv_cell = 0.0;
  int nx = 1, ny = 1, nz = 1;
  std::vector<std::uint32_t> cell_start;  // size cells + 1
  std::vector<std::uint32_t> items;       // particle indices sorted by cell, ascending within

  int clamp_coord(double v, double lo_v, int n) const {
    const int c = static_cast<int>((v - lo_v) * inv_cell);
    return std::clamp(c, 0, n - 1);
  }
  std::size_t cell_of(const Vec3& p, int& cx, int& cy, int& cz) const {
    cx = clamp_coord(p.x, lo.x, nx);
    cy = clamp_coord(p.y, lo.y, ny);
    cz = clamp_coord(p.z, lo.z, nz);
    return (static_cast<std::size_t>(cz) * ny + cy) * nx + cx;
  }
};

// Steps 1–2 of the build: bounding box, cell size, counting sort of particles into cells.
Grid make_grid(const std::vector<Vec3>& x, double cell) {
  Grid g;
  Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
          std::numeric_limits<double>::max()};
  Vec3 hi = -lo;
  for (const Vec3& p : x) {
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  }
  // A few escaped particles must not blow up the grid: grow cells until there are at most
  // ~8 cells per particle (a coarse grid is still correct, only slower).
  const double max_cells = 8.0 * static_cast<double>(x.size()) + 64.0;
  for (;;) {
    double cells = 1.0;
    int n[3];
    for (int d = 0; d < 3; ++d) {
      n[d] = static_cast<int>(std::floor((hi[d] - lo[d]) / cell)) + 1;
      cells *= n[d];
    }
    if (cells <= max_cells) {
      g.nx = n[0];
      g.ny = n[1];
      g.nz = n[2];
      break;
    }
    cell *= 1.5;
  }
  g.lo = lo;
  g.inv_cell = 1.0 / cell;
  const std::size_t n_cells = static_cast<std::size_t>(g.nx) * g.ny * g.nz;
  std::vector<std::uint32_t> cell_index(x.size());
  g.cell_start.assign(n_cells + 1, 0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    int cx, cy, cz;
    cell_index[i] = static_cast<std::uint32_t>(g.cell_of(x[i], cx, cy, cz));
    ++g.cell_start[cell_index[i] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) g.cell_start[c + 1] += g.cell_start[c];
  g.items.resize(x.size());
  std::vector<std::uint32_t> fill(g.cell_start.begin(), g.cell_start.end() - 1);
  for (std::size_t i = 0; i < x.size(); ++i)
    g.items[fill[cell_index[i]]++] = static_cast<std::uint32_t>(i);
  return g;
}

}  // namespace

void build_neighbor_list(const std::vector<Vec3>& x, const std::vector<double>& radius, double skin,
                         NeighborList& out) {
  const std::size_t n = x.size();
  out.skin = skin;
  out.x_at_build = x;
  out.row_start.assign(n + 1, 0);
  out.partner.clear();
  if (n == 0) {
    out.in_start.assign(1, 0);
    out.in_pair.clear();
    return;
  }
  const double r_max = *std::max_element(radius.begin(), radius.end());
  const Grid g = make_grid(x, 2.0 * r_max + skin);

  // Step 3: the particles are cut into fixed blocks, scanned by the threads in any order; each
  // block keeps its rows, and the blocks are concatenated in particle order, so the list is the
  // same for any thread count and schedule.
  const std::size_t block_size = 2048;
  const std::size_t n_blocks = (n + block_size - 1) / block_size;
  std::vector<std::vector<std::uint32_t>> block_partners(n_blocks);
  const std::ptrdiff_t n_blocks_signed = static_cast<std::ptrdiff_t>(n_blocks);
#pragma omp parallel for schedule(dynamic, 1) if (static_cast <std::ptrdiff_t>(n) > kMinParallel)
  for (std::ptrdiff_t b = 0; b < n_blocks_signed; ++b) {
    const std::size_t begin = static_cast<std::size_t>(b) * block_size;
    const std::size_t end = std::min(n, begin + block_size);
    std::vector<std::uint32_t>& mine = block_partners[static_cast<std::size_t>(b)];
    mine.reserve((end - begin) * 8);
    for (std::size_t i = begin; i < end; ++i) {
      const std::size_t row_begin = mine.size();
      int cx, cy, cz;
      g.cell_of(x[i], cx, cy, cz);
      for (int dz = std::max(cz - 1, 0); dz <= std::min(cz + 1, g.nz - 1); ++dz) {
        for (int dy = std::max(cy - 1, 0); dy <= std::min(cy + 1, g.ny - 1); ++dy) {
          for (int dx = std::max(cx - 1, 0); dx <= std::min(cx + 1, g.nx - 1); ++dx) {
            const std::size_t c = (static_cast<std::size_t>(dz) * g.ny + dy) * g.nx + dx;
            for (std::uint32_t s = g.cell_start[c]; s < g.cell_start[c + 1]; ++s) {
              const std::uint32_t j = g.items[s];
              if (j <= i) continue;
              const double cut = radius[i] + radius[j] + skin;
              if (norm2(x[i] - x[j]) < cut * cut) mine.push_back(j);
            }
          }
        }
      }
      std::sort(mine.begin() + static_cast<std::ptrdiff_t>(row_begin), mine.end());
      out.row_start[i + 1] = static_cast<std::uint32_t>(mine.size() - row_begin);
    }
  }
  for (std::size_t i = 0; i < n; ++i) out.row_start[i + 1] += out.row_start[i];
  out.partner.reserve(out.row_start[n]);
  for (const auto& block : block_partners)
    out.partner.insert(out.partner.end(), block.begin(), block.end());

  // Step 4: the transpose, by a counting sort on the partner; i stays ascending in each row.
  out.in_start.assign(n + 1, 0);
  for (std::uint32_t j : out.partner) ++out.in_start[j + 1];
  for (std::size_t j = 0; j < n; ++j) out.in_start[j + 1] += out.in_start[j];
  out.in_pair.resize(out.partner.size());
  std::vector<std::uint32_t> fill(out.in_start.begin(), out.in_start.end() - 1);
  for (std::uint32_t k = 0; k < out.partner.size(); ++k) out.in_pair[fill[out.partner[k]]++] = k;
}

bool neighbor_list_outdated(const std::vector<Vec3>& x, const NeighborList& list) {
  if (x.size() != list.x_at_build.size()) return true;
  const double limit2 = 0.25 * list.skin * list.skin;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(x.size());
  int outdated = 0;
#pragma omp parallel for schedule(static) reduction(| : outdated) if (n > kMinParallel)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    if (norm2(x[i] - list.x_at_build[i]) > limit2) outdated = 1;
  return outdated != 0;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> brute_force_pairs(
    const std::vector<Vec3>& x, const std::vector<double>& radius, double skin) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::uint32_t i = 0; i < x.size(); ++i) {
    for (std::uint32_t j = i + 1; j < x.size(); ++j) {
      const double cut = radius[i] + radius[j] + skin;
      if (norm2(x[i] - x[j]) < cut * cut) pairs.emplace_back(i, j);
    }
  }
  return pairs;
}

}  // namespace chutewear
