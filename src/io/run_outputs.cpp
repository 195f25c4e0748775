// SPDX-License-Identifier: MIT
#include "io/run_outputs.hpp"

#include "io/json_units.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iomanip>

#include "core/error.hpp"
#include "dem/rigid_body.hpp"
#include "geometry/stl.hpp"
#include "wear/field_table.hpp"

namespace chutewear {

StateTotals compute_totals(const World& world) {
  const Particles& p = world.particles;
  StateTotals t;
  for (std::size_t i = 0; i < p.size(); ++i) {
    t.max_speed = std::max(t.max_speed, norm(p.v[i]));
    if (p.body[i] != kFreeBody) continue;  // counted with its clump below
    t.kinetic_translational += 0.5 * p.mass[i] * norm2(p.v[i]);
    t.kinetic_rotational += 0.5 / p.inv_inertia[i] * norm2(p.omega[i]);
    t.potential -= p.mass[i] * dot(world.gravity, p.x[i]);
    t.mass += p.mass[i];
  }
  const Bodies& b = world.bodies;
  for (std::size_t k = 0; k < b.size(); ++k) {
    t.kinetic_translational += 0.5 * b.mass[k] * norm2(b.v[k]);
    t.kinetic_rotational +=
        rotational_kinetic_energy(b.q[k], b.angular_momentum[k], b.inv_inertia[k]);
    t.potential -= b.mass[k] * dot(world.gravity, b.x[k]);
    t.mass += b.mass[k];
  }
  return t;
}

namespace {

const char* kTimeseriesHeader =
    "time,step,particles,kinetic_energy_translational,kinetic_energy_rotational,"
    "potential_energy,contacts_particle_particle,contacts_particle_wall,max_speed,"
    "neighbor_rebuilds,contacts_particle_mesh,fed_mass,removed_mass,mass";
// The field table's columns of a mesh with these wear models (wear/field_table.hpp).
std::vector<const MeshColumn*> columns_of(const WearKinds& kinds, bool timeseries) {
  std::vector<const MeshColumn*> out;
  for (const MeshColumn& c : mesh_columns())
    if ((timeseries ? c.timeseries : c.summary) &&
        is_present(triangle_array(c.array).presence, kinds))
      out.push_back(&c);
  return out;
}

// The file of another series (mesh_NAME, bodies) written with a particle frame: the same
// number, another prefix ("particles_00012.vtp" → "bodies_00012.vtp").
std::string series_file(const std::string& prefix, const std::string& particle_file) {
  return prefix + particle_file.substr(std::string("particles").size());
}
const char* kTraceHeader = "time,step,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz\n";

// Keeps the header and the rows of a CSV file whose second column (the step) is at most
// `last_step`. Throws InputError when the file is missing.
void truncate_csv_after(const std::string& path, std::uint64_t last_step) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": missing; cannot resume this run");
  std::string header, line, kept;
  std::getline(in, header);
  kept = header + "\n";
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    if (comma == std::string::npos) break;  // a torn last line
    const std::uint64_t step = std::strtoull(line.c_str() + comma + 1, nullptr, 10);
    if (step > last_step) break;
    kept += line + "\n";
  }
  in.close();
  write_file_atomically(path, kept);
}

}  // namespace

void open_run_csv(std::ofstream& file, const std::string& path, const std::string& header,
                  std::optional<std::uint64_t> resume_after) {
  if (resume_after) {
    truncate_csv_after(path, *resume_after);
    file.open(path, std::ios::app);
  } else {
    file.open(path, std::ios::trunc);
    file << header;
  }
  if (!file) throw RunError(path + ": cannot open for writing");
  file.flush();
}

std::string checkpoint_path(const std::string& dir) {
  return dir + "/checkpoint.bin";
}

std::string manifest_path(const std::string& dir) {
  return dir + "/checkpoint_mpi.bin";
}

std::string rank_checkpoint_path(const std::string& dir, std::uint64_t sequence, int rank) {
  return dir + "/checkpoint_mpi." + std::to_string(sequence % 2) + "." + std::to_string(rank) +
         ".bin";
}

std::string RunOutputs::timeseries_header() const {
  std::string header = kTimeseriesHeader;
  for (std::size_t m = 0; m < case_.world.meshes.size(); ++m) {
    const std::string prefix = "," + case_.world.meshes[m].name() + ".";
    for (const MeshColumn* col : columns_of(case_.world.wear.kinds(m), true)) {
      if (triangle_array(col->array).type == TriangleArray::Type::vector3)
        for (const char* axis : {"_x", "_y", "_z"}) header.append(prefix).append(col->name) += axis;
      else
        header.append(prefix).append(col->name);
    }
  }
  return header + '\n';
}

