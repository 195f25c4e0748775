// SPDX-License-Identifier: MIT
// Strain and stress recovery to the nodes, von Mises stress, and where the maxima are.
#pragma once

#include "fem/element_matrix.hpp"
#include "fem/material.hpp"
#include "fem/mesh.hpp"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace chutewear::fem {

/// Nodal result fields. Tensors are Voigt (xx, yy, zz, xy, yz, xz); strains use engineering
/// shear (gamma_xy = 2 eps_xy).
struct NodalFields {
  std::vector<Eigen::Vector3d> displacement;  ///< m
  std::vector<Voigt> strain;                  ///< recovered, averaged over the elements at a node
  std::vector<Voigt> stress;                  ///< Pa, recovered and averaged likewise
  std::vector<double> von_mises;              ///< Pa, from the averaged nodal stress
};

/// Recovers strain and stress at the nodes: each element samples its stress at
/// recovery_points(type) (2x2x2 Gauss points for hexahedra, where the quadratic element's
/// stresses are most accurate; Zienkiewicz et al., 7th ed., section 6.11), extrapolates them to
/// its nodes, and every node averages the values of its elements. At an interface between two
/// materials the average smooths the stress jump; the element values are exact on each side.
NodalFields recover_fields(const Mesh& mesh, std::span<const ElasticMaterial> materials,
                           const Eigen::VectorXd& u);

/// A maximum and where it is.
struct Extreme {
  double value = 0;                                    ///< the maximum
  int node = -1;                                       ///< node index
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< node coordinates, m
};

/// Largest displacement magnitude, largest |u_z| and largest nodal von Mises stress.
struct FieldExtremes {
  Extreme displacement;    ///< max |u|, m
  Extreme displacement_z;  ///< max |u_z|, m (value keeps its sign)
  Extreme von_mises;       ///< max von Mises, Pa
};

/// Finds the extremes of the nodal fields.
FieldExtremes find_extremes(const Mesh& mesh, const NodalFields& fields);

}  // namespace chutewear::fem
