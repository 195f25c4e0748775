// SPDX-License-Identifier: MIT
// The summary.json of a run: the same keys serial and decomposed over MPI ranks (docs/mpi.md).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>

#include "core/diagnostics.hpp"
#include "dem/solver.hpp"
#include "io/case.hpp"
#include "run/case_runner.hpp"
#include "run/chute_coupling.hpp"
#include "run/liner_life.hpp"
#include "run/particle_sources.hpp"
#include "run/phase_clock.hpp"

namespace chutewear {

/// How a run's time loop ended and what it measured.
struct RunTally {
  bool interrupted = false, stopped_steady = false, stopped_worn_through = false;
  std::uint64_t first_step = 0;  ///< the step the run started (or resumed) from
  double wall = 0.0;             ///< s, the time loop's
  double particle_steps = 0.0;   ///< Σ spheres over the steps run (of all ranks)
  const PhaseClock& phases;
};

/// The summary of a run that every run writes (a decomposed run adds its ranks' keys):
/// how it ended, the time step's figures, `tally`'s, the solver's, `world`'s meshes and sphere
/// count, the mass balance and, for a chute, its answer, coupling and wear evolution (the
/// coupling's files flushed first); last the warnings of `diag`, to which these add.
nlohmann::json run_summary(const Case& c, const RunOptions& options, const TimeStepChoice& ts,
                           const RunTally& tally, const Solver& solver, const World& world,
                           const ParticleSources& sources, std::optional<ChuteCoupling>& coupling,
                           const std::optional<LinerLife>& life, Diagnostics& diag);

}  // namespace chutewear