RunOutputs::RunOutputs(const std::string& dir, const Case& c)
    : dir_(dir), case_(c), pvd_(dir + "/particles.pvd") {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RunError(dir + ": cannot create the output folder: " + ec.message());
  // A stale checkpoint must not be resumed: the serial one, a decomposed run's set.
  std::filesystem::remove(checkpoint_path(dir), ec);
  std::filesystem::remove(manifest_path(dir), ec);
  std::vector<std::filesystem::path> rank_files;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
    if (entry.path().filename().string().starts_with("checkpoint_mpi."))
      rank_files.push_back(entry.path());
  for (const auto& path : rank_files) std::filesystem::remove(path, ec);
  if (!c.expanded.empty()) write_file_atomically(dir + "/case_expanded.yaml", c.expanded);
  for (const MeshWall& m : c.world.meshes) {
    mesh_pvd_.emplace_back(dir + "/mesh_" + m.name() + ".pvd");
    write_stl(dir + "/mesh_" + m.name() + ".stl", m.mesh());
  }
  if (!c.world.clump_templates.empty()) {
    bodies_pvd_.emplace(dir + "/bodies.pvd");
    write_file_atomically(dir + "/clumps.json", clump_templates_json(c.world).dump(2) + "\n");
  }
  open_run_csv(timeseries_, dir + "/timeseries.csv", timeseries_header(), std::nullopt);
  timeseries_ << std::setprecision(10);
  trace_ = !c.outputs.trace_ids.empty();
  if (trace_) {
    open_run_csv(trace_file_, dir + "/trace.csv", kTraceHeader, std::nullopt);
    trace_file_ << std::setprecision(12);
  }
}

RunOutputs::RunOutputs(const std::string& dir, const Case& c, const Checkpoint& resume)
    : dir_(dir),
      case_(c),
      pvd_(dir + "/particles.pvd", resume.pvd_frames),
      frame_(resume.pvd_frames.size()) {
  for (const MeshWall& m : c.world.meshes) {
    PvdSeries::Frames frames;
    for (const auto& [t, f] : resume.pvd_frames)
      frames.emplace_back(t, series_file("mesh_" + m.name(), f));
    mesh_pvd_.emplace_back(dir + "/mesh_" + m.name() + ".pvd", std::move(frames));
  }
  if (!c.world.clump_templates.empty()) {
    PvdSeries::Frames frames;
    for (const auto& [t, f] : resume.pvd_frames) frames.emplace_back(t, series_file("bodies", f));
    bodies_pvd_.emplace(dir + "/bodies.pvd", std::move(frames));
  }
  open_run_csv(timeseries_, dir + "/timeseries.csv", timeseries_header(), resume.solver.steps);
  timeseries_ << std::setprecision(10);
  trace_ = !c.outputs.trace_ids.empty();
  if (trace_) {
    open_run_csv(trace_file_, dir + "/trace.csv", kTraceHeader, resume.solver.steps);
    trace_file_ << std::setprecision(12);
  }
}

void RunOutputs::write_checkpoint(const Solver& solver, const World& world,
                                  const SourcesState& sources, std::uint64_t frames_written,
                                  std::uint64_t rows_written, const CouplingState& coupling) {
  chutewear::write_checkpoint(
      checkpoint_path(dir_),
      CheckpointView{case_.fingerprint, solver.settings().dt, world.particles, world.bodies,
                     solver.state(), solver.neighbor_positions(), sources, frames_written,
                     rows_written, pvd_.frames(), coupling});
  drop_manifest();
}

Checkpoint RunOutputs::snapshot(const Solver& solver, const World& world,
                                const SourcesState& sources, std::uint64_t frames_written,
                                std::uint64_t rows_written, const CouplingState& coupling) const {
  return Checkpoint{case_.fingerprint, solver.settings().dt,
                    world.particles,   world.bodies,
                    solver.state(),    solver.neighbor_positions(),
                    sources,           frames_written,
                    rows_written,      pvd_.frames(),
                    coupling};
}

void RunOutputs::write_checkpoint(const Checkpoint& snapshot) {
  chutewear::write_checkpoint(checkpoint_path(dir_), snapshot);
  drop_manifest();
}

void RunOutputs::drop_manifest() {
  std::error_code ec;
  std::filesystem::remove(manifest_path(dir_), ec);
}

void RunOutputs::write_frame(const Solver& solver, const World& world) {
  if (!case_.outputs.write_vtk) return;
  char name[64];
  std::snprintf(name, sizeof name, "particles_%05zu.vtp", frame_++);
  write_particles_vtp(dir_ + "/" + name, world.particles, world.bodies);
  if (bodies_pvd_) {
    const std::string file = series_file("bodies", name);
    write_bodies_vtp(dir_ + "/" + file, world.bodies);
    bodies_pvd_->add(solver.time(), file);
  }
  for (std::size_t m = 0; m < world.meshes.size(); ++m) {
    const MeshWall& wall = world.meshes[m];
    const std::string file = series_file("mesh_" + wall.name(), name);
    write_mesh_vtp(dir_ + "/" + file, wall, wall.pose(solver.time()), solver.mesh_fields(m),
                   world.wear.kinds(m));
    mesh_pvd_[m].add(solver.time(), file);
  }
  pvd_.add(solver.time(), name);
}

