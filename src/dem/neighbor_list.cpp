// SPDX-License-Identifier: MIT
#include "dem/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/error.hpp"
#include "dem/parallel.hpp"

namespace chutewear {
namespace {

// Part t of `parts` near-equal contiguous parts of [0, size).
std::size_t part_begin(std::size_t size, std::size_t parts, std::size_t t) {
  return size * t / parts;
}

// Stable counting sort, run by every thread of the enclosing parallel region (a team of one
// outside any). for_part(t, parts, f) calls f(item, key) for the items of part t of `parts`
// contiguous parts of the sequence, in order, each key < key_count; place(item, s) is then
// called once per item with its position s in the sorted order (items grouped by key, ascending
// within each key), and start gets key_count + 1 entries, start[c] the first position of key c.
// Each thread counts its part's keys (count holds parts × key_count, local key_count and
// part_total parts entries, all sized by the caller); the counts of one key are turned into
// offsets in part order, so every part places its items behind those of the parts before it,
// and the result is the serial one for any thread count. Two barriers: thread t turns the counts
// of its key range into offsets within the range (local) and the range's total; after the
// second, every thread adds the totals of the ranges before a key's own. One thread calls
// before_place() before the second barrier; the caller adds one before reading what place wrote.
template <class ForPart, class BeforePlace, class Place>
void counting_sort(ForPart for_part, std::size_t key_count, std::vector<std::uint32_t>& count,
                   std::vector<std::uint32_t>& local, std::vector<std::uint32_t>& part_total,
                   std::vector<std::uint32_t>& start, BeforePlace before_place, Place place) {
  const std::size_t parts = static_cast<std::size_t>(omp_get_num_threads());
  const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
  std::uint32_t* const mine = count.data() + t * key_count;
  std::fill(mine, mine + key_count, 0u);
  for_part(t, parts, [&](const auto&, std::uint32_t key) { ++mine[key]; });
#pragma omp barrier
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
    local[c] = range_total;
    range_total += sum;
  }
  part_total[t] = range_total;
  if (t == 0) before_place();
#pragma omp barrier
  // The key ranges' first positions: range_start[u] for the range of thread u.
  thread_local std::vector<std::uint32_t> range_start, range_end;
  range_start.assign(parts + 1, 0);
  range_end.resize(parts);
  for (std::size_t u = 0; u < parts; ++u) {
    range_start[u + 1] = range_start[u] + part_total[u];
    range_end[u] = static_cast<std::uint32_t>(part_begin(key_count, parts, u + 1));
  }
  for (std::size_t c = c_begin; c < c_end; ++c) start[c] = range_start[t] + local[c];
  if (t + 1 == parts) start[key_count] = range_start[parts];
  for_part(t, parts, [&](const auto& item, std::uint32_t key) {
    std::size_t r = 0;
    while (key >= range_end[r]) ++r;  // the range of the key: a compare for two threads
    place(item, range_start[r] + local[key] + mine[key]++);
  });
}

// Sorts a row of the list ascending. A row holds a few partners (~2–10): an insertion sort does
// it in fewer steps than std::sort's dispatch; long rows (spheres far larger than the rest) go
// to std::sort.
void sort_row(std::uint32_t* first, std::uint32_t* last) {
  if (last - first > 32) {
    std::sort(first, last);
    return;
  }
  for (std::uint32_t* i = first + 1; i < last; ++i) {
    const std::uint32_t v = *i;
    std::uint32_t* j = i;
    for (; j > first && *(j - 1) > v; --j) *j = *(j - 1);
    *j = v;
  }
}

// A candidate pair of particle indices, lower < higher.
struct IndexPair {
  std::uint32_t lower;
  std::uint32_t higher;
};

// Rows of the 3×3×3 neighbourhood that can hold slots after a sphere's own (cell order is
// z-major, then y): the own row and the next in the own plane, then the three of the plane
// above.
constexpr std::size_t kForwardRows = 5;
// Spheres in those rows from which a cell's candidates are gathered into contiguous arrays
// (CellCandidates); fewer are tested where they lie.
constexpr std::size_t kGatherFrom = 32;

struct Grid {
  Vec3 lo;
  double inv_cell = 0.0;
  int nx = 1, ny = 1, nz = 1;
  std::vector<std::uint32_t> cell_start;  // size cells + 1
  // The spheres in cell order (slots), so that a cell's spheres are contiguous, as a structure
  // of arrays: slot s holds sphere items[s], its position (x, y, z)[s], radius[s], body[s].
  std::vector<std::uint32_t> items;  // particle indices sorted by cell, ascending within
  std::vector<double> x, y, z, radius;
  std::vector<std::uint32_t> body;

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

// What one thread found in its part of the spheres before the grid is laid out.
struct PartBounds {
  double lo[3], hi[3];
  double r_max;
  std::size_t first_bad;  // the first sphere whose position is not finite, or n
};

// Scratch of the build, shared by the threads of its parallel region and kept by the calling
// thread from one build to the next: arrays allocated afresh cost a page fault per 4 KiB on every
// rebuild, which on the benchmark machine took as long as the whole pair scan.
struct Workspace {
  Grid grid;
  std::vector<std::uint32_t> cell_index;            // cell of each particle
  std::vector<std::uint32_t> counts;                // scratch of counting_sort, per thread
  std::vector<std::uint32_t> local;                 // of counting_sort, per key
  std::vector<std::uint32_t> part_total;            // of counting_sort, per thread
  std::vector<PartBounds> bounds;                   // per thread
  std::vector<std::vector<IndexPair>> block_pairs;  // pairs found by each block of slots
  std::size_t first_bad = 0;                        // of all spheres
};

// Step 1 of the build (one thread): the bounding box of the threads' parts, the cell size and
// the grid's dimensions. Sets ws.first_bad to the first sphere whose position is not finite
// (n if none), leaving the grid unset then.
void lay_out_grid(std::size_t n, double skin, std::size_t parts, Workspace& ws) {
  double lo[3], hi[3], r_max = 0.0;
  ws.first_bad = n;
  for (int d = 0; d < 3; ++d) {
    lo[d] = std::numeric_limits<double>::max();
    hi[d] = -lo[d];
  }
  for (std::size_t t = 0; t < parts; ++t) {
    const PartBounds& b = ws.bounds[t];
    ws.first_bad = std::min(ws.first_bad, b.first_bad);
    r_max = std::max(r_max, b.r_max);
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], b.lo[d]);
      hi[d] = std::max(hi[d], b.hi[d]);
    }
  }
  if (ws.first_bad < n) return;
  double cell = 2.0 * r_max + skin;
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
  g.lo = {lo[0], lo[1], lo[2]};
  g.inv_cell = 1.0 / cell;
  const std::size_t n_cells = static_cast<std::size_t>(g.nx) * g.ny * g.nz;
  g.cell_start.resize(n_cells + 1);
  ws.counts.resize(std::max(ws.counts.size(), parts * n_cells));
  ws.local.resize(std::max(ws.local.size(), n_cells));
}

