// SPDX-License-Identifier: MIT
#include "run/run_summary.hpp"

#include "io/json_units.hpp"
#include "io/run_outputs.hpp"
#include "run/chute_answer.hpp"

namespace chutewear {

nlohmann::json run_summary(const Case& c, const RunOptions& options, const TimeStepChoice& ts,
                           const RunTally& tally, const Solver& solver, const World& world,
                           const ParticleSources& sources, std::optional<ChuteCoupling>& coupling,
                           const std::optional<LinerLife>& life, Diagnostics& diag) {
  const double dt = ts.dt;
  const double wall = tally.wall;
  nlohmann::json summary = {
      {"status", tally.interrupted ? "interrupted" : "completed"},
      {"stopped", tally.interrupted            ? "interrupted"
                  : tally.stopped_steady       ? "steady wear rate"
                  : tally.stopped_worn_through ? "worn through"
                                               : "end_time"},
      {"case_file", c.file},
      {"inputs", c.echo},
      {"time_step", with_unit(dt, "s")},
      {"rayleigh_time", with_unit(ts.report.rayleigh, "s")},
      {"rayleigh_fraction", dt / ts.report.rayleigh},
      {"hertz_contact_time",
       {{"value", ts.report.contact_time},
        {"unit", "s"},
        {"impact_velocity_m_s", ts.report.impact_velocity},
        {"pair", ts.report.shortest_pair}}},
      {"steps_per_contact", ts.report.contact_time / dt},
      {"steps", solver.step_count()},
      {"resumed_from_step", tally.first_step},
      {"simulated_time", with_unit(solver.time(), "s")},
      {"threads", options.threads},
      {"wall_time", with_unit(wall, "s")},
      {"wall_time_shares", tally.phases.json()},
      {"particle_steps_per_second", wall > 0.0 ? tally.particle_steps / wall : 0.0},
      {"neighbor_rebuilds", solver.neighbor_rebuilds()},
      {"meshes", mesh_summary(solver, world)},
      {"particles", world.particles.size()},
      {"mass_balance", sources.summary(solver.time(), diag)},
  };
  if (c.chute) {
    coupling->flush();
    summary["chute"] =
        chute_answer(c, solver, options.out_dir, coupling->state(), tally.stopped_steady, diag);
    summary["coupling"] = coupling->summary();
    if (life) summary["chute"]["wear_evolution"] = life->summary(c, diag);
  }
  summary["warnings"] = diag.warnings();
  return summary;
}

}  // namespace chutewear
