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

/// Steps a World with velocity Verlet (half kick, drift, forces, half kick) for translation
/// and rotation. Forces are summed per particle in a fixed order, so results are bitwise the
/// same for any thread count.
class Solver {
 public:
  /// Takes the world by reference (it must outlive the solver) and evaluates the initial forces.
  Solver(World& world, SolverSettings settings);

  /// Advances one time step.
  void step();

  double time() const { return time_; }
  std::uint64_t step_count() const { return steps_; }
  const SolverSettings& settings() const { return settings_; }
  const ContactCounts& contact_counts() const { return counts_; }
  std::uint64_t neighbor_rebuilds() const { return rebuilds_; }

 private:
  /// What a touching pair (i, j) of the half list contributes to its partner j.
  struct PartnerShare {
    Vec3 force;   // on i; j receives −force
    Vec3 torque;  // on j
  };

  void rebuild_neighbors();
  /// Evaluates all forces; `spring_dt` is the time over which contact springs advance.
  void compute_forces(double spring_dt);
  template <class Rolling>
  void own_contacts(const Rolling& rolling, double spring_dt);
  void gather_partner_shares();

  World& world_;
  SolverSettings settings_;
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  std::uint64_t rebuilds_ = 0;
  ContactCounts counts_;
  NeighborList list_;
  // Per neighbour-list entry: whether the pair touches, its history and the partner's share.
  // Shares of non-touching entries are stale and never read; histories are cleared when a
  // contact ends.
  std::vector<std::uint8_t> pair_touching_;
  std::vector<ContactHistory> pair_history_;
  std::vector<PartnerShare> pair_share_;
  // Per (wall, particle), wall-major [w * n + i]: touching flag and history.
  std::vector<std::uint8_t> wall_touching_;
  std::vector<ContactHistory> wall_history_;
};

}  // namespace chutewear
