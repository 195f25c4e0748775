// SPDX-License-Identifier: MIT
#include "dem/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "dem/parallel.hpp"

namespace chutewear {
namespace {

// Part t of `parts` near-equal contiguous parts of [0, size).
std::size_t part_begin(std::size_t size, std::size_t parts, std::size_t t) {
  return size * t / parts;
}

// Stable counting sort of the indices 0 .. keys.size()-1 by their key (< key_count): start gets
// key_count + 1 entries, and place(k, s) is called once per index k with its position s in the
// sorted order (indices grouped by key, start[c] the first position of key c, ascending within
// each key). Thread t counts the keys of its contiguous part of the indices (count is that
// scratch); the counts of one key are turned into offsets in thread order, so every part places
// its indices behind those of the parts before it, and the result is the serial one for any
// thread count.
template <class Place>
void counting_sort(std::span<const std::uint32_t> keys, std::size_t key_count, bool parallel,
                   std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& count,
                   Place place) {
  const std::size_t m = keys.size();
  std::vector<std::uint32_t> part_total;
  start.resize(key_count + 1);
#pragma omp parallel if (parallel)
  {
    const std::size_t parts = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
#pragma omp single
    {
      count.resize(parts * key_count);
      part_total.resize(parts);
    }
    std::uint32_t* const mine = count.data() + t * key_count;
    std::fill(mine, mine + key_count, 0u);
    const std::size_t k_begin = part_begin(m, parts, t), k_end = part_begin(m, parts, t + 1);
    for (std::size_t k = k_begin; k < k_end; ++k) ++mine[keys[k]];
#pragma omp barrier
    // Per key of this thread's key range: each part's offset among the key's indices, and the
    // key's total in start[c].
    const std::size_t c_begin = part_begin(key_count, parts, t);
    const std::size_t c_end = part_begin(key_count, parts, t + 1);
    std::uint32_t range_total = 0;
    for (std::size_t c = c_begin; c < c_end; ++c) {
      std::uint32_t sum = 0;
      for (std::size_t u = 0; u < parts; ++u) {
        const std::uint32_t v = count[u * key_count + c];
        count[u * key_count + c] = sum;
        sum += v;
      }
      start[c] = sum;
      range_total += sum;
    }
    part_total[t] = range_total;
#pragma omp barrier
    std::uint32_t offset = 0;
    for (std::size_t u = 0; u < t; ++u) offset += part_total[u];
    for (std::size_t c = c_begin; c < c_end; ++c) {
      const std::uint32_t total = start[c];
      start[c] = offset;
      offset += total;
    }
    if (t + 1 == parts) start[key_count] = static_cast<std::uint32_t>(m);
#pragma omp barrier
    for (std::size_t k = k_begin; k < k_end; ++k) {
      const std::uint32_t c = keys[k];
      place(static_cast<std::uint32_t>(k), start[c] + mine[c]++);
    }
  }
}

// A candidate pair of particle indices, lower < higher.
struct IndexPair {
  std::uint32_t lower;
  std::uint32_t higher;
};

// A sphere as the pair scan reads it, stored in cell order so that a cell's spheres are
// contiguous.
struct Slot {
  Vec3 x;
  double radius;
};

struct Grid {
  Vec3 lo;
  double inv_cell = 0.0;
  int nx = 1, ny = 1, nz = 1;
  std::vector<std::uint32_t> cell_start;  // size cells + 1
  std::vector<std::uint32_t> items;       // particle indices sorted by cell, ascending within
  std::vector<Slot> slot;                 // slot[s]: the sphere items[s]
  std::vector<std::uint32_t> body;        // body[s]: the body of items[s]

