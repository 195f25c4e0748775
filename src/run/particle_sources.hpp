// SPDX-License-Identifier: MIT
// The case's particle factories and outflow regions applied to a running solver: insertion
// events add particles, outflow checks delete them, and the mass balance is kept.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <span>
#include <vector>

#include "core/diagnostics.hpp"
#include "dem/domain.hpp"
#include "dem/factory.hpp"
#include "dem/outflow.hpp"
#include "dem/solver.hpp"
#include "io/case.hpp"
#include "io/checkpoint.hpp"

namespace chutewear {

/// Owns the live factories and outflows of a run.
class ParticleSources {
 public:
  explicit ParticleSources(const Case& c);

  bool empty() const { return factories_.empty() && outflows_.empty(); }
  /// Runs the insertion events and outflow checks due at the solver's time, then tells the
  /// solver about the changed particles. Warns once per factory when it falls short. Returns
  /// false when `stop_requested` turned true during an insertion event: that factory is as it
  /// was, but earlier factories of this call may have added particles, so the state is part-way
  /// through a step and must not be checkpointed (the run resumes from its last checkpoint).
  /// With a `domain` (a decomposed run, docs/mpi.md; every rank calls it alike, without a stop
  /// test): every rank runs every event on the same spheres, gathered, and so decides alike.
  bool apply(Solver& solver, World& world, Diagnostics& diag, const StopTest& stop_requested = {},
             Domain* domain = nullptr);

  /// The state to checkpoint (with the factories' and outflows' current states).
  const SourcesState& state();
  /// Restores a checkpointed state (same case).
  void restore(const SourcesState& state);
  double fed_mass() const { return state_.fed_mass; }
  double removed_mass() const { return state_.removed_mass; }
  /// Shortfall warnings at the end of a run, and the "factories"/"outflows" summary figures.
  nlohmann::json summary(double time, Diagnostics& diag) const;

 private:
  void remove_outflows(Solver& solver, World& world, Domain* domain);
  /// Every region's collect() over the spheres (x, mass): the indices they take, ascending,
  /// each once; the regions' totals updated.
  std::vector<std::uint32_t> collect_outflows(std::span<const Vec3> x,
                                              std::span<const double> mass);
  std::vector<ParticleFactory> factories_;
  std::vector<OutflowRegion> outflows_;
  std::vector<char> clumps_;  // per factory: inserts clumps
  std::vector<char> warned_;
  double outflow_interval_ = 0.0;
  SourcesState state_;
};

/// A copy of the case's world with one particle of each factory's smallest and largest size
/// added at its region, so time-step estimates cover particles that do not exist yet.
World with_factory_samples(const Case& c);

}  // namespace chutewear
