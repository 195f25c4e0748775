// SPDX-License-Identifier: MIT
// Size distributions as a bulk-materials engineer states them — a sieve table or a
// Rosin–Rammler law — turned into discrete size classes with their mass fractions, for a
// factory's DiscreteSizes (docs/factories.md "Sieve tables and Rosin–Rammler").
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace chutewear {

/// A sieve analysis: apertures [m], strictly ascending, and either the cumulative mass fraction
/// passing each aperture (non-decreasing, 0 at the first, 1 at the last) or the mass fraction
/// retained in each class between consecutive apertures (one fewer value; ≥ 0, normalised).
struct SieveTable {
  std::vector<double> aperture;  ///< m
  std::vector<double> passing;   ///< per aperture, in [0, 1]; or empty
  std::vector<double> retained;  ///< per class (aperture.size() − 1 values); or empty
};

/// Rosin & Rammler (1933): the mass fraction passing size d is P(d) = 1 − exp(−(d/d′)ⁿ), d′
/// the characteristic size (63.2 % passing) and n the uniformity. Simulated truncated to
/// [d_min, d_max] and split into `classes` classes of equal mass.
struct RosinRammler {
  double characteristic_size = 0.0;  ///< d′ [m], > 0
  double uniformity = 0.0;           ///< n, > 0
  double d_min = 0.0;                ///< m, ≥ 0; the fines below are not simulated
  double d_max = 0.0;                ///< m, > d_min; the coarse tail above is not simulated
  int classes = 10;                  ///< ≥ 1
};

/// One size class: a representative size and the share of the mass.
struct SizeClassShare {
  double size = 0.0;           ///< m
  double mass_fraction = 0.0;  ///< > 0; the fractions of a distribution sum to 1
};

/// d′ from a median size d50 [m]: P(d50) = ½ gives d′ = d50 / (ln 2)^(1/n).
double rosin_rammler_characteristic_from_d50(double d50, double uniformity);
/// P(d) of a Rosin–Rammler law.
double rosin_rammler_passing(const RosinRammler& rr, double d);
/// The size at which P(d) = p, p in [0, 1): d′ (−ln(1 − p))^(1/n).
double rosin_rammler_size(const RosinRammler& rr, double p);

/// The classes of a sieve table: one per pair of consecutive apertures holding mass, sized at
/// the geometric mean √(a_k a_{k+1}) of its apertures (the midpoint on the logarithmic scale of
/// sieve series), with its mass fraction (classes holding none are left out). Throws InputError
/// naming the value for an empty table, fewer than two apertures, an aperture ≤ 0 or not above
/// the one before, both or neither of passing and retained, a count that does not match, a
/// fraction outside [0, 1] (passing) or < 0 (retained), a decreasing passing, passing not 0 at
/// the first or not 1 at the last aperture, or nothing retained at all.
std::vector<SizeClassShare> sieve_classes(const SieveTable& table);

/// The classes of a Rosin–Rammler law truncated to [d_min, d_max]: `classes` classes of equal
/// mass 1/K between P_lo = P(d_min) and P_hi = P(d_max), class k (0-based) sized at its own
/// mass median, the size where P = P_lo + (P_hi − P_lo)(k + ½)/K. Throws InputError naming the
/// value for d′ ≤ 0, n ≤ 0, d_min < 0, d_max ≤ d_min, classes < 1 or a range holding no mass.
std::vector<SizeClassShare> rosin_rammler_classes(const RosinRammler& rr);

}  // namespace chutewear
