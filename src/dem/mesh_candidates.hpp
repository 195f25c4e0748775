// SPDX-License-Identifier: MIT
// Verlet list of the mesh triangles near each sphere (the particle–wall analogue of the
// neighbour list), found on a uniform cell grid per mesh built in the mesh's body frame.
#pragma once

#include <cstdint>
#include <functional>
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

  /// The same build in two parts, so that a caller can add its own work per row in the same
  /// parallel region. `prepare` (outside a region) poses the meshes at `time` and updates
  /// their grids; `build_in_region` is called by every thread of a region: it finds the
  /// candidates, sizes `out` and calls `allocate(total)` on one thread, then writes the rows,
  /// calling `row_done(i, begin, end)` on the thread that wrote row i = out.ref[begin, end). Its
  /// last loop has no barrier: `out` is complete after the caller's next barrier or the end of the
  /// region.
  void prepare(const std::vector<MeshWall>& meshes, double time, const std::vector<double>& radius,
               double skin);
  void build_in_region(
      const std::vector<MeshWall>& meshes, const std::vector<Vec3>& x,
      const std::vector<double>& radius, double skin, MeshCandidates& out,
      const std::function<void(std::size_t)>& allocate,
      const std::function<void(std::size_t, std::uint32_t, std::uint32_t)>& row_done);

 private:
  struct Grid;
  std::vector<std::unique_ptr<Grid>> grids_;
  std::vector<MeshPose> poses_;
  // The candidates of each chunk of spheres and where the chunk starts in the result.
  std::vector<std::vector<MeshTriangleRef>> chunk_refs_;
  std::vector<std::uint32_t> chunk_start_;
  std::vector<std::uint32_t> row_count_;  // candidates per sphere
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
