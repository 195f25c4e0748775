// SPDX-License-Identifier: MIT
// Gmsh MSH 4.1 import: node order, named sets, and an exact uniaxial-stress solve.
#include "core/error.hpp"
#include "fem/constraints.hpp"
#include "fem/gmsh_reader.hpp"
#include "fem/loads.hpp"
#include "fem/solver.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace chutewear::fem {
namespace {

const std::string kData = CHUTEWEAR_FEM_TEST_DATA;

// After reordering to VTK order every mid-edge node of these straight-edged meshes sits at the
// midpoint of the two corners its VTK position names: this pins the Gmsh-to-VTK permutation.
void expect_vtk_mid_nodes(const Mesh& mesh) {
  const auto natural = node_natural_coordinates(mesh.type);
  const int corners = mesh.type == ElementType::Hex20 ? 8 : 4;
  for (int e = 0; e < mesh.element_count(); ++e) {
    const auto ids = mesh.element(e);
    for (int m = corners; m < mesh.nodes_per_element(); ++m) {
      // The corners whose natural coordinates average to this node's.
      int found = 0;
      for (int a = 0; a < corners; ++a)
        for (int b = a + 1; b < corners; ++b)
          if (((natural[a] + natural[b]) / 2 - natural[m]).norm() < 1e-12) {
            EXPECT_LT((mesh.nodes[ids[m]] - (mesh.nodes[ids[a]] + mesh.nodes[ids[b]]) / 2).norm(),
                      1e-12)
                << "element " << e << " node " << m;
            ++found;
          }
      EXPECT_EQ(found, 1);
    }
  }
}

// Uniaxial stress along `axis`: the loaded face set carries tension s, the fixed face set is
// held along the axis only, and three nodes of it stop the rigid motions without restraining
// Poisson contraction. Linear displacement fields are exact in these elements.
void expect_uniaxial(const Mesh& mesh, const std::string& fixed, const std::string& loaded,
                     int axis, double length) {
  const ElasticMaterial steel;
  const std::vector<ElasticMaterial> materials = {steel};
  Constraints bc;
  std::array<bool, 3> along = {false, false, false};
  along[axis] = true;
  bc.fix(mesh.node_sets.at(fixed), along);
  const auto& face = mesh.node_sets.at(fixed);
  const int a = face.front();
  bc.fix({a});
  // A second node of the face on a different line stops the rotation about the axis.
  int b = face.back();
  for (int n : face)
    if ((mesh.nodes[n] - mesh.nodes[a]).norm() > (mesh.nodes[b] - mesh.nodes[a]).norm()) b = n;
  const Eigen::Vector3d d = mesh.nodes[b] - mesh.nodes[a];
  const int c =
      std::abs(d((axis + 1) % 3)) > std::abs(d((axis + 2) % 3)) ? (axis + 2) % 3 : (axis + 1) % 3;
  bc.prescribe(b, c, 0.0);
  StaticSolver solver(mesh, materials, bc);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(mesh.nodes.size()));
  const double s = 1e6;
  add_pressure(mesh, mesh.face_sets.at(loaded), -s, f);
  const Eigen::VectorXd u = solver.solve(f);
  const double expected = s * length / steel.youngs_modulus;
  for (int n : mesh.node_sets.at(loaded)) EXPECT_NEAR(u(3 * n + axis), expected, 1e-9 * expected);
}

TEST(Gmsh, ReadsTwentyNodeHexahedraWithNamedSets) {
  const Mesh mesh = read_gmsh_file(kData + "/bar_hex20.msh");
  EXPECT_EQ(mesh.type, ElementType::Hex20);
  EXPECT_EQ(mesh.element_count(), 2);
  EXPECT_EQ(mesh.nodes.size(), 32u);
  ASSERT_EQ(mesh.face_sets.at("fixed").size(), 1u);
  ASSERT_EQ(mesh.face_sets.at("loaded").size(), 1u);
  EXPECT_EQ(mesh.node_sets.at("loaded").size(), 8u);
  check_mesh(mesh, 1, "bar_hex20.msh");
  expect_vtk_mid_nodes(mesh);
  expect_uniaxial(mesh, "fixed", "loaded", 0, 0.1);
}

TEST(Gmsh, ReadsTenNodeTetrahedra) {
  const Mesh mesh = read_gmsh_file(kData + "/cube_tet10.msh");
  EXPECT_EQ(mesh.type, ElementType::Tet10);
  EXPECT_EQ(mesh.element_count(), 5);
  EXPECT_EQ(mesh.face_sets.at("top").size(), 2u);
  check_mesh(mesh, 1, "cube_tet10.msh");
  expect_vtk_mid_nodes(mesh);
  expect_uniaxial(mesh, "bottom", "top", 2, 0.1);
}

TEST(Gmsh, RejectsUnsupportedOrBrokenFiles) {
  auto error_of = [](const std::string& text) {
    std::istringstream in(text);
    try {
      read_gmsh(in, "bad.msh");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n").find("bad.msh:2: MSH version 2.2"),
            std::string::npos);
  EXPECT_NE(error_of("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n").find("no volume elements"),
            std::string::npos);
  EXPECT_NE(error_of("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1 1 1\n3 1 0 1\n1\n0 0 x\n")
                .find("bad.msh:8: expected a number, got 'x'"),
            std::string::npos);
}

}  // namespace
}  // namespace chutewear::fem
