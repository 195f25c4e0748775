// SPDX-License-Identifier: MIT
// The liner's life, simulated (docs/liner-life.md): a run of epochs, each a window of DEM whose
// per-triangle Archard depth, multiplied by an acceleration factor, wears the chute mesh in
// along the plate normal (volume-conserving, wear/worn_surface.hpp) and thins the FEM liner
// under it, until the deepest point reaches the allowance.
#pragma once

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "dem/solver.hpp"
#include "geometry/triangle_mesh.hpp"
#include "io/case.hpp"
#include "io/checkpoint.hpp"
#include "io/vtk_writer.hpp"
#include "run/chute_coupling.hpp"

namespace chutewear {

/// Drives the wear epochs of a case with chute.wear_evolution. Call after_interval at the end
/// of every accepted coupling interval.
class LinerLife {
 public:
  /// Keeps the chute mesh as built (the rest surface, which must be unworn and undeformed) and,
  /// when it `writes` (a serial run, rank 0 of a decomposed one), opens liner_life.csv and
  /// liner.pvd in `out_dir`; the other ranks wear their chute and FEM alike without files. The
  /// epochs' state lives in the coupling's (CouplingState::liner), so snapshots and checkpoints
  /// carry it; `resume`: continue from it, dropping the CSV rows written after it, and put the
  /// worn surface back on the chute mesh (the solver's checkpointed candidates were listed for
  /// it) and under the FEM.
  LinerLife(const Case& c, const std::string& out_dir, ChuteCoupling& coupling, World& world,
            bool resume, bool writes);

  /// At the end of an accepted coupling interval at the solver's time: opens the first epoch
  /// once the time reaches `start`; closes an epoch whose window has passed: the factor
  /// a = min(acceleration, max step / deepest vertex increment, what brings the deepest point
  /// to the allowance), worn depth h_t += a ΔQ_t / A_t, operating time += a · window; moves the
  /// chute mesh (re-listing the solver's candidates) and thins the FEM liner. Returns true at
  /// wear-through.
  bool after_interval(Solver& solver, World& world, Diagnostics& diag);

  /// The "wear_evolution" block of summary.json's chute (from the process that writes the
  /// files); warns when the run ended before wear-through.
  nlohmann::json summary(const Case& c, Diagnostics& diag) const;

 private:
  void write_frame(const std::vector<double>& vertex_depth);
  // Vertex offsets of the worn surface (−d_v n) put on the chute mesh.
  void wear_mesh(World& world, const std::vector<double>& vertex_depth) const;

  const WearEvolution& settings_;
  std::size_t mesh_index_;
  double hours_per_year_;
  std::string out_dir_;
  TriangleMesh rest_;
  Vec3 normal_;  // the plate's unit normal, towards the bulk
  ChuteCoupling& coupling_;
  LinerLifeState& state_;  // in the coupling's state
  PvdSeries pvd_;
  std::ofstream csv_;
  bool writes_;
};

}  // namespace chutewear
