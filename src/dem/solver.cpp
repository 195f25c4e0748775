// SPDX-License-Identifier: MIT
#include "dem/solver.hpp"

#include <omp.h>
#include <algorithm>
#include <bit>

#include <cmath>
#include <cstddef>
#include <optional>
#include <utility>

#include "core/error.hpp"
#include "dem/domain.hpp"
#include "dem/parallel.hpp"
#include "dem/rigid_body.hpp"
#include "geometry/sphere_triangle.hpp"

namespace chutewear {

double adaptive_skin(const SolverSettings& s, double max_speed) {
  if (!(s.max_skin > s.skin)) return s.skin;
  const double wanted = 2.0 * kStepsPerRebuild * max_speed * s.dt;
  double level = s.skin;
  while (level < wanted && level < s.max_skin) level *= std::sqrt(2.0);
  return std::min(level, s.max_skin);
}

Solver::Solver(World& world, SolverSettings settings, Domain* domain)
    : world_(world), settings_(settings), domain_(domain) {
  if (!world_.wear.resolved(world_.meshes.size())) resolve_wear(world_);
  state_.skin = state_.mesh_skin = settings_.skin;
  const bool rolling = has_rolling_spring(world_.rolling);
  state_.pair_springs.assign(0, rolling);
  state_.mesh_springs.assign(0, rolling);
  state_.wall_springs.assign(world_.walls.size() * world_.particles.size(), rolling);
  state_.wall_touching.assign(state_.wall_springs.size(), 0);
  for (std::size_t m = 0; m < world_.meshes.size(); ++m)
    state_.mesh_fields.emplace_back(world_.meshes[m].mesh().num_triangles(), world_.wear.kinds(m));
  rebuild_lists(true, true, state_.time);
  compute_forces(state_.time);
}

Solver::Solver(World& world, SolverSettings settings, SolverState state,
               const std::vector<Vec3>& neighbor_positions, Domain* domain)
    : world_(world), settings_(settings), domain_(domain), state_(std::move(state)) {
  if (!world_.wear.resolved(world_.meshes.size())) resolve_wear(world_);
  const Particles& p = world_.particles;
  if (neighbor_positions.size() != p.size())
    throw RunError("checkpoint: neighbour positions do not match the particle count");
  build_neighbor_list(neighbor_positions, p.radius, state_.skin, list_, p.body);
  // A checkpoint holds rolling springs exactly when the case's rolling model keeps them.
  const bool rolling = has_rolling_spring(world_.rolling);
  state_.pair_springs.keeps_rolling = state_.wall_springs.keeps_rolling =
      state_.mesh_springs.keeps_rolling = rolling;
  const std::size_t pairs = list_.pair_count(), walls = world_.walls.size() * p.size();
  if (state_.pair_touching.size() != pairs || !state_.pair_springs.fits(pairs) ||
      state_.wall_touching.size() != walls || !state_.wall_springs.fits(walls))
    throw RunError("checkpoint: contact state does not match the neighbour list or the walls");
  // The shares are not saved: pass 1 rewrites those of the touching pairs before they are read.
  state_.pair_share.assign(pairs, PartnerShare{});
  near_walls_.resize(p.size());
#pragma omp parallel num_threads(threads_for(p.size()))
  find_near_walls(list_.skin);
  const std::size_t candidates = state_.mesh_candidates.size();
  // Without meshes the candidate state stays empty.
  const std::size_t rows = world_.meshes.empty() ? 0 : p.size() + 1;
  bool meshes_fit = state_.mesh_fields.size() == world_.meshes.size() &&
                    state_.mesh_candidates.row_start.size() == rows &&
                    (rows == 0 || state_.mesh_candidates.row_start.back() == candidates) &&
                    state_.mesh_touching.size() == candidates &&
                    state_.mesh_springs.fits(candidates) &&
                    state_.mesh_x_at_build.size() == (rows == 0 ? 0 : p.size());
  for (std::size_t m = 0; meshes_fit && m < world_.meshes.size(); ++m) {
    const TriangleFields& f = state_.mesh_fields[m];
    const std::size_t n = world_.meshes[m].mesh().num_triangles();
    const WearKinds kinds = world_.wear.kinds(m);
    meshes_fit = f.size() == n && f.erosion_volume.size() == (kinds.finnie ? n : 0) &&
                 f.energy_wear_volume.size() == (kinds.energy ? n : 0);
  }
  for (const MeshTriangleRef& r : state_.mesh_candidates.ref)
    meshes_fit = meshes_fit && r.mesh < world_.meshes.size() &&
                 r.triangle < world_.meshes[r.mesh].mesh().num_triangles();
  if (!meshes_fit) throw RunError("checkpoint: mesh contact state does not match the meshes");
  mesh_records_.resize(candidates);
  index_candidates_by_triangle();
}

// The neighbour list (from the spheres' positions, after the spatial sort or the
// redistribution when due) and the mesh candidates, each with the history of what both the old
// and the new list hold carried over: the merges, the plane walls near each sphere and the
// candidates' search share one parallel region (each region's start and end a futex wake-up
// per thread under passive waiting).
void Solver::rebuild_lists(bool neighbors, bool meshes, double time) {
  meshes = meshes && !world_.meshes.empty();
  if (!neighbors && !meshes) return;
  const Particles& p = world_.particles;
  NeighborList fresh;
  ContactSprings springs;
  std::vector<std::uint8_t> touching;
  if (neighbors) {
    if (domain_)
      redistribute();
    else if (sort_due())
      sort_particles();
    if (settings_.max_skin > settings_.skin) {
      const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
      double v2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : v2) if (n > kMinParallel)
      for (std::ptrdiff_t i = 0; i < n; ++i) v2 = std::max(v2, norm2(p.v[i]));
      if (domain_) v2 = domain_->comm().max(v2);
      state_.skin = adaptive_skin(settings_, std::sqrt(v2));
    }
    // The merge below reads only the old rows and their state: the transpose, the build
    // positions and the shares (rewritten for every touching pair before they are read) go
    // first, so that they do not coexist with the new list (lower peak memory).
    std::vector<PartnerShare>().swap(state_.pair_share);
    std::vector<std::uint32_t>().swap(list_.in_start);
    std::vector<std::uint32_t>().swap(list_.share_slot);
    std::vector<Vec3>().swap(list_.x_at_build);
    build_neighbor_list(p.x, p.radius, state_.skin, fresh, p.body);
    // Pairs present in both lists keep their history (rows are sorted by partner, so a merge
    // per row finds them); new pairs start with an empty one.
    springs.assign(fresh.pair_count(), state_.pair_springs.keeps_rolling);
    touching.assign(fresh.pair_count(), 0);
    near_walls_.resize(p.size());
  }
  const bool merge_pairs = neighbors && !list_.row_start.empty();
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());

  // The candidates' state is carried over in the build itself: each row as soon as it is
  // placed (a merge per row, sorted by triangle), with the position it was built from.
  MeshCandidates cand;
  ContactSprings mesh_springs;
  std::vector<std::uint8_t> mesh_touching;
  const MeshCandidates& old = state_.mesh_candidates;
  const bool merge_candidates = !old.row_start.empty();
  if (meshes) {
    state_.mesh_skin = state_.skin;
    mesh_finder_.prepare(world_.meshes, time, p.radius, state_.mesh_skin);
    state_.mesh_x_at_build.resize(p.size());
  }
  const auto allocate = [&](std::size_t size) {
    mesh_springs.assign(size, state_.mesh_springs.keeps_rolling);
    mesh_touching.assign(size, 0);
  };
  const auto merge_row = [&](std::size_t i, std::uint32_t begin, std::uint32_t end) {
    state_.mesh_x_at_build[i] = p.x[i];
    if (!merge_candidates) return;
    std::uint32_t a = old.row_start[i];
    const std::uint32_t a_end = old.row_start[i + 1];
    for (std::uint32_t b = begin; b < end; ++b) {
      while (a < a_end && old.ref[a] < cand.ref[b]) ++a;
      if (a < a_end && old.ref[a] == cand.ref[b]) {
        mesh_springs.set(b, state_.mesh_springs.get(a));
        mesh_touching[b] = state_.mesh_touching[a];
      }
    }
  };
