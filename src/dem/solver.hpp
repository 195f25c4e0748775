// SPDX-License-Identifier: MIT
// The DEM time loop: velocity Verlet, neighbour list with skin, contact forces.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/contact_springs.hpp"
#include "dem/mesh_candidates.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/parallel.hpp"
#include "dem/timed_blocks.hpp"
#include "dem/world.hpp"
#include "wear/triangle_fields.hpp"

namespace chutewear {

class Domain;

/// Numerical settings of a run.
struct SolverSettings {
  double dt = 0.0;    ///< time step [s]
  double skin = 0.0;  ///< neighbour-list and mesh-candidate skin [m]; the smallest if it adapts
  /// Largest skin [m]: above `skin`, the skin adapts to the flow at each rebuild (adaptive_skin);
  /// at or below it, the skin stays `skin`.
  double max_skin = 0.0;
  /// The spheres are put in Morton order (spatial_order.hpp) at every this many neighbour
  /// rebuilds (0: never). Numerics only: each pair's contribution is the same, only the order
  /// of the per-sphere sums changes.
  std::uint32_t sort_every = 8;
};

/// Worlds of at most this many spheres are never re-sorted (they fit in the cache anyway, and
/// small test worlds keep the numbering they were built with).
inline constexpr std::size_t kMinSorted = 1024;

/// Neighbour-list rebuilds aim at one per this many steps in adaptive mode.
inline constexpr double kStepsPerRebuild = 10.0;

/// The skin for lists built now, in adaptive mode (numerics only, no physics): the fastest
/// sphere should take kStepsPerRebuild steps to move half of it, 2 K v_max Δt, rounded up to
/// a level skin·√2^k so that it changes seldom (the mesh grids are kept while it stays), and
/// kept within [skin, max_skin]. Results do not depend on the skin (only touching pairs
/// contribute, in a fixed order); the speed does.
double adaptive_skin(const SolverSettings& s, double max_speed);

/// Counters of the last force evaluation.
struct ContactCounts {
  std::uint64_t particle_particle = 0;
  std::uint64_t particle_wall = 0;  ///< planes
  std::uint64_t particle_mesh = 0;  ///< mesh triangles
};

/// What a touching pair (i, j) of the half list contributes to its partner j.
struct PartnerShare {
  Vec3 force;   ///< on i; j receives −force [N]
  Vec3 torque;  ///< on j [N·m]
};

/// Everything besides the World that the solver carries from step to step (saved in
/// checkpoints, except the shares). Pair arrays are indexed like the neighbour list, but the
/// shares like its transpose (NeighborList::share_slot), +0 for a pair that does not touch;
/// wall arrays wall-major, [w * n + i]. Histories are cleared when a contact ends.
struct SolverState {
  double time = 0.0;  ///< s
  std::uint64_t steps = 0;
  std::uint64_t rebuilds = 0;
  double skin = 0.0;       ///< skin of the current neighbour list [m]
  double mesh_skin = 0.0;  ///< skin of the current mesh candidates [m]
  ContactCounts counts;
  std::vector<std::uint8_t> pair_touching;
  ContactSprings pair_springs;
  std::vector<PartnerShare> pair_share;
  std::vector<std::uint8_t> wall_touching;
  ContactSprings wall_springs;
  // Mesh walls: candidate triangles per particle, with the particle positions and the time
  // they were found for, the contact state per candidate, and each mesh's per-triangle fields.
  MeshCandidates mesh_candidates;
  std::vector<Vec3> mesh_x_at_build;
  double mesh_build_time = 0.0;  ///< s
  std::vector<std::uint8_t> mesh_touching;
  ContactSprings mesh_springs;
  std::vector<TriangleFields> mesh_fields;  ///< one per world mesh
};

/// Steps a World with velocity Verlet (half kick, drift, forces, half kick) for translation
/// and rotation. Forces are summed per particle in a fixed order, so results are bitwise the
/// same for any thread count.
class Solver {
 public:
  /// Takes the world by reference (it must outlive the solver) and evaluates the initial forces.
  /// With a `domain` (it must outlive the solver), the world holds this rank's spheres of a
  /// decomposed run (domain.hpp): the solver then sorts, counts and commits as the serial run
  /// over all ranks does, and the caller exchanges the ghosts after each step.
  Solver(World& world, SolverSettings settings, Domain* domain = nullptr);
  /// Resumes from a checkpoint: the world holds the saved particles, `state` the saved solver
  /// state and `neighbor_positions` the positions the saved neighbour list was built from (the
  /// list is rebuilt from them, identically). Throws RunError if they do not fit together. A
  /// decomposed run passes its `domain`, restored with the world by resume_rank.
  Solver(World& world, SolverSettings settings, SolverState state,
         const std::vector<Vec3>& neighbor_positions, Domain* domain = nullptr);

