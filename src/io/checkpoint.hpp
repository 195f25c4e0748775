// SPDX-License-Identifier: MIT
// Checkpoints: the complete state of a run, so a stopped run resumes exactly where it was
// (bitwise the same results as a run that never stopped).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "dem/particles.hpp"
#include "dem/solver.hpp"

namespace chutewear {

/// What a checkpoint holds.
struct Checkpoint {
  std::uint64_t case_fingerprint = 0;  ///< of the case text; a resume must use the same case
  double dt = 0.0;                     ///< s
  Particles particles;
  SolverState solver;
  std::vector<Vec3> neighbor_positions;
  std::uint64_t frames_written = 0;    ///< output schedule counters
  std::uint64_t rows_written = 0;
  std::vector<std::pair<double, std::string>> pvd_frames;  ///< the .pvd listing so far
};

/// Writes a checkpoint atomically (temporary file, then rename).
void write_checkpoint(const std::string& path, const Checkpoint& c);

/// Reads a checkpoint. Throws InputError naming the file if it is missing, truncated or of
/// another format version.
Checkpoint read_checkpoint(const std::string& path);

/// FNV-1a 64-bit hash (stable across platforms and runs).
std::uint64_t fingerprint(const std::string& text);

}  // namespace chutewear