#pragma omp parallel num_threads(threads_for(p.size()))
  {
    if (merge_pairs) {
#pragma omp for schedule(static) nowait
      for (std::ptrdiff_t i = 0; i < n; ++i) {
        std::uint32_t a = list_.row_start[i];
        const std::uint32_t a_end = list_.row_start[i + 1];
        for (std::uint32_t b = fresh.row_start[i]; b < fresh.row_start[i + 1]; ++b) {
          while (a < a_end && list_.partner[a] < fresh.partner[b]) ++a;
          if (a < a_end && list_.partner[a] == fresh.partner[b]) {
            springs.set(b, state_.pair_springs.get(a));
            touching[b] = state_.pair_touching[a];
          }
        }
      }
    }
    if (neighbors) find_near_walls(fresh.skin);
    if (meshes)
      mesh_finder_.build_in_region(world_.meshes, p.x, p.radius, state_.mesh_skin, cand, allocate,
                                   merge_row);
  }
  if (neighbors) {
    list_ = std::move(fresh);
    state_.pair_springs = std::move(springs);
    state_.pair_touching = std::move(touching);
    state_.pair_share.resize(list_.pair_count());  // +0 until pass 1 writes the touching ones
    ++state_.rebuilds;
  }
  if (meshes) {
    state_.mesh_candidates = std::move(cand);
    state_.mesh_springs = std::move(mesh_springs);
    state_.mesh_touching = std::move(mesh_touching);
    state_.mesh_build_time = time;
    mesh_records_.resize(state_.mesh_candidates.size());
    index_candidates_by_triangle();
  }
}

// A sphere moves at most skin/2 between rebuilds (neighbor_list_outdated) and planes do not
// move, so a plane farther than the skin from a sphere's surface now cannot touch it before the
// next rebuild: the force loop skips it. Its contact state is ended here, as the force loop
// would have at its next evaluation (the sphere is not touching it), so the state is the same.
void Solver::find_near_walls(double reach) {
  const Particles& p = world_.particles;
  const std::size_t n = p.size();
  const std::size_t masked = std::min(world_.walls.size(), kMaskedWalls);
  const std::ptrdiff_t n_signed = static_cast<std::ptrdiff_t>(n);
#pragma omp for schedule(static) nowait
  for (std::ptrdiff_t i = 0; i < n_signed; ++i) {
    std::uint64_t near = 0;
    for (std::size_t w = 0; w < masked; ++w) {
      if (world_.walls[w].contact(p.x[i], p.radius[i]).overlap > -reach) {
        near |= std::uint64_t{1} << w;
        continue;
      }
      const std::size_t slot = w * n + static_cast<std::size_t>(i);
      if (state_.wall_touching[slot]) {
        state_.wall_touching[slot] = 0;
        state_.wall_springs.set(slot, ContactHistory{});
      }
    }
    near_walls_[i] = near;
  }
}

