// SPDX-License-Identifier: MIT
// Two-way DEM–FEM coupling of the chute (the paper's Figure 2, docs/coupling.md): every interval
// the chute's time-averaged per-triangle loads go to the FEM, and the FEM displacement moves the
// DEM chute mesh; an interval is rerun from its start until the displacement it ran with agrees
// with the one its loads produce.
#pragma once

#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "coupling/chute_surface_fem.hpp"
#include "dem/solver.hpp"
#include "io/case.hpp"
#include "io/checkpoint.hpp"
#include "io/vtk_writer.hpp"

namespace chutewear {

/// Drives the chute FEM through a run. The caller owns the DEM state and its snapshots; this
/// class says when an interval ends and whether its pass is accepted.
class ChuteCoupling {
 public:
  /// Builds and factorises the chute plate and checks that the chute is a fixed wall; writes
  /// nothing, so a run checks its chute before it creates its output folder. Throws InputError
  /// naming the case file and the key.
  ChuteCoupling(const Case& c, double dt, const std::string& out_dir);
  /// Starts fem.pvd and coupling.csv in the output folder, or (`resume`) continues them from
  /// `state`, dropping the coupling.csv rows written after it.
  void open_outputs(const CouplingState& state, bool resume);
  /// Continues from `state` without files: the other ranks of a decomposed run, which solve the
  /// FEM alike (from the same reduced loads) but leave the outputs to rank 0.
  void continue_from(const CouplingState& state);

  /// Steps of DEM per coupling interval.
  std::uint64_t interval_steps() const { return interval_steps_; }
  /// Whether the current pass ends after the solver's latest step.
  bool pass_ends(const Solver& solver, std::uint64_t total_steps) const;
  const CouplingState& state() const { return state_; }
  void set_state(const CouplingState& state) { state_ = state; }
  /// The worn chute's part of the state (run/liner_life.hpp keeps it here, so the interval
  /// snapshots and checkpoints carry it).
  LinerLifeState& liner_state() { return state_.liner; }

  /// Opens the next interval at the solver's time: remembers the chute's impulses and sets
  /// the pass's deformation ramp (from where the mesh is to the last FEM displacement).
  void begin_interval(const Solver& solver);
  /// Remembers the chute's per-triangle impulses the first time it is called at or after the
  /// start of the wear rate's window (chute_answer.hpp, wear_fit_start) less `within` [s], so
  /// that the answer's pressures average the steady flow only. begin_interval calls it with
  /// half an interval (intervals restart from their start, so only an accepted state is kept);
  /// a run without coupling intervals calls it after every step with half a step.
  void mark_window_start(const Solver& solver, double within);
  /// Puts the pass's deformation on the chute mesh and re-lists the solver's mesh candidates
  /// (two-way only; call after begin_interval, next_iteration or a restore).
  void start_pass(Solver& solver, World& world) const;
  /// Ends a pass: solves the FEM under the pass's mean loads. Returns true when the pass is
  /// accepted (one-way, converged, or out of iterations: then warns), writing (after
  /// open_outputs) the coupling.csv row and, on the case's frame schedule and at the `last`
  /// interval, the FEM frame; false when
  /// the interval must be rerun with next_iteration().
  bool end_pass(const Solver& solver, Diagnostics& diag, bool last);
  /// After a rejected pass and the caller's restore: the next pass with the relaxed guess.
  void next_iteration();
  /// For a run without coupling intervals (mode none): one FEM solve under the run-averaged
  /// loads, written as fem_00000.vtu.
  void solve_run_average(const Solver& solver);

  /// Thins the FEM liner under the worn chute surface and refactorises (ChuteFem::set_worn_depth);
  /// the FEM frames show the thinned plate from now on.
  void thin_liner(std::span<const double> vertex_depth);
  /// Max |u| [m] and max von Mises [Pa] of the latest accepted interval (0 before the first).
  double last_displacement() const { return last_displacement_; }
  double last_von_mises() const { return last_von_mises_; }

  /// The "coupling" block of summary.json.
  nlohmann::json summary() const;
  /// Flushes coupling.csv.
  void flush() { csv_.flush(); }

 private:
  std::vector<Vec3> mean_triangle_forces(const Solver& solver, const std::vector<Vec3>& start,
                                         double duration) const;
  void write_fem_frame(double time, const ChuteFemSolution& s);

  const ChuteSettings& settings_;
  const std::string out_dir_;
  double window_start_ = 0.0;  ///< s, the wear rate's window start
  std::uint64_t interval_steps_ = 1;
  std::uint64_t frame_every_ = 1;        // intervals per FEM frame: about one per particle frame
  std::unique_ptr<ChuteStructure> fem_;  // the plate, or the wedges of a curved chute
  fem::Mesh world_mesh_;                 // the FEM mesh in world coordinates, for the frames
  CouplingState state_;
  std::vector<Vec3> pending_guess_;  // the next pass's displacement after a rejection
  std::vector<Vec3> last_solution_;  // the latest accepted FEM displacement (predictor)
  double last_change_ = 0.0;         // max |u_FEM − u_guess| of the latest pass [m]
  double last_displacement_ = 0.0, last_von_mises_ = 0.0;  // of the latest accepted interval
  PvdSeries fem_pvd_;
  std::ofstream csv_;
  bool writes_ = false;  // open_outputs was called: this process writes the files
};

}  // namespace chutewear
