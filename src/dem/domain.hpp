// SPDX-License-Identifier: MIT
// One rank's part of a spatially decomposed DEM run (docs/mpi.md): the spheres it owns (centre
// in its box of the DomainGrid) and the ghosts it holds (owned elsewhere, within the halo), each
// with its global order key, the position it has in the storage order of the serial run. The
// local arrays are kept in key order, so every per-sphere sum runs in the serial order and the
// run is bitwise the serial one. The Solver redistributes the spheres at every neighbour-list
// rebuild (solver_domain.cpp); between rebuilds the owners send their ghosts' state each step.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "dem/domain_grid.hpp"
#include "dem/particles.hpp"
#include "dem/rank_comm.hpp"

namespace chutewear {

/// Every per-sphere value of Particles for a free sphere, with its key: a sphere as it travels
/// between the ranks.
struct SphereState {
  std::uint64_t key;
  ParticleId id;
  Vec3 x, v, omega, force, torque;
  double radius, mass, inv_mass, inv_inertia;
  MaterialId material;
};

/// Sphere i of `p` with its key.
SphereState sphere_state(const Particles& p, std::size_t i, std::uint64_t key);
/// Appends a free sphere.
void append_sphere(Particles& p, const SphereState& s);

class Domain {
 public:
  /// `halo` [m]: at least the largest diameter plus the largest skin, so that an owned sphere's
  /// every neighbour-list partner is local. `sort_every` is the serial run's
  /// SolverSettings::sort_every (the decomposed solver sorts by the global Morton order at the
  /// same rebuilds), `particles` the global sphere count (fixed). Rank 0 starts owning every
  /// sphere, keys 0, 1, … in storage order; the first rebuild hands them out. The count follows
  /// the factories and outflows (on_appended, on_removed).
  Domain(RankComm& comm, DomainGrid grid, double halo, std::uint32_t sort_every,
         std::size_t local_particles, std::uint64_t particles);

  RankComm& comm() { return comm_; }
  const DomainGrid& grid() const { return grid_; }
  double halo() const { return halo_; }
  std::uint32_t sort_every() const { return sort_every_; }
  std::uint64_t global_particles() const { return particles_; }

  /// Per local sphere: its global order key (ascending) and whether this rank owns it.
  std::vector<std::uint64_t> key;
  std::vector<std::uint8_t> owned;
  /// Per rank: the owned spheres whose state goes to it each step, and the ghosts that come
  /// from it (local indices, in key order on both sides).
  std::vector<std::vector<std::uint32_t>> send, recv;

  /// Sends every ghost its owner's state of the end of the step (x, v, ω, force, torque), so
  /// that the next step's kick and drift give the ghost exactly the owner's values.
  void exchange_ghosts(Particles& p);
  /// The owned spheres of all ranks, in key order (the serial storage order), into `global` on
  /// rank 0; collective.
  void gather_particles(const Particles& local, Particles& global);
  /// New keys in the global Morton order of the owned spheres' centres on cells of `cell` [m],
  /// ties in the old key order: the order the serial run's sort gives (spatial_order.hpp).
  /// Returns the new key of every local sphere (owned or ghost); collective.
  std::vector<std::uint64_t> morton_keys(const Particles& p, double cell);
  /// Moves the grid's cuts to the quantiles of the owned spheres' work along each cut axis
  /// (domain_balance.hpp); `work[i]` is local sphere i's (0 for a ghost). Collective; the
  /// redistribution that follows hands the spheres out by the new cuts.
  void rebalance(const Particles& p, std::span<const std::uint32_t> work);
  /// Books the spheres owned since the last call as owned for the steps up to `step`, then
  /// counts the owned spheres anew (call after each redistribution).
  void account_load(std::uint64_t step);
  /// Per rank, the owned sphere-steps up to `step` (the work each rank did); collective.
  std::vector<std::uint64_t> owned_sphere_steps(std::uint64_t step);
  /// A resumed run's load: this rank's owned sphere-steps up to `step` (its checkpoint's),
  /// and the spheres it owns now (call once they are laid out).
  void resume_load(std::uint64_t owned_sphere_steps, std::uint64_t step);

  /// The owned spheres of all ranks that `pick` (a local index) takes, in key order, on every
  /// rank; collective.
  std::vector<SphereState> all_owned(const Particles& p,
                                     const std::function<bool(std::size_t)>& pick);
  /// Call once the local arrays have grown to `local_particles` by appending spheres that every
  /// rank appended alike (a factory's insertions): they take the next keys in their order, as
  /// the serial run appends them; rank 0 owns them until the rebuild that follows hands them out,
  /// the other ranks drop their copies there.
  void on_appended(std::size_t local_particles);
  /// Call before the local spheres at `indices` (ascending: every local copy, owned or ghost, of
  /// the spheres deleted on all ranks) are deleted: the keys of the others close up as the
  /// serial storage does. Collective.
  void on_removed(std::span<const std::uint32_t> indices);

 private:
  RankComm& comm_;
  DomainGrid grid_;
  double halo_;
  std::uint32_t sort_every_;
  std::uint64_t particles_;
  std::uint64_t owned_now_ = 0, owned_sphere_steps_ = 0, accounted_step_ = 0;
};

}  // namespace chutewear
