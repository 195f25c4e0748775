// SPDX-License-Identifier: MIT
// FEM plate benchmarks and convergence study (docs/performance-fem.md, docs/validation-fem.md).
//   fem_bench timing NX NY NZ [cholmod|ldlt]   time assembly, factorisation and solves
//   fem_bench convergence                      alpha table against Kirchhoff (PHYSICS.md C7)
//   fem_bench ccx NX NY NZ FILE.inp            the same plate as a CalculiX deck (C3D20)
//   fem_bench case CASE.yaml OUT               the whole `chutewear fem` command, wall time
//   fem_bench span N [quarter] [NZ]            the 1000 x 400 mm plates of issue 20, N elements
//                                              across the 400 mm span (docs/validation-fem.md)
// The plate is 1.5 m x 1.0 m x 10 mm steel (E = 206 GPa, nu = 0.3) under 1 kPa on the top face.
#include "app/fem_command.hpp"
#include "fem/constraints.hpp"
#include "fem/loads.hpp"
#include "fem/plate_mesh.hpp"
#include "fem/recovery.hpp"
#include "fem/solver.hpp"
#include "fem/surface_loads.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

namespace fem = chutewear::fem;

namespace {

constexpr double kThickness = 0.01, kPressure = 1000.0;
const fem::ElasticMaterial kSteel{"steel", 206e9, 0.3};

fem::Mesh plate(double length, double width, int nx, int ny, int nz, fem::ElementType type) {
  fem::PlateSpec spec;
  spec.length = length;
  spec.width = width;
  spec.elements_x = nx;
  spec.elements_y = ny;
  spec.layers = {{kThickness, nz, 0}};
  spec.type = type;
  return fem::generate_plate_mesh(spec);
}

fem::Constraints supports(const fem::Mesh& mesh, bool clamped) {
  fem::Constraints bc;
  for (const char* side : {"x_min", "x_max", "y_min", "y_max"})
    bc.fix(mesh.node_sets.at(clamped ? std::string(side) : std::string(side) + ".mid"));
  return bc;
}

Eigen::VectorXd pressure_load(const fem::Mesh& mesh) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(mesh.nodes.size()));
  fem::add_pressure(mesh, mesh.face_sets.at("top"), kPressure, f);
  return f;
}

double peak_rss_mib() {
  rusage r{};
  getrusage(RUSAGE_SELF, &r);
  return static_cast<double>(r.ru_maxrss) / 1024.0;
}

int timing(int nx, int ny, int nz, fem::SolverKind kind) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const fem::Mesh mesh = plate(1.5, 1.0, nx, ny, nz, fem::ElementType::Hex20);
  const fem::Constraints bc = supports(mesh, true);
  const double mesh_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const std::vector<fem::ElasticMaterial> materials = {kSteel};
  fem::StaticSolver solver(mesh, materials, bc, kind);
  const Eigen::VectorXd f = pressure_load(mesh);
  const Eigen::VectorXd u = solver.solve(f);
  const double first = solver.last_solve_seconds();
  // Re-solve with a new load (the coupling loop's case): best of five.
  double resolve = 1e9;
  for (int i = 0; i < 5; ++i) {
    const Eigen::VectorXd again = solver.solve(f * (1.0 + 0.1 * i));
    resolve = std::min(resolve, solver.last_solve_seconds());
  }
  const auto t1 = Clock::now();
  const fem::NodalFields fields = fem::recover_fields(mesh, materials, u);
  const double recovery_s = std::chrono::duration<double>(Clock::now() - t1).count();
  const auto& r = solver.report();
  std::printf(
      "elements %d x %d x %d hex20 | nodes %zu | dofs %d (free %d) | nnz(K) %lld | nnz(L) %lld\n"
      "mesh %.3f s | assembly %.3f s | factorisation %.3f s | first solve %.4f s | re-solve "
      "%.4f s | recovery %.3f s | factor memory %.1f MiB | peak RSS %.1f MiB | solver %s | w_max "
      "%.6e m\n",
      nx, ny, nz, mesh.nodes.size(), r.dofs, r.free_dofs, r.stiffness_nonzeros, r.factor_nonzeros,
      mesh_s, r.assembly_seconds, r.factorisation_seconds, first, resolve, recovery_s,
      static_cast<double>(r.factor_bytes) / (1 << 20), peak_rss_mib(),
      std::string(fem::solver_name(kind)).c_str(), -u.reshaped(3, u.size() / 3).row(2).minCoeff());
  return 0;
}

