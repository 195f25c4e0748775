// SPDX-License-Identifier: MIT
#include "fem/fem_run.hpp"

#include "core/error.hpp"
#include "fem/loads.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace chutewear::fem {
namespace {

namespace fs = std::filesystem;

void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw RunError("cannot write " + tmp.string());
    out << text;
    out.flush();
    if (!out) throw RunError("failed writing " + tmp.string());
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec)
    throw RunError("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
}

nlohmann::json vec(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

nlohmann::json extreme(const Extreme& e) {
  return {{"value", e.value}, {"node", e.node}, {"position", vec(e.position)}};
}

// Full symmetric 3x3 tensor from Voigt (xx, yy, zz, xy, yz, xz); shear_scale = 0.5 turns
// engineering shear strain into tensor components.
void write_tensor(std::ostringstream& out, const Voigt& v, double shear_scale) {
  const double xy = v(3) * shear_scale, yz = v(4) * shear_scale, xz = v(5) * shear_scale;
  out << v(0) << ' ' << xy << ' ' << xz << ' ' << xy << ' ' << v(1) << ' ' << yz << ' ' << xz << ' '
      << yz << ' ' << v(2) << '\n';
}

}  // namespace

FemResult solve_fem_case(const FemCase& c) {
  using Clock = std::chrono::steady_clock;
  FemResult r;
  StaticSolver solver(c.mesh, c.materials, c.constraints, c.solver);
  const Eigen::VectorXd u = solver.solve(c.load);
  r.solver = solver.report();
  r.solve_seconds = solver.last_solve_seconds();
  const auto t0 = Clock::now();
  r.fields = recover_fields(c.mesh, c.materials, u);
  r.extremes = find_extremes(c.mesh, r.fields);
  r.recovery_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  r.applied_force = total_force(c.load);
  // Reactions: K u - f at the prescribed DOFs (elsewhere it is round-off).
  const Eigen::VectorXd residual = solver.residual_forces(u, c.load);
  for (const auto& [dof, value] : c.constraints.values())
    r.reaction_force(dof % 3) += residual(dof);
  return r;
}

nlohmann::json fem_summary(const FemCase& c, const FemResult& r) {
  nlohmann::json mats = nlohmann::json::array();
  for (const ElasticMaterial& m : c.materials)
    mats.push_back({{"name", m.name},
                    {"youngs_modulus_Pa", m.youngs_modulus},
                    {"poisson_ratio", m.poisson_ratio}});
  const double scale = std::max(r.applied_force.norm(), 1e-300);
  return {{"case", c.name},
          {"source", c.source},
          {"mesh",
           {{"origin", c.mesh_origin},
            {"element", std::string(element_name(c.mesh.type))},
            {"nodes", c.mesh.nodes.size()},
            {"elements", c.mesh.element_count()},
            {"dofs", r.solver.dofs},
            {"free_dofs", r.solver.free_dofs}}},
          {"materials", mats},
          {"solver",
           {{"kind", std::string(solver_name(r.solver.kind))},
            {"stiffness_nonzeros", r.solver.stiffness_nonzeros},
            {"factor_nonzeros", r.solver.factor_nonzeros},
            {"factor_bytes", r.solver.factor_bytes},
            {"pivot_ratio", r.solver.pivot_ratio},
            {"assembly_s", r.solver.assembly_seconds},
            {"factorisation_s", r.solver.factorisation_seconds},
            {"solve_s", r.solve_seconds},
            {"recovery_s", r.recovery_seconds}}},
          {"equilibrium",
           {{"applied_force_N", vec(r.applied_force)},
            {"reaction_force_N", vec(r.reaction_force)},
            {"relative_error", (r.applied_force + r.reaction_force).norm() / scale}}},
          {"max",
           {{"displacement_m", extreme(r.extremes.displacement)},
            {"displacement_z_m", extreme(r.extremes.displacement_z)},
            {"von_mises_Pa", extreme(r.extremes.von_mises)}}},
          {"notes", c.notes},
          {"files", c.write_vtu ? nlohmann::json{"fem.vtu", "summary.json"}
                                : nlohmann::json{"summary.json"}}};
}

std::string fem_vtu(const Mesh& mesh, const NodalFields& fields) {
  std::ostringstream out;
  out.precision(17);
  const size_t nn = mesh.nodes.size();
  const int ne = mesh.element_count();
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n<UnstructuredGrid>\n"
      << "<Piece NumberOfPoints=\"" << nn << "\" NumberOfCells=\"" << ne << "\">\n";
  out << "<PointData Vectors=\"displacement\" Scalars=\"von_mises\" Tensors=\"stress\">\n";
  out << "<DataArray type=\"Float64\" Name=\"displacement\" NumberOfComponents=\"3\" "
         "format=\"ascii\">\n";
  for (const auto& d : fields.displacement) out << d.x() << ' ' << d.y() << ' ' << d.z() << '\n';
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"strain\" NumberOfComponents=\"9\" "
         "format=\"ascii\">\n";
  for (const auto& e : fields.strain) write_tensor(out, e, 0.5);
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"stress\" NumberOfComponents=\"9\" "
         "format=\"ascii\">\n";
  for (const auto& s : fields.stress) write_tensor(out, s, 1.0);
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"von_mises\" format=\"ascii\">\n";
  for (double v : fields.von_mises) out << v << '\n';
  out << "</DataArray>\n</PointData>\n<CellData Scalars=\"material\">\n"
      << "<DataArray type=\"Int32\" Name=\"material\" format=\"ascii\">\n";
  for (int e = 0; e < ne; ++e) out << mesh.material[e] << '\n';
  out << "</DataArray>\n</CellData>\n<Points>\n"
      << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : mesh.nodes) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  out << "</DataArray>\n</Points>\n<Cells>\n"
      << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (int e = 0; e < ne; ++e) {
    for (int id : mesh.element(e)) out << id << ' ';
    out << '\n';
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (int e = 1; e <= ne; ++e) out << static_cast<long long>(e) * mesh.nodes_per_element() << '\n';
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (int e = 0; e < ne; ++e) out << vtk_cell_type(mesh.type) << '\n';
  out << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return out.str();
}

void write_fem_outputs(const std::string& out_dir, const FemCase& c, const FemResult& r) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw RunError("cannot create output folder " + out_dir + ": " + ec.message());
  if (c.write_vtu) write_atomically(fs::path(out_dir) / "fem.vtu", fem_vtu(c.mesh, r.fields));
  write_atomically(fs::path(out_dir) / "summary.json", fem_summary(c, r).dump(2) + "\n");
}

}  // namespace chutewear::fem
