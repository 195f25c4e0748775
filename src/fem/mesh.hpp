// SPDX-License-Identifier: MIT
// The FEM mesh: nodes, one element family, per-element material, named face and node sets.
#pragma once

#include "fem/element.hpp"

#include <Eigen/Core>

#include <map>
#include <span>
#include <string>
#include <vector>

namespace chutewear::fem {

/// One face of one element (face numbering of fem/element.hpp).
struct FaceRef {
  int element = 0;  ///< element index
  int face = 0;     ///< local face index, 0 .. face_count(type) - 1
};

/// A solid mesh with a single element family. Plain data: the generator and the Gmsh reader fill
/// it; everything downstream reads it. Coordinates in metres.
struct Mesh {
  ElementType type = ElementType::Hex20;  ///< element family of every element
  std::vector<Eigen::Vector3d> nodes;     ///< node coordinates, m
  std::vector<int> connectivity;          ///< node_count(type) node indices per element, VTK order
  std::vector<int> material;              ///< per element: index into the model's material list
  std::map<std::string, std::vector<FaceRef>> face_sets;  ///< named boundary faces (loads)
  std::map<std::string, std::vector<int>> node_sets;      ///< named node sets (supports)

  /// Number of elements.
  int element_count() const { return static_cast<int>(material.size()); }
  /// Nodes per element.
  int nodes_per_element() const { return node_count(type); }
  /// The node indices of element e.
  std::span<const int> element(int e) const {
    const auto n = static_cast<size_t>(nodes_per_element());
    return {connectivity.data() + static_cast<size_t>(e) * n, n};
  }
  /// Node coordinates of element e as a 3 x n matrix.
  Eigen::Matrix3Xd element_coordinates(int e) const;
};

/// Sorted, unique node indices touched by a list of faces.
std::vector<int> face_set_nodes(const Mesh& mesh, const std::vector<FaceRef>& faces);

/// Checks a mesh for use: connectivity size, node and material indices in range, every node used
/// by an element, and a positive Jacobian at every stiffness quadrature point (no inverted or
/// degenerate element). Throws chutewear::InputError naming `source` and the first bad element.
void check_mesh(const Mesh& mesh, int material_count, const std::string& source);

/// Axis-aligned bounding box of the nodes: (min, max).
std::pair<Eigen::Vector3d, Eigen::Vector3d> bounding_box(const Mesh& mesh);

}  // namespace chutewear::fem