void Solver::renumber_wall_state(const std::vector<std::int64_t>& new_index, std::size_t n_new) {
  // The map keeps the order of the spheres, so every slot moves within the same arrays: forward
  // when the blocks shrink (a slot only moves down), backward when they grow (only up).
  const std::size_t n_old = new_index.size(), walls = world_.walls.size();
  std::vector<std::uint8_t>& touching = state_.wall_touching;
  ContactSprings& springs = state_.wall_springs;
  const auto move = [&](std::size_t w, std::size_t i) {
    if (new_index[i] < 0) return;
    const std::size_t from = w * n_old + i;
    const std::size_t to = w * n_new + static_cast<std::size_t>(new_index[i]);
    touching[to] = touching[from];
    springs.set(to, springs.get(from));
  };
  if (n_new <= n_old) {
    for (std::size_t w = 0; w < walls; ++w)
      for (std::size_t i = 0; i < n_old; ++i) move(w, i);
    touching.resize(walls * n_new);
    springs.resize(walls * n_new);
    return;
  }
  touching.resize(walls * n_new);
  springs.resize(walls * n_new);
  for (std::size_t w = walls; w-- > 0;) {
    for (std::size_t i = n_old; i-- > 0;) move(w, i);
    // The newcomers (new_index is the identity here) start without contact.
    std::fill(touching.begin() + w * n_new + n_old, touching.begin() + (w + 1) * n_new, 0);
    for (std::size_t i = n_old; i < n_new; ++i) springs.set(w * n_new + i, ContactHistory{});
  }
}

void Solver::on_particles_added() {
  Particles& p = world_.particles;
  const std::size_t n_old = list_.particle_count(), n = p.size();
  if (n == n_old) return;
  if (domain_) domain_->on_appended(n);
  std::vector<std::int64_t> same(n_old);
  for (std::size_t i = 0; i < n_old; ++i) same[i] = static_cast<std::int64_t>(i);
  renumber_wall_state(same, n);
  // Empty rows for the newcomers, so the merges of the rebuilds carry the old state over.
  list_.row_start.resize(n + 1, list_.row_start.back());
  list_.x_at_build.resize(n);
  if (!world_.meshes.empty()) {
    state_.mesh_candidates.row_start.resize(n + 1, state_.mesh_candidates.row_start.back());
    state_.mesh_x_at_build.resize(n);
  }
  for (std::size_t i = n_old; i < n; ++i) {
    p.force[i] = p.mass[i] * world_.gravity;
    p.torque[i] = Vec3{};
  }
  rebuild_lists(true, true, state_.time);
}

void Solver::remove_particles(std::span<const std::uint32_t> indices) {
  if (domain_)
    domain_->on_removed(indices);  // every rank calls it, some perhaps with no index
  else if (indices.empty())
    return;
  Particles& p = world_.particles;
  const std::size_t n_old = p.size();
  std::vector<std::int64_t> new_index(n_old);
  std::size_t kept = 0;
  for (std::size_t i = 0, k = 0; i < n_old; ++i) {
    if (k < indices.size() && indices[k] == i) {
      new_index[i] = -1;
      ++k;
    } else {
      new_index[i] = static_cast<std::int64_t>(kept++);
    }
  }
  renumber_wall_state(new_index, kept);
  // Renumber the old pair list (rows stay sorted: the map keeps the order), so the rebuild
  // below carries the surviving pairs' history over by its usual merge.
  NeighborList old;
  old.row_start.push_back(0);
  ContactSprings pair_springs;
  pair_springs.assign(0, state_.pair_springs.keeps_rolling);
  std::vector<std::uint8_t> pair_touching;
  for (std::size_t i = 0; i < n_old; ++i) {
    if (new_index[i] < 0) continue;
    for (std::uint32_t k = list_.row_start[i]; k < list_.row_start[i + 1]; ++k) {
      const std::int64_t j = new_index[list_.partner[k]];
      if (j < 0) continue;
      old.partner.push_back(static_cast<std::uint32_t>(j));
      pair_springs.push_back(state_.pair_springs.get(k));
      pair_touching.push_back(state_.pair_touching[k]);
    }
    old.row_start.push_back(static_cast<std::uint32_t>(old.partner.size()));
    old.x_at_build.push_back(list_.x_at_build[i]);
  }
  list_ = std::move(old);
  state_.pair_springs = std::move(pair_springs);
  state_.pair_touching = std::move(pair_touching);
  if (!world_.meshes.empty()) {
    MeshCandidates cand;
    cand.row_start.push_back(0);
    ContactSprings springs;
    springs.assign(0, state_.mesh_springs.keeps_rolling);
    std::vector<std::uint8_t> touching;
    std::vector<Vec3> x_at_build;
    const MeshCandidates& c = state_.mesh_candidates;
    for (std::size_t i = 0; i < n_old; ++i) {
      if (new_index[i] < 0) continue;
      for (std::uint32_t k = c.row_start[i]; k < c.row_start[i + 1]; ++k) {
        cand.ref.push_back(c.ref[k]);
        springs.push_back(state_.mesh_springs.get(k));
        touching.push_back(state_.mesh_touching[k]);
      }
      cand.row_start.push_back(static_cast<std::uint32_t>(cand.ref.size()));
      x_at_build.push_back(state_.mesh_x_at_build[i]);
    }
    state_.mesh_candidates = std::move(cand);
    state_.mesh_springs = std::move(springs);
    state_.mesh_touching = std::move(touching);
    state_.mesh_x_at_build = std::move(x_at_build);
  }
  remove_bodies_of(indices, world_.bodies, p);
  p.remove(indices);
  rebuild_lists(true, true, state_.time);
}