// The spheres a cell's spheres are tested against, gathered once per cell: the slots of the
// rows of its neighbourhood that follow its own (kForwardRows), in slot order, so that a
// sphere's distance tests run as one loop over contiguous data that the compiler vectorises,
// whatever the length of each row. The own row comes first.
struct CellCandidates {
  std::vector<double> x, y, z, radius;
  std::vector<std::uint32_t> item, body;
  std::vector<std::uint8_t> keep;  // the test's outcome per candidate
  std::size_t size = 0;

  void gather(const Grid& g, std::uint32_t first, std::uint32_t last) {
    const auto copy = [&](const auto& from, auto& to) {
      std::copy(from.begin() + first, from.begin() + last, to.begin() + size);
    };
    copy(g.x, x);
    copy(g.y, y);
    copy(g.z, z);
    copy(g.radius, radius);
    copy(g.items, item);
    copy(g.body, body);
    size += last - first;
  }
  void reserve(std::size_t n) {
    if (x.size() >= n) return;
    for (std::vector<double>* v : {&x, &y, &z, &radius}) v->resize(2 * n);
    for (std::vector<std::uint32_t>* v : {&item, &body}) v->resize(2 * n);
    keep.resize(2 * n + 8);
  }
};

// The pairs of slots [begin, end) of the cell-ordered spheres (step 3 of the build): each
// unordered pair is tested once, from its lower slot, against the slots after it in its 3×3×3
// neighbourhood (half the distance tests of a scan of the whole neighbourhood), and written as
// (lower, higher) particle index. Scanning in cell order keeps the neighbourhood of consecutive
// spheres in cache; the three cells of a row of the neighbourhood are consecutive, so their
// spheres are one contiguous run of slots. `cand` is the calling thread's scratch.
void scan_block(const Grid& g, double skin, std::size_t begin, std::size_t end,
                CellCandidates& cand, std::vector<IndexPair>& out) {
  out.clear();
  std::array<std::pair<std::uint32_t, std::uint32_t>, kForwardRows> runs;
  std::size_t n_runs = 0, cell = std::numeric_limits<std::size_t>::max();
  bool gathered = false;
  for (std::size_t s = begin; s < end; ++s) {
    const Vec3 p{g.x[s], g.y[s], g.z[s]};
    int cx, cy, cz;
    const std::size_t c = g.cell_of(p, cx, cy, cz);
    if (c != cell) {
      cell = c;
      n_runs = 0;
      std::size_t candidates = 0;
      const std::size_t x_lo = static_cast<std::size_t>(std::max(cx - 1, 0));
      const std::size_t x_hi = static_cast<std::size_t>(std::min(cx + 1, g.nx - 1));
      for (int dz = cz; dz <= std::min(cz + 1, g.nz - 1); ++dz) {
        for (int dy = dz == cz ? cy : std::max(cy - 1, 0); dy <= std::min(cy + 1, g.ny - 1); ++dy) {
          const std::size_t row_cell = (static_cast<std::size_t>(dz) * g.ny + dy) * g.nx;
          runs[n_runs] = {g.cell_start[row_cell + x_lo], g.cell_start[row_cell + x_hi + 1]};
          candidates += runs[n_runs].second - runs[n_runs].first;
          ++n_runs;
        }
      }
      // A sparse neighbourhood is scanned in place: gathering it would cost more than its
      // tests.
      gathered = candidates >= kGatherFrom;
      if (gathered) {
        cand.reserve(candidates);
        cand.size = 0;
        for (std::size_t r = 0; r < n_runs; ++r) cand.gather(g, runs[r].first, runs[r].second);
        // The outcomes are read eight at a time (below): the bytes past the last are zero.
        std::fill(cand.keep.begin() + static_cast<std::ptrdiff_t>(cand.size),
                  cand.keep.begin() + static_cast<std::ptrdiff_t>(cand.size) + 8, std::uint8_t{0});
      }
    }
    const double reach = g.radius[s] + skin;
    const std::uint32_t own = g.body[s];
    const bool free_body = own == kFreeBody;
    const std::uint32_t self = g.items[s];
    if (!gathered) {
      const auto after_self = static_cast<std::uint32_t>(s + 1);
      for (std::size_t r = 0; r < n_runs; ++r) {
        for (std::uint32_t t = std::max(runs[r].first, after_self); t < runs[r].second; ++t) {
          const Vec3 d{g.x[t] - p.x, g.y[t] - p.y, g.z[t] - p.z};
          const double cut = reach + g.radius[t];
          if ((norm2(d) < cut * cut) & (free_body | (g.body[t] != own))) {
            const std::uint32_t j = g.items[t];
            out.push_back({std::min(self, j), std::max(self, j)});
          }
        }
      }
      continue;
    }
    // The own row holds the sphere (candidate 0 is its first slot): the candidates after it
    // start at its successor's place.
    const std::size_t first = s + 1 - runs[0].first;
    const std::size_t last = cand.size;
    const double* const x = cand.x.data();
    const double* const y = cand.y.data();
    const double* const z = cand.z.data();
    const double* const radius = cand.radius.data();
    const std::uint32_t* const body = cand.body.data();
    std::uint8_t* const keep = cand.keep.data();
    // |xq − xp|² summed as norm2 sums it, so the list is the scalar test's to the bit.
    for (std::size_t k = first; k < last; ++k) {
      const double dx = x[k] - p.x, dy = y[k] - p.y, dz = z[k] - p.z;
      const double cut = reach + radius[k];
      keep[k] = static_cast<std::uint8_t>((dx * dx + dy * dy + dz * dz < cut * cut) &
                                          (free_body | (body[k] != own)));
    }
    // Few candidates are kept (1 in 5 to 1 in 20): eight outcomes at a time are read as one
    // word, and only its set bytes are visited (the bytes past `last` are zero, set by the
    // gather).
    for (std::size_t k = first; k < last; k += 8) {
      std::uint64_t word;
      std::memcpy(&word, keep + k, sizeof word);
      for (; word != 0; word &= word - 1) {
        const std::uint32_t j = cand.item[k + static_cast<std::size_t>(std::countr_zero(word)) / 8];
        out.push_back({std::min(self, j), std::max(self, j)});
      }
    }
  }
}

}  // namespace