void RunOutputs::write_timeseries_row(const Solver& solver, const World& world,
                                      const SourcesState& sources) {
  const StateTotals t = compute_totals(world);
  const ContactCounts& cc = solver.contact_counts();
  // The row goes out in one write, flushed: a killed run leaves whole rows only.
  std::ostringstream row;
  row << std::setprecision(10);
  row << solver.time() << ',' << solver.step_count() << ',' << world.particles.size() << ','
      << t.kinetic_translational << ',' << t.kinetic_rotational << ',' << t.potential << ','
      << cc.particle_particle << ',' << cc.particle_wall << ',' << t.max_speed << ','
      << solver.neighbor_rebuilds() << ',' << cc.particle_mesh << ',' << sources.fed_mass << ','
      << sources.removed_mass << ',' << t.mass;
  for (std::size_t m = 0; m < world.meshes.size(); ++m) {
    const MeshWall& wall = world.meshes[m];
    for (const MeshColumn* col : columns_of(world.wear.kinds(m), true)) {
      const ColumnValue v = reduce(*col, solver.mesh_fields(m), wall.mesh());
      if (v.type == TriangleArray::Type::vector3) {
        const Vec3 w = wall.pose(solver.time()).direction_to_world(v.vector);
        row << ',' << w.x << ',' << w.y << ',' << w.z;
      } else if (v.type == TriangleArray::Type::int64) {
        row << ',' << v.count;
      } else {
        row << ',' << v.scalar;
      }
    }
  }
  row << '\n';
  timeseries_ << row.str() << std::flush;
  if (!timeseries_) throw RunError(dir_ + "/timeseries.csv: write failed (disk full?)");
}

void RunOutputs::write_trace(const Solver& solver, const World& world) {
  if (!trace_) return;
  // The spheres are stored in a spatial order (spatial_order.hpp): one pass finds the traced
  // ones, written in the order the case lists them; one that has left the domain is skipped.
  const Particles& p = world.particles;
  const std::vector<ParticleId>& traced = case_.outputs.trace_ids;
  std::vector<std::size_t> at(traced.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t k = 0; k < traced.size(); ++k)
      if (traced[k] == p.id[i]) at[k] = i;
  for (const std::size_t i : at) {
    if (i == p.size()) continue;
    trace_file_ << solver.time() << ',' << solver.step_count() << ',' << value(p.id[i]);
    for (const Vec3* v : {&p.x[i], &p.v[i], &p.omega[i], &p.force[i], &p.torque[i]})
      trace_file_ << ',' << v->x << ',' << v->y << ',' << v->z;
    trace_file_ << '\n';
  }
}

void RunOutputs::flush() {
  timeseries_.flush();
  if (trace_file_.is_open()) trace_file_.flush();
  if (!timeseries_ || (trace_file_.is_open() && !trace_file_))
    throw RunError(dir_ + ": writing the CSV outputs failed (disk full?)");
}

nlohmann::json clump_templates_json(const World& world) {
  using nlohmann::json;
  json out = json::array();
  for (const ClumpTemplate& t : world.clump_templates) {
    json spheres = json::array();
    for (const SubSphere& s : t.spheres)
      spheres.push_back({s.centre.x, s.centre.y, s.centre.z, s.radius});
    const Quaternion& q = t.principal_to_input;
    out.push_back({{"name", t.name},
                   {"spheres_principal_frame_m", spheres},
                   {"volume_m3", t.volume},
                   {"principal_moments_per_density_m5",
                    {t.principal_moments.x, t.principal_moments.y, t.principal_moments.z}},
                   {"centre_of_mass_input_frame_m",
                    {t.centre_of_mass_input.x, t.centre_of_mass_input.y, t.centre_of_mass_input.z}},
                   {"principal_to_input_quaternion_wxyz", {q.w, q.x, q.y, q.z}},
                   {"equivalent_diameter_m", t.equivalent_diameter},
                   {"bounding_radius_m", t.bounding_radius},
                   {"exact", t.exact}});
  }
  return out;
}

nlohmann::json mesh_summary(const Solver& solver, const World& world) {
  using nlohmann::json;
  json out = json::array();
  for (std::size_t m = 0; m < world.meshes.size(); ++m) {
    const MeshWall& wall = world.meshes[m];
    const TriangleFields& f = solver.mesh_fields(m);
    const Vec3 force =
        wall.pose(solver.time()).direction_to_world(totals(f, wall.mesh()).mean_force);
    json entry = {{"name", wall.name()},
                  {"triangles", wall.mesh().num_triangles()},
                  {"area", with_unit(wall.mesh().total_area(), "m^2")},
                  {"mean_force", {{"value", {force.x, force.y, force.z}}, {"unit", "N"}}},
                  {"averaged_over", with_unit(f.elapsed, "s")}};
    for (const MeshColumn* col : columns_of(world.wear.kinds(m), false)) {
      const ColumnValue v = reduce(*col, f, wall.mesh());
      const std::string unit(triangle_array(col->array).unit);
      entry[std::string(col->name)] =
          v.type == TriangleArray::Type::int64 ? json(v.count) : with_unit(v.scalar, unit.c_str());
    }
    out.push_back(entry);
  }
  return out;
}

void RunOutputs::write_summary(const nlohmann::json& summary) {
  write_file_atomically(dir_ + "/summary.json", summary.dump(2) + "\n");
}

}  // namespace chutewear