void Solver::index_candidates_by_triangle() {
  const MeshCandidates& cand = state_.mesh_candidates;
  triangle_offset_.assign(1, 0);
  for (const MeshWall& m : world_.meshes)
    triangle_offset_.push_back(triangle_offset_.back() + m.mesh().num_triangles());
  // A counting sort by triangle, stable in candidate order (= particle order).
  by_triangle_start_.assign(triangle_offset_.back() + 1, 0);
  for (const MeshTriangleRef& r : cand.ref)
    ++by_triangle_start_[triangle_offset_[r.mesh] + r.triangle + 1];
  for (std::size_t g = 1; g < by_triangle_start_.size(); ++g)
    by_triangle_start_[g] += by_triangle_start_[g - 1];
  by_triangle_.resize(cand.size());
  std::vector<std::uint32_t> next(by_triangle_start_.begin(), by_triangle_start_.end() - 1);
  for (std::uint32_t i = 0; i + 1 < cand.row_start.size(); ++i)
    for (std::uint32_t k = cand.row_start[i]; k < cand.row_start[i + 1]; ++k) {
      const MeshTriangleRef r = cand.ref[k];
      by_triangle_[next[triangle_offset_[r.mesh] + r.triangle]++] = {k, i};
    }
}

// The candidates hold every triangle within r + skin of a centre when they were built; they
// stay complete while (particle displacement) + (mesh displacement) ≤ skin.
bool Solver::mesh_candidates_outdated(double time, double largest_moved2) const {
  if (world_.meshes.empty()) return false;
  double mesh_moved = 0.0;
  for (const MeshWall& m : world_.meshes)
    mesh_moved = std::max(mesh_moved, m.max_displacement(state_.mesh_build_time, time));
  const double allowed = state_.mesh_skin - mesh_moved;
  return allowed <= 0.0 || largest_moved2 > allowed * allowed;
}

namespace {

// ω/|ω|, zero for a sphere that does not spin: the constant-torque rolling model's direction,
// one square root per sphere per step instead of two per contact.
Vec3 spin_axis_of(const Vec3& omega) {
  const double w = norm(omega);
  return w > 0.0 ? omega * (1.0 / w) : Vec3{};
}

// The clump sums (PHYSICS.md A8): F = M g + Σ F_s, T = Σ (τ_s + (x_s − X) × F_s) over its
// sub-spheres in template order.
void sum_clump(Bodies& b, const Particles& p, const Vec3& gravity, std::size_t k) {
  Vec3 f = b.mass[k] * gravity, t{};
  for (std::uint32_t s = b.first[k]; s < b.first[k] + b.count[k]; ++s) {
    f += p.force[s];
    t += p.torque[s] + cross(p.x[s] - b.x[k], p.force[s]);
  }
  b.force[k] = f;
  b.torque[k] = t;
}

// Half kick of a clump: translation and NO_SQUISH angular momentum, with the new ω.
void kick_clump(Bodies& b, std::size_t k, double half_dt) {
  b.v[k] += (half_dt / b.mass[k]) * b.force[k];
  b.angular_momentum[k] = half_kick_angular(b.angular_momentum[k], b.torque[k], 2.0 * half_dt);
  b.omega[k] = angular_velocity_world(b.q[k], b.angular_momentum[k], b.inv_inertia[k]);
}

// Drift of a clump over dt (position, NO_SQUISH orientation, ω).
void drift_clump(Bodies& b, std::size_t k, double dt) {
  b.x[k] += dt * b.v[k];
  b.q[k] = drift_orientation(b.q[k], b.angular_momentum[k], b.inv_inertia[k], dt);
  b.omega[k] = angular_velocity_world(b.q[k], b.angular_momentum[k], b.inv_inertia[k]);
}

}  // namespace

void Solver::step(std::span<std::uint64_t> also_sum) {
  std::visit([&](const auto& rolling) { step_with(rolling, also_sum); }, world_.rolling);
}

void Solver::begin_force_evaluation(double time, int threads) {
  force_time_ = time;
  poses_.clear();
  for (const MeshWall& m : world_.meshes) poses_.push_back(m.pose(time));
  spin_axis_.resize(world_.particles.size());
  contact_blocks_.prepare(threads);
  gather_blocks_.prepare(threads);
  commit_blocks_.prepare(threads);
}

void Solver::end_force_evaluation(const ContactCounts& counts) {
  contact_blocks_.rebalance();
  gather_blocks_.rebalance();
  commit_blocks_.rebalance();
  if (!domain_) state_.counts = counts;
}

