// SPDX-License-Identifier: MIT
// Isotropic linear-elastic material for the FEM plate.
#pragma once

#include <Eigen/Core>

#include <string>

namespace chutewear::fem {

/// Isotropic linear-elastic solid, SI units. The default is structural steel, E = 206 GPa,
/// nu = 0.3 (measured values for plate steels lie between 200 and 210 GPa; see docs/fem.md). The
/// seed paper's DEM wall shear modulus (1e6 Pa, its Table 1) is a softened contact value and is
/// never used for the structure.
struct ElasticMaterial {
  std::string name = "steel";     ///< label used in case files and summaries
  double youngs_modulus = 206e9;  ///< E in Pa, > 0
  double poisson_ratio = 0.3;     ///< nu, in (-1, 0.5)
};

/// Lame's first parameter lambda = E nu / ((1 + nu)(1 - 2 nu)) in Pa.
double lame_lambda(const ElasticMaterial& m);
/// Shear modulus G = mu = E / (2 (1 + nu)) in Pa.
double shear_modulus(const ElasticMaterial& m);

/// 6x6 elasticity matrix in Voigt order (xx, yy, zz, xy, yz, xz), engineering shear strains
/// (gamma = 2 epsilon), so that stress = D * strain.
Eigen::Matrix<double, 6, 6> elasticity_matrix(const ElasticMaterial& m);

/// von Mises equivalent stress of a Voigt stress vector (xx, yy, zz, xy, yz, xz), in Pa.
double von_mises(const Eigen::Matrix<double, 6, 1>& s);

}  // namespace chutewear::fem
