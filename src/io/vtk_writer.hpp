// SPDX-License-Identifier: MIT
// VTK XML writers (ParaView): particle PolyData frames and the .pvd time series that lists them.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "dem/bodies.hpp"
#include "dem/mesh_wall.hpp"
#include "dem/particles.hpp"
#include "wear/triangle_fields.hpp"

namespace chutewear {

/// Writes the particles as a VTK XML PolyData file (.vtp, raw appended binary, one vertex per
/// sphere, in ascending id) with point data id, radius, material, velocity, angular_velocity,
/// force, body (the clump's row in the bodies file, −1 for a free sphere).
/// Written to a temporary name and renamed, so a reader never sees half a file.
void write_particles_vtp(const std::string& path, const Particles& particles, const Bodies& bodies);

/// Writes the clumps as a VTK XML PolyData file (.vtp, one vertex per clump at its centre of
/// mass, in ascending id) with point data id, template, mass, velocity, angular_velocity,
/// orientation (unit quaternion w, x, y, z: principal frame → world), force and torque. The
/// sub-spheres are in the particle files (with their `body` index), so ParaView shows the real
/// shapes there.
void write_bodies_vtp(const std::string& path, const Bodies& bodies);

/// Writes a mesh wall at its pose as a VTK XML PolyData file (.vtp, triangles) with the
/// per-triangle fields as cell data: wear_depth [m], wear_volume [m³], normal_energy and
/// tangential_energy [J] and per area [J/m²], mean_pressure and mean_shear over the run [Pa],
/// window_pressure, window_shear [Pa] and window_force [N] of the last closed averaging window,
/// peak_pressure [Pa], impacts, mean_impact_speed [m/s], area [m²]. Atomic like the above.
void write_mesh_vtp(const std::string& path, const MeshWall& wall, const MeshPose& pose,
                    const TriangleFields& fields);

/// A ParaView collection (.pvd): one entry per frame, (time [s], file name relative to the .pvd).
class PvdSeries {
 public:
  using Frames = std::vector<std::pair<double, std::string>>;
  /// A series at `path`, continuing from `frames` (empty for a new run).
  explicit PvdSeries(std::string path, Frames frames = {})
      : path_(std::move(path)), frames_(std::move(frames)) {}
  /// Adds a frame and rewrites the .pvd atomically, so it is valid after every frame.
  void add(double time, const std::string& file);
  const Frames& frames() const { return frames_; }

 private:
  std::string path_;
  Frames frames_;
};

/// Writes `text` to `path` through a temporary file and a rename (atomic on POSIX).
void write_file_atomically(const std::string& path, const std::string& text);

/// Same, for content streamed by `write` (no copy of it in memory).
void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);

}  // namespace chutewear
