// SPDX-License-Identifier: MIT
#include "run/liner_life.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <sstream>
#include <utility>

#include "core/error.hpp"
#include "io/json_units.hpp"
#include "io/run_outputs.hpp"
#include "wear/worn_surface.hpp"

namespace chutewear {

namespace {

constexpr const char* kHeader =
    "epoch,step,time,acceleration,operating_hours,calendar_years,max_depth,max_vertex_depth,"
    "mean_depth,removed_volume,archard_volume,max_displacement,max_von_mises\n";

TriangleId tri(std::size_t t) {
  return TriangleId(static_cast<std::uint32_t>(t));
}

// Columns of kHeader the summary takes from the first and the last epoch's row.
constexpr std::size_t kDisplacementColumn = 11, kVonMisesColumn = 12;

// The first and the last data row of liner_life.csv as numbers (empty when it has none): the
// rows of a resumed run are the uninterrupted run's, so the summary reads them from the file.
std::pair<std::vector<double>, std::vector<double>> first_and_last_rows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // the header
  std::vector<double> first, last;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) row.push_back(std::stod(cell));
    if (first.empty()) first = row;
    last = std::move(row);
  }
  return {first, last};
}

}  // namespace

LinerLife::LinerLife(const Case& c, const std::string& out_dir, ChuteCoupling& coupling,
                     World& world, bool resume, bool writes)
    : settings_(*c.chute->wear_evolution),
      mesh_index_(c.chute->mesh_index),
      hours_per_year_(c.chute->duty.hours_per_year),
      out_dir_(out_dir),
      rest_(world.meshes[c.chute->mesh_index].mesh()),
      normal_(plate_normal(rest_)),
      coupling_(coupling),
      state_(coupling.liner_state()),
      pvd_(out_dir + "/liner.pvd", coupling.liner_state().frames),
      writes_(writes) {
  if (!resume) state_.depth.assign(rest_.num_triangles(), 0.0);
  if (writes_) {
    open_run_csv(csv_, out_dir + "/liner_life.csv", kHeader,
                 resume ? std::optional(coupling.state().interval_start_step) : std::nullopt);
  }
  if (resume && state_.epochs > 0) {
    const std::vector<double> d = vertex_wear_depths(rest_, state_.depth);
    wear_mesh(world, d);
    if (!state_.worn_through) coupling_.thin_liner(d);
  }
}

void LinerLife::wear_mesh(World& world, const std::vector<double>& vertex_depth) const {
  std::vector<Vec3> offsets(vertex_depth.size());
  for (std::size_t v = 0; v < offsets.size(); ++v) offsets[v] = -vertex_depth[v] * normal_;
  world.meshes[mesh_index_].set_wear(std::move(offsets));
}

