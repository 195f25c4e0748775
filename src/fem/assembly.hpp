// SPDX-License-Identifier: MIT
// Global stiffness assembly into a precomputed sparse pattern (lower triangle, CSC).
#pragma once

#include "fem/material.hpp"
#include "fem/mesh.hpp"

#include <Eigen/SparseCore>

#include <span>

namespace chutewear::fem {

/// Global sparse matrix type: column-major, 32-bit indices (what CHOLMOD's int interface takes).
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// Assembles the global stiffness K (3 DOFs per node, DOF 3 n + c for node n, component c).
/// Only the lower triangle is stored. The pattern comes from node adjacency and element
/// matrices are added in place, so memory stays at the size of K (a triplet list would need
/// 9 n_e n^2 entries, about 2 GB for a 40 000-element hex20 mesh).
SparseMatrix assemble_stiffness(const Mesh& mesh, std::span<const ElasticMaterial> materials);

}  // namespace chutewear::fem
