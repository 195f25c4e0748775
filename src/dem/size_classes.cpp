// SPDX-License-Identifier: MIT
#include "dem/size_classes.hpp"

#include <cmath>

#include "core/error.hpp"

namespace chutewear {
namespace {

std::string at(const char* key, std::size_t k, double v) {
  return std::string(key) + "[" + std::to_string(k) + "] = " + number_text(v);
}

// A passing value is a cumulative mass fraction in [0, 1]; a retained one any share ≥ 0 (the
// shares are normalised, so percentages work too).
void check_share(const char* key, std::size_t k, double v, bool cumulative) {
  if (!std::isfinite(v) || v < 0.0)
    throw InputError("sieve " + at(key, k, v) + " must be finite and ≥ 0");
  if (cumulative && v > 1.0)
    throw InputError("sieve " + at(key, k, v) +
                     " is above 1 (passing is a mass fraction in [0, 1], not percent)");
}

}  // namespace

double rosin_rammler_characteristic_from_d50(double d50, double uniformity) {
  return d50 / std::pow(std::log(2.0), 1.0 / uniformity);
}

double rosin_rammler_passing(const RosinRammler& rr, double d) {
  return -std::expm1(-std::pow(d / rr.characteristic_size, rr.uniformity));
}

double rosin_rammler_size(const RosinRammler& rr, double p) {
  return rr.characteristic_size * std::pow(-std::log1p(-p), 1.0 / rr.uniformity);
}

std::vector<SizeClassShare> sieve_classes(const SieveTable& t) {
  const std::vector<double>& a = t.aperture;
  if (a.empty()) throw InputError("the sieve table is empty (give aperture and passing)");
  if (a.size() < 2)
    throw InputError("the sieve table has one aperture; it needs at least two (one class)");
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (!std::isfinite(a[k]) || !(a[k] > 0.0))
      throw InputError("sieve " + at("aperture", k, a[k]) + " m must be > 0");
    if (k > 0 && !(a[k] > a[k - 1]))
      throw InputError("sieve " + at("aperture", k, a[k]) + " m is not above " +
                       at("aperture", k - 1, a[k - 1]) + " m (apertures must increase)");
  }
  if (t.passing.empty() == t.retained.empty())
    throw InputError("the sieve table needs exactly one of passing and retained");
  std::vector<double> share(a.size() - 1);
  if (!t.passing.empty()) {
    const std::vector<double>& p = t.passing;
    if (p.size() != a.size())
      throw InputError("the sieve table has " + std::to_string(a.size()) + " apertures but " +
                       std::to_string(p.size()) + " passing values (one per aperture)");
    for (std::size_t k = 0; k < p.size(); ++k) {
      check_share("passing", k, p[k], true);
      if (k > 0 && p[k] < p[k - 1])
        throw InputError("sieve " + at("passing", k, p[k]) + " is below " +
                         at("passing", k - 1, p[k - 1]) +
                         " (the cumulative mass passing cannot decrease)");
    }
    if (p.front() != 0.0)
      throw InputError("sieve " + at("passing", 0, p.front()) +
                       " must be 0: the smallest aperture bounds the smallest class (add a "
                       "smaller aperture for the fines)");
    if (p.back() != 1.0)
      throw InputError("sieve " + at("passing", p.size() - 1, p.back()) +
                       " must be 1: everything passes the largest aperture");
    for (std::size_t k = 0; k + 1 < p.size(); ++k) share[k] = p[k + 1] - p[k];
  } else {
    const std::vector<double>& r = t.retained;
    if (r.size() + 1 != a.size())
      throw InputError("the sieve table has " + std::to_string(a.size()) + " apertures but " +
                       std::to_string(r.size()) +
                       " retained values (one per class: " + std::to_string(a.size() - 1) + ")");
    double total = 0.0;
    for (std::size_t k = 0; k < r.size(); ++k) {
      check_share("retained", k, r[k], false);
      total += r[k];
    }
    if (!(total > 0.0)) throw InputError("the sieve table retains nothing (all retained are 0)");
    for (std::size_t k = 0; k < r.size(); ++k) share[k] = r[k] / total;
  }
  std::vector<SizeClassShare> out;
  for (std::size_t k = 0; k < share.size(); ++k)
    if (share[k] > 0.0) out.push_back({std::sqrt(a[k] * a[k + 1]), share[k]});
  return out;
}

std::vector<SizeClassShare> rosin_rammler_classes(const RosinRammler& rr) {
  const auto bad = [](const std::string& what, double v, const char* rule) {
    throw InputError("Rosin–Rammler " + what + " = " + number_text(v) + " " + rule);
  };
  if (!std::isfinite(rr.characteristic_size) || !(rr.characteristic_size > 0.0))
    bad("characteristic size d'", rr.characteristic_size, "m must be > 0");
  if (!std::isfinite(rr.uniformity) || !(rr.uniformity > 0.0))
    bad("uniformity n", rr.uniformity, "must be > 0");
  if (!std::isfinite(rr.d_min) || rr.d_min < 0.0) bad("d_min", rr.d_min, "m must be ≥ 0");
  if (!std::isfinite(rr.d_max) || !(rr.d_max > rr.d_min))
    bad("d_max", rr.d_max, ("m must be above d_min = " + number_text(rr.d_min) + " m").c_str());
  if (rr.classes < 1) bad("classes", rr.classes, "must be ≥ 1");
  const double lo = rosin_rammler_passing(rr, rr.d_min), hi = rosin_rammler_passing(rr, rr.d_max);
  if (!(hi > lo))
    throw InputError("Rosin–Rammler: [d_min, d_max] = [" + number_text(rr.d_min) + ", " +
                     number_text(rr.d_max) +
                     "] m holds no mass (d' = " + number_text(rr.characteristic_size) +
                     " m, n = " + number_text(rr.uniformity) + ")");
  std::vector<SizeClassShare> out;
  for (int k = 0; k < rr.classes; ++k)
    out.push_back(
        {rosin_rammler_size(rr, lo + (hi - lo) * (k + 0.5) / rr.classes), 1.0 / rr.classes});
  return out;
}

}  // namespace chutewear
