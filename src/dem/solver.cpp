// SPDX-License-Identifier: MIT
#include "dem/solver.hpp"

#include <cstddef>

namespace chutewear {

Solver::Solver(World& world, SolverSettings settings) : world_(world), settings_(settings) {
  wall_history_.assign(world_.walls.size() * world_.particles.size(), ContactHistory{});
  wall_touching_.assign(wall_history_.size(), 0);
  rebuild_neighbors();
  // The initial forces must not advance the springs: the first step's evaluation adds the
  // tangential displacement of that step, and no time has passed yet.
  compute_forces(0.0);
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
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      std::uint32_t a = list_.row_start[i];
      const std::uint32_t a_end = list_.row_start[i + 1];
      for (std::uint32_t b = fresh.row_start[i]; b < fresh.row_start[i + 1]; ++b) {
        while (a < a_end && list_.partner[a] < fresh.partner[b]) ++a;
        if (a < a_end && list_.partner[a] == fresh.partner[b]) {
          history[b] = pair_history_[a];
          touching[b] = pair_touching_[a];
        }
      }
    }
  }
  list_ = std::move(fresh);
  pair_history_ = std::move(history);
  pair_touching_ = std::move(touching);
  pair_share_.resize(list_.pair_count());
  ++rebuilds_;
}

void Solver::step() {
  Particles& p = world_.particles;
  const double dt = settings_.dt;
  const double half_dt = 0.5 * dt;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    p.v[i] += (half_dt * p.inv_mass[i]) * p.force[i];
    p.omega[i] += (half_dt * p.inv_inertia[i]) * p.torque[i];
    p.x[i] += dt * p.v[i];
  }
  if (neighbor_list_outdated(p.x, list_)) rebuild_neighbors();
  compute_forces(dt);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    p.v[i] += (half_dt * p.inv_mass[i]) * p.force[i];
    p.omega[i] += (half_dt * p.inv_inertia[i]) * p.torque[i];
  }
  time_ += dt;
  ++steps_;
}

void Solver::compute_forces(double spring_dt) {
  std::visit(
      [this, spring_dt](const auto& rolling) { own_contacts(rolling, spring_dt); },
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
#pragma omp parallel for schedule(static) reduction(+ : touching, wall_touching)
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
        if (pair_touching_[k]) {
          pair_touching_[k] = 0;
          pair_history_[k] = ContactHistory{};
        }
        continue;
      }
      pair_touching_[k] = 1;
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
      c.v_rel = (p.v[i] + cross(c.omega_i, -c.lever_i * c.n)) -
                (p.v[j] + cross(c.omega_j, c.lever_j * c.n));
      if constexpr (Rolling::needs_inertia) {
        // Ai et al. (2011): Ir = 1.4 (mi Ri² · mj Rj²) / (mi Ri² + mj Rj²) (PHYSICS.md A5).
        const double ai = p.mass[i] * ri * ri, aj = p.mass[j] * rj * rj;
        c.rolling_inertia = 1.4 * ai * aj / (ai + aj);
      }
      const ContactResult r = evaluate_contact(c, mt.pair(p.material[i], p.material[j]), opt,
                                               rolling, dt, pair_history_[k]);
      f += r.force;
      t += r.torque_i;
      pair_share_[k] = PartnerShare{r.force, r.torque_j};
    }
    for (std::size_t w = 0; w < world_.walls.size(); ++w) {
      const PlaneWall& wall = world_.walls[w];
      const std::size_t slot = w * n_particles + i;
      const WallContactPoint wc = wall.contact(xi, ri);
      if (wc.overlap <= 0.0) {
        if (wall_touching_[slot]) {
          wall_touching_[slot] = 0;
          wall_history_[slot] = ContactHistory{};
        }
        continue;
      }
      wall_touching_[slot] = 1;
      ++wall_touching;
      ContactFrame c;
      c.n = wc.normal;
      c.overlap = wc.overlap;
      c.r_eff = ri;
      c.m_eff = p.mass[i];
      c.lever_i = ri - 0.5 * wc.overlap;
      c.omega_i = p.omega[i];
      c.v_rel = p.v[i] + cross(c.omega_i, -c.lever_i * c.n) - wc.wall_velocity;
      if constexpr (Rolling::needs_inertia) c.rolling_inertia = 1.4 * p.mass[i] * ri * ri;
      const ContactResult r = evaluate_contact(c, mt.pair(p.material[i], wall.material), opt,
                                               rolling, dt, wall_history_[slot]);
      f += r.force;
      t += r.torque_i;
    }
    p.force[i] = f;
    p.torque[i] = t;
  }
  counts_.particle_particle = touching;
  counts_.particle_wall = wall_touching;
}

// Pass 2, per particle: gravity and the shares of the pairs in which it is the partner, in the
// transposed list's order (fixed, so the sum does not depend on the thread count).
void Solver::gather_partner_shares() {
  Particles& p = world_.particles;
  const Vec3 g = world_.gravity;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    Vec3 f = p.force[i] + p.mass[i] * g;
    Vec3 t = p.torque[i];
    for (std::uint32_t s = list_.in_start[i]; s < list_.in_start[i + 1]; ++s) {
      const std::uint32_t k = list_.in_pair[s];
      if (!pair_touching_[k]) continue;
      f -= pair_share_[k].force;
      t += pair_share_[k].torque;
    }
    p.force[i] = f;
    p.torque[i] = t;
  }
}

}  // namespace chutewear
