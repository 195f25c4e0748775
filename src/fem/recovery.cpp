// SPDX-License-Identifier: MIT
#include "fem/recovery.hpp"

#include <cmath>

namespace chutewear::fem {

NodalFields recover_fields(const Mesh& mesh, std::span<const ElasticMaterial> materials,
                           const Eigen::VectorXd& u) {
  const size_t n_nodes = mesh.nodes.size();
  NodalFields out;
  out.displacement.resize(n_nodes);
  for (size_t n = 0; n < n_nodes; ++n)
    out.displacement[n] = u.segment<3>(3 * static_cast<Eigen::Index>(n));
  out.strain.assign(n_nodes, Voigt::Zero());
  out.stress.assign(n_nodes, Voigt::Zero());
  std::vector<int> count(n_nodes, 0);

  const int nn = mesh.nodes_per_element();
  const auto& points = recovery_points(mesh.type);
  const Eigen::MatrixXd& extrapolate = recovery_extrapolation(mesh.type);
  Eigen::Matrix3Xd ue(3, nn);
  Eigen::Matrix<double, 6, Eigen::Dynamic> sampled(6, static_cast<Eigen::Index>(points.size()));
  for (int e = 0; e < mesh.element_count(); ++e) {
    const auto ids = mesh.element(e);
    const Eigen::Matrix3Xd x = mesh.element_coordinates(e);
    for (int a = 0; a < nn; ++a) ue.col(a) = out.displacement[ids[a]];
    for (size_t p = 0; p < points.size(); ++p)
      sampled.col(static_cast<Eigen::Index>(p)) = element_strain(mesh.type, x, ue, points[p]);
    // Extrapolate the strain (linear in the sampled values, so stress follows through D).
    const Eigen::Matrix<double, 6, Eigen::Dynamic> nodal = sampled * extrapolate.transpose();
    const Eigen::Matrix<double, 6, 6> d = elasticity_matrix(materials[mesh.material[e]]);
    for (int a = 0; a < nn; ++a) {
      out.strain[ids[a]] += nodal.col(a);
      out.stress[ids[a]] += d * nodal.col(a);
      ++count[ids[a]];
    }
  }
  out.von_mises.resize(n_nodes);
  for (size_t n = 0; n < n_nodes; ++n) {
    if (count[n] > 0) {
      out.strain[n] /= count[n];
      out.stress[n] /= count[n];
    }
    out.von_mises[n] = von_mises(out.stress[n]);
  }
  return out;
}

FieldExtremes find_extremes(const Mesh& mesh, const NodalFields& fields) {
  FieldExtremes x;
  auto update = [&](Extreme& ex, double value, double key, size_t n) {
    if (ex.node < 0 || key > std::abs(ex.value)) {
      ex.value = value;
      ex.node = static_cast<int>(n);
      ex.position = mesh.nodes[n];
    }
  };
  for (size_t n = 0; n < mesh.nodes.size(); ++n) {
    const double mag = fields.displacement[n].norm();
    update(x.displacement, mag, mag, n);
    update(x.displacement_z, fields.displacement[n].z(), std::abs(fields.displacement[n].z()), n);
    update(x.von_mises, fields.von_mises[n], fields.von_mises[n], n);
  }
  return x;
}

}  // namespace chutewear::fem
