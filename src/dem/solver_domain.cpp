// SPDX-License-Identifier: MIT
// The solver's side of a decomposed run (domain.hpp, docs/mpi.md): at every neighbour-list
// rebuild each rank sends each sphere it owns, with all the contact state the solver keeps for
// it, to the rank that owns it now and to the ranks that hold it as a ghost; the ranks then
// lay their spheres out in key order and the rebuild merges the histories as it always does.
// Contacts are counted and the mesh fields summed once, by the owner of the sphere.
#include <algorithm>
#include <cstddef>
#include <string>

#include "core/error.hpp"
#include "dem/byte_buffer.hpp"
#include "dem/domain.hpp"
#include "dem/solver.hpp"

namespace chutewear {
namespace {

// A sphere as it travels, before its contact state.
struct SphereHeader {
  SphereState sphere;
  std::uint32_t pairs;       // half-list entries (i, j) with j after i in the key order
  std::uint32_t candidates;  // mesh candidates
  std::uint8_t mesh_rows;    // whether the sender had mesh candidate rows (every rank alike)
  std::uint8_t owned;        // whether the receiver owns it
};

struct PairEntry {
  std::uint64_t partner;  // key
  std::uint8_t touching;
  ContactHistory springs;
};

struct CandidateEntry {
  MeshTriangleRef ref;
  std::uint8_t touching;
  ContactHistory springs;
};

struct WallEntry {
  std::uint8_t touching;
  ContactHistory springs;
};

// A sphere received, with its state.
struct Arrival {
  SphereHeader h;
  std::vector<WallEntry> walls;
  Vec3 mesh_x_at_build;
  std::vector<CandidateEntry> candidates;
  std::vector<PairEntry> pairs;
};

ContactHistory negated(const ContactHistory& h) {
  return {-h.shear, -h.rolling};
}

}  // namespace

void Solver::redistribute() {
  Domain& dom = *domain_;
  RankComm& comm = dom.comm();
  Particles& p = world_.particles;
  const std::size_t n = p.size(), walls = world_.walls.size();
  // The serial run's sort, at the same rebuilds (sort_due with the global count): new keys.
  std::vector<std::uint64_t> key = dom.key;
  if (dom.sort_every() > 0 && dom.global_particles() > kMinSorted &&
      state_.rebuilds % dom.sort_every() == 0) {
    double r_max = 0.0;
    for (const double r : p.radius) r_max = std::max(r_max, r);
    key = dom.morton_keys(p, 2.0 * comm.max(r_max) + state_.skin);
  }
  // The work of a sphere: itself and its half-list pairs (the contact pass's cost).
  std::vector<std::uint32_t> work(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (dom.owned[i])
      work[i] = 1 + (list_.row_start.empty() ? 0 : list_.row_start[i + 1] - list_.row_start[i]);
  dom.rebalance(p, work);
  const bool mesh_rows = !state_.mesh_candidates.row_start.empty();
  std::vector<std::vector<char>> to(static_cast<std::size_t>(comm.size()));
  std::vector<char> record;
  for (std::size_t i = 0; i < n; ++i) {
    if (!dom.owned[i]) continue;
    const std::uint32_t c0 = mesh_rows ? state_.mesh_candidates.row_start[i] : 0;
    const std::uint32_t c1 = mesh_rows ? state_.mesh_candidates.row_start[i + 1] : 0;
    const std::uint32_t k0 = list_.row_start.empty() ? 0 : list_.row_start[i];
    const std::uint32_t k1 = list_.row_start.empty() ? 0 : list_.row_start[i + 1];
    record.clear();
    put(record, SphereHeader{key[i], p.id[i], p.x[i], p.v[i], p.omega[i], p.force[i], p.torque[i],
                             p.radius[i], p.mass[i], p.inv_mass[i], p.inv_inertia[i], p.material[i],
                             k1 - k0, c1 - c0, mesh_rows, 0});
    for (std::size_t w = 0; w < walls; ++w) {
      const std::size_t slot = w * n + i;
      put(record, WallEntry{state_.wall_touching[slot], state_.wall_springs.get(slot)});
    }
    if (mesh_rows) put(record, state_.mesh_x_at_build[i]);
    for (std::uint32_t k = c0; k < c1; ++k)
      put(record, CandidateEntry{state_.mesh_candidates.ref[k], state_.mesh_touching[k],
                                 state_.mesh_springs.get(k)});
    for (std::uint32_t k = k0; k < k1; ++k)
      put(record,
          PairEntry{key[list_.partner[k]], state_.pair_touching[k], state_.pair_springs.get(k)});
    const int owner = dom.grid().owner(p.x[i]);
    std::vector<int> targets = dom.grid().ghost_ranks(p.x[i], dom.halo());
    targets.push_back(owner);
    for (const int t : targets) {
      record[offsetof(SphereHeader, owned)] = static_cast<char>(t == owner);
      std::vector<char>& out = to[static_cast<std::size_t>(t)];
      out.insert(out.end(), record.begin(), record.end());
    }
  }
  const std::vector<std::vector<char>> from = comm.exchange(to);

  std::vector<Arrival> in;
  for (const std::vector<char>& bytes : from)
    for (ByteReader r(bytes); !r.done();) {
      Arrival& a = in.emplace_back();
      a.h = r.get<SphereHeader>();
      for (std::size_t w = 0; w < walls; ++w) a.walls.push_back(r.get<WallEntry>());
      if (a.h.mesh_rows) a.mesh_x_at_build = r.get<Vec3>();
      for (std::uint32_t k = 0; k < a.h.candidates; ++k)
        a.candidates.push_back(r.get<CandidateEntry>());
      for (std::uint32_t k = 0; k < a.h.pairs; ++k) a.pairs.push_back(r.get<PairEntry>());
    }
  std::sort(in.begin(), in.end(),
            [](const Arrival& a, const Arrival& b) { return a.h.sphere.key < b.h.sphere.key; });
  const std::size_t m = in.size();
  for (std::size_t s = 1; s < m; ++s)
    if (in[s].h.sphere.key == in[s - 1].h.sphere.key)
      throw RunError("decomposition: a sphere arrived twice on rank " +
                     std::to_string(comm.rank()));

  // The spheres in key order, and their plane-wall state.
  Particles local;
  local.next_id = p.next_id;
  local.reserve(m);
  dom.key.resize(m);
  dom.owned.resize(m);
  state_.wall_touching.assign(walls * m, 0);
  state_.wall_springs.assign(walls * m, state_.wall_springs.keeps_rolling);
  for (std::size_t s = 0; s < m; ++s) {
    const SphereHeader& h = in[s].h;
    append_sphere(local, h.sphere);
    dom.key[s] = h.sphere.key;
    dom.owned[s] = h.owned;
    for (std::size_t w = 0; w < walls; ++w) {
      state_.wall_touching[w * m + s] = in[s].walls[w].touching;
      state_.wall_springs.set(w * m + s, in[s].walls[w].springs);
    }
  }
  world_.particles = std::move(local);

  // The old pair list in the new numbering, for the rebuild's merge. An owned sphere's row came
  // from its owner, whose copy of every pair of the sphere is right (all its partners are local
  // there); a pair whose ends swapped in a new Morton order is seen from the other end, where
  // its springs point the other way (as in sort_particles).
  const auto index_of = [&](std::uint64_t k) -> std::int64_t {
    const auto it = std::lower_bound(dom.key.begin(), dom.key.end(), k);
    return it != dom.key.end() && *it == k ? it - dom.key.begin() : -1;
  };
  struct LocalPair {
    std::uint32_t i, j;
    std::uint8_t touching;
    ContactHistory springs;
  };
  std::vector<LocalPair> pairs;
  for (std::size_t s = 0; s < m; ++s)
    for (const PairEntry& e : in[s].pairs) {
      const std::int64_t j = index_of(e.partner);
      if (j < 0) continue;
      const auto a = static_cast<std::uint32_t>(s), b = static_cast<std::uint32_t>(j);
      pairs.push_back(a < b ? LocalPair{a, b, e.touching, e.springs}
                            : LocalPair{b, a, e.touching, negated(e.springs)});
    }
  std::sort(pairs.begin(), pairs.end(), [](const LocalPair& x, const LocalPair& y) {
    return x.i != y.i ? x.i < y.i : x.j < y.j;
  });
  NeighborList old;
  old.row_start.assign(m + 1, 0);
  state_.pair_springs.assign(0, state_.pair_springs.keeps_rolling);
  state_.pair_touching.clear();
  for (const LocalPair& e : pairs) {
    ++old.row_start[e.i + 1];
    old.partner.push_back(e.j);
    state_.pair_springs.push_back(e.springs);
    state_.pair_touching.push_back(e.touching);
  }
  for (std::size_t s = 0; s < m; ++s) old.row_start[s + 1] += old.row_start[s];
  list_ = std::move(old);

  // Mesh candidates: each sphere's row as its owner had it (built at the same time, for the
  // same position and skin, it is the row this rank would build).
  if (mesh_rows) {
    MeshCandidates c;
    c.row_start.assign(1, 0);
    state_.mesh_springs.assign(0, state_.mesh_springs.keeps_rolling);
    state_.mesh_touching.clear();
    state_.mesh_x_at_build.resize(m);
    for (std::size_t s = 0; s < m; ++s) {
      for (const CandidateEntry& e : in[s].candidates) {
        c.ref.push_back(e.ref);
        state_.mesh_springs.push_back(e.springs);
        state_.mesh_touching.push_back(e.touching);
      }
      c.row_start.push_back(static_cast<std::uint32_t>(c.ref.size()));
      state_.mesh_x_at_build[s] = in[s].mesh_x_at_build;
    }
    state_.mesh_candidates = std::move(c);
    mesh_records_.resize(state_.mesh_candidates.size());
    index_candidates_by_triangle();
  }

  // The ghost lists of the per-step exchange, from the same positions on both sides.
  for (auto& l : dom.send) l.clear();
  for (auto& l : dom.recv) l.clear();
  const Particles& q = world_.particles;
  for (std::uint32_t s = 0; s < m; ++s) {
    if (!dom.owned[s]) {
      dom.recv[static_cast<std::size_t>(dom.grid().owner(q.x[s]))].push_back(s);
      continue;
    }
    for (const int g : dom.grid().ghost_ranks(q.x[s], dom.halo()))
      dom.send[static_cast<std::size_t>(g)].push_back(s);
  }
  dom.account_load(state_.steps);
}

void Solver::count_owned_contacts() {
  const Domain& dom = *domain_;
  const std::size_t n = world_.particles.size();
  std::uint64_t pairs = 0, walls = 0, meshes = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!dom.owned[i]) continue;
    for (std::uint32_t k = list_.row_start[i]; k < list_.row_start[i + 1]; ++k)
      pairs += state_.pair_touching[k];
    for (std::size_t w = 0; w < world_.walls.size(); ++w) walls += state_.wall_touching[w * n + i];
    if (!world_.meshes.empty())
      for (std::uint32_t k = state_.mesh_candidates.row_start[i];
           k < state_.mesh_candidates.row_start[i + 1]; ++k)
        meshes += state_.mesh_touching[k];
  }
  std::uint64_t counts[3] = {pairs, walls, meshes};
  domain_->comm().sum(counts);
  state_.counts = {counts[0], counts[1], counts[2]};
}

