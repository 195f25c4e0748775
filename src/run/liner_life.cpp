// SPDX-License-Identifier: MIT
#include "run/liner_life.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "io/json_units.hpp"
#include "wear/worn_surface.hpp"

namespace chutewear {

namespace {

constexpr const char* kHeader =
    "epoch,time,acceleration,operating_hours,calendar_years,max_depth,max_vertex_depth,"
    "mean_depth,removed_volume,archard_volume,max_displacement,max_von_mises\n";

TriangleId tri(std::size_t t) {
  return TriangleId(static_cast<std::uint32_t>(t));
}

}  // namespace

LinerLife::LinerLife(const Case& c, const std::string& out_dir)
    : settings_(*c.chute->wear_evolution),
      mesh_index_(c.chute->mesh_index),
      hours_per_year_(c.chute->duty.hours_per_year),
      out_dir_(out_dir),
      rest_(c.world.meshes[c.chute->mesh_index].mesh()),
      normal_(plate_normal(rest_)),
      depth_(rest_.num_triangles(), 0.0),
      pvd_(out_dir + "/liner.pvd") {
  const std::string path = out_dir + "/liner_life.csv";
  csv_.open(path, std::ios::trunc);
  if (!csv_) throw RunError(path + ": cannot open for writing");
  csv_ << kHeader << std::flush;
}

bool LinerLife::after_interval(Solver& solver, World& world, ChuteCoupling& coupling,
                               Diagnostics& diag) {
  const double time = solver.time(), half_step = 0.5 * solver.settings().dt;
  const std::vector<double>& volume = solver.mesh_fields(mesh_index_).wear_volume;
  if (!open_) {
    if (time < settings_.start - half_step) return false;
    open_ = true;
    epoch_start_ = time;
    volume_at_start_ = volume;
    write_frame(std::vector<double>(rest_.num_vertices(), 0.0));
    return false;
  }
  if (time < epoch_start_ + settings_.window - half_step) return false;
  const double window = time - epoch_start_;
  // This epoch's simulated depth per triangle and per vertex.
  std::vector<double> dh(depth_.size());
  for (std::size_t t = 0; t < dh.size(); ++t)
    dh[t] = (volume[t] - volume_at_start_[t]) / rest_.area(tri(t));
  const std::vector<double> dd = vertex_wear_depths(rest_, dh);
  const double max_dd = *std::max_element(dd.begin(), dd.end());
  const double max_dh = *std::max_element(dh.begin(), dh.end());
  if (epochs_ == 0) initial_rate_ = max_dh / window;
  double a = settings_.acceleration > 0.0 ? settings_.acceleration
                                          : std::numeric_limits<double>::infinity();
  if (max_dd > 0.0)
    a = std::min(a, settings_.max_step_over_radius * settings_.particle_radius / max_dd);
  // The factor that brings the first triangle exactly to the allowance.
  double through = std::numeric_limits<double>::infinity();
  std::size_t first = 0;
  for (std::size_t t = 0; t < dh.size(); ++t)
    if (dh[t] > 0.0 && (settings_.allowance - depth_[t]) / dh[t] < through) {
      through = (settings_.allowance - depth_[t]) / dh[t];
      first = t;
    }
  if (through <= a) {
    a = through;
    worn_through_ = true;
  }
  if (!std::isfinite(a)) {
    diag.warn("liner life: no wear on the chute in epoch " + std::to_string(epochs_ + 1) +
              " (t = " + number_text(epoch_start_) + " to " + number_text(time) +
              " s); it stands for its own length of operation");
    a = 1.0;
  }
  for (std::size_t t = 0; t < dh.size(); ++t) depth_[t] += a * dh[t];
  if (worn_through_) depth_[first] = settings_.allowance;  // exactly, not to round-off
  operating_ += a * window;
  min_factor_ = epochs_ == 0 ? a : std::min(min_factor_, a);
  max_factor_ = std::max(max_factor_, a);
  ++epochs_;
  deepest_ =
      static_cast<std::uint32_t>(std::max_element(depth_.begin(), depth_.end()) - depth_.begin());

  const std::vector<double> d = vertex_wear_depths(rest_, depth_);
  std::vector<Vec3> offsets(d.size());
  for (std::size_t v = 0; v < d.size(); ++v) offsets[v] = -d[v] * normal_;
  world.meshes[mesh_index_].set_wear(std::move(offsets));
  solver.on_walls_deformed();
  if (!worn_through_) coupling.thin_liner(d);

  const double hours = operating_ / 3600.0;
  std::ostringstream row;  // one write, flushed: a killed run leaves whole rows only
  row << std::setprecision(10) << epochs_ << ',' << time << ',' << a << ',' << hours << ','
      << hours / hours_per_year_ << ',' << depth_[deepest_] << ','
      << *std::max_element(d.begin(), d.end()) << ','
      << archard_volume(rest_, depth_) / rest_.total_area() << ',' << removed_volume(rest_, d)
      << ',' << archard_volume(rest_, depth_) << ',' << coupling.last_displacement() << ','
      << coupling.last_von_mises() << '\n';
  csv_ << row.str() << std::flush;
  write_frame(d);
  epoch_start_ = time;
  volume_at_start_ = volume;
  return worn_through_;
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
  for (double h : depth_) x << h << '\n';
  x << "</DataArray></CellData>\n<PointData><DataArray type=\"Float64\" Name=\"vertex_depth\" "
       "format=\"ascii\">\n";
  for (double h : vertex_depth) x << h << '\n';
  x << "</DataArray></PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  char name[32];
  std::snprintf(name, sizeof name, "liner_%05zu.vtp", pvd_.frames().size());
  write_file_atomically(out_dir_ + "/" + name, x.str());
  // The .pvd's "time" is the operating time in hours, so ParaView steps through the life.
  pvd_.add(operating_ / 3600.0, name);
}

nlohmann::json LinerLife::summary(const Case& c, Diagnostics& diag) const {
  const double hours = operating_ / 3600.0;
  const double naive = initial_rate_ > 0.0 ? settings_.allowance / initial_rate_ / 3600.0 : 0.0;
  const std::vector<double> d = vertex_wear_depths(rest_, depth_);
  const auto c3 = rest_.corners(tri(deepest_));
  const Vec3 where = (c3[0] + c3[1] + c3[2]) / 3.0;
  if (!worn_through_) {
    std::ostringstream msg;
    msg << std::setprecision(3) << c.file << ": the liner did not wear through by end_time: "
        << "deepest point " << 1000.0 * depth_[deepest_] << " mm of the "
        << 1000.0 * settings_.allowance << " mm allowance after " << hours << " operating hours in "
        << epochs_ << " epochs; give a longer end_time or a larger max_step_over_radius";
    diag.warn(msg.str());
  }
  nlohmann::json j = {
      {"worn_through", worn_through_},
      {"allowance", with_unit(settings_.allowance, "m")},
      {"epochs", epochs_},
      {"operating_hours", with_unit(hours, "h")},
      {"max_depth", with_unit(depth_[deepest_], "m")},
      {"max_vertex_depth", with_unit(*std::max_element(d.begin(), d.end()), "m")},
      {"deepest_point",
       {{"triangle", deepest_}, {"position", {where.x, where.y, where.z}}, {"unit", "m"}}},
      {"acceleration", {{"min", min_factor_}, {"max", max_factor_}}},
      {"max_step", with_unit(settings_.max_step_over_radius * settings_.particle_radius, "m")},
      {"removed_volume", with_unit(removed_volume(rest_, d), "m^3")},
      {"archard_volume", with_unit(archard_volume(rest_, depth_), "m^3")},
      {"initial_rate", with_unit(initial_rate_ * 1000.0 * 3600.0, "mm/h")},
      {"naive_life_hours", naive > 0.0 ? nlohmann::json(naive) : nlohmann::json(nullptr)},
      {"files", {"liner_life.csv", "liner.pvd"}}};
  j["life"] = worn_through_ ? nlohmann::json{{"hours", hours},
                                             {"years", hours / hours_per_year_},
                                             {"at_hours_per_year", hours_per_year_}}
                            : nlohmann::json(nullptr);
  if (worn_through_ && naive > 0.0) j["life_over_naive"] = hours / naive;
  return j;
}

}  // namespace chutewear