  // Clamped as a double, then converted: far from `lo` the cell number exceeds an int (and
  // v − lo may overflow to inf), which a conversion first would make undefined.
  int clamp_coord(double v, double lo_v, int n) const {
    return static_cast<int>(std::clamp((v - lo_v) * inv_cell, 0.0, static_cast<double>(n - 1)));
  }
  std::size_t cell_of(const Vec3& p, int& cx, int& cy, int& cz) const {
    cx = clamp_coord(p.x, lo.x, nx);
    cy = clamp_coord(p.y, lo.y, ny);
    cz = clamp_coord(p.z, lo.z, nz);
    return (static_cast<std::size_t>(cz) * ny + cy) * nx + cx;
  }
};

// Scratch of the build, kept by the calling thread from one build to the next: arrays allocated
// afresh cost a page fault per 4 KiB on every rebuild, which on the benchmark machine took as
// long as the whole pair scan.
struct Workspace {
  Grid grid;
  std::vector<std::uint32_t> cell_index;            // cell of each particle
  std::vector<std::uint32_t> counts;                // scratch of counting_sort
  std::vector<std::vector<IndexPair>> block_pairs;  // pairs found by each block of slots
  std::vector<std::uint32_t> lower, higher;         // every pair's indices, in block order
};

// Steps 1–2 of the build: bounding box, cell size, parallel counting sort of the spheres into
// cells, and the spheres copied in cell order.
void make_grid(const std::vector<Vec3>& x, const std::vector<double>& radius,
               std::span<const std::uint32_t> body, double cell, bool parallel, Workspace& ws) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(x.size());
  double lo_x = std::numeric_limits<double>::max(), lo_y = lo_x, lo_z = lo_x;
  double hi_x = -lo_x, hi_y = hi_x, hi_z = hi_x;
  std::ptrdiff_t first_bad = n;  // the first sphere whose position is not finite
#pragma omp parallel for schedule(static) if (parallel) reduction(min                            \
                                                                  : lo_x, lo_y, lo_z, first_bad) \
    reduction(max                                                                                \
              : hi_x, hi_y, hi_z)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!(std::isfinite(x[i].x) && std::isfinite(x[i].y) && std::isfinite(x[i].z)))
      first_bad = std::min(first_bad, i);
    lo_x = std::min(lo_x, x[i].x);
    lo_y = std::min(lo_y, x[i].y);
    lo_z = std::min(lo_z, x[i].z);
    hi_x = std::max(hi_x, x[i].x);
    hi_y = std::max(hi_y, x[i].y);
    hi_z = std::max(hi_z, x[i].z);
  }
  if (first_bad < n) {
    const Vec3& p = x[static_cast<std::size_t>(first_bad)];
    throw RunError("sphere " + std::to_string(first_bad) + " (of radius " +
                   number_text(radius[static_cast<std::size_t>(first_bad)]) +
                   " m) is at a position that is not finite (" + number_text(p.x) + ", " +
                   number_text(p.y) + ", " + number_text(p.z) +
                   "): the run has become unstable; a smaller time step (time_step) may help");
  }
  const Vec3 lo{lo_x, lo_y, lo_z}, hi{hi_x, hi_y, hi_z};
  // A few escaped particles must not blow up the grid: grow cells until there are at most
  // ~16 cells per particle (a coarse grid is still correct, only slower), and never more than
  // an int (and the uint32 cell index) holds. The list does not depend on the cell size, only
  // the time to build it. Cells along an axis are counted as doubles, from half the extent
  // over half the cell (hi − lo itself overflows for spheres near ±1.8e308 m): the counts
  // are converted to int only once they fit.
  const double max_cells = std::min(16.0 * static_cast<double>(n) + 64.0,
                                    static_cast<double>(std::numeric_limits<std::int32_t>::max()));
  const auto cells_along = [&](int d) {
    return std::floor((0.5 * hi[d] - 0.5 * lo[d]) / (0.5 * cell)) + 1.0;
  };
  // First a cell no axis alone holds more than max_cells of, then growth in 10 % steps until
  // their product fits (a few hundred steps at most).
  for (int d = 0; d < 3; ++d)
    cell = std::max(cell, (0.5 * hi[d] - 0.5 * lo[d]) / (0.5 * max_cells));
  Grid& g = ws.grid;
  while (cells_along(0) * cells_along(1) * cells_along(2) > max_cells) cell *= 1.1;
  g.nx = static_cast<int>(cells_along(0));
  g.ny = static_cast<int>(cells_along(1));
  g.nz = static_cast<int>(cells_along(2));
  g.lo = lo;
  g.inv_cell = 1.0 / cell;
  const std::size_t n_cells = static_cast<std::size_t>(g.nx) * g.ny * g.nz;
  ws.cell_index.resize(x.size());
