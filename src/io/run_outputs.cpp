// SPDX-License-Identifier: MIT
#include "io/run_outputs.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iomanip>

#include "core/error.hpp"

namespace chutewear {

StateTotals compute_totals(const World& world) {
  const Particles& p = world.particles;
  StateTotals t;
  for (std::size_t i = 0; i < p.size(); ++i) {
    t.kinetic_translational += 0.5 * p.mass[i] * norm2(p.v[i]);
    t.kinetic_rotational += 0.5 / p.inv_inertia[i] * norm2(p.omega[i]);
    t.potential -= p.mass[i] * dot(world.gravity, p.x[i]);
    t.max_speed = std::max(t.max_speed, norm(p.v[i]));
  }
  return t;
}

RunOutputs::RunOutputs(const std::string& dir, const Case& c)
    : dir_(dir), case_(c), pvd_(dir + "/particles.pvd") {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RunError(dir + ": cannot create the output folder: " + ec.message());
  timeseries_.open(dir + "/timeseries.csv");
  if (!timeseries_) throw RunError(dir + "/timeseries.csv: cannot open for writing");
  timeseries_ << "time,step,particles,kinetic_energy_translational,kinetic_energy_rotational,"
                 "potential_energy,contacts_particle_particle,contacts_particle_wall,"
                 "max_speed,neighbor_rebuilds\n";
  timeseries_ << std::setprecision(10);
  const Particles& p = c.world.particles;
  for (ParticleId id : c.outputs.trace_ids) {
    const auto it = std::find(p.id.begin(), p.id.end(), id);
    trace_slots_.push_back(static_cast<std::size_t>(it - p.id.begin()));
  }
  if (!trace_slots_.empty()) {
    trace_.open(dir + "/trace.csv");
    if (!trace_) throw RunError(dir + "/trace.csv: cannot open for writing");
    trace_ << "time,step,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz\n";
    trace_ << std::setprecision(12);
  }
}

void RunOutputs::write_frame(const Solver& solver, const World& world) {
  if (!case_.outputs.write_vtk) return;
  char name[64];
  std::snprintf(name, sizeof name, "particles_%05zu.vtp", frame_++);
  write_particles_vtp(dir_ + "/" + name, world.particles);
  pvd_.add(solver.time(), name);
}

void RunOutputs::write_timeseries_row(const Solver& solver, const World& world) {
  const StateTotals t = compute_totals(world);
  const ContactCounts& cc = solver.contact_counts();
  timeseries_ << solver.time() << ',' << solver.step_count() << ',' << world.particles.size() << ','
              << t.kinetic_translational << ',' << t.kinetic_rotational << ',' << t.potential << ','
              << cc.particle_particle << ',' << cc.particle_wall << ',' << t.max_speed << ','
              << solver.neighbor_rebuilds() << '\n';
}

void RunOutputs::write_trace(const Solver& solver, const World& world) {
  const Particles& p = world.particles;
  for (std::size_t i : trace_slots_) {
    trace_ << solver.time() << ',' << solver.step_count() << ',' << value(p.id[i]);
    for (const Vec3* v : {&p.x[i], &p.v[i], &p.omega[i], &p.force[i], &p.torque[i]})
      trace_ << ',' << v->x << ',' << v->y << ',' << v->z;
    trace_ << '\n';
  }
}

void RunOutputs::flush() {
  timeseries_.flush();
  if (trace_.is_open()) trace_.flush();
  if (!timeseries_ || (trace_.is_open() && !trace_))
    throw RunError(dir_ + ": writing the CSV outputs failed (disk full?)");
}

void RunOutputs::write_summary(const nlohmann::json& summary) {
  write_file_atomically(dir_ + "/summary.json", summary.dump(2) + "\n");
}

}  // namespace chutewear