  /// Advances one time step. Decomposed runs: the caller's `also_sum` are summed over the ranks
  /// in the step's own reduction (its rebuild decisions), so that a run loop's flags cost no
  /// all-reduce of their own; a serial run leaves them as they are.
  void step(std::span<std::uint64_t> also_sum = {});
  /// Call after appending particles to the world (between steps): gives them contact state
  /// and rebuilds the lists. They must not overlap anything (a factory guarantees it); their
  /// first force is their weight. Decomposed: every rank appends the same ones and calls it.
  void on_particles_added();
  /// Deletes the particles at the given storage indices (ascending; clumps whole, see
  /// whole_clumps) with their contact state and bodies; the contacts among the others keep
  /// their history. Decomposed: every rank calls it when some sphere goes, with the indices of
  /// its every copy (owned or ghost) of the deleted spheres, perhaps none.
  void remove_particles(std::span<const std::uint32_t> indices);
  /// Call after a mesh wall got a new deformation (MeshWall::set_deformation) between steps:
  /// re-lists the candidate triangles for the mesh as it is now (contacts keep their history).
  void on_walls_deformed() { rebuild_lists(false, true, state_.time); }

  double time() const { return state_.time; }
  std::uint64_t step_count() const { return state_.steps; }
  const SolverSettings& settings() const { return settings_; }
  /// The contacts of the last force evaluation. Decomposed: as of the last
  /// count_owned_contacts(), which a decomposed run calls before it writes them.
  const ContactCounts& contact_counts() const { return state_.counts; }
  /// Decomposed runs: the contact counts over all ranks, each contact counted by the owner of
  /// its sphere (of the pair's first sphere), into contact_counts(). Collective; a step leaves
  /// them uncounted (one reduction and one pass over the pairs less per step), since only the
  /// outputs and checkpoints read them.
  void count_owned_contacts();
  std::uint64_t neighbor_rebuilds() const { return state_.rebuilds; }
  const SolverState& state() const { return state_; }
  const std::vector<Vec3>& neighbor_positions() const { return list_.x_at_build; }
  /// Per-triangle fields of world mesh m.
  const TriangleFields& mesh_fields(std::size_t m) const { return state_.mesh_fields[m]; }
  /// Decomposed runs (solver_domain.cpp): this rank's part of a checkpoint, every sphere it
  /// owns with its key, all its contact state (the records of the redistribution) and the
  /// position it had at the last neighbour build; resume_rank reads them back.
  std::vector<char> owned_records() const;
  /// Appends to `out` the records of the owned spheres among local spheres [first, last), as
  /// owned_records() has them (a checkpoint written block by block).
  void owned_records(std::size_t first, std::size_t last, std::vector<char>& out) const;