bool LinerLife::after_interval(Solver& solver, World& world, Diagnostics& diag) {
  LinerLifeState& st = state_;
  const double time = solver.time(), half_step = 0.5 * solver.settings().dt;
  const std::vector<double>& volume = solver.mesh_fields(mesh_index_).wear_volume;
  if (!st.open) {
    if (time < settings_.start - half_step) return false;
    st.open = 1;
    st.epoch_start = time;
    st.volume_at_start = volume;
    if (writes_) write_frame(std::vector<double>(rest_.num_vertices(), 0.0));
    return false;
  }
  // The window in whole coupling intervals, the nearest number (at least one).
  const double interval = static_cast<double>(coupling_.interval_steps()) * solver.settings().dt;
  if (time < st.epoch_start + std::max(settings_.window, interval) - 0.5 * interval) return false;
  const double window = time - st.epoch_start;
  // This epoch's simulated depth per triangle and per vertex.
  std::vector<double> dh(st.depth.size());
  for (std::size_t t = 0; t < dh.size(); ++t)
    dh[t] = (volume[t] - st.volume_at_start[t]) / rest_.area(tri(t));
  const std::vector<double> dd = vertex_wear_depths(rest_, dh);
  const double max_dd = *std::max_element(dd.begin(), dd.end());
  const double max_dh = *std::max_element(dh.begin(), dh.end());
  if (st.epochs == 0) st.initial_rate = max_dh / window;
  double a = settings_.acceleration > 0.0 ? settings_.acceleration
                                          : std::numeric_limits<double>::infinity();
  if (max_dd > 0.0)
    a = std::min(a, settings_.max_step_over_radius * settings_.particle_radius / max_dd);
  // The factor that brings the first triangle exactly to the allowance.
  double through = std::numeric_limits<double>::infinity();
  std::size_t first = 0;
  for (std::size_t t = 0; t < dh.size(); ++t)
    if (dh[t] > 0.0 && (settings_.allowance - st.depth[t]) / dh[t] < through) {
      through = (settings_.allowance - st.depth[t]) / dh[t];
      first = t;
    }
  if (through <= a) {
    a = through;
    st.worn_through = 1;
  }
  if (!std::isfinite(a)) {
    diag.warn("liner life: no wear on the chute in epoch " + std::to_string(st.epochs + 1) +
              " (t = " + number_text(st.epoch_start) + " to " + number_text(time) +
              " s); it stands for its own length of operation");
    a = 1.0;
  }
  for (std::size_t t = 0; t < dh.size(); ++t) st.depth[t] += a * dh[t];
  if (st.worn_through) st.depth[first] = settings_.allowance;  // exactly, not to round-off
  st.operating += a * window;
  st.min_factor = st.epochs == 0 ? a : std::min(st.min_factor, a);
  st.max_factor = std::max(st.max_factor, a);
  ++st.epochs;
  st.deepest = static_cast<std::uint32_t>(std::max_element(st.depth.begin(), st.depth.end()) -
                                          st.depth.begin());

  const std::vector<double> d = vertex_wear_depths(rest_, st.depth);
  wear_mesh(world, d);
  solver.on_walls_deformed();
  if (!st.worn_through) coupling_.thin_liner(d);

  if (writes_) {
    const double hours = st.operating / 3600.0;
    std::ostringstream row;  // one write, flushed: a killed run leaves whole rows only
    row << std::setprecision(10) << st.epochs << ',' << solver.step_count() << ',' << time << ','
        << a << ',' << hours << ',' << hours / hours_per_year_ << ',' << st.depth[st.deepest] << ','
        << *std::max_element(d.begin(), d.end()) << ','
        << archard_volume(rest_, st.depth) / rest_.total_area() << ',' << removed_volume(rest_, d)
        << ',' << archard_volume(rest_, st.depth) << ',' << coupling_.last_displacement() << ','
        << coupling_.last_von_mises() << '\n';
    csv_ << row.str() << std::flush;
    write_frame(d);
  }
  st.epoch_start = time;
  st.volume_at_start = volume;
  return st.worn_through != 0;
}

void LinerLife::write_frame(const std::vector<double>& vertex_depth) {
  // The worn surface (rest vertices moved in by their depth) with the worn depth per triangle
  // and per vertex, as VTK XML PolyData (ASCII: a few hundred triangles).
  std::ostringstream x;
  x << std::setprecision(10);
  x << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
       "byte_order=\"LittleEndian\">\n<PolyData>\n<Piece NumberOfPoints=\""
    << rest_.num_vertices() << "\" NumberOfPolys=\"" << rest_.num_triangles() << "\">\n";
  x << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t v = 0; v < rest_.num_vertices(); ++v) {
    const Vec3 p = rest_.vertices()[v] - vertex_depth[v] * normal_;
    x << p.x << ' ' << p.y << ' ' << p.z << '\n';
  }
  x << "</DataArray></Points>\n<Polys><DataArray type=\"Int64\" Name=\"connectivity\" "
       "format=\"ascii\">\n";
  for (const Triangle& k : rest_.triangles()) x << k[0] << ' ' << k[1] << ' ' << k[2] << '\n';
  x << "</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t t = 1; t <= rest_.num_triangles(); ++t) x << 3 * t << '\n';
  x << "</DataArray></Polys>\n<CellData Scalars=\"worn_depth\"><DataArray type=\"Float64\" "
       "Name=\"worn_depth\" format=\"ascii\">\n";
  for (double h : state_.depth) x << h << '\n';
  x << "</DataArray></CellData>\n<PointData><DataArray type=\"Float64\" Name=\"vertex_depth\" "
       "format=\"ascii\">\n";
  for (double h : vertex_depth) x << h << '\n';
  x << "</DataArray></PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  char name[32];
  std::snprintf(name, sizeof name, "liner_%05zu.vtp", pvd_.frames().size());
  write_file_atomically(out_dir_ + "/" + name, x.str());
  // The .pvd's "time" is the operating time in hours, so ParaView steps through the life.
  pvd_.add(state_.operating / 3600.0, name);
  state_.frames = pvd_.frames();
}

