// SPDX-License-Identifier: MIT
#include "dem/factory.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "core/error.hpp"
#include "dem/fill.hpp"
#include "dem/random_orientation.hpp"

namespace chutewear {
namespace {

std::string num(double v, int precision = 6) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string label(const FactorySpec& spec) {
  return spec.name.empty() ? std::string("factory") : "factory '" + spec.name + "'";
}

/// Spheres hashed into cubic cells of edge h ≥ the largest possible contact distance, so a
/// candidate can overlap only spheres in the 27 cells around its own.
class SphereGrid {
 public:
  SphereGrid(const Vec3& origin, double h) : origin_(origin), h_(h) {}

  void add(const Vec3& x, double r) {
    cells_[key(cell(x))].push_back(static_cast<std::uint32_t>(x_.size()));
    x_.push_back(x);
    r_.push_back(r);
  }

  /// True when the sphere (c, r) comes closer than `gap` to a stored sphere.
  bool overlaps(const Vec3& c, double r, double gap) const {
    const auto k = cell(c);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find(key({k[0] + dx, k[1] + dy, k[2] + dz}));
          if (it == cells_.end()) continue;
          for (std::uint32_t j : it->second) {
            const double d = r + r_[j] + gap;
            if (norm2(c - x_[j]) < d * d) return true;
          }
        }
    return false;
  }

 private:
  std::array<std::int64_t, 3> cell(const Vec3& x) const {
    return {static_cast<std::int64_t>(std::floor((x.x - origin_.x) / h_)),
            static_cast<std::int64_t>(std::floor((x.y - origin_.y) / h_)),
            static_cast<std::int64_t>(std::floor((x.z - origin_.z) / h_))};
  }
  static std::uint64_t key(const std::array<std::int64_t, 3>& k) {
    // 21 bits per axis, offset so small negative indices stay distinct; an index outside the
    // range would only alias another cell, which costs distance checks, never correctness.
    constexpr std::int64_t off = 1 << 20, mask = (1 << 21) - 1;
    return static_cast<std::uint64_t>((k[0] + off) & mask) |
           (static_cast<std::uint64_t>((k[1] + off) & mask) << 21) |
           (static_cast<std::uint64_t>((k[2] + off) & mask) << 42);
  }

