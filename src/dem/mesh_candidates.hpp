// SPDX-License-Identifier: MIT
// Verlet list of the mesh triangles near each sphere (the particle–wall analogue of the
// neighbour list), found on a uniform cell grid per mesh built in the mesh's body frame.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/vec3.hpp"
#include "dem/mesh_wall.hpp"

namespace chutewear {

/// A triangle of one of the world's meshes. Ordered by (mesh, triangle).
struct MeshTriangleRef {
  std::uint32_t mesh = 0;
  std::uint32_t triangle = 0;
  friend constexpr bool operator==(const MeshTriangleRef&, const MeshTriangleRef&) = default;
  friend constexpr auto operator<=>(const MeshTriangleRef&, const MeshTriangleRef&) = default;
};

/// Candidate triangles per particle, CSR: the triangles near i are
/// ref[row_start[i] .. row_start[i+1]), sorted by (mesh, triangle).
struct MeshCandidates {
  std::vector<std::uint32_t> row_start;  ///< size n + 1
  std::vector<MeshTriangleRef> ref;
  std::size_t size() const { return ref.size(); }
};

/// Builds the candidate lists again and again (the solver's, every few steps in fast flow),
/// keeping each mesh's triangle grid in between: a grid is in the mesh's body frame, so it
/// holds while the mesh moves rigidly, and is rebuilt only when the mesh's vertices moved
/// (TriangleMesh::revision) or the reach changed (a larger particle).
class MeshCandidateFinder {
 public:
  MeshCandidateFinder();
  ~MeshCandidateFinder();
  MeshCandidateFinder(MeshCandidateFinder&&) noexcept;
  MeshCandidateFinder& operator=(MeshCandidateFinder&&) noexcept;

  /// Lists, for each sphere, every triangle of every mesh (posed at `time`) closer to its
  /// centre than radius + skin. Deterministic: the result does not depend on the number of
  /// threads.
  void build(const std::vector<MeshWall>& meshes, double time, const std::vector<Vec3>& x,
             const std::vector<double>& radius, double skin, MeshCandidates& out);

 private:
  struct Grid;
  std::vector<std::unique_ptr<Grid>> grids_;
};

/// One build with a fresh finder (a one-off query).
void build_mesh_candidates(const std::vector<MeshWall>& meshes, double time,
                           const std::vector<Vec3>& x, const std::vector<double>& radius,
                           double skin, MeshCandidates& out);

/// Reference O(N·T) search with the same criterion (tests).
MeshCandidates brute_force_mesh_candidates(const std::vector<MeshWall>& meshes, double time,
                                           const std::vector<Vec3>& x,
                                           const std::vector<double>& radius, double skin);

}  // namespace chutewear