// One parallel region for the whole build (each region's start is a futex wake-up per thread
// under passive waiting, docs/performance.md), its steps separated by the barriers of the
// counting sorts and of the loops whose results another thread reads.
void build_neighbor_list(const std::vector<Vec3>& x, const std::vector<double>& radius, double skin,
                         NeighborList& out, std::span<const std::uint32_t> body) {
  const std::size_t n = x.size();
  out.skin = skin;
  if (n == 0) {
    out.x_at_build.clear();
    out.partner.clear();
    out.row_start.assign(1, 0);
    out.in_start.assign(1, 0);
    out.share_slot.clear();
    return;
  }
  const int threads = threads_for(n);
  const std::size_t parts = static_cast<std::size_t>(threads);
  thread_local Workspace workspace;  // reused by the next build on this thread (see Workspace)
  Workspace& ws = workspace;         // the calling thread's, shared by the region's threads
  Grid& g = ws.grid;
  ws.bounds.resize(parts);
  ws.part_total.resize(parts);
  ws.counts.resize(std::max(ws.counts.size(), parts * n));
  ws.local.resize(std::max(ws.local.size(), n));
  ws.cell_index.resize(n);
  g.items.resize(n);
  for (std::vector<double>* v : {&g.x, &g.y, &g.z, &g.radius}) v->resize(n);
  g.body.resize(n);
  out.x_at_build.resize(n);
  out.row_start.resize(n + 1);
  out.in_start.resize(n + 1);
  const std::size_t block_size = 256;  // slots per block of the pair scan
  const std::size_t n_blocks = (n + block_size - 1) / block_size;
  ws.block_pairs.resize(n_blocks);
#pragma omp parallel num_threads(threads)
  {
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t i_begin = part_begin(n, parts, t), i_end = part_begin(n, parts, t + 1);
    // Step 1: the bounding box and largest radius of this thread's part, then the grid.
    PartBounds bounds{{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                       std::numeric_limits<double>::max()},
                      {-std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
                       -std::numeric_limits<double>::max()},
                      0.0,
                      n};
    for (std::size_t i = i_begin; i < i_end; ++i) {
      out.x_at_build[i] = x[i];
      if (!(std::isfinite(x[i].x) && std::isfinite(x[i].y) && std::isfinite(x[i].z)))
        bounds.first_bad = std::min(bounds.first_bad, i);
      for (int d = 0; d < 3; ++d) {
        bounds.lo[d] = std::min(bounds.lo[d], x[i][d]);
        bounds.hi[d] = std::max(bounds.hi[d], x[i][d]);
      }
      bounds.r_max = std::max(bounds.r_max, radius[i]);
    }
    ws.bounds[t] = bounds;
#pragma omp barrier
#pragma omp single
    lay_out_grid(n, skin, parts, ws);
    // Every thread reads the same first_bad after the single's barrier.
    if (ws.first_bad == n) {
      // Step 2: a counting sort of the spheres into cells; each is copied to its slot in cell
      // order as it is placed.
      for (std::size_t i = i_begin; i < i_end; ++i) {
        int cx, cy, cz;
        ws.cell_index[i] = static_cast<std::uint32_t>(g.cell_of(x[i], cx, cy, cz));
      }
      const auto spheres_of_part = [&](std::size_t u, std::size_t us, auto&& f) {
        for (std::size_t i = part_begin(n, us, u); i < part_begin(n, us, u + 1); ++i)
          f(static_cast<std::uint32_t>(i), ws.cell_index[i]);
      };
      counting_sort(
          spheres_of_part, g.cell_start.size() - 1, ws.counts, ws.local, ws.part_total,
          g.cell_start, [] {},
          [&](std::uint32_t i, std::uint32_t s) {
            g.items[s] = i;
            g.x[s] = x[i].x;
            g.y[s] = x[i].y;
            g.z[s] = x[i].z;
            g.radius[s] = radius[i];
            g.body[s] = body.empty() ? kFreeBody : body[i];
          });
#pragma omp barrier
      // Step 3: the slots are cut into fixed blocks, scanned by the threads in any order.
      // Each thread's scratch, kept from one build to the next (see Workspace).
      thread_local CellCandidates cand;
      const std::ptrdiff_t n_blocks_signed = static_cast<std::ptrdiff_t>(n_blocks);
#pragma omp for schedule(dynamic, 1)
      for (std::ptrdiff_t b = 0; b < n_blocks_signed; ++b) {
        const std::size_t begin = static_cast<std::size_t>(b) * block_size;
        scan_block(g, skin, begin, std::min(n, begin + block_size), cand,
                   ws.block_pairs[static_cast<std::size_t>(b)]);
      }
      // Step 4: the pairs in rows by their lower index (a counting sort over the blocks in
      // block order, so the same for any thread count), then each row sorted by partner: the
      // list depends only on the set of pairs.
      const auto pairs_of_part = [&](std::size_t u, std::size_t us, auto&& f) {
        for (std::size_t b = part_begin(n_blocks, us, u); b < part_begin(n_blocks, us, u + 1); ++b)
          for (const IndexPair& pair : ws.block_pairs[b]) f(pair, pair.lower);
      };
      counting_sort(
          pairs_of_part, n, ws.counts, ws.local, ws.part_total, out.row_start,
          [&] {
            std::size_t total = 0;
            for (const std::vector<IndexPair>& pairs : ws.block_pairs) total += pairs.size();
            out.partner.resize(total);
            out.share_slot.resize(total);
          },
          [&](const IndexPair& pair, std::uint32_t s) { out.partner[s] = pair.higher; });
#pragma omp barrier
      const std::ptrdiff_t n_signed = static_cast<std::ptrdiff_t>(n);
#pragma omp for schedule(static)
      for (std::ptrdiff_t i = 0; i < n_signed; ++i)
        sort_row(out.partner.data() + out.row_start[i], out.partner.data() + out.row_start[i + 1]);
      // Step 5: the transpose, by a counting sort on the partner; i stays ascending in each row.
      const std::size_t m = out.partner.size();
      const auto entries_of_part = [&](std::size_t u, std::size_t us, auto&& f) {
        for (std::size_t k = part_begin(m, us, u); k < part_begin(m, us, u + 1); ++k)
          f(static_cast<std::uint32_t>(k), out.partner[k]);
      };
      counting_sort(
          entries_of_part, n, ws.counts, ws.local, ws.part_total, out.in_start, [] {},
          [&](std::uint32_t k, std::uint32_t s) { out.share_slot[k] = s; });
    }
  }
  if (ws.first_bad < n) {
    const Vec3& p = x[ws.first_bad];
    throw RunError("sphere " + std::to_string(ws.first_bad) + " (of radius " +
                   number_text(radius[ws.first_bad]) + " m) is at a position that is not finite (" +
                   number_text(p.x) + ", " + number_text(p.y) + ", " + number_text(p.z) +
                   "): the run has become unstable; a smaller time step (time_step) may help");
  }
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
