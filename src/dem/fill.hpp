// SPDX-License-Identifier: MIT
// Particle fills: spheres placed on a lattice or at random without overlap inside a box.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "dem/particles.hpp"

namespace chutewear {

/// An axis-aligned box [m].
struct Box {
  Vec3 min, max;
};

/// Simple-cubic lattice of equal spheres, optionally jittered, filling the box in x, then y,
/// then z order until `count` spheres (or the box is full).
struct LatticeFill {
  Box box;
  double radius = 0.0;                 ///< m
  double spacing = 0.0;                ///< centre distance [m], ≥ 2 radius
  double jitter = 0.0;                 ///< uniform offset in [−jitter, jitter] per axis [m]
  std::optional<std::uint64_t> count;  ///< at most this many spheres; absent: fill the box
  std::uint64_t seed = 1;
  Vec3 velocity;
  MaterialId material{};
};

/// Spheres at uniformly random non-overlapping positions (random sequential addition), radii
/// uniform in [radius_min, radius_max].
struct RandomFill {
  Box box;
  double radius_min = 0.0, radius_max = 0.0;  ///< m
  std::uint64_t count = 0;
  std::uint64_t seed = 1;
  Vec3 velocity;
  MaterialId material{};
};

/// How many spheres a lattice fill places: `count`, or as many as the box holds when fewer or no
/// count is given. Exact as a double up to 2^53, so boxes of any size give a number to check.
double lattice_fill_size(const LatticeFill& fill);

/// The spheres of a lattice fill. Throws InputError if not even one sphere fits.
std::vector<ParticleSpec> generate(const LatticeFill& fill);

/// The spheres of a random fill, not overlapping each other. Throws InputError at once when the
/// spheres (of the smallest radius) hold more volume than the densest packing of the box
/// (π/√18 ≈ 0.7405), and naming how many were placed if the box is too full to place `count`.
std::vector<ParticleSpec> generate(const RandomFill& fill);

/// Uniform double in [0, 1) from a 64-bit engine, portable across standard libraries.
double uniform01(std::uint64_t& state);

}  // namespace chutewear