nlohmann::json LinerLife::summary(const Case& c, Diagnostics& diag) const {
  const LinerLifeState& st = state_;
  const double hours = st.operating / 3600.0;
  const double naive = st.initial_rate > 0.0 ? settings_.allowance / st.initial_rate / 3600.0 : 0.0;
  const std::vector<double> d = vertex_wear_depths(rest_, st.depth);
  const auto c3 = rest_.corners(tri(st.deepest));
  const Vec3 where = (c3[0] + c3[1] + c3[2]) / 3.0;
  if (!st.worn_through) {
    std::ostringstream msg;
    msg << std::setprecision(3) << c.file << ": the liner did not wear through by end_time: "
        << "deepest point " << 1000.0 * st.depth[st.deepest] << " mm of the "
        << 1000.0 * settings_.allowance << " mm allowance after " << hours << " operating hours in "
        << st.epochs << " epochs; give a longer end_time or a larger max_step_over_radius";
    diag.warn(msg.str());
  }
  nlohmann::json j = {
      {"worn_through", st.worn_through != 0},
      {"allowance", with_unit(settings_.allowance, "m")},
      {"epochs", st.epochs},
      {"operating_hours", with_unit(hours, "h")},
      {"max_depth", with_unit(st.depth[st.deepest], "m")},
      {"max_vertex_depth", with_unit(*std::max_element(d.begin(), d.end()), "m")},
      {"deepest_point",
       {{"triangle", st.deepest}, {"position", {where.x, where.y, where.z}}, {"unit", "m"}}},
      {"acceleration", {{"min", st.min_factor}, {"max", st.max_factor}}},
      {"max_step", with_unit(settings_.max_step_over_radius * settings_.particle_radius, "m")},
      {"removed_volume", with_unit(removed_volume(rest_, d), "m^3")},
      {"archard_volume", with_unit(archard_volume(rest_, st.depth), "m^3")},
      {"initial_rate", with_unit(st.initial_rate * 1000.0 * 3600.0, "mm/h")},
      {"naive_life_hours", naive > 0.0 ? nlohmann::json(naive) : nlohmann::json(nullptr)},
      {"files", {"liner_life.csv", "liner.pvd"}}};
  j["life"] = st.worn_through ? nlohmann::json{{"hours", hours},
                                               {"years", hours / hours_per_year_},
                                               {"at_hours_per_year", hours_per_year_}}
                              : nlohmann::json(nullptr);
  if (st.worn_through && naive > 0.0) j["life_over_naive"] = hours / naive;
  // The plate over the life: the last coupling interval of the first and of the last epoch.
  const auto [first, last] = first_and_last_rows(out_dir_ + "/liner_life.csv");
  if (first.size() > kVonMisesColumn && last.size() > kVonMisesColumn) {
    j["max_displacement"] = {{"first_epoch", with_unit(first[kDisplacementColumn], "m")},
                             {"last_epoch", with_unit(last[kDisplacementColumn], "m")}};
    j["max_von_mises"] = {{"first_epoch", with_unit(first[kVonMisesColumn], "Pa")},
                          {"last_epoch", with_unit(last[kVonMisesColumn], "Pa")}};
  }
  return j;
}

}  // namespace chutewear
