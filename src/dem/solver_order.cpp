// SPDX-License-Identifier: MIT
// The solver's side of the spatial sort (spatial_order.hpp): when it is due, and how the
// contact state it keeps per sphere follows the new numbering.
#include <algorithm>

#include "dem/solver.hpp"
#include "dem/spatial_order.hpp"

namespace chutewear {

bool Solver::sort_due() const {
  // The rebuild count is checkpointed, so a resumed run sorts at the same rebuilds.
  return settings_.sort_every > 0 && world_.particles.size() > kMinSorted &&
         state_.rebuilds % settings_.sort_every == 0;
}

void Solver::sort_particles() {
  Particles& p = world_.particles;
  const std::size_t n = p.size();
  const double r_max = *std::max_element(p.radius.begin(), p.radius.end());
  // The neighbour grid's cell: a sphere's partners lie in the 27 cells around its own.
  const SphereOrder order = morton_order(p, world_.bodies, 2.0 * r_max + state_.skin);
  apply_order(order, p, world_.bodies);
  const std::vector<std::uint32_t>& new_of_old = order.new_of_old;

  std::vector<std::int64_t> new_index(new_of_old.begin(), new_of_old.end());
  renumber_wall_state(new_index, n);

  // The pair list in the new numbering, for the merge of the rebuild that follows: a pair
  // (i, j) becomes (min, max) of its new indices; when its ends swap, the history is seen from
  // the other sphere, where the tangential and rolling springs point the other way (the
  // relative velocity i − j and the normal change sign, PHYSICS.md A4–A5).
  if (!list_.row_start.empty()) {
    struct Entry {
      std::uint32_t partner;
      std::uint32_t pair;  // in the old list
      bool swapped;
    };
    std::vector<std::uint32_t> start(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = list_.row_start[i]; k < list_.row_start[i + 1]; ++k)
        ++start[std::min(new_of_old[i], new_of_old[list_.partner[k]]) + 1];
    for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
    std::vector<Entry> entry(list_.pair_count());
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = list_.row_start[i]; k < list_.row_start[i + 1]; ++k) {
        const std::uint32_t a = new_of_old[i], b = new_of_old[list_.partner[k]];
        entry[next[std::min(a, b)]++] = {std::max(a, b), k, a > b};
      }
    NeighborList renumbered;
    renumbered.row_start = start;
    renumbered.partner.resize(entry.size());
    std::vector<ContactHistory> history(entry.size());
    std::vector<std::uint8_t> touching(entry.size());
    for (std::size_t i = 0; i < n; ++i) {
      std::sort(entry.begin() + start[i], entry.begin() + start[i + 1],
                [](const Entry& x, const Entry& y) { return x.partner < y.partner; });
      for (std::uint32_t s = start[i]; s < start[i + 1]; ++s) {
        const Entry& e = entry[s];
        const ContactHistory& h = state_.pair_history[e.pair];
        renumbered.partner[s] = e.partner;
        history[s] = e.swapped ? ContactHistory{-h.shear, -h.rolling} : h;
        touching[s] = state_.pair_touching[e.pair];
      }
    }
    list_ = std::move(renumbered);
    state_.pair_history = std::move(history);
    state_.pair_touching = std::move(touching);
  }

  // Mesh candidates: each sphere's row moves with it (rows stay sorted by triangle).
  if (!state_.mesh_candidates.row_start.empty()) {
    const MeshCandidates& c = state_.mesh_candidates;
    MeshCandidates moved;
    moved.row_start.assign(1, 0);
    moved.ref.reserve(c.size());
    std::vector<ContactHistory> history;
    std::vector<std::uint8_t> touching;
    history.reserve(c.size());
    touching.reserve(c.size());
    std::vector<Vec3> x_at_build(n);
    for (std::size_t s = 0; s < n; ++s) {
      const std::uint32_t i = order.old_of_new[s];
      for (std::uint32_t k = c.row_start[i]; k < c.row_start[i + 1]; ++k) {
        moved.ref.push_back(c.ref[k]);
        history.push_back(state_.mesh_history[k]);
        touching.push_back(state_.mesh_touching[k]);
      }
      moved.row_start.push_back(static_cast<std::uint32_t>(moved.ref.size()));
      x_at_build[s] = state_.mesh_x_at_build[i];
    }
    state_.mesh_candidates = std::move(moved);
    state_.mesh_history = std::move(history);
    state_.mesh_touching = std::move(touching);
    state_.mesh_x_at_build = std::move(x_at_build);
    index_candidates_by_triangle();
  }
}

}  // namespace chutewear