  Vec3 origin_;
  double h_;
  std::vector<Vec3> x_;
  std::vector<double> r_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

FactorySpec validated(FactorySpec spec) {
  const std::string what = label(spec);
  if (!spec.count && !spec.mass_rate) throw InputError(what + ": give count, mass_rate or both");
  if (spec.count && *spec.count == 0) throw InputError(what + ": count must be ≥ 1, got 0");
  if (spec.mass_rate && (!std::isfinite(*spec.mass_rate) || !(*spec.mass_rate > 0.0)))
    throw InputError(what + ": mass_rate must be > 0 kg/s, got " + num(*spec.mass_rate));
  if (!std::isfinite(spec.start_time))
    throw InputError(what + ": start_time must be finite, got " + num(spec.start_time));
  if (spec.end_time && (!std::isfinite(*spec.end_time) || !(*spec.end_time > spec.start_time)))
    throw InputError(what + ": end_time (" + num(*spec.end_time) +
                     " s) must be finite and after start_time (" + num(spec.start_time) + " s)");
  if (!std::isfinite(spec.insert_every) || spec.insert_every < 0.0)
    throw InputError(what + ": insert_every must be ≥ 0 s, got " + num(spec.insert_every));
  if (!finite(spec.velocity)) throw InputError(what + ": velocity must be finite");
  if (!finite(spec.velocity_spread) || spec.velocity_spread.x < 0.0 ||
      spec.velocity_spread.y < 0.0 || spec.velocity_spread.z < 0.0)
    throw InputError(what + ": velocity_spread must be finite and ≥ 0 m/s in every component");
  if (!std::isfinite(spec.clearance) || spec.clearance < 0.0)
    throw InputError(what + ": clearance must be ≥ 0 m, got " + num(spec.clearance));
  if (spec.max_attempts == 0) throw InputError(what + ": max_attempts must be ≥ 1");
  return spec;
}

}  // namespace

ParticleFactory::ParticleFactory(FactorySpec spec)
    : spec_(validated(std::move(spec))), sampler_(spec_.sizes, spec_.density, label(spec_)) {
  validate_region(spec_.region, sampler_.max_radius(), label(spec_));
  state_.rng = spec_.seed;
  state_.next = sampler_.draw(state_.rng);
}

double ParticleFactory::mass_due(double time) const {
  if (!spec_.mass_rate) return 0.0;
  const double t = spec_.end_time ? std::min(time, *spec_.end_time) : time;
  return t > spec_.start_time ? *spec_.mass_rate * (t - spec_.start_time) : 0.0;
}

double ParticleFactory::achieved_rate(double time) const {
  const double t = spec_.end_time ? std::min(time, *spec_.end_time) : time;
  return t > spec_.start_time ? state_.placed_mass / (t - spec_.start_time) : 0.0;
}

bool ParticleFactory::reached(double time, double t_event) const {
  // A time summed from many steps may land a rounding error short of an event time.
  const double tol = 1e-9 * spec_.insert_every + 1e-12 * std::max(1.0, std::abs(t_event));
  return time >= t_event - tol;
}

bool ParticleFactory::is_due(double time) const {
  if (state_.finished || !reached(time, spec_.start_time)) return false;
  if (spec_.end_time && reached(time, *spec_.end_time)) return true;  // the closing event
  if (spec_.insert_every <= 0.0) return true;
  return reached(time,
                 spec_.start_time + static_cast<double>(state_.next_event) * spec_.insert_every);
}

bool ParticleFactory::wants_more(double due_mass) const {
  if (spec_.count && state_.placed_count >= *spec_.count) return false;
  if (!spec_.mass_rate) return true;
  // Place the next particle once the budget covers half of it: the placed mass then stays
  // within half a particle of mass_rate × elapsed time, ahead or behind (rounding, not lag).
  return due_mass - state_.placed_mass >= 0.5 * state_.next.mass;
}

InsertionBatch ParticleFactory::insert(double time, std::span<const Vec3> existing_x,
                                       std::span<const double> existing_r,
                                       const WallOverlapTest& overlaps_walls,
                                       const StopTest& stop_requested) {
  InsertionBatch batch;
  if (!is_due(time)) return batch;
  const FactoryState before = state_;  // restored when the event is cancelled
  if (existing_x.size() != existing_r.size())
    throw RunError(label(spec_) + ": existing_x and existing_r differ in length");
  const double due = mass_due(time);

  if (wants_more(due)) {
    // 1. Only spheres that can reach into the region matter: keep those whose centre lies
    //    within r_i + r_max + clearance of the region's bounding box.
    const double r_new = sampler_.max_radius();
    const double gap = spec_.clearance;
    const Box bounds = region_bounds(spec_.region);
    std::vector<std::uint32_t> near;
    double r_near = 0.0;
    for (std::size_t i = 0; i < existing_x.size(); ++i) {
      const double m = existing_r[i] + r_new + gap;
      const Vec3& p = existing_x[i];
      if (p.x < bounds.min.x - m || p.x > bounds.max.x + m || p.y < bounds.min.y - m ||
          p.y > bounds.max.y + m || p.z < bounds.min.z - m || p.z > bounds.max.z + m)
        continue;
      near.push_back(static_cast<std::uint32_t>(i));
      r_near = std::max(r_near, existing_r[i]);
    }
    // 2. Cell edge = the largest contact distance, new–existing or new–new.
    SphereGrid grid(bounds.min, std::max(r_new + r_near, 2.0 * r_new) + gap);
    for (std::uint32_t i : near) grid.add(existing_x[i], existing_r[i]);

    // 3. Random sequential addition: try positions for the particle drawn ahead; on success
    //    draw the next one. A failure ends the event and leaves that particle next in line, so
    //    large particles are not skipped in favour of small ones when space is short.
    while (wants_more(due)) {
      const ParticleDraw& p = state_.next;
      bool placed = false;
      Vec3 c;
      for (std::uint32_t a = 0; a < spec_.max_attempts && !placed; ++a) {
        if (stop_requested && stop_requested()) {
          state_ = before;
          InsertionBatch cancelled;
          cancelled.cancelled = true;
          return cancelled;
        }
        ++batch.attempts;
        c = sample_centre(spec_.region, p.radius, state_.rng);
        placed = !grid.overlaps(c, p.radius, gap) &&
                 !(overlaps_walls && overlaps_walls(c, p.radius + gap));
      }
      if (!placed) {
        batch.shortfall = true;
        break;
      }
      Insertion ins;
      ins.position = c;
      ins.orientation = random_orientation(state_.rng);
      ins.velocity = spec_.velocity;
      for (int d = 0; d < 3; ++d)
        ins.velocity[d] += spec_.velocity_spread[d] * (2.0 * uniform01(state_.rng) - 1.0);
      ins.radius = p.radius;
      ins.mass = p.mass;
      ins.template_index = p.template_index;
      ins.material = spec_.material;
      grid.add(c, p.radius);
      batch.mass += p.mass;
      state_.placed_mass += p.mass;
      ++state_.placed_count;
      batch.particles.push_back(ins);
      state_.next = sampler_.draw(state_.rng);
    }
  }

  // 4. Bookkeeping and the next event.
  ++state_.events;
  state_.attempts += batch.attempts;
  if (batch.shortfall) {
    if (state_.shortfall_events == 0) state_.first_shortfall_time = time;
    ++state_.shortfall_events;
  }
  const bool count_done = spec_.count && state_.placed_count >= *spec_.count;
  if (count_done || (spec_.end_time && reached(time, *spec_.end_time))) state_.finished = true;
  if (spec_.insert_every > 0.0) {
    const double k = std::floor((time - spec_.start_time) / spec_.insert_every + 1e-9) + 1.0;
    state_.next_event =
        std::max<std::uint64_t>(state_.next_event + 1, static_cast<std::uint64_t>(k));
  }
  return batch;
}

std::string ParticleFactory::shortfall_message(double time) const {
  if (!has_shortfall()) return {};
  const std::string what = label(spec_);
  const bool owed = spec_.count && !spec_.mass_rate ? state_.placed_count < *spec_.count
                                                    : mass_budget(time) >= 0.5 * state_.next.mass;
  if (!owed)
    return what + " fell short at " + std::to_string(state_.shortfall_events) + " of " +
           std::to_string(state_.events) + " insertion events (the first at " +
           num(state_.first_shortfall_time) +
           " s) and caught up later: the feed was uneven — enlarge the region or lower the rate";
  if (spec_.mass_rate) {
    const double t = spec_.end_time ? std::min(time, *spec_.end_time) : time;
    return what + " placed " + num(achieved_rate(time), 3) + " kg/s of the requested " +
           num(*spec_.mass_rate, 3) + " kg/s over " + num(spec_.start_time) + "–" + num(t) +
           " s (" + std::to_string(state_.placed_count) + " particles, " +
           std::to_string(state_.shortfall_events) + " of " + std::to_string(state_.events) +
           " insertion events fell short, the first at " + num(state_.first_shortfall_time) +
           " s): region full — enlarge it or lower the rate";
  }
  return what + " placed " + std::to_string(state_.placed_count) + " of the requested " +
         std::to_string(*spec_.count) + " particles (" + std::to_string(state_.shortfall_events) +
         " of " + std::to_string(state_.events) +
         " insertion events fell short): region full — enlarge it or lower the count";
}

ParticleSpec sphere_spec(const Insertion& insertion) {
  ParticleSpec s;
  s.position = insertion.position;
  s.velocity = insertion.velocity;
  s.radius = insertion.radius;
  s.material = insertion.material;
  return s;
}

}  // namespace chutewear
