// SPDX-License-Identifier: MIT
// STL files: read ASCII or binary (told apart by the file size, not by the "solid" keyword),
// with a unit scale and a rigid placement; write binary or ASCII.
#pragma once

#include <filesystem>
#include <string>

#include "geometry/rigid_transform.hpp"
#include "geometry/triangle_mesh.hpp"

namespace chutewear {

/// How read_stl turns file coordinates into metres and places the mesh.
struct StlOptions {
  std::string name;          ///< mesh name; the file name without extension if empty
  double scale = 1.0;        ///< metres per file unit (0.001 for a file in mm), > 0
  RigidTransform transform;  ///< applied after scaling: rotate about the origin, then translate
  MeshOptions mesh;          ///< merge, coplanar and degenerate tolerances (source is the path)
};

/// File flavour for write_stl.
enum class StlFormat { binary, ascii };

/// Reads an ASCII or binary STL file; triangle i (TriangleId i, counted from 0 in messages) is the
/// file's i-th facet. A file is binary when its size is exactly 84 + 50 n bytes
/// for the n its header declares (binary files may begin with "solid"), ASCII when it begins
/// with "solid" and reads as text. Triangles keep the file's vertex order; the facet normals in
/// the file are ignored (normals follow the right-hand rule). Throws InputError naming the file
/// for: a missing or unreadable file, an empty file, a truncated binary file, no triangles, a
/// non-finite coordinate, a degenerate triangle, malformed ASCII (with the line number), or a
/// bad scale or transform.
TriangleMesh read_stl(const std::filesystem::path& path, const StlOptions& options = {});

/// Writes the mesh as STL (binary: 32-bit floats; ASCII: 17 significant digits, so reading it
/// back gives the same coordinates). Throws RunError if the file cannot be written.
void write_stl(const std::filesystem::path& path, const TriangleMesh& mesh,
               StlFormat format = StlFormat::binary);

}  // namespace chutewear
