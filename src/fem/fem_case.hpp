// SPDX-License-Identifier: MIT
// The standalone FEM load case (docs/fem.md): read from YAML, validated, resolved to a model.
#pragma once

#include "fem/constraints.hpp"
#include "fem/material.hpp"
#include "fem/mesh.hpp"
#include "fem/solver.hpp"
#include "fem/surface_loads.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace chutewear::fem {

/// A fully resolved FEM case: mesh, materials, supports and the assembled load vector.
struct FemCase {
  std::string source;                       ///< the case file path
  std::string name;                         ///< case name (summary and output titles)
  Mesh mesh;                                ///< generated or imported mesh
  std::string mesh_origin;                  ///< "plate generator" or the .msh path
  std::vector<ElasticMaterial> materials;   ///< indexed by Mesh::material
  Constraints constraints;                  ///< supports
  Eigen::VectorXd load;                     ///< nodal forces, N (size 3 n)
  SolverKind solver = SolverKind::Cholmod;  ///< direct solver
  bool write_vtu = true;                    ///< write fem.vtu next to summary.json
  std::vector<std::string> notes;           ///< how loads and supports were resolved
  std::vector<std::string> warnings;        ///< e.g. a mesh coarser than the default one
};

/// Reads and validates a case file and builds its model. Every problem (unknown key, wrong type,
/// missing key, value out of range, unknown set or material name, unreadable mesh or load file)
/// throws chutewear::InputError as "FILE:LINE: KEY.PATH: what is wrong, got VALUE".
FemCase read_fem_case(const std::string& path);

/// Reads triangle forces from CSV text: one triangle per line,
/// "x1,y1,z1,x2,y2,z2,x3,y3,z3,fx,fy,fz" (m, N); blank lines and lines starting with '#' are
/// skipped. Throws chutewear::InputError naming `source` and the line.
SurfaceTriangleLoads read_triangle_loads_csv(const std::string& text, const std::string& source);

}  // namespace chutewear::fem
