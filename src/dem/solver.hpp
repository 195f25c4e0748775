// SPDX-License-Identifier: MIT
// The DEM time loop: velocity Verlet, neighbour list with skin, contact forces.
#pragma once

#include <cstdint>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/world.hpp"

namespace chutewear {

/// Numerical settings of a run.
struct SolverSettings {
  double dt = 0.0;    ///< time step [s]
  double skin = 0.0;  ///< neighbour-list skin [m]
};

/// Counters of the last force evaluation.
struct ContactCounts {
  std::uint64_t particle_particle = 0;
  std::uint64_t particle_wall = 0;
};

/// What a touching pair (i, j) of the half list contributes to its partner j.
struct PartnerShare {
  Vec3 force;   ///< on i; j receives −force [N]
  Vec3 torque;  ///< on j [N·m]
};

/// Everything besides the World that the solver carries from step to step (saved in
/// checkpoints). Pair arrays are indexed like the neighbour list; wall arrays wall-major,
/// [w * n + i]. Shares of non-touching pairs are stale and never read; histories are cleared
/// when a contact ends.
struct SolverState {
  double time = 0.0;  ///< s
  std::uint64_t steps = 0;
  std::uint64_t rebuilds = 0;
  ContactCounts counts;
  std::vector<std::uint8_t> pair_touching;
  std::vector<ContactHistory> pair_history;
  std::vector<PartnerShare> pair_share;
  std::vector<std::uint8_t> wall_touching;
  std::vector<ContactHistory> wall_history;
};

/// Steps a World with velocity Verlet (half kick, drift, forces, half kick) for translation
/// and rotation. Forces are summed per particle in a fixed order, so results are bitwise the
/// same for any thread count.
class Solver {
 public:
  /// Takes the world by reference (it must outlive the solver) and evaluates the initial forces.
  Solver(World& world, SolverSettings settings);
  /// Resumes from a checkpoint: the world holds the saved particles, `state` the saved solver
  /// state and `neighbor_positions` the positions the saved neighbour list was built from (the
  /// list is rebuilt from them, identically). Throws RunError if they do not fit together.
  Solver(World& world, SolverSettings settings, SolverState state,
         const std::vector<Vec3>& neighbor_positions);

  /// Advances one time step.
  void step();

  double time() const { return state_.time; }
  std::uint64_t step_count() const { return state_.steps; }
  const SolverSettings& settings() const { return settings_; }
  const ContactCounts& contact_counts() const { return state_.counts; }
  std::uint64_t neighbor_rebuilds() const { return state_.rebuilds; }
  const SolverState& state() const { return state_; }
  const std::vector<Vec3>& neighbor_positions() const { return list_.x_at_build; }

 private:
  void rebuild_neighbors();
  /// Evaluates all forces; `spring_dt` is the time over which contact springs advance.
  void compute_forces(double spring_dt);
  template <class Rolling>
  void own_contacts(const Rolling& rolling, double spring_dt);
  void gather_partner_shares();

  World& world_;
  SolverSettings settings_;
  SolverState state_;
  NeighborList list_;
  std::vector<Vec3> spin_axis_;  // ω/|ω| per particle, refreshed at each force evaluation
};

}  // namespace chutewear
