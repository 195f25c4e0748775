// SPDX-License-Identifier: MIT
// One rank's part of a spatially decomposed DEM run (docs/mpi.md): the spheres it owns (centre
// in its box of the DomainGrid) and the ghosts it holds (owned elsewhere, within the halo), each
// with its global order key, the position it has in the storage order of the serial run. The
// local arrays are kept in key order, so every per-sphere sum runs in the serial order and the
// run is bitwise the serial one. The Solver redistributes the spheres at every neighbour-list
// rebuild (solver_domain.cpp); between rebuilds the owners send their ghosts' state each step.
// A clump (multi-sphere body) travels whole: all its sub-spheres have one owner, the rank of its
// first sub-sphere, and every rank near one of them holds them all.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "dem/bodies.hpp"
#include "dem/domain_grid.hpp"
#include "dem/particles.hpp"
#include "dem/rank_comm.hpp"

namespace chutewear {

/// Every per-sphere value of Particles, with its key and its place in its clump: a sphere as it
/// travels between the ranks. A clump's sub-spheres are one run of the serial storage, so their
/// keys are consecutive: key − sub is the key of its first one.
struct SphereState {
  std::uint64_t key;
  ParticleId id;
  Vec3 x, v, omega, force, torque;
  double radius, mass, inv_mass, inv_inertia;
  MaterialId material;
  std::uint32_t sub;  ///< index in its clump (0: the first sub-sphere); kFreeBody for a free one
};

/// Sphere i of `p` (of its clump in `b`, if any) with its key.
SphereState sphere_state(const Particles& p, const Bodies& b, std::size_t i, std::uint64_t key);
/// Appends a sphere; `body` is its clump's index in the bodies it is laid out with, or kFreeBody.
void append_sphere(Particles& p, const SphereState& s, std::uint32_t body);

/// The storage indices [first, first + count) of the unit (a free sphere or a whole clump) that
/// sphere i belongs to.
struct Unit {
  std::uint32_t first, count;
};
Unit unit_of(const Particles& p, const Bodies& b, std::size_t i);

class Domain {
 public:
  /// `halo` [m]: at least the largest diameter plus the largest skin, plus the farthest a
  /// clump's sub-sphere lies from its first one, so that an owned sphere's every neighbour-list
  /// partner is local (unit_ranks). `sort_every` is the serial run's
  /// SolverSettings::sort_every (the decomposed solver sorts by the global Morton order at the
  /// same rebuilds), `particles` the global sphere count (fixed). Rank 0 starts owning every
  /// sphere, keys 0, 1, … in storage order (a fresh run then keeps its own part on every
  /// rank: keep_own_part); the first rebuild hands them out. The count follows the factories
  /// and outflows (on_appended, on_removed).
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
  /// from it (local indices, in key order on both sides); likewise the clumps (local bodies).
  /// The next rebuild reads from them which ranks hold each sphere before it.
  std::vector<std::vector<std::uint32_t>> send, recv, send_bodies, recv_bodies;

  /// The rank that owns a unit whose spheres lie at `x` (a free sphere, or a clump's sub-spheres
  /// in their order) and the other ranks that hold it as a ghost, ascending. A clump is owned by
  /// the box of its first sub-sphere, so that its owner holds all its sub-spheres' partners (the
  /// halo reaches its farthest sub-sphere) and sums their forces in the serial order; it is held
  /// whole by every rank within the halo of one of its sub-spheres (or whose box holds one), so
  /// that every holder places its sub-spheres from its pose.
  int unit_ranks(std::span<const Vec3> x, std::vector<int>& holders) const;
  /// The ghost lists (send, recv and their clumps' lists) anew, from each local unit's owner
  /// and ghost holders as `ranks_of` gives them (unit_ranks of the positions of the neighbour
  /// build, the same on the owner's and the holder's side); a clump's with its first
  /// sub-sphere.
  void list_ghosts(const Particles& p, const Bodies& b,
                   const std::function<int(const Unit&, std::vector<int>&)>& ranks_of);
  /// A fresh run's start on every rank: `p` and `b` are the whole case (keys 0, 1, … in storage
  /// order, as the constructor gave them); keeps the units this rank's box holds, owned or as
  /// a ghost (unit_ranks), drops the others and lists the ghosts. So no rank holds the whole
  /// case's solver state and the first rebuild moves only the spheres the load balance moves
  /// (docs/mpi.md, "Memory").
  void keep_own_part(Particles& p, Bodies& b);

  /// Sends every ghost its owner's state of the end of the step (x, v, ω, force, torque; a
  /// clump's pose, momenta, force and torque), so that the next step's kick and drift give the
  /// ghost exactly the owner's values.
  void exchange_ghosts(Particles& p, Bodies& b);
  /// The owned spheres and clumps of all ranks, in key order (the serial storage order), into
  /// `global` and `global_bodies` on rank 0; collective.
  void gather_particles(const Particles& local, const Bodies& local_bodies, Particles& global,
                        Bodies& global_bodies);
  /// New keys in the global Morton order of the owned units (a free sphere at its centre, a
  /// clump at its centre of mass, its sub-spheres consecutive) on cells of `cell` [m], ties in
  /// the old key order: the order the serial run's sort gives (spatial_order.hpp). Returns the
  /// new key of every local sphere (owned or ghost); collective.
  std::vector<std::uint64_t> morton_keys(const Particles& p, const Bodies& b, double cell);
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
  std::vector<SphereState> all_owned(const Particles& p, const Bodies& b,
                                     const std::function<bool(std::size_t)>& pick);
  /// Call once the local arrays have grown to `local_particles` by appending spheres that every
  /// rank appended alike (a factory's insertions): they take the next keys in their order, as
  /// the serial run appends them; rank 0 owns them until the rebuild that follows hands them out,
  /// the other ranks drop their copies there.
  void on_appended(std::size_t local_particles);
  /// Call before the local spheres at `indices` (ascending: every local copy, owned or ghost, of
  /// the spheres deleted on all ranks) are deleted: the keys of the others close up as the
  /// serial storage does, and the sphere ghost lists are renumbered. Collective.
  void on_removed(std::span<const std::uint32_t> indices);

 private:
  RankComm& comm_;
  DomainGrid grid_;
  double halo_;
  std::uint32_t sort_every_;
  std::uint64_t particles_;
  std::uint64_t owned_now_ = 0, owned_sphere_steps_ = 0, accounted_step_ = 0;
  std::vector<std::vector<char>> ghosts_out_, ghosts_in_;  // exchange_ghosts' buffers, per rank
};

}  // namespace chutewear