// A step is one parallel region unless a list is rebuilt: each region's start and each barrier
// is a futex wake-up per thread under passive waiting (docs/performance.md), so the kick and
// drift, the rebuild decision and the force evaluation with its closing kick and wall commit
// share one region, with a barrier only where a thread reads what another wrote. A step that
// rebuilds a list ends the region after the drift, rebuilds (with its own parallel loops) and
// evaluates the forces in a second region; so does every step of a decomposed run, whose
// decision and commit need the other ranks.
template <class Rolling>
void Solver::step_with(const Rolling& rolling, std::span<std::uint64_t> also_sum) {
  Particles& p = world_.particles;
  Bodies& b = world_.bodies;
  const double dt = settings_.dt;
  const double half_dt = 0.5 * dt;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
  const std::ptrdiff_t nb = static_cast<std::ptrdiff_t>(b.size());
  const bool clumps = nb > 0, meshes = !world_.meshes.empty();
  const double t_new = state_.time + dt;
  for (MeshWall& m : world_.meshes) m.deform_to(t_new);
  int threads = threads_for(p.size());
  begin_force_evaluation(t_new, threads);
  const ForcePass pass{dt, half_dt, !domain_ && meshes};
  ContactCounts counts;
  // How far the spheres now are from where the neighbour list and the mesh candidates were
  // built, measured as they move.
  double list_moved2 = 0.0, mesh_moved2 = 0.0;
  const auto rebuild_due = [&] {
    return domain_ || neighbor_list_outdated(list_moved2, list_) ||
           mesh_candidates_outdated(t_new, mesh_moved2);
  };
#pragma omp parallel num_threads(threads)
  {
    // Kick and drift of the free spheres; a clump's sub-spheres (zero inverse mass) are placed
    // from their clump in the next loop, which writes none of this loop's data.
#pragma omp for schedule(static) nowait reduction(max : list_moved2, mesh_moved2)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (clumps && p.body[i] != kFreeBody) continue;
      p.v[i] += (half_dt * p.inv_mass[i]) * p.force[i];
      p.omega[i] += (half_dt * p.inv_inertia[i]) * p.torque[i];
      p.x[i] += dt * p.v[i];
      if constexpr (Rolling::needs_spin_axis) spin_axis_[i] = spin_axis_of(p.omega[i]);
      list_moved2 = std::max(list_moved2, norm2(p.x[i] - list_.x_at_build[i]));
      if (meshes) mesh_moved2 = std::max(mesh_moved2, norm2(p.x[i] - state_.mesh_x_at_build[i]));
    }
#pragma omp for schedule(static) reduction(max : list_moved2, mesh_moved2)
    for (std::ptrdiff_t k = 0; k < nb; ++k) {
      kick_clump(b, static_cast<std::size_t>(k), half_dt);
      drift_clump(b, static_cast<std::size_t>(k), dt);
      place_sub_spheres(b, static_cast<std::size_t>(k), world_.clump_templates[b.template_index[k]],
                        p);
      // The sub-spheres turn at the clump's ω (place_sub_spheres): one spin axis for all.
      const Vec3 clump_spin_axis = Rolling::needs_spin_axis ? spin_axis_of(b.omega[k]) : Vec3{};
      for (std::uint32_t s = b.first[k]; s < b.first[k] + b.count[k]; ++s) {
        if constexpr (Rolling::needs_spin_axis) spin_axis_[s] = clump_spin_axis;
        list_moved2 = std::max(list_moved2, norm2(p.x[s] - list_.x_at_build[s]));
        if (meshes) mesh_moved2 = std::max(mesh_moved2, norm2(p.x[s] - state_.mesh_x_at_build[s]));
      }
    }
    // Every thread reads the same displacements after the loop's barrier, so takes the same
    // branch.
    if (!rebuild_due()) force_pass(rolling, pass, true, counts);
  }
  if (rebuild_due()) {
    // A rebuild may renumber the spheres (sort_particles, redistribute), which leaves the
    // largest displacement as it is; the drift's spin axes hold unless the neighbour list was
    // rebuilt.
    bool spin_axes_ready = false;
    if (domain_) {
      // A decomposed run rebuilds when some rank must, as the serial run over all spheres
      // does: both decisions in one reduction (neither depends on the other's rebuild), with
      // the caller's flags.
      std::vector<std::uint64_t> due{neighbor_list_outdated(list_moved2, list_),
                                     mesh_candidates_outdated(t_new, mesh_moved2)};
      due.insert(due.end(), also_sum.begin(), also_sum.end());
      domain_->comm().sum(due);
      std::copy(due.begin() + 2, due.end(), also_sum.begin());
      rebuild_lists(due[0] > 0, due[1] > 0, t_new);
      spin_axes_ready = due[0] == 0;
    } else {
      const bool list_due = neighbor_list_outdated(list_moved2, list_);
      rebuild_lists(list_due, mesh_candidates_outdated(t_new, mesh_moved2), t_new);
      spin_axes_ready = !list_due;
    }
    threads = threads_for(p.size());
    begin_force_evaluation(t_new, threads);
#pragma omp parallel num_threads(threads)
    force_pass(rolling, pass, spin_axes_ready, counts);
  }
  end_force_evaluation(counts);
  if (meshes) {
    if (domain_) {
      commit_owned_records(dt);
    } else {
      const bool close_window = (state_.steps + 1) % world_.wear.options.window_steps == 0;
      for (TriangleFields& fields : state_.mesh_fields) fields.end_step(dt, close_window);
    }
  }
  state_.time += dt;
  ++state_.steps;
}

// The initial forces: no spring advances (the first step's evaluation adds the tangential
// displacement of that step, and no time has passed yet), no kick, no wall record committed.
void Solver::compute_forces(double time) {
  const int threads = threads_for(world_.particles.size());
  begin_force_evaluation(time, threads);
  ContactCounts counts;
  std::visit(
      [&](const auto& rolling) {
#pragma omp parallel num_threads(threads)
        force_pass(rolling, ForcePass{0.0, 0.0, false}, false, counts);
      },
      world_.rolling);
  end_force_evaluation(counts);
}

