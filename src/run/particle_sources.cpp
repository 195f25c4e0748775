// SPDX-License-Identifier: MIT
#include "run/particle_sources.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

#include "dem/bodies.hpp"
#include "dem/region_walls.hpp"
#include "io/json_units.hpp"

namespace chutewear {

ParticleSources::ParticleSources(const Case& c)
    : outflows_(c.outflows),
      clumps_(c.factory_clumps),
      warned_(c.factories.size(), 0),
      outflow_interval_(c.outflow_interval) {
  for (const FactorySpec& s : c.factories) factories_.emplace_back(s);
}

namespace {

bool within(const Box& b, const Vec3& x, double margin) {
  for (int d = 0; d < 3; ++d)
    if (x[d] < b.min[d] - margin || x[d] > b.max[d] + margin) return false;
  return true;
}

}  // namespace

bool ParticleSources::apply(Solver& solver, World& world, Diagnostics& diag,
                            const StopTest& stop_requested, Domain* domain) {
  const double t = solver.time();
  Particles& p = world.particles;
  const std::size_t n_start = p.size();
  bool added = false;
  std::vector<Vec3> near_x;
  std::vector<double> near_r;
  for (std::size_t f = 0; f < factories_.size(); ++f) {
    ParticleFactory& factory = factories_[f];
    if (!factory.is_due(t)) continue;
    std::span<const Vec3> existing_x = p.x;
    std::span<const double> existing_r = p.radius;
    if (domain) {
      // The spheres the factory looks at (centre within r_i + r_new + clearance of its region;
      // the halo bounds r_i), gathered from their owners, and this call's newcomers, which
      // every rank holds alike: the same set on every rank and the same as the serial run's.
      const Box bounds = region_bounds(factory.spec().region);
      const double margin =
          domain->halo() + factory.sizes().max_radius() + factory.spec().clearance;
      near_x.clear();
      near_r.clear();
      for (const SphereState& s : domain->all_owned(p, world.bodies, [&](std::size_t i) {
             return i < n_start && within(bounds, p.x[i], margin);
           })) {
        near_x.push_back(s.x);
        near_r.push_back(s.radius);
      }
      near_x.insert(near_x.end(), p.x.begin() + static_cast<std::ptrdiff_t>(n_start), p.x.end());
      near_r.insert(near_r.end(), p.radius.begin() + static_cast<std::ptrdiff_t>(n_start),
                    p.radius.end());
      existing_x = near_x;
      existing_r = near_r;
    }
    const RegionWalls walls(world, t, region_bounds(factory.spec().region),
                            factory.sizes().max_radius() + factory.spec().clearance);
    const InsertionBatch batch = factory.insert(
        t, existing_x, existing_r, [&](const Vec3& c, double r) { return walls.overlaps(c, r); },
        stop_requested);
    if (batch.cancelled) {
      if (added) solver.on_particles_added();  // the earlier factories' particles
      return false;
    }
    for (const Insertion& ins : batch.particles) {
      if (!clumps_[f]) {
        p.add(sphere_spec(ins), factory.spec().density);
        continue;
      }
      const auto& o = ins.orientation;
      add_clump(world.bodies, p, world.clump_templates[ins.template_index], ins.template_index,
                ins.position, Quaternion{o[0], o[1], o[2], o[3]}, ins.velocity, {}, ins.material,
                factory.spec().density);
    }
    state_.fed_count += batch.particles.size();
    state_.fed_mass += batch.mass;
    added = added || !batch.particles.empty();
    if (batch.shortfall && !warned_[f]) {
      warned_[f] = 1;
      diag.warn(factory.shortfall_message(t));
    }
  }
  if (added) solver.on_particles_added();
  if (outflows_.empty() || t < static_cast<double>(state_.next_outflow_check) * outflow_interval_ -
                                   0.5 * solver.settings().dt)
    return true;
  ++state_.next_outflow_check;
  remove_outflows(solver, world, domain);
  return true;
}

std::vector<std::uint32_t> ParticleSources::collect_outflows(std::span<const Vec3> x,
                                                             std::span<const double> mass) {
  std::vector<std::uint32_t> doomed;
  for (OutflowRegion& o : outflows_) {
    const OutflowBatch b = o.collect(x, mass);
    doomed.insert(doomed.end(), b.indices.begin(), b.indices.end());
  }
  // A particle inside two regions is counted by both regions' totals but deleted once.
  std::sort(doomed.begin(), doomed.end());
  doomed.erase(std::unique(doomed.begin(), doomed.end()), doomed.end());
  return doomed;
}

void ParticleSources::remove_outflows(Solver& solver, World& world, Domain* domain) {
  Particles& p = world.particles;
  if (domain) {
    // The spheres some region takes, gathered from their owners in key order (the serial
    // storage order): the regions count and sum them as the serial run does, on every rank.
    const std::vector<SphereState> taken = domain->all_owned(p, world.bodies, [&](std::size_t i) {
      return std::any_of(outflows_.begin(), outflows_.end(),
                         [&](const OutflowRegion& o) { return o.takes(p.x[i]); });
    });
    std::vector<Vec3> x;
    std::vector<double> mass;
    for (const SphereState& s : taken) {
      x.push_back(s.x);
      mass.push_back(s.mass);
    }
    const std::vector<std::uint32_t> doomed = collect_outflows(x, mass);
    if (doomed.empty()) return;
    // A clump leaves whole when one of its sub-spheres does: the units taken, each named by
    // the key of its first sphere (ascending, as the serial run counts them), with its mass (a
    // sub-sphere carries its clump's).
    std::vector<std::uint64_t> units;
    for (const std::uint32_t d : doomed) {
      const SphereState& s = taken[d];
      const std::uint64_t first = s.key - (s.sub == kFreeBody ? 0 : s.sub);
      if (!units.empty() && units.back() == first) continue;
      units.push_back(first);
      state_.removed_mass += s.mass;
      ++state_.removed_count;
    }
    // Every local copy of their spheres, owned or ghost (both lists ascend).
    std::vector<std::uint32_t> local;
    for (std::size_t i = 0, k = 0; i < domain->key.size() && k < units.size(); ++i) {
      const std::uint64_t first = domain->key[i] - (i - unit_of(p, world.bodies, i).first);
      while (k < units.size() && units[k] < first) ++k;
      if (k < units.size() && units[k] == first) local.push_back(static_cast<std::uint32_t>(i));
    }
    solver.remove_particles(local);
    return;
  }
  std::vector<std::uint32_t> doomed = collect_outflows(p.x, p.mass);
  if (doomed.empty()) return;
  // A clump leaves whole when one of its sub-spheres does.
  doomed = whole_clumps(doomed, world.bodies, p);
  for (std::uint32_t i : doomed) {
    const std::uint32_t b = p.body[i];
    if (b == kFreeBody) {
      state_.removed_mass += p.mass[i];
      ++state_.removed_count;
    } else if (world.bodies.first[b] == i) {  // each clump once, at its first sub-sphere
      state_.removed_mass += world.bodies.mass[b];
      ++state_.removed_count;
    }
  }
  solver.remove_particles(doomed);
}

const SourcesState& ParticleSources::state() {
  state_.factories.clear();
  for (const ParticleFactory& f : factories_) state_.factories.push_back(f.state());
  state_.outflows.clear();
  for (const OutflowRegion& o : outflows_) state_.outflows.push_back(o.state());
  return state_;
}

void ParticleSources::restore(const SourcesState& state) {
  state_ = state;
  for (std::size_t f = 0; f < factories_.size() && f < state.factories.size(); ++f) {
    factories_[f].set_state(state.factories[f]);
    warned_[f] = state.factories[f].shortfall_events > 0;  // warned before the stop
  }
  for (std::size_t o = 0; o < outflows_.size() && o < state.outflows.size(); ++o)
    outflows_[o].set_state(state.outflows[o]);
}

nlohmann::json ParticleSources::summary(double time, Diagnostics& diag) const {
  using nlohmann::json;
  json out = {{"fed_particles", state_.fed_count},
              {"fed_mass", with_unit(state_.fed_mass, "kg")},
              {"removed_particles", state_.removed_count},
              {"removed_mass", with_unit(state_.removed_mass, "kg")},
              {"factories", json::array()}};
  for (const ParticleFactory& f : factories_) {
    if (f.has_shortfall()) diag.warn(f.shortfall_message(time));
    out["factories"].push_back(
        {{"name", f.spec().name},
         {"placed_particles", f.state().placed_count},
         {"placed_mass", with_unit(f.state().placed_mass, "kg")},
         {"achieved_rate", with_unit(f.achieved_rate(time), "kg/s")},
         {"target_rate", with_unit(f.spec().mass_rate.value_or(0.0), "kg/s")},
         {"shortfall", f.has_shortfall()}});
  }
  return out;
}

World with_factory_samples(const Case& c) {
  World w = c.world;
  for (std::size_t k = 0; k < c.factories.size(); ++k) {
    const FactorySpec& f = c.factories[k];
    const SizeSampler sampler(f.sizes, f.density, f.name);
    const double r_min = smallest_contact_radius(c, k);
    Vec3 top;
    if (const auto* b = std::get_if<Box>(&f.region))
      top = {0.5 * (b->min.x + b->max.x), 0.5 * (b->min.y + b->max.y), b->max.z};
    else {
      const auto& cy = std::get<CylinderRegion>(f.region);
      top = {cy.centre_x, cy.centre_y, cy.z_max};
    }
    // The fastest insertion: each component at its largest magnitude.
    const Vec3 v{std::abs(f.velocity.x) + f.velocity_spread.x,
                 std::abs(f.velocity.y) + f.velocity_spread.y,
                 std::abs(f.velocity.z) + f.velocity_spread.z};
    for (double r : {r_min, sampler.max_radius()})
      w.particles.add(ParticleSpec{top, v, {}, r, f.material}, f.density);
  }
  return w;
}

}  // namespace chutewear
