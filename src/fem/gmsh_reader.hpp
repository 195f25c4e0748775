// SPDX-License-Identifier: MIT
// Import of Gmsh MSH 4.1 ASCII meshes of hexahedra or tetrahedra.
#pragma once

#include "fem/mesh.hpp"

#include <istream>
#include <string>

namespace chutewear::fem {

/// Reads a Gmsh MSH 4.1 ASCII mesh (Gmsh reference manual, section "MSH file format").
/// - Volume elements become the solid elements: all of one type among 4-node and 10-node
///   tetrahedra, 8-node and 20-node hexahedra (Gmsh types 4, 11, 5, 17); nodes are reordered to
///   VTK order. Every element gets material 0.
/// - Each physical group of dimension 0-2 becomes a node set (all its nodes); a physical surface
///   also becomes a face set (its triangles or quadrangles matched to solid element faces).
///   Groups are named by $PhysicalNames, or by their tag number when unnamed.
/// Throws chutewear::InputError naming `source` and the line for a malformed or unsupported file.
Mesh read_gmsh(std::istream& in, const std::string& source);

/// Opens and reads a .msh file (see read_gmsh).
Mesh read_gmsh_file(const std::string& path);

}  // namespace chutewear::fem
