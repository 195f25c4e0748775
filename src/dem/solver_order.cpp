// SPDX-License-Identifier: MIT
// The solver's side of the spatial sort (spatial_order.hpp): when it is due, and how the
// contact state it keeps per sphere follows the new numbering.
#include <algorithm>
#include <functional>
#include <span>

#include "dem/parallel.hpp"
#include "dem/permute_in_place.hpp"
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

  // The arrays below are each permuted in place by one thread, several at a time (run_each),
  // once every renumbering is known.
  std::vector<std::function<void()>> jobs;
  const auto permute = [&](auto span, const auto& old_of) {
    jobs.emplace_back([span, &old_of] {
      thread_local std::vector<bool> done;
      permute_in_place(span, old_of, done);
    });
  };
  // Every wall's block [w · n, (w + 1) · n) of the plane-wall state.
  const auto old_sphere = [&](std::size_t s) { return order.old_of_new[s]; };
  for (std::size_t w = 0; w < world_.walls.size(); ++w) {
    permute(std::span(state_.wall_touching).subspan(w * n, n), old_sphere);
    permute(std::span(state_.wall_springs.shear).subspan(w * n, n), old_sphere);
    if (state_.wall_springs.keeps_rolling)
      permute(std::span(state_.wall_springs.rolling).subspan(w * n, n), old_sphere);
  }

  // The pair list in the new numbering, for the merge of the rebuild that follows: a pair
  // (i, j) becomes (min, max) of its new indices; when its ends swap, the history is seen from
  // the other sphere, where the tangential and rolling springs point the other way (the
  // relative velocity i − j and the normal change sign, PHYSICS.md A4–A5). The pairs are only
  // renumbered, so the pair arrays are permuted in place; the shares, the transpose and the
  // build positions are rewritten by the rebuild and dropped first.
  std::vector<PartnerShare>().swap(state_.pair_share);
  std::vector<std::uint32_t>().swap(list_.in_start);
  std::vector<std::uint32_t>().swap(list_.share_slot);
  std::vector<Vec3>().swap(list_.x_at_build);
  struct Entry {
    std::uint32_t partner;
    std::uint32_t pair;  // in the old list
    bool swapped;
  };
  std::vector<Entry> entry;
  const auto old_pair = [&](std::size_t s) { return entry[s].pair; };
  if (!list_.row_start.empty()) {
    std::vector<std::uint32_t> start(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = list_.row_start[i]; k < list_.row_start[i + 1]; ++k)
        ++start[std::min(new_of_old[i], new_of_old[list_.partner[k]]) + 1];
    for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
    entry.resize(list_.pair_count());
    {
      std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
      for (std::size_t i = 0; i < n; ++i)
        for (std::uint32_t k = list_.row_start[i]; k < list_.row_start[i + 1]; ++k) {
          const std::uint32_t a = new_of_old[i], b = new_of_old[list_.partner[k]];
          entry[next[std::min(a, b)]++] = {std::max(a, b), k, a > b};
        }
    }
    const std::ptrdiff_t n_signed = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) num_threads(threads_for(n))
    for (std::ptrdiff_t i = 0; i < n_signed; ++i)
      std::sort(entry.begin() + start[i], entry.begin() + start[i + 1],
                [](const Entry& x, const Entry& y) { return x.partner < y.partner; });
    list_.row_start = std::move(start);
    for (std::size_t s = 0; s < entry.size(); ++s) list_.partner[s] = entry[s].partner;
    ContactSprings& springs = state_.pair_springs;
    permute(std::span(springs.shear), old_pair);
    permute(std::span(springs.rolling), old_pair);  // empty without a spring
    permute(std::span(state_.pair_touching), old_pair);
  }

  // Mesh candidates: each sphere's row moves with it (rows stay sorted by triangle), a
  // permutation of the candidates applied in place.
  std::vector<std::uint32_t> old_candidate;  // of each new candidate
  const auto old_candidate_of = [&](std::size_t s) { return old_candidate[s]; };
  if (!state_.mesh_candidates.row_start.empty()) {
    MeshCandidates& c = state_.mesh_candidates;
    old_candidate.reserve(c.size());
    std::vector<std::uint32_t> row_start(1, 0);
    row_start.reserve(n + 1);
    for (std::size_t s = 0; s < n; ++s) {
      const std::uint32_t i = order.old_of_new[s];
      for (std::uint32_t k = c.row_start[i]; k < c.row_start[i + 1]; ++k)
        old_candidate.push_back(k);
      row_start.push_back(static_cast<std::uint32_t>(old_candidate.size()));
    }
    c.row_start = std::move(row_start);
    permute(std::span(c.ref), old_candidate_of);
    permute(std::span(state_.mesh_springs.shear), old_candidate_of);
    permute(std::span(state_.mesh_springs.rolling), old_candidate_of);
    permute(std::span(state_.mesh_touching), old_candidate_of);
    permute(std::span(state_.mesh_x_at_build), old_sphere);
  }
  run_each(jobs, threads_for(n));
  // A pair whose ends swapped is seen from the other sphere (see above).
  for (std::size_t s = 0; s < entry.size(); ++s)
    if (entry[s].swapped) {
      const ContactHistory h = state_.pair_springs.get(s);
      state_.pair_springs.set(s, ContactHistory{-h.shear, -h.rolling});
    }
  if (!state_.mesh_candidates.row_start.empty()) index_candidates_by_triangle();
}

}  // namespace chutewear