double alpha(double a, double b, bool clamped, int per_metre, int nz, fem::ElementType type) {
  const fem::Mesh mesh = plate(b, a, static_cast<int>(std::lround(b * per_metre)),
                               static_cast<int>(std::lround(a * per_metre)), nz, type);
  const std::vector<fem::ElasticMaterial> materials = {kSteel};
  fem::StaticSolver solver(mesh, materials, supports(mesh, clamped));
  const Eigen::VectorXd u = solver.solve(pressure_load(mesh));
  const double w =
      -u(3 * fem::nearest_node(mesh, Eigen::Vector3d(b / 2, a / 2, kThickness / 2)) + 2);
  const double d = kSteel.youngs_modulus * std::pow(kThickness, 3) / (12 * (1 - 0.09));
  return w * d / (kPressure * std::pow(a, 4));
}

int convergence() {
  struct Row {
    double b;
    bool clamped;
    double ref;
  };
  const Row rows[] = {
      {1.5, false, 0.007724}, {1.0, false, 0.004062}, {1.5, true, 0.00220}, {1.0, true, 0.001265}};
  std::printf(
      "| element | in-plane size | through thickness | b/a | support | alpha FEM | alpha ref | "
      "error |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const Row& row : rows)
    for (auto [type, per_metre, nz] :
         {std::tuple{fem::ElementType::Hex20, 5, 2}, std::tuple{fem::ElementType::Hex20, 10, 1},
          std::tuple{fem::ElementType::Hex20, 10, 2}, std::tuple{fem::ElementType::Hex20, 20, 1},
          std::tuple{fem::ElementType::Hex20, 20, 2}, std::tuple{fem::ElementType::Hex20, 40, 2},
          std::tuple{fem::ElementType::Hex8, 20, 2}, std::tuple{fem::ElementType::Hex8, 40, 4}}) {
      const double al = alpha(1.0, row.b, row.clamped, per_metre, nz, type);
      std::printf("| %s | %.0f mm | %d | %.1f | %s | %.6f | %.6f | %+.2f %% |\n",
                  std::string(fem::element_name(type)).c_str(), 1000.0 / per_metre, nz, row.b,
                  row.clamped ? "clamped" : "simply supported", al, row.ref,
                  100 * (al / row.ref - 1));
      std::fflush(stdout);
    }
  return 0;
}

// CalculiX deck of the clamped plate. C3D20 node order is Abaqus's, which is VTK's; face 2 of
// C3D20 is the top face (nodes 5-8).
int write_ccx(int nx, int ny, int nz, const std::string& path) {
  const fem::Mesh mesh = plate(1.5, 1.0, nx, ny, nz, fem::ElementType::Hex20);
  std::ofstream out(path);
  out.precision(17);
  out << "*HEADING\nchutewear plate benchmark\n*NODE, NSET=NALL\n";
  for (size_t n = 0; n < mesh.nodes.size(); ++n)
    out << n + 1 << ", " << mesh.nodes[n].x() << ", " << mesh.nodes[n].y() << ", "
        << mesh.nodes[n].z() << "\n";
  out << "*ELEMENT, TYPE=C3D20, ELSET=EALL\n";
  for (int e = 0; e < mesh.element_count(); ++e) {
    const auto ids = mesh.element(e);
    out << e + 1;
    for (size_t a = 0; a < ids.size(); ++a) out << (a == 15 ? ",\n" : ", ") << ids[a] + 1;
    out << "\n";
  }
  out << "*NSET, NSET=FIXED\n";
  const fem::Constraints bc = supports(mesh, true);
  int count = 0;
  for (const auto& [dof, value] : bc.values())
    if (dof % 3 == 0) out << dof / 3 + 1 << (++count % 10 == 0 ? ",\n" : ", ");
  out << "\n*BOUNDARY\nFIXED, 1, 3\n*MATERIAL, NAME=STEEL\n*ELASTIC\n206e9, 0.3\n"
      << "*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL\n*STEP\n*STATIC\n*DLOAD\n";
  for (const fem::FaceRef& f : mesh.face_sets.at("top"))
    out << f.element + 1 << ", P2, " << kPressure << "\n";
  out << "*NODE FILE\nU\n*EL FILE\nS\n*END STEP\n";
  return 0;
}

// Issue 20's plates: 1000 x 400 x 10 mm steel, N hex20 elements across the 400 mm span (square
// elements), NZ through the thickness. "uniform": four edges clamped, 1 kPa on the top face.
// "patch": the long edges (y = 0, y = 0.4) clamped, the short ends free, 1 kN spread uniformly
// over a central 100 x 100 mm patch. A quarter model (x <= 0.5, y <= 0.2, symmetry planes
// u_x = 0 at x = 0.5 and u_y = 0 at y = 0.2) gives the fine references. Prints the centre
// deflection of the mid-plane and the centre stresses sigma_xx, sigma_yy at the bottom face.
int span(int n, bool quarter, int nz) {
  const double length = 1.0, width = 0.4;
  const double lx = quarter ? length / 2 : length, ly = quarter ? width / 2 : width;
  const int ny = quarter ? n / 2 : n, nx = static_cast<int>(std::lround(ny * lx / ly));
  const fem::Mesh mesh = plate(lx, ly, nx, ny, nz, fem::ElementType::Hex20);
  const std::vector<fem::ElasticMaterial> materials = {kSteel};
  for (bool patch : {false, true}) {
    fem::Constraints bc;
    bc.fix(mesh.node_sets.at("y_min"));
    if (!quarter) bc.fix(mesh.node_sets.at("y_max"));
    if (!patch) {
      bc.fix(mesh.node_sets.at("x_min"));
      if (!quarter) bc.fix(mesh.node_sets.at("x_max"));
    }
    if (quarter) {
      bc.fix(mesh.node_sets.at("x_max"), {true, false, false});
      bc.fix(mesh.node_sets.at("y_max"), {false, true, false});
    }
    const auto t0 = std::chrono::steady_clock::now();
    fem::StaticSolver solver(mesh, materials, bc);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(mesh.nodes.size()));
    if (patch) {
      // The patch [0.45, 0.55] x [0.15, 0.25] (its quarter in the quarter model) as two
      // triangles on the top face, 1 kN in all.
      const double x0 = 0.45, y0 = 0.15, x1 = quarter ? 0.5 : 0.55, y1 = quarter ? 0.2 : 0.25;
      const double total = quarter ? 250.0 : 1000.0;
      fem::SurfaceTriangleLoads loads;
      const Eigen::Vector3d a(x0, y0, kThickness), b(x1, y0, kThickness), c(x1, y1, kThickness),
          d(x0, y1, kThickness);
      loads.triangles = {{a, b, c}, {a, c, d}};
      loads.force = {Eigen::Vector3d(0, 0, -total / 2), Eigen::Vector3d(0, 0, -total / 2)};
      fem::add_triangle_loads(mesh, mesh.face_sets.at("top"), loads, f);
    } else {
      f = pressure_load(mesh);
    }
    const Eigen::VectorXd u = solver.solve(f);
    const fem::NodalFields fields = fem::recover_fields(mesh, materials, u);
    const double w = -u(3 * fem::nearest_node(mesh, Eigen::Vector3d(0.5, 0.2, kThickness / 2)) + 2);
    const fem::Voigt& s =
        fields.stress[static_cast<size_t>(fem::nearest_node(mesh, Eigen::Vector3d(0.5, 0.2, 0.0)))];
    std::printf(
        "%s %s N %d NZ %d | elements %d x %d | dofs %d | w %.7e m | sxx %.7e Pa | syy "
        "%.7e Pa | %.1f s\n",
        patch ? "patch  " : "uniform", quarter ? "quarter" : "full   ", n, nz, nx, ny,
        solver.report().dofs, w, s(0), s(1),
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  try {
    if (mode == "timing" && argc >= 5)
      return timing(std::stoi(argv[2]), std::stoi(argv[3]), std::stoi(argv[4]),
                    argc > 5 && std::string(argv[5]) == "ldlt" ? fem::SolverKind::Ldlt
                                                               : fem::SolverKind::Cholmod);
    if (mode == "convergence") return convergence();
    if (mode == "span" && argc >= 3)
      return span(std::stoi(argv[2]), argc > 3 && std::string(argv[3]) == "quarter",
                  argc > 4 ? std::stoi(argv[4]) : 2);
    if (mode == "case" && argc >= 4) {
      const auto t0 = std::chrono::steady_clock::now();
      const int rc = chutewear::app::run_fem_command(argv[2], argv[3], false);
      std::printf("total wall %.3f s | peak RSS %.1f MiB\n",
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                  peak_rss_mib());
      return rc;
    }
    if (mode == "ccx" && argc >= 6)
      return write_ccx(std::stoi(argv[2]), std::stoi(argv[3]), std::stoi(argv[4]), argv[5]);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "usage: fem_bench timing NX NY NZ [cholmod|ldlt] | convergence | ccx NX NY NZ FILE "
               "| case CASE OUT\n";
  return 2;
}