// Called by every thread of the enclosing parallel region (a team of one outside any): the
// spin axes unless the drift wrote them, pass 1, pass 2 with the closing kick, the clump sums
// (with their closing kick and their sub-spheres placed), the wall commit, each after the
// barrier that makes the data it reads complete. Blocks of passes 1 and 2 and of the commit
// are sized by the time each thread took last step (the pile costs more than the stream).
template <class Rolling>
void Solver::force_pass(const Rolling& rolling, const ForcePass& pass, bool spin_axes_ready,
                        ContactCounts& counts) {
  Particles& p = world_.particles;
  Bodies& b = world_.bodies;
  const std::size_t n = p.size();
  if constexpr (Rolling::needs_spin_axis) {
    if (!spin_axes_ready) {
      const std::ptrdiff_t n_signed = static_cast<std::ptrdiff_t>(n);
#pragma omp for schedule(static)
      for (std::ptrdiff_t i = 0; i < n_signed; ++i) spin_axis_[i] = spin_axis_of(p.omega[i]);
    }
  }
  double started = omp_get_wtime();
  const auto [begin, end] = contact_blocks_.share(n);
  own_contacts(rolling, pass.dt, begin, end, counts);
  contact_blocks_.record(omp_get_wtime() - started);
#pragma omp barrier
  started = omp_get_wtime();
  const auto [g_begin, g_end] = gather_blocks_.share(n);
  gather_partner_shares(pass.closing_half_dt, g_begin, g_end);
  gather_blocks_.record(omp_get_wtime() - started);
  const std::ptrdiff_t nb = static_cast<std::ptrdiff_t>(b.size());
  if (nb == 0 && !pass.commit) return;
#pragma omp barrier
#pragma omp for schedule(static) nowait
  for (std::ptrdiff_t k = 0; k < nb; ++k) {
    sum_clump(b, p, world_.gravity, static_cast<std::size_t>(k));
    if (pass.closing_half_dt > 0.0) {
      kick_clump(b, static_cast<std::size_t>(k), pass.closing_half_dt);
      // The sub-spheres' velocities of the new state.
      place_sub_spheres(b, static_cast<std::size_t>(k), world_.clump_templates[b.template_index[k]],
                        p);
    }
  }
  if (!pass.commit) return;
  if (nb > 0) {
#pragma omp barrier
  }
  started = omp_get_wtime();
  const auto [c_begin, c_end] = commit_blocks_.share(triangle_offset_.back());
  commit_mesh_records(pass.dt, c_begin, c_end);
  commit_blocks_.record(omp_get_wtime() - started);
}

