// SPDX-License-Identifier: MIT
#include "dem/solver.hpp"

#include <cstddef>

#include "core/error.hpp"
#include "dem/parallel.hpp"

namespace chutewear {

Solver::Solver(World& world, SolverSettings settings) : world_(world), settings_(settings) {
  state_.wall_history.assign(world_.walls.size() * world_.particles.size(), ContactHistory{});
  state_.wall_touching.assign(state_.wall_history.size(), 0);
  rebuild_neighbors();
  // The initial forces must not advance the springs: the first step's evaluation adds the
  // tangential displacement of that step, and no time has passed yet.
  compute_forces(0.0);
}

Solver::Solver(World& world, SolverSettings settings, SolverState state,
               const std::vector<Vec3>& neighbor_positions)
    : world_(world), settings_(settings), state_(std::move(state)) {
  const Particles& p = world_.particles;
  if (neighbor_positions.size() != p.size())
    throw RunError("checkpoint: neighbour positions do not match the particle count");
  build_neighbor_list(neighbor_positions, p.radius, settings_.skin, list_);
  const std::size_t pairs = list_.pair_count(), walls = world_.walls.size() * p.size();
  if (state_.pair_touching.size() != pairs || state_.pair_history.size() != pairs ||
      state_.pair_share.size() != pairs || state_.wall_touching.size() != walls ||
      state_.wall_history.size() != walls)
    throw RunError("checkpoint: contact state does not match the neighbour list or the walls");
}

void Solver::rebuild_neighbors() {
  const Particles& p = world_.particles;
  NeighborList fresh;
  build_neighbor_list(p.x, p.radius, settings_.skin, fresh);
  // Carry the history of pairs present in both lists over (rows are sorted by partner, so a
  // merge per row finds them); new pairs start with an empty history.
  std::vector<ContactHistory> history(fresh.pair_count());
  std::vector<std::uint8_t> touching(fresh.pair_count(), 0);
  if (!list_.row_start.empty()) {
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static) if (n > kMinParallel)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      std::uint32_t a = list_.row_start[i];
      const std::uint32_t a_end = list_.row_start[i + 1];
      for (std::uint32_t b = fresh.row_start[i]; b < fresh.row_start[i + 1]; ++b) {
        while (a < a_end && list_.partner[a] < fresh.partner[b]) ++a;
        if (a < a_end && list_.partner[a] == fresh.partner[b]) {
          history[b] = state_.pair_history[a];
          touching[b] = state_.pair_touching[a];
        }
      }
    }
  }
  list_ = std::move(fresh);
  state_.pair_history = std::move(history);
  state_.pair_touching = std::move(touching);
  // Shares are rewritten for every touching pair before they are read: drop the old ones first
  // instead of copying them into a grown array (lower peak memory).
  std::vector<PartnerShare>().swap(state_.pair_share);
  state_.pair_share.resize(list_.pair_count());
  ++state_.rebuilds;
}

void Solver::step() {
  Particles& p = world_.particles;
  const double dt = settings_.dt;
  const double half_dt = 0.5 * dt;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static) if (n > kMinParallel)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    p.v[i] += (half_dt * p.inv_mass[i]) * p.force[i];
    p.omega[i] += (half_dt * p.inv_inertia[i]) * p.torque[i];
    p.x[i] += dt * p.v[i];
  }
  if (neighbor_list_outdated(p.x, list_)) rebuild_neighbors();
  compute_forces(dt);
#pragma omp parallel for schedule(static) if (n > kMinParallel)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    p.v[i] += (half_dt * p.inv_mass[i]) * p.force[i];
    p.omega[i] += (half_dt * p.inv_inertia[i]) * p.torque[i];
  }
  state_.time += dt;
  ++state_.steps;
}

void Solver::compute_forces(double spring_dt) {
  std::visit([this, spring_dt](const auto& rolling) { own_contacts(rolling, spring_dt); },
             world_.rolling);
  gather_partner_shares();
}

// Pass 1, per particle i: its own half-list row (one evaluation per touching pair, the share
// of partner j stored in the entry) and its walls. Writes only i's force and torque.
template <class Rolling>
void Solver::own_contacts(const Rolling& rolling, double dt) {
  Particles& p = world_.particles;
  const MaterialTable& mt = world_.materials;
  const ContactOptions opt = world_.contact;
  const std::size_t n_particles = p.size();
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(n_particles);
  std::uint64_t touching = 0, wall_touching = 0;
  if constexpr (Rolling::needs_spin_axis) {
    // One square root per body per step instead of two per contact.
    spin_axis_.resize(n_particles);
#pragma omp parallel for schedule(static) if (n > kMinParallel)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const double w = norm(p.omega[i]);
      spin_axis_[i] = w > 0.0 ? p.omega[i] * (1.0 / w) : Vec3{};
    }
  }
