// SPDX-License-Identifier: MIT
// Element kernels: stiffness matrix and strain of one isoparametric solid element.
#pragma once

#include "fem/element.hpp"
#include "fem/material.hpp"

#include <Eigen/Core>

namespace chutewear::fem {

/// Voigt strain or stress vector (xx, yy, zz, xy, yz, xz); strains use engineering shear.
using Voigt = Eigen::Matrix<double, 6, 1>;

/// Stiffness matrix (3n x 3n, DOF order u0x, u0y, u0z, u1x, ...) of one element with nodal
/// coordinates x (3 x n), K = int B^T D B dV (Zienkiewicz et al., 7th ed., eq. 6.12), integrated
/// with stiffness_rule(type). Uses the isotropic form of B^T D B, so that block (a, b) is
/// K_ab,ik = int [lambda dNa/dx_i dNb/dx_k + mu (dNa/dx_k dNb/dx_i + delta_ik grad Na . grad Nb)].
Eigen::MatrixXd element_stiffness(ElementType type, const Eigen::Matrix3Xd& x,
                                  const ElasticMaterial& material);

/// Small strain eps = B u (Voigt, engineering shear) at natural point xi, for nodal coordinates x
/// (3 x n) and nodal displacements u (3 x n).
Voigt element_strain(ElementType type, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& u,
                     const Eigen::Vector3d& xi);

/// Volume of an element, m^3 (the stiffness rule integrates it exactly for straight edges).
double element_volume(ElementType type, const Eigen::Matrix3Xd& x);

}  // namespace chutewear::fem
