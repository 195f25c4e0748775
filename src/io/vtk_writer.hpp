// SPDX-License-Identifier: MIT
// VTK XML writers (ParaView): particle PolyData frames and the .pvd time series that lists them.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "dem/particles.hpp"

namespace chutewear {

/// Writes the particles as a VTK XML PolyData file (.vtp, raw appended binary, one vertex per
/// sphere) with point data id, radius, material, velocity, angular_velocity, force.
/// Written to a temporary name and renamed, so a reader never sees half a file.
void write_particles_vtp(const std::string& path, const Particles& particles);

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