namespace {

// What one owned sphere's contact gives its triangle this step.
struct TriangleShare {
  std::uint32_t triangle;  // numbered over all meshes (triangle_offset_)
  std::uint64_t key;       // of the sphere: the serial order of a triangle's contacts
  Vec3 force_on_wall;
  WallWork work;
  double impact_speed;
};

}  // namespace

void Solver::commit_owned_records(double dt) {
  const Particles& p = world_.particles;
  const WallWear& wear = world_.wear;
  const MeshCandidates& cand = state_.mesh_candidates;
  std::vector<char> mine;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!domain_->owned[i]) continue;
    for (std::uint32_t k = cand.row_start[i]; k < cand.row_start[i + 1]; ++k) {
      if (!state_.mesh_touching[k]) continue;
      const MeshTriangleRef ref = cand.ref[k];
      const WallContactRecord& rec = mesh_records_[k];
      put(mine, TriangleShare{
                    triangle_offset_[ref.mesh] + ref.triangle, domain_->key[i], rec.force_on_wall,
                    wall_work(rec, wear.on_mesh(ref.mesh, p.material[i]), wear.options.normal_force,
                              p.mass[i], p.v[i], p.omega[i], dt),
                    rec.impact_speed(wear.options.min_impact_speed)});
    }
  }
  // Every rank sums all shares, each triangle's in key order: the serial commit's order, so
  // the fields are bitwise the serial ones (and alike on every rank).
  const std::vector<char> all = domain_->comm().all_gather(mine);
  std::vector<TriangleShare> shares;
  shares.reserve(all.size() / sizeof(TriangleShare));
  for (ByteReader r(all); !r.done();) shares.push_back(r.get<TriangleShare>());
  std::sort(shares.begin(), shares.end(), [](const TriangleShare& a, const TriangleShare& b) {
    return a.triangle != b.triangle ? a.triangle < b.triangle : a.key < b.key;
  });
  std::size_t mesh = 0;
  for (std::size_t s = 0; s < shares.size(); ++s) {
    const std::uint32_t g = shares[s].triangle;
    while (g >= triangle_offset_[mesh + 1]) ++mesh;
    const std::uint32_t t = g - triangle_offset_[mesh];
    state_.mesh_fields[mesh].add(t, shares[s].force_on_wall, shares[s].work,
                                 shares[s].impact_speed);
    if (s + 1 == shares.size() || shares[s + 1].triangle != g)
      state_.mesh_fields[mesh].end_triangle_step(world_.meshes[mesh].mesh(), t, dt);
  }
  const bool close_window = (state_.steps + 1) % world_.wear.options.window_steps == 0;
  for (TriangleFields& fields : state_.mesh_fields) fields.end_step(dt, close_window);
}

}  // namespace chutewear