#pragma omp parallel for schedule(static) if (parallel)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    int cx, cy, cz;
    ws.cell_index[i] = static_cast<std::uint32_t>(g.cell_of(x[i], cx, cy, cz));
  }
  g.items.resize(x.size());
  counting_sort(ws.cell_index, n_cells, parallel, g.cell_start, ws.counts,
                [&](std::uint32_t k, std::uint32_t s) { g.items[s] = k; });
  g.slot.resize(x.size());
  g.body.resize(x.size());
#pragma omp parallel for schedule(static) if (parallel)
  for (std::ptrdiff_t s = 0; s < n; ++s) {
    const std::uint32_t i = g.items[s];
    g.slot[s] = {x[i], radius[i]};
    g.body[s] = body.empty() ? kFreeBody : body[i];
  }
}

}  // namespace

void build_neighbor_list(const std::vector<Vec3>& x, const std::vector<double>& radius, double skin,
                         NeighborList& out, std::span<const std::uint32_t> body) {
  const std::size_t n = x.size();
  out.skin = skin;
  out.x_at_build = x;
  out.partner.clear();
  if (n == 0) {
    out.row_start.assign(1, 0);
    out.in_start.assign(1, 0);
    out.share_slot.clear();
    return;
  }
  const bool parallel = n > static_cast<std::size_t>(kMinParallel);
  const double r_max = *std::max_element(radius.begin(), radius.end());
  thread_local Workspace ws;  // reused by the next build on this thread (see Workspace)
  make_grid(x, radius, body, 2.0 * r_max + skin, parallel, ws);
  const Grid& g = ws.grid;

  // Step 3: the slots (spheres in cell order) are cut into fixed blocks, scanned by the threads
  // in any order. Each unordered pair is tested once, from its lower slot: the scan of slot s
  // looks only at the slots after it in its 3×3×3 neighbourhood (half the distance tests of a
  // scan of the whole neighbourhood), and a pair found is written as (lower, higher) particle
  // index into its block's buffer. Scanning in cell order keeps the neighbourhood of
  // consecutive spheres in cache; the three cells of a row of the neighbourhood are consecutive,
  // so their spheres are one contiguous run of slots.
  const std::size_t block_size = 256;
  const std::size_t n_blocks = (n + block_size - 1) / block_size;
  std::vector<std::vector<IndexPair>>& block_pairs = ws.block_pairs;
  block_pairs.resize(n_blocks);
  const std::ptrdiff_t n_blocks_signed = static_cast<std::ptrdiff_t>(n_blocks);
#pragma omp parallel if (parallel)
  {
    std::vector<IndexPair> row;  // candidates of one sphere, written before they are tested
#pragma omp for schedule(dynamic, 1)
    for (std::ptrdiff_t b = 0; b < n_blocks_signed; ++b) {
      const std::size_t begin = static_cast<std::size_t>(b) * block_size;
      const std::size_t end = std::min(n, begin + block_size);
      std::vector<IndexPair>& mine = block_pairs[static_cast<std::size_t>(b)];
      mine.clear();
      std::array<std::pair<std::uint32_t, std::uint32_t>, 9> runs;
      std::size_t n_runs = 0, cell = std::numeric_limits<std::size_t>::max();
      for (std::size_t s = begin; s < end; ++s) {
        const Slot& p = g.slot[s];
        int cx, cy, cz;
        const std::size_t c = g.cell_of(p.x, cx, cy, cz);
        if (c != cell) {
          cell = c;
          n_runs = 0;
          std::size_t candidates = 0;
          const std::size_t x_lo = static_cast<std::size_t>(std::max(cx - 1, 0));
          const std::size_t x_hi = static_cast<std::size_t>(std::min(cx + 1, g.nx - 1));
          for (int dz = std::max(cz - 1, 0); dz <= std::min(cz + 1, g.nz - 1); ++dz) {
            for (int dy = std::max(cy - 1, 0); dy <= std::min(cy + 1, g.ny - 1); ++dy) {
              const std::size_t row_cell = (static_cast<std::size_t>(dz) * g.ny + dy) * g.nx;
              runs[n_runs] = {g.cell_start[row_cell + x_lo], g.cell_start[row_cell + x_hi + 1]};
              candidates += runs[n_runs].second - runs[n_runs].first;
              ++n_runs;
            }
          }
          if (row.size() < candidates) row.resize(2 * candidates);
        }
        const double reach = p.radius + skin;
        const std::uint32_t own = g.body[s];
        const std::uint32_t self = g.items[s];
        const auto after_self = static_cast<std::uint32_t>(s + 1);
        std::size_t found = 0;
        for (std::size_t r = 0; r < n_runs; ++r) {
          for (std::uint32_t t = std::max(runs[r].first, after_self); t < runs[r].second; ++t) {
            const Slot& q = g.slot[t];
            const double cut = reach + q.radius;
            const std::uint32_t j = g.items[t];
            // Branch-free: the candidate is always written, and kept by advancing the count.
            const bool keep =
                (norm2(q.x - p.x) < cut * cut) & ((own == kFreeBody) | (g.body[t] != own));
            row[found] = {std::min(self, j), std::max(self, j)};
            found += keep;
          }
        }
        mine.insert(mine.end(), row.begin(), row.begin() + static_cast<std::ptrdiff_t>(found));
      }
    }
  }
  // The pairs in rows by their lower index (a counting sort over the blocks in block order, so
  // the same for any thread count), then each row sorted by partner: the list depends only on
  // the set of pairs.
  std::vector<std::uint32_t> block_start(n_blocks + 1, 0);
  for (std::size_t b = 0; b < n_blocks; ++b)
    block_start[b + 1] = block_start[b] + static_cast<std::uint32_t>(block_pairs[b].size());
  std::vector<std::uint32_t>&lower = ws.lower, &higher = ws.higher;
  lower.resize(block_start[n_blocks]);
  higher.resize(block_start[n_blocks]);
#pragma omp parallel for schedule(static) if (parallel)
  for (std::ptrdiff_t b = 0; b < n_blocks_signed; ++b) {
    const std::vector<IndexPair>& mine = block_pairs[static_cast<std::size_t>(b)];
    for (std::size_t k = 0; k < mine.size(); ++k) {
      lower[block_start[b] + k] = mine[k].lower;
      higher[block_start[b] + k] = mine[k].higher;
    }
  }
  out.partner.resize(lower.size());
  counting_sort(lower, n, parallel, out.row_start, ws.counts,
                [&](std::uint32_t k, std::uint32_t s) { out.partner[s] = higher[k]; });
  const std::ptrdiff_t n_signed = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (parallel)
  for (std::ptrdiff_t i = 0; i < n_signed; ++i)
    std::sort(out.partner.begin() + out.row_start[i], out.partner.begin() + out.row_start[i + 1]);

  // Step 4: the transpose, by a counting sort on the partner; i stays ascending in each row.
  out.share_slot.resize(out.partner.size());
  counting_sort(out.partner, n, parallel, out.in_start, ws.counts,
                [&](std::uint32_t k, std::uint32_t s) { out.share_slot[k] = s; });
}

bool neighbor_list_outdated(double largest_moved2, const NeighborList& list) {
  return largest_moved2 > 0.25 * list.skin * list.skin;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> brute_force_pairs(
    const std::vector<Vec3>& x, const std::vector<double>& radius, double skin,
    std::span<const std::uint32_t> body) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::uint32_t i = 0; i < x.size(); ++i) {
    for (std::uint32_t j = i + 1; j < x.size(); ++j) {
      if (!body.empty() && body[i] != kFreeBody && body[i] == body[j]) continue;
      const double cut = radius[i] + radius[j] + skin;
      if (norm2(x[i] - x[j]) < cut * cut) pairs.emplace_back(i, j);
    }
  }
  return pairs;
}

}  // namespace chutewear