#pragma omp parallel for schedule(static) reduction(+ : touching, wall_touching) \
    if (n > kMinParallel)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const Vec3 xi = p.x[i];
    const double ri = p.radius[i];
    Vec3 f{}, t{};
    for (std::uint32_t k = list_.row_start[i]; k < list_.row_start[i + 1]; ++k) {
      const std::uint32_t j = list_.partner[k];
      const Vec3 d = xi - p.x[j];
      const double dist2 = norm2(d);
      const double rj = p.radius[j];
      const double r_sum = ri + rj;
      if (dist2 >= r_sum * r_sum) {
        if (state_.pair_touching[k]) {
          state_.pair_touching[k] = 0;
          state_.pair_history[k] = ContactHistory{};
        }
        continue;
      }
      state_.pair_touching[k] = 1;
      ++touching;
      const double dist = std::sqrt(dist2);
      ContactFrame c;
      c.n = d * (1.0 / dist);
      c.overlap = r_sum - dist;
      c.r_eff = ri * rj / r_sum;
      c.m_eff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
      // Contact point in the middle of the overlap (PHYSICS.md A4: cri = ri − δ/2).
      c.lever_i = ri - 0.5 * c.overlap;
      c.lever_j = rj - 0.5 * c.overlap;
      c.omega_i = p.omega[i];
      c.omega_j = p.omega[j];
      if constexpr (Rolling::needs_spin_axis) {
        c.spin_axis_i = spin_axis_[i];
        c.spin_axis_j = spin_axis_[j];
      }
      c.v_rel = (p.v[i] + cross(c.omega_i, -c.lever_i * c.n)) -
                (p.v[j] + cross(c.omega_j, c.lever_j * c.n));
      if constexpr (Rolling::needs_inertia) {
        // Ai et al. (2011): Ir = 1.4 (mi Ri² · mj Rj²) / (mi Ri² + mj Rj²) (PHYSICS.md A5).
        const double ai = p.mass[i] * ri * ri, aj = p.mass[j] * rj * rj;
        c.rolling_inertia = 1.4 * ai * aj / (ai + aj);
      }
      const ContactResult r = evaluate_contact(c, mt.pair(p.material[i], p.material[j]), opt,
                                               rolling, dt, state_.pair_history[k]);
      f += r.force;
      t += r.torque_i;
      state_.pair_share[k] = PartnerShare{r.force, r.torque_j};
    }
    for (std::size_t w = 0; w < world_.walls.size(); ++w) {
      const PlaneWall& wall = world_.walls[w];
      const std::size_t slot = w * n_particles + i;
      const WallContactPoint wc = wall.contact(xi, ri);
      if (wc.overlap <= 0.0) {
        if (state_.wall_touching[slot]) {
          state_.wall_touching[slot] = 0;
          state_.wall_history[slot] = ContactHistory{};
        }
        continue;
      }
      state_.wall_touching[slot] = 1;
      ++wall_touching;
      ContactFrame c;
      c.n = wc.normal;
      c.overlap = wc.overlap;
      c.r_eff = ri;
      c.m_eff = p.mass[i];
      c.lever_i = ri - 0.5 * wc.overlap;
      c.omega_i = p.omega[i];
      if constexpr (Rolling::needs_spin_axis) c.spin_axis_i = spin_axis_[i];
      c.v_rel = p.v[i] + cross(c.omega_i, -c.lever_i * c.n) - wc.wall_velocity;
      if constexpr (Rolling::needs_inertia) c.rolling_inertia = 1.4 * p.mass[i] * ri * ri;
      const ContactResult r = evaluate_contact(c, mt.pair(p.material[i], wall.material), opt,
                                               rolling, dt, state_.wall_history[slot]);
      f += r.force;
      t += r.torque_i;
    }
    p.force[i] = f;
    p.torque[i] = t;
  }
  state_.counts.particle_particle = touching;
  state_.counts.particle_wall = wall_touching;
}

// Pass 2, per particle: gravity and the shares of the pairs in which it is the partner, in the
// transposed list's order (fixed, so the sum does not depend on the thread count).
void Solver::gather_partner_shares() {
  Particles& p = world_.particles;
  const Vec3 g = world_.gravity;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static) if (n > kMinParallel)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    Vec3 f = p.force[i] + p.mass[i] * g;
    Vec3 t = p.torque[i];
    for (std::uint32_t s = list_.in_start[i]; s < list_.in_start[i + 1]; ++s) {
      const std::uint32_t k = list_.in_pair[s];
      if (!state_.pair_touching[k]) continue;
      f -= state_.pair_share[k].force;
      t += state_.pair_share[k].torque;
    }
    p.force[i] = f;
    p.torque[i] = t;
  }
}

}  // namespace chutewear
