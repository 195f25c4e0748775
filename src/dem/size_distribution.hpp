// SPDX-License-Identifier: MIT
// What a particle factory inserts: one size, radii uniform in a range, or a discrete list of
// size classes (which may stand for clump templates: a bounding radius, a mass, an index).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace chutewear {

/// Every particle the same. For a clump, `radius` is its bounding radius and `mass` its mass.
struct ConstantSize {
  double radius = 0.0;  ///< (bounding) radius [m]
  /// kg; absent: a solid sphere of `radius` at the factory's density.
  std::optional<double> mass = std::nullopt;
  std::uint32_t template_index = 0;  ///< opaque to the factory, passed through to Insertion
};

/// Sphere radii uniformly distributed (by number) in [radius_min, radius_max].
struct UniformSize {
  double radius_min = 0.0;  ///< m
  double radius_max = 0.0;  ///< m
};

/// One class of a discrete distribution.
struct SizeClass {
  double radius = 0.0;  ///< (bounding) radius [m]
  double weight = 0.0;  ///< relative share, > 0 (need not sum to 1)
  /// kg; absent: a solid sphere of `radius` at the factory's density.
  std::optional<double> mass = std::nullopt;
  std::uint32_t template_index = 0;  ///< opaque to the factory, passed through to Insertion
};

/// What the weights of a discrete distribution are shares of.
enum class WeightBasis {
  number,  ///< share of the particle count
  mass,    ///< share of the inserted mass (how sieve analyses report a size distribution)
};

/// A discrete list of size classes.
struct DiscreteSizes {
  std::vector<SizeClass> classes;
  WeightBasis basis = WeightBasis::mass;
};

/// A particle template: a closed set of size distributions.
using SizeDistribution = std::variant<ConstantSize, UniformSize, DiscreteSizes>;

/// One drawn particle: its (bounding) radius, mass and template.
struct ParticleDraw {
  double radius = 0.0;               ///< m
  double mass = 0.0;                 ///< kg
  std::uint32_t template_index = 0;  ///< for UniformSize always 0
  /// The bytes the compiler would pad with, zero: checkpoints write this struct as it lies in
  /// memory (FactoryState), and two identical runs must write identical files.
  std::uint32_t unused = 0;
};
static_assert(sizeof(ParticleDraw) == 8 + 8 + 4 + 4, "ParticleDraw has no padding bytes");

/// Draws particles from a distribution. Validated and precomputed once at construction.
class SizeSampler {
 public:
  /// Throws InputError naming `what` (e.g. "factory 'feed'") for a non-positive or non-finite
  /// radius, mass or density, radius_min > radius_max, an empty class list, or a weight ≤ 0.
  SizeSampler(SizeDistribution distribution, double density, const std::string& what);

  /// One particle. Draws exactly one number from `rng` (none for ConstantSize).
  ParticleDraw draw(std::uint64_t& rng) const;

  double max_radius() const { return max_radius_; }  ///< largest radius that can be drawn [m]
  double max_mass() const { return max_mass_; }      ///< largest mass that can be drawn [kg]
  double mean_mass() const { return mean_mass_; }    ///< expected mass of one draw [kg]
  const SizeDistribution& distribution() const { return distribution_; }

 private:
  SizeDistribution distribution_;
  double density_;
  std::vector<double> cumulative_;  ///< discrete: number probabilities, cumulated, last = 1
  std::vector<double> class_mass_;  ///< discrete: mass of each class [kg]
  double max_radius_ = 0.0, max_mass_ = 0.0, mean_mass_ = 0.0;
};

/// The smallest (bounding) radius a distribution can give [m].
double min_radius(const SizeDistribution& sizes);

/// Mass of a solid sphere [kg] of radius r [m] and density rho [kg/m³].
double sphere_mass(double r, double rho);

}  // namespace chutewear
