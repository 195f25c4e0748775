// SPDX-License-Identifier: MIT
// A triangle-mesh wall of a world: the mesh in its own (body) frame, its material and its motion.
#pragma once

#include <string>
#include <vector>

#include "core/ids.hpp"
#include "geometry/mesh_motion.hpp"
#include "geometry/triangle_mesh.hpp"

namespace chutewear {

/// A small elastic deformation of a mesh wall (the FEM displacement of two-way coupling), in
/// body coordinates: vertex v sits at reference[v] + from[v] at t0 and moves linearly to
/// reference[v] + to[v] at t1, staying there after. Empty vectors: no deformation.
struct MeshDeformation {
  std::vector<Vec3> from, to;  ///< vertex displacements [m], one per vertex, or both empty
  double t0 = 0.0, t1 = 0.0;   ///< s, t1 > t0
};

/// One named mesh wall. The mesh stays in body coordinates (its coordinates at t = 0, plus any
/// elastic deformation); the pose of `motion` places it at any time.
class MeshWall {
 public:
  /// Precomputes the per-face belt velocities and the motion's displacement bound.
  MeshWall(TriangleMesh mesh, MaterialId material, RigidMotion motion = {},
           SurfaceMotion surface = {});

  const std::string& name() const { return mesh_.name(); }
  const TriangleMesh& mesh() const { return mesh_; }
  MaterialId material() const { return material_; }
  const RigidMotion& motion() const { return motion_; }
  const SurfaceMotion& surface() const { return surface_; }
  MeshPose pose(double t) const { return MeshPose(motion_, t); }

  /// Velocity of the surface material relative to the mesh at body point x on triangle t
  /// (belt and spin; zero for a plain wall), in body coordinates [m/s].
  Vec3 surface_velocity(TriangleId t, const Vec3& x) const {
    Vec3 v = face_belt_velocity_.empty() ? Vec3{} : face_belt_velocity_[index(t)];
    if (surface_.spin_rate != 0.0)
      v += surface_.spin_rate * cross(surface_.spin_axis, x - surface_.spin_point);
    return v;
  }
  /// Upper bound of how far any point of the mesh moves between t0 and t1 [m]:
  /// |v|·|t1 − t0| + |θ(t1) − θ(t0)|·(largest distance of a vertex from the axis) + the
  /// deformation's largest vertex travel in that time.
  double max_displacement(double t0, double t1) const;

  /// Starts a deformation ramp (from must be where the vertices are now). Throws RunError when
  /// the sizes do not match the mesh or t1 <= t0.
  void set_deformation(MeshDeformation deformation);
  const MeshDeformation& deformation() const { return deformation_; }
  /// Moves the vertices to where the deformation puts them at time t (no-op without one). To
  /// spare recomputing the mesh every step, they move only once they would move by more than
  /// kDeformationLag (and always at the ramp's start and end); max_displacement includes the lag.
  void deform_to(double t);
  /// Largest distance between the vertices as placed and as the ramp puts them [m].
  static constexpr double kDeformationLag = 1e-7;
  /// Moves the vertices permanently by `offsets` (body frame, one per vertex, from the mesh as
  /// built; the worn surface of docs/liner-life.md): from now on vertex v sits at
  /// rest[v] + offsets[v] + the deformation's displacement. The caller re-lists the solver's
  /// mesh candidates (Solver::on_walls_deformed). Throws RunError when the size differs.
  void set_wear(std::vector<Vec3> offsets);
  const std::vector<Vec3>& wear() const { return wear_; }
  /// Velocity of the deforming surface at body point x of triangle t [m/s], body frame: the
  /// vertex rates interpolated linearly (zero outside the ramp or without a deformation).
  Vec3 deformation_velocity(TriangleId t, const Vec3& x, double time) const;
  /// Upper bound of the speed of the wall's material anywhere on the mesh [m/s]: translation +
  /// rotation rate × reach from the axis + belt speed + spin rate × reach from the spin axis.
  double max_surface_speed() const;

 private:
  TriangleMesh mesh_;
  MaterialId material_{};
  RigidMotion motion_;
  SurfaceMotion surface_;
  std::vector<Vec3> face_belt_velocity_;  // per triangle, body frame; empty without a belt
  double axis_reach_ = 0.0;               // largest vertex distance from the rotation axis [m]
  double spin_reach_ = 0.0;               // largest vertex distance from the spin axis [m]
  std::vector<Vec3> reference_;           // vertices as built (body frame)
  std::vector<Vec3> wear_;                // permanent vertex offsets by wear; empty: none
  MeshDeformation deformation_;
  double deformation_travel_ = 0.0;  // max |to − from| over the vertices [m]
  double applied_fraction_ = -1.0;   // ramp fraction the vertices were last placed at (< 0: none)
  double ramp_fraction(double t) const;
  void place_vertices(double s);  // at reference + wear + deformation at ramp fraction s
};

}  // namespace chutewear