// Pass 1, per particle i of [begin, end): its own half-list row (one evaluation per touching
// pair, the share of partner j stored in the entry) and its walls. Writes only i's force and
// torque; adds the touching contacts to `counts`.
template <class Rolling>
void Solver::own_contacts(const Rolling& rolling, double dt, std::size_t begin, std::size_t end,
                          ContactCounts& counts) {
  Particles& p = world_.particles;
  const MaterialTable& mt = world_.materials;
  const ContactOptions opt = world_.contact;
  const std::size_t n_particles = p.size();
  std::uint64_t touching = 0, wall_touching = 0, mesh_touching = 0;
  constexpr std::uint32_t kChunk = 32;  // list entries tested before their contacts are evaluated
  for (std::size_t i = begin; i < end; ++i) {
    const Vec3 xi = p.x[i];
    const double ri = p.radius[i];
    const double mi = p.mass[i];
    Vec3 f{}, t{};
    // The row in chunks: first the touching test of each entry without a branch (in a bed
    // about half the candidates touch, a test no predictor learns), keeping the touching
    // entries in row order; then the contact law over those. A pair that stopped touching is
    // cleared only in a chunk that holds one.
    for (std::uint32_t k0 = list_.row_start[i]; k0 < list_.row_start[i + 1]; k0 += kChunk) {
      const std::uint32_t k1 = std::min<std::uint32_t>(k0 + kChunk, list_.row_start[i + 1]);
      std::uint32_t touching_k[kChunk];
      double dist2_of[kChunk], rj_of[kChunk], mj_of[kChunk];
      std::uint32_t n_touching = 0;
      bool ended = false;
      for (std::uint32_t k = k0; k < k1; ++k) {
        const std::uint32_t j = list_.partner[k];
        const double rj = p.radius[j];
        const double r_sum = ri + rj;
        const double dist2 = norm2(xi - p.x[j]);
        const bool touches = dist2 < r_sum * r_sum;
        touching_k[n_touching] = k;
        dist2_of[n_touching] = dist2;
        rj_of[n_touching] = rj;
        mj_of[n_touching] = p.mass[j];
        n_touching += touches;
        ended |= state_.pair_touching[k] > touches;
      }
      if (ended) {
        for (std::uint32_t k = k0; k < k1; ++k) {
          const std::uint32_t j = list_.partner[k];
          const double r_sum = ri + p.radius[j];
          if (norm2(xi - p.x[j]) < r_sum * r_sum || !state_.pair_touching[k]) continue;
          state_.pair_touching[k] = 0;
          state_.pair_springs.set(k, ContactHistory{});
          state_.pair_share[list_.share_slot[k]] = PartnerShare{};
        }
      }
      touching += n_touching;
      // The square roots and divisions of the touching pairs' geometry, in one loop that the
      // compiler vectorises (each result correctly rounded, as in scalar code): in the contact
      // law they are a chain of long latencies per pair.
      double inv_dist[kChunk], overlap[kChunk], r_eff[kChunk], m_eff[kChunk], sqrt_rd[kChunk];
      for (std::uint32_t m = 0; m < n_touching; ++m) {
        const double dist = std::sqrt(dist2_of[m]);
        const double rj = rj_of[m], mj = mj_of[m];
        const double r_sum = ri + rj;
        inv_dist[m] = 1.0 / dist;
        overlap[m] = r_sum - dist;
        // R* = ri rj / (ri + rj) and m* = mi mj / (mi + mj) (PHYSICS.md A1) from one division.
        const double m_sum = mi + mj;
        const double inv_sums = 1.0 / (r_sum * m_sum);
        r_eff[m] = (ri * rj) * m_sum * inv_sums;
        m_eff[m] = (mi * mj) * r_sum * inv_sums;
        sqrt_rd[m] = std::sqrt(r_eff[m] * overlap[m]);  // √(R* δn) (PHYSICS.md A2)
      }
      for (std::uint32_t m = 0; m < n_touching; ++m) {
        const std::uint32_t k = touching_k[m];
        const std::uint32_t j = list_.partner[k];
        const Vec3 d = xi - p.x[j];
        const double rj = rj_of[m];
        state_.pair_touching[k] = 1;
        ContactFrame c;
        c.n = d * inv_dist[m];
        c.overlap = overlap[m];
        c.r_eff = r_eff[m];
        c.m_eff = m_eff[m];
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
        Vec3 no_rolling;
        ContactHistoryRef h = state_.pair_springs.at(k, no_rolling);
        const ContactResult r = evaluate_contact(
            c, sqrt_rd[m], mt.pair(p.material[i], p.material[j]), opt, rolling, dt, h);
        f += r.force;
        t += r.torque_i;
        state_.pair_share[list_.share_slot[k]] = PartnerShare{r.force, r.torque_j};
      }
    }
    // Only the planes that were within the skin at the last rebuild (find_near_walls).
    const auto plane_contact = [&](std::size_t w) {
      const PlaneWall& wall = world_.walls[w];
      const std::size_t slot = w * n_particles + i;
      const WallContactPoint wc = wall.contact(xi, ri);
      if (wc.overlap <= 0.0) {
        if (state_.wall_touching[slot]) {
          state_.wall_touching[slot] = 0;
          state_.wall_springs.set(slot, ContactHistory{});
        }
        return;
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
      Vec3 no_rolling;
      ContactHistoryRef h = state_.wall_springs.at(slot, no_rolling);
      const ContactResult r =
          evaluate_contact(c, mt.pair(p.material[i], wall.material), opt, rolling, dt, h);
      f += r.force;
      t += r.torque_i;
    };
    for (std::uint64_t near = near_walls_[i]; near != 0; near &= near - 1)
      plane_contact(static_cast<std::size_t>(std::countr_zero(near)));
    for (std::size_t w = kMaskedWalls; w < world_.walls.size(); ++w) plane_contact(w);
    if (!world_.meshes.empty()) mesh_touching += mesh_contacts(i, rolling, dt, f, t);
    p.force[i] = f;
    p.torque[i] = t;
  }
#pragma omp atomic
  counts.particle_particle += touching;
#pragma omp atomic
  counts.particle_wall += wall_touching;
#pragma omp atomic
  counts.particle_mesh += mesh_touching;
}

// The candidates of particle i in three passes: find the contacts (one per touched surface
// feature, by the ownership rules of PHYSICS.md A7.2); hand the tangential history of a contact
// that just ended over to a new one on a coplanar neighbour (A7.3, the particle slid across a
// flat triangulated surface); then evaluate the forces and record what the wall received.
template <class Rolling>
std::uint64_t Solver::mesh_contacts(std::size_t i, const Rolling& rolling, double dt, Vec3& f,
                                    Vec3& t) {
  const MeshCandidates& cand = state_.mesh_candidates;
  const std::uint32_t b0 = cand.row_start[i], b1 = cand.row_start[i + 1];
  if (b0 == b1) return 0;
  const Particles& p = world_.particles;
  const Vec3 xi = p.x[i];
  const double ri = p.radius[i];
  thread_local std::vector<std::optional<SphereTriangleContact>> hit;
  thread_local std::vector<std::uint8_t> handed_over;
  hit.assign(b1 - b0, std::nullopt);
  handed_over.assign(b1 - b0, 0);
  std::uint32_t mesh = ~0u;
  Vec3 xb;
  for (std::uint32_t k = b0; k < b1; ++k) {
    const MeshTriangleRef ref = cand.ref[k];
    if (ref.mesh != mesh) {
      mesh = ref.mesh;
      xb = poses_[mesh].to_body(xi);
    }
    hit[k - b0] =
        sphere_triangle_contact(xb, ri, world_.meshes[mesh].mesh(), TriangleId(ref.triangle));
  }
  for (std::uint32_t k = b0; k < b1; ++k) {
    if (!hit[k - b0] || state_.mesh_touching[k]) continue;
    const MeshTriangleRef ref = cand.ref[k];
    const TriangleMesh& tm = world_.meshes[ref.mesh].mesh();
    for (std::uint32_t k2 = b0; k2 < b1; ++k2) {
      const MeshTriangleRef ref2 = cand.ref[k2];
      if (hit[k2 - b0] || !state_.mesh_touching[k2] || ref2.mesh != ref.mesh ||
          !tm.is_coplanar_neighbour(TriangleId(ref.triangle), TriangleId(ref2.triangle)))
        continue;
      state_.mesh_springs.set(k, state_.mesh_springs.get(k2));
      handed_over[k - b0] = 1;
      break;
    }
  }
  const MaterialTable& mt = world_.materials;
  std::uint64_t touching = 0;
  for (std::uint32_t k = b0; k < b1; ++k) {
    const std::optional<SphereTriangleContact>& sc = hit[k - b0];
    if (!sc) {
      if (state_.mesh_touching[k]) {
        state_.mesh_touching[k] = 0;
        state_.mesh_springs.set(k, ContactHistory{});
      }
      continue;
    }
    const bool impact = !state_.mesh_touching[k] && !handed_over[k - b0];
    state_.mesh_touching[k] = 1;
    ++touching;
    const MeshTriangleRef ref = cand.ref[k];
    const MeshWall& wall = world_.meshes[ref.mesh];
    const MeshPose& pose = poses_[ref.mesh];
    ContactFrame c;
    c.n = pose.direction_to_world(sc->normal);
    c.overlap = sc->overlap;
    c.r_eff = ri;
    c.m_eff = p.mass[i];
    c.lever_i = ri - 0.5 * sc->overlap;
    c.omega_i = p.omega[i];
    c.omega_j = pose.angular_velocity() +
                pose.direction_to_world(wall.surface().spin_rate * wall.surface().spin_axis);
    if constexpr (Rolling::needs_spin_axis) c.spin_axis_i = spin_axis_[i];
    // Wall velocity at the contact: the rigid motion plus the surface's own velocity (A7.4).
    const Vec3 point = pose.to_world(sc->point);
    const auto tri = TriangleId(ref.triangle);
    const Vec3 v_wall =
        pose.velocity_at(point) +
        pose.direction_to_world(wall.surface_velocity(tri, sc->point) +
                                wall.deformation_velocity(tri, sc->point, force_time_));
    c.v_rel = p.v[i] + cross(c.omega_i, -c.lever_i * c.n) - v_wall;
    if constexpr (Rolling::needs_inertia) c.rolling_inertia = 1.4 * p.mass[i] * ri * ri;
    const PairCoefficients& pair = mt.pair(p.material[i], wall.material());
    Vec3 no_rolling;
    ContactHistoryRef h = state_.mesh_springs.at(k, no_rolling);
    const ContactResult r = evaluate_contact(c, pair, world_.contact, rolling, dt, h);
    f += r.force;
    t += r.torque_i;
    // What the triangle receives this step; the work is evaluated at the commit.
    WallContactRecord& rec = mesh_records_[k];
    rec.normal = c.n;
    rec.wall_velocity = v_wall;
    rec.lever = c.lever_i;
    rec.normal_force = r.normal_force;
    rec.elastic_normal_force = r.elastic_normal_force;
    rec.tangential_force = r.tangential_force;
    rec.force_on_wall = pose.direction_to_body(-r.force);
    rec.approach_velocity = c.v_rel;  // before this step's contact force acted
    rec.approach_speed = -dot(c.v_rel, c.n);
    rec.starts = impact;
  }
  return touching;
}

// The wall-record commit of triangles [begin, end) (numbered over all meshes), each
// triangle's contacts in particle order, with the velocities at the end of the step.
void Solver::commit_mesh_records(double dt, std::size_t begin, std::size_t end) {
  const Particles& p = world_.particles;
  const WallWear& wear = world_.wear;
  std::size_t m = 0;
  for (std::size_t g = begin; g < end; ++g) {
    while (g >= triangle_offset_[m + 1]) ++m;
    TriangleFields& fields = state_.mesh_fields[m];
    const std::uint32_t t = static_cast<std::uint32_t>(g - triangle_offset_[m]);
    bool touched = false;
    for (std::uint32_t s = by_triangle_start_[g]; s < by_triangle_start_[g + 1]; ++s) {
      const auto [k, i] = by_triangle_[s];
      if (!state_.mesh_touching[k]) continue;
      const WallContactRecord& rec = mesh_records_[k];
      const WallWork work = wall_work(rec, wear.on_mesh(m, p.material[i]),
                                      wear.options.normal_force, p.mass[i], p.v[i], p.omega[i], dt);
      fields.add(t, rec.force_on_wall, work, rec.impact_speed(wear.options.min_impact_speed));
      touched = true;
    }
    if (touched) fields.end_triangle_step(world_.meshes[m].mesh(), t, dt);
  }
}

// Pass 2, per particle of [begin, end): gravity and the shares of the pairs in which it is the
// partner, in the transposed list's order (fixed, so the sum does not depend on the thread
// count). The shares are stored in that order, so this pass reads them front to back, every
// entry: a pair that does not touch holds +0, and adding +0 leaves a sum unchanged bit for bit
// unless the sum is −0, which these sums never are (each starts from +0 in pass 1, and x + y is
// −0 only when both are −0).
void Solver::gather_partner_shares(double closing_half_dt, std::size_t begin, std::size_t end) {
  Particles& p = world_.particles;
  const Vec3 g = world_.gravity;
  const bool kick = closing_half_dt > 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    // A clump's weight acts on the clump (sum_clump), not on each sub-sphere, whose `mass` is
    // the clump's for the contact law.
    Vec3 f = p.body[i] == kFreeBody ? p.force[i] + p.mass[i] * g : p.force[i];
    Vec3 t = p.torque[i];
    for (std::uint32_t s = list_.in_start[i]; s < list_.in_start[i + 1]; ++s) {
      f -= state_.pair_share[s].force;
      t += state_.pair_share[s].torque;
    }
    p.force[i] = f;
    p.torque[i] = t;
    // The closing half kick of the step, while f and t are in registers (a clump's sub-sphere,
    // of zero inverse mass, is left alone: its clump is kicked after the clump sums).
    if (kick) {
      p.v[i] += (closing_half_dt * p.inv_mass[i]) * f;
      p.omega[i] += (closing_half_dt * p.inv_inertia[i]) * t;
    }
  }
}

}  // namespace chutewear
