// SPDX-License-Identifier: MIT
#include "dem/fill.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <unordered_map>

#include "core/error.hpp"
#include "core/memory_budget.hpp"

namespace chutewear {

double uniform01(std::uint64_t& state) {
  // splitmix64 (Steele, Lea & Flood 2014): tiny, fast, identical on every platform.
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

namespace {

// Lattice sites along each axis, as doubles (a 1e12 m box has more than an int holds).
std::array<double, 3> lattice_sites(const LatticeFill& fill) {
  const double margin = fill.radius + fill.jitter;
  std::array<double, 3> n{};
  for (int d = 0; d < 3; ++d) {
    const double usable = fill.box.max[d] - fill.box.min[d] - 2.0 * margin;
    n[d] = usable < 0.0 ? 0.0 : std::floor(usable / fill.spacing + 1e-9) + 1.0;
  }
  return n;
}

}  // namespace

double lattice_fill_size(const LatticeFill& fill) {
  const auto n = lattice_sites(fill);
  const double capacity = n[0] * n[1] * n[2];
  return fill.count ? std::min(static_cast<double>(*fill.count), capacity) : capacity;
}

std::vector<ParticleSpec> generate(const LatticeFill& fill) {
  std::uint64_t rng = fill.seed;
  const double margin = fill.radius + fill.jitter;
  const double size = lattice_fill_size(fill);
  if (size == 0.0)
    throw InputError("lattice fill: not one sphere of radius " + std::to_string(fill.radius) +
                     " m fits in the box");
  if (size > static_cast<double>(kMaxParticles))
    throw InputError("lattice fill: " + number_text(size) + " spheres are more than " +
                     std::to_string(kMaxParticles) + " (32-bit particle indices); give a count");
  const auto sites = lattice_sites(fill);
  // Each axis with more sites than an int holds is cut to what the count can reach.
  int n[3];
  for (int d = 0; d < 3; ++d) n[d] = static_cast<int>(std::min(sites[d], size));
  const auto count = static_cast<std::uint64_t>(size);
  std::vector<ParticleSpec> out;
  out.reserve(count);
  for (int k = 0; k < n[2] && out.size() < count; ++k)
    for (int j = 0; j < n[1] && out.size() < count; ++j)
      for (int i = 0; i < n[0] && out.size() < count; ++i) {
        ParticleSpec s;
        const int idx[3] = {i, j, k};
        for (int d = 0; d < 3; ++d)
          s.position[d] = fill.box.min[d] + margin + idx[d] * fill.spacing +
                          fill.jitter * (2.0 * uniform01(rng) - 1.0);
        s.velocity = fill.velocity;
        s.radius = fill.radius;
        s.material = fill.material;
        out.push_back(s);
      }
  return out;
}

std::vector<ParticleSpec> generate(const RandomFill& fill) {
  std::uint64_t rng = fill.seed;
  const double cell = 2.0 * fill.radius_max;
  // Hash grid of placed spheres, cell = largest diameter: overlap needs only the 27 cells around.
  auto key = [&](const Vec3& p) {
    const auto c = [&](int d) {
      return static_cast<std::int64_t>(std::floor((p[d] - fill.box.min[d]) / cell));
    };
    return std::array<std::int64_t, 3>{c(0), c(1), c(2)};
  };
  auto hash = [](const std::array<std::int64_t, 3>& k) {
    return static_cast<std::uint64_t>((k[0] * 73856093) ^ (k[1] * 19349663) ^ (k[2] * 83492791));
  };
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid;
  // The spheres cannot fill more of the box than the densest packing of equal spheres,
  // π/√18 (Kepler's conjecture, proved by Hales 2005): refuse at once, not after 1000 × count
  // attempts.
  const double box_volume = (fill.box.max.x - fill.box.min.x) * (fill.box.max.y - fill.box.min.y) *
                            (fill.box.max.z - fill.box.min.z);
  const double sphere_volume = 4.0 / 3.0 * std::numbers::pi * std::pow(fill.radius_min, 3);
  if (static_cast<double>(fill.count) * sphere_volume >
      std::numbers::pi / std::sqrt(18.0) * box_volume)
    throw InputError("random fill: " + std::to_string(fill.count) + " spheres of radius " +
                     number_text(fill.radius_min) +
                     " m hold more volume than the densest packing (" +
                     "0.74) of the box; enlarge the box or lower the count");
  if (fill.count > kMaxParticles)
    throw InputError("random fill: " + std::to_string(fill.count) + " spheres are more than " +
                     std::to_string(kMaxParticles) + " (32-bit particle indices)");
  std::vector<ParticleSpec> out;
  out.reserve(fill.count);
  const std::uint64_t max_attempts = 1000 * fill.count + 1000;
  std::uint64_t attempts = 0;
  while (out.size() < fill.count) {
    if (++attempts > max_attempts)
      throw InputError("random fill: placed only " + std::to_string(out.size()) + " of " +
                       std::to_string(fill.count) + " spheres without overlap after " +
                       std::to_string(max_attempts) +
                       " attempts; enlarge the box or lower the count");
    ParticleSpec s;
    s.radius = fill.radius_min + (fill.radius_max - fill.radius_min) * uniform01(rng);
    bool fits = true;
    for (int d = 0; d < 3; ++d) {
      const double lo = fill.box.min[d] + s.radius, hi = fill.box.max[d] - s.radius;
      if (hi < lo) fits = false;
      s.position[d] = lo + (hi - lo) * uniform01(rng);
    }
    if (!fits)
      throw InputError("random fill: the box is smaller than one sphere of radius " +
                       std::to_string(s.radius) + " m");
    const auto k = key(s.position);
    for (int dz = -1; dz <= 1 && fits; ++dz)
      for (int dy = -1; dy <= 1 && fits; ++dy)
        for (int dx = -1; dx <= 1 && fits; ++dx) {
          auto it = grid.find(hash({k[0] + dx, k[1] + dy, k[2] + dz}));
          if (it == grid.end()) continue;
          for (std::uint32_t o : it->second) {
            const double r = s.radius + out[o].radius;
            if (norm2(s.position - out[o].position) < r * r) {
              fits = false;
              break;
            }
          }
        }
    if (!fits) continue;
    s.velocity = fill.velocity;
    s.material = fill.material;
    grid[hash(k)].push_back(static_cast<std::uint32_t>(out.size()));
    out.push_back(s);
  }
  return out;
}

}  // namespace chutewear
