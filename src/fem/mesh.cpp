// SPDX-License-Identifier: MIT
#include "fem/mesh.hpp"

#include "core/error.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <limits>
#include <sstream>

namespace chutewear::fem {

Eigen::Matrix3Xd Mesh::element_coordinates(int e) const {
  const auto ids = element(e);
  Eigen::Matrix3Xd x(3, static_cast<Eigen::Index>(ids.size()));
  for (size_t a = 0; a < ids.size(); ++a) x.col(static_cast<Eigen::Index>(a)) = nodes[ids[a]];
  return x;
}

std::vector<int> face_set_nodes(const Mesh& mesh, const std::vector<FaceRef>& faces) {
  std::vector<int> out;
  for (const FaceRef& f : faces) {
    const auto ids = mesh.element(f.element);
    for (int local : face_nodes(mesh.type, f.face)) out.push_back(ids[local]);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void check_mesh(const Mesh& mesh, int material_count, const std::string& source) {
  const int nn = mesh.nodes_per_element();
  const int ne = mesh.element_count();
  auto fail = [&](const std::string& what) { throw InputError(source + ": " + what); };
  if (ne == 0) fail("mesh has no elements");
  if (mesh.connectivity.size() != static_cast<size_t>(ne) * static_cast<size_t>(nn))
    fail("connectivity size does not match the element count");
  std::vector<char> used(mesh.nodes.size(), 0);
  for (int e = 0; e < ne; ++e) {
    if (mesh.material[e] < 0 || mesh.material[e] >= material_count)
      fail("element " + std::to_string(e) + " has no valid material");
    for (int id : mesh.element(e)) {
      if (id < 0 || static_cast<size_t>(id) >= mesh.nodes.size())
        fail("element " + std::to_string(e) + " refers to missing node " + std::to_string(id));
      used[id] = 1;
    }
  }
  const auto unused = std::find(used.begin(), used.end(), 0);
  if (unused != used.end())
    fail("node " + std::to_string(unused - used.begin()) +
         " belongs to no element (it would make the stiffness matrix singular)");
  Eigen::VectorXd n;
  Eigen::MatrixXd dn;
  for (int e = 0; e < ne; ++e) {
    const Eigen::Matrix3Xd x = mesh.element_coordinates(e);
    for (const QuadraturePoint& q : stiffness_rule(mesh.type)) {
      element_shape(mesh.type, q.xi, n, dn);
      const double det = (x * dn).determinant();
      if (!(det > 0)) {
        std::ostringstream msg;
        msg << "element " << e << " is inverted or degenerate (Jacobian determinant " << det
            << " at a quadrature point); check the node order";
        fail(msg.str());
      }
    }
  }
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> bounding_box(const Mesh& mesh) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& p : mesh.nodes) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

}  // namespace chutewear::fem