 private:
  /// Rebuilds the neighbour list (when `neighbors`) and the mesh candidates for the meshes
  /// posed at `time` (when `meshes`), keeping the contact history of what both the old and the
  /// new lists hold.
  void rebuild_lists(bool neighbors, bool meshes, double time);
  /// Marks per sphere the plane walls within `reach` (the neighbour list's skin) of its surface
  /// (the others cannot touch it before the next rebuild) and ends its contact state with the
  /// others. After each build of the neighbour list, by every thread of the enclosing parallel
  /// region (near_walls_ sized before it), as the region's last loop: it has no barrier of its
  /// own (the region's end is one; two in a row cost a sleep more per thread and rebuild).
  void find_near_walls(double reach);
  /// Plane walls beyond this many are checked for every sphere at every step.
  static constexpr std::size_t kMaskedWalls = 64;
  /// Decomposed runs (solver_domain.cpp): sends every owned sphere with its contact state to
  /// its owner and ghost holders on other ranks that did not hold it before, and lays the
  /// spheres kept and received out in key order, at the start of a rebuild (with the serial
  /// run's sort, when due).
  void redistribute();
  /// Appends sphere i's record (its state, plane-wall slots, mesh candidates, half-list row
  /// with partner keys) under the keys `key` of the local spheres.
  void put_record(std::vector<char>& out, std::size_t i,
                  const std::vector<std::uint64_t>& key) const;
  /// commit_mesh_records over all ranks: the owners' contacts, each triangle's in key order.
  void commit_owned_records(double dt);
  /// Puts the world's spheres and bodies in Morton order (at the start of a rebuild, when due)
  /// and renumbers every per-sphere state the solver keeps: the pair list with its histories
  /// (a pair whose ends swap gets its history negated), the wall and mesh contact state.
  void sort_particles();
  bool sort_due() const;
  /// Re-lays the plane-wall arrays ([w · n + i]) in place for a new particle numbering that
  /// keeps the spheres' order: new_index[i] of each old particle, or −1 when deleted; `n_new`
  /// particles afterwards. When n_new > n_old the map is the identity and the newcomers
  /// (appended) start without contact.
  void renumber_wall_state(const std::vector<std::int64_t>& new_index, std::size_t n_new);
  /// Whether the mesh candidates must be rebuilt for the meshes posed at `time`, given the
  /// square of the largest sphere displacement since their build.
  bool mesh_candidates_outdated(double time, double largest_moved2) const;
  /// What a force evaluation does besides passes 1 and 2.
  struct ForcePass {
    double dt;               ///< the step's: springs advance and walls wear over it (0: none)
    double closing_half_dt;  ///< > 0: the spheres' and clumps' closing half kick
    bool commit;             ///< the wall records are committed in the region (serial, meshes)
  };
  template <class Rolling>
  void step_with(const Rolling& rolling, std::span<std::uint64_t> also_sum);
  /// Evaluates the initial forces at `time`: no spring advances, no kick, no wear recorded.
  void compute_forces(double time);
  /// Before a force evaluation's parallel region of `threads` threads: the mesh poses at
  /// `time`, the spin-axis array sized, the timed blocks prepared.
  void begin_force_evaluation(double time, int threads);
  /// After it: the blocks rebalanced, the contact counts stored (over all ranks).
  void end_force_evaluation(const ContactCounts& counts);
  /// The force evaluation and what follows it in a step, run by every thread of the enclosing
  /// parallel region; `spin_axes_ready` when the drift wrote them.
  template <class Rolling>
  void force_pass(const Rolling& rolling, const ForcePass& pass, bool spin_axes_ready,
                  ContactCounts& counts);
  template <class Rolling>
  void own_contacts(const Rolling& rolling, double spring_dt, std::size_t begin, std::size_t end,
                    ContactCounts& counts);
  /// Adds the mesh contacts of particle i to f and t; returns how many touch.
  template <class Rolling>
  std::uint64_t mesh_contacts(std::size_t i, const Rolling& rolling, double dt, Vec3& f, Vec3& t);
  /// Pass 2 of particles [begin, end): gravity and the partners' shares, then the closing half
  /// kick if closing_half_dt > 0.
  void gather_partner_shares(double closing_half_dt, std::size_t begin, std::size_t end);
  /// Lists each triangle's candidates in particle order (the commit's transpose).
  void index_candidates_by_triangle();
  /// Commits this step's wall contact records of triangles [begin, end) to the per-triangle
  /// fields, each triangle's contacts in particle order, with the velocities at the end of the
  /// step (the triangles of all meshes numbered mesh after mesh).
  void commit_mesh_records(double dt, std::size_t begin, std::size_t end);

  World& world_;
  SolverSettings settings_;
  Domain* domain_ = nullptr;  // this rank's part of a decomposed run, or none
  SolverState state_;
  NeighborList list_;
  std::vector<Vec3> spin_axis_;  // ω/|ω| per particle, refreshed at each force evaluation
  std::vector<std::uint64_t> near_walls_;  // per sphere, bit w: plane w is within the skin
  std::vector<MeshPose> poses_;            // of each mesh at the current force evaluation
  MeshCandidateFinder mesh_finder_;        // keeps the meshes' grids between candidate builds
  TimedBlocks contact_blocks_;             // the threads' shares of the contact loop,
  TimedBlocks gather_blocks_;              // of the partner-share gather
  TimedBlocks commit_blocks_;              // and of the wall-record commit (by triangle)
  double force_time_ = 0.0;  // time of the forces being computed (deforming walls) [s]
  std::vector<WallContactRecord> mesh_records_;  // per mesh candidate, this step's (transient)
  // The candidates by triangle: triangles of all meshes numbered mesh after mesh from
  // triangle_offset_[m]; those of triangle g are by_triangle_[by_triangle_start_[g] …
  // by_triangle_start_[g + 1]), in particle order.
  struct CandidateOf {
    std::uint32_t candidate;  // index in the candidate list
    std::uint32_t particle;
  };
  std::vector<std::uint32_t> triangle_offset_;
  std::vector<std::uint32_t> by_triangle_start_;
  std::vector<CandidateOf> by_triangle_;
};

/// A rank's solver state of a resumed decomposed run, for the resume constructor.
struct RankResume {
  SolverState state;
  std::vector<Vec3> neighbor_positions;
};

/// Resumes this rank of a decomposed run from a checkpoint (solver_domain.cpp): `records` are
/// the owned_records() of every rank that wrote it, on any grid; the spheres this rank owns or
/// holds as a ghost on the grid of `domain` (placed as the last redistribution would have, by
/// their positions then) go into `world.particles` (its next_id kept) in key order, with the
/// domain's keys, ownership and ghost lists; `shared` holds the state every rank shares (time,
/// steps, rebuilds, skins, contact counts, mesh fields) and no per-sphere arrays.
RankResume resume_rank(World& world, Domain& domain, const SolverState& shared,
                       std::span<const std::vector<char>> records);

}  // namespace chutewear
