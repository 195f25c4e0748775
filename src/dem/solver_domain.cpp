// SPDX-License-Identifier: MIT
// The solver's side of a decomposed run (domain.hpp, docs/mpi.md): at every neighbour-list
// rebuild each rank sends each sphere it owns, with all the contact state the solver keeps for
// it, to the rank that owns it now and to the ranks that hold it as a ghost; the ranks then
// lay their spheres out in key order and the rebuild merges the histories as it always does.
// A clump goes whole, its body state with its first sub-sphere (Domain::unit_ranks). Contacts
// are counted and the mesh fields summed once, by the owner of the sphere.
#include <algorithm>
#include <cstddef>
#include <span>
#include <string>

#include "core/error.hpp"
#include "dem/byte_buffer.hpp"
#include "dem/domain.hpp"
#include "dem/solver.hpp"

namespace chutewear {
namespace {

// A sphere as it travels, before its clump's state (a first sub-sphere's) and contact state.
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
  BodyState body;  // when h.sphere.sub == 0
  std::vector<WallEntry> walls;
  Vec3 mesh_x_at_build;
  std::vector<CandidateEntry> candidates;
  std::vector<PairEntry> pairs;
  Vec3 neighbor_x;  // where the last neighbour list was built (read from a checkpoint only)
};

ContactHistory negated(const ContactHistory& h) {
  return {-h.shear, -h.rolling};
}

// The rest of a sphere's record after its header (Solver::put_record's order).
Arrival read_arrival(ByteReader& r, std::size_t walls) {
  Arrival a;
  a.h = r.get<SphereHeader>();
  if (a.h.sphere.sub == 0) a.body = r.get<BodyState>();
  for (std::size_t w = 0; w < walls; ++w) a.walls.push_back(r.get<WallEntry>());
  if (a.h.mesh_rows) a.mesh_x_at_build = r.get<Vec3>();
  for (std::uint32_t k = 0; k < a.h.candidates; ++k)
    a.candidates.push_back(r.get<CandidateEntry>());
  for (std::uint32_t k = 0; k < a.h.pairs; ++k) a.pairs.push_back(r.get<PairEntry>());
  return a;
}

// Lays the received spheres out in key order: the particles `p` and clumps `b` (their next_id
// kept), the domain's keys and ownership, and in `s` their plane-wall, pair and mesh-candidate
// state; the pair list as `list` (rows and partners, sorted). An owned sphere's row came from its
// owner, whose copy of every pair of the sphere is right (all its partners are local there); a pair
// whose ends swapped in a new Morton order is seen from the other end, where its springs point
// the other way (as in sort_particles).
void lay_out(std::vector<Arrival>& in, std::size_t walls, bool mesh_rows, Domain& dom, Particles& p,
             Bodies& b, SolverState& s, NeighborList& list) {
  std::sort(in.begin(), in.end(),
            [](const Arrival& a, const Arrival& b) { return a.h.sphere.key < b.h.sphere.key; });
  const std::size_t m = in.size();
  for (std::size_t k = 1; k < m; ++k)
    if (in[k].h.sphere.key == in[k - 1].h.sphere.key)
      throw RunError("decomposition: a sphere arrived twice on rank " +
                     std::to_string(dom.comm().rank()));
  const std::uint64_t next_id = p.next_id;
  p = Particles{};
  p.next_id = next_id;
  p.reserve(m);
  const std::uint64_t next_body_id = b.next_id;
  b = Bodies{};
  b.next_id = next_body_id;
  dom.key.resize(m);
  dom.owned.resize(m);
  s.wall_touching.assign(walls * m, 0);
  s.wall_springs.assign(walls * m, s.wall_springs.keeps_rolling);
  for (std::size_t k = 0; k < m; ++k) {
    const SphereHeader& h = in[k].h;
    if (h.sphere.sub == 0) append_body(b, in[k].body, static_cast<std::uint32_t>(k));
    append_sphere(p, h.sphere,
                  h.sphere.sub == kFreeBody ? kFreeBody : static_cast<std::uint32_t>(b.size() - 1));
    dom.key[k] = h.sphere.key;
    dom.owned[k] = h.owned;
    for (std::size_t w = 0; w < walls; ++w) {
      s.wall_touching[w * m + k] = in[k].walls[w].touching;
      s.wall_springs.set(w * m + k, in[k].walls[w].springs);
    }
  }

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
  for (std::size_t k = 0; k < m; ++k)
    for (const PairEntry& e : in[k].pairs) {
      const std::int64_t j = index_of(e.partner);
      if (j < 0) continue;
      const auto a = static_cast<std::uint32_t>(k), b = static_cast<std::uint32_t>(j);
      pairs.push_back(a < b ? LocalPair{a, b, e.touching, e.springs}
                            : LocalPair{b, a, e.touching, negated(e.springs)});
    }
  std::sort(pairs.begin(), pairs.end(), [](const LocalPair& x, const LocalPair& y) {
    return x.i != y.i ? x.i < y.i : x.j < y.j;
  });
  list = NeighborList{};
  list.row_start.assign(m + 1, 0);
  s.pair_springs.assign(0, s.pair_springs.keeps_rolling);
  s.pair_touching.clear();
  for (const LocalPair& e : pairs) {
    ++list.row_start[e.i + 1];
    list.partner.push_back(e.j);
    s.pair_springs.push_back(e.springs);
    s.pair_touching.push_back(e.touching);
  }
  for (std::size_t k = 0; k < m; ++k) list.row_start[k + 1] += list.row_start[k];

  // Mesh candidates: each sphere's row as its owner had it (built at the same time, for the
  // same position and skin, it is the row this rank would build).
  if (!mesh_rows) return;
  MeshCandidates c;
  c.row_start.assign(1, 0);
  s.mesh_springs.assign(0, s.mesh_springs.keeps_rolling);
  s.mesh_touching.clear();
  s.mesh_x_at_build.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    for (const CandidateEntry& e : in[k].candidates) {
      c.ref.push_back(e.ref);
      s.mesh_springs.push_back(e.springs);
      s.mesh_touching.push_back(e.touching);
    }
    c.row_start.push_back(static_cast<std::uint32_t>(c.ref.size()));
    s.mesh_x_at_build[k] = in[k].mesh_x_at_build;
  }
  s.mesh_candidates = std::move(c);
}

// The ghost lists of the per-step exchange, from the positions `x` of the neighbour build
// (the same on the owner's and the holder's side); a clump's with its first sub-sphere.
void list_ghosts(Domain& dom, const std::vector<Vec3>& x, const Particles& p, const Bodies& b) {
  for (auto* lists : {&dom.send, &dom.recv, &dom.send_bodies, &dom.recv_bodies})
    for (auto& l : *lists) l.clear();
  std::vector<int> holders;
  for (std::uint32_t s = 0; s < x.size();) {
    const Unit u = unit_of(p, b, s);
    const std::uint32_t body = p.body[s];
    const int owner = dom.unit_ranks(std::span(x).subspan(u.first, u.count), holders);
    const auto add = [&](std::vector<std::vector<std::uint32_t>>& spheres,
                         std::vector<std::vector<std::uint32_t>>& bodies, int rank) {
      for (std::uint32_t k = u.first; k < u.first + u.count; ++k)
        spheres[static_cast<std::size_t>(rank)].push_back(k);
      if (body != kFreeBody) bodies[static_cast<std::size_t>(rank)].push_back(body);
    };
    if (!dom.owned[s])
      add(dom.recv, dom.recv_bodies, owner);
    else
      for (const int g : holders) add(dom.send, dom.send_bodies, g);
    s = u.first + u.count;
  }
}

}  // namespace

void Solver::put_record(std::vector<char>& out, std::size_t i,
                        const std::vector<std::uint64_t>& key) const {
  const Particles& p = world_.particles;
  const std::size_t n = p.size();
  const bool mesh_rows = !state_.mesh_candidates.row_start.empty();
  const std::uint32_t c0 = mesh_rows ? state_.mesh_candidates.row_start[i] : 0;
  const std::uint32_t c1 = mesh_rows ? state_.mesh_candidates.row_start[i + 1] : 0;
  const std::uint32_t k0 = list_.row_start.empty() ? 0 : list_.row_start[i];
  const std::uint32_t k1 = list_.row_start.empty() ? 0 : list_.row_start[i + 1];
  const SphereState sphere = sphere_state(p, world_.bodies, i, key[i]);
  put(out, SphereHeader{sphere, k1 - k0, c1 - c0, mesh_rows, 0});
  if (sphere.sub == 0) put(out, body_state(world_.bodies, p.body[i]));
  for (std::size_t w = 0; w < world_.walls.size(); ++w) {
    const std::size_t slot = w * n + i;
    put(out, WallEntry{state_.wall_touching[slot], state_.wall_springs.get(slot)});
  }
  if (mesh_rows) put(out, state_.mesh_x_at_build[i]);
  for (std::uint32_t k = c0; k < c1; ++k)
    put(out, CandidateEntry{state_.mesh_candidates.ref[k], state_.mesh_touching[k],
                            state_.mesh_springs.get(k)});
  for (std::uint32_t k = k0; k < k1; ++k)
    put(out, PairEntry{key[list_.partner[k]], state_.pair_touching[k], state_.pair_springs.get(k)});
}

void Solver::redistribute() {
  Domain& dom = *domain_;
  RankComm& comm = dom.comm();
  const Particles& p = world_.particles;
  const Bodies& bodies = world_.bodies;
  const std::size_t walls = world_.walls.size();
  // The serial run's sort, at the same rebuilds (sort_due with the global count): new keys.
  std::vector<std::uint64_t> key = dom.key;
  if (dom.sort_every() > 0 && dom.global_particles() > kMinSorted &&
      state_.rebuilds % dom.sort_every() == 0) {
    double r_max = 0.0;
    for (const double r : p.radius) r_max = std::max(r_max, r);
    key = dom.morton_keys(p, bodies, 2.0 * comm.max(r_max) + state_.skin);
  }
  // The work of a sphere: itself and its half-list pairs (the contact pass's cost).
  std::vector<std::uint32_t> work(p.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (dom.owned[i])
      work[i] = 1 + (list_.row_start.empty() ? 0 : list_.row_start[i + 1] - list_.row_start[i]);
  dom.rebalance(p, work);
  std::vector<std::vector<char>> to(static_cast<std::size_t>(comm.size()));
  std::vector<char> record;
  std::vector<int> targets;  // of the unit of sphere i, from its first sphere on
  int owner = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!dom.owned[i]) continue;
    record.clear();
    put_record(record, i, key);
    if (const Unit u = unit_of(p, bodies, i); u.first == i) {
      owner = dom.unit_ranks(std::span(p.x).subspan(u.first, u.count), targets);
      targets.push_back(owner);
    }
    for (const int t : targets) {
      record[offsetof(SphereHeader, owned)] = static_cast<char>(t == owner);
      std::vector<char>& out = to[static_cast<std::size_t>(t)];
      out.insert(out.end(), record.begin(), record.end());
    }
  }
  const std::vector<std::vector<char>> from = comm.exchange(to);
  std::vector<Arrival> in;
  for (const std::vector<char>& bytes : from)
    for (ByteReader r(bytes); !r.done();) in.push_back(read_arrival(r, walls));
  // The old pair list in the new numbering, for the rebuild's merge.
  lay_out(in, walls, !state_.mesh_candidates.row_start.empty(), dom, world_.particles,
          world_.bodies, state_, list_);
  if (!state_.mesh_candidates.row_start.empty()) {
    mesh_records_.resize(state_.mesh_candidates.size());
    index_candidates_by_triangle();
  }
  list_ghosts(dom, world_.particles.x, world_.particles, world_.bodies);
  dom.account_load(state_.steps);
}

std::vector<char> Solver::owned_records() const {
  std::vector<char> out;
  for (std::size_t i = 0; i < world_.particles.size(); ++i)
    if (domain_->owned[i]) {
      put(out, list_.x_at_build[i]);
      put_record(out, i, domain_->key);
    }
  return out;
}

RankResume resume_rank(World& world, Domain& domain, const SolverState& shared,
                       std::span<const std::vector<char>> records) {
  const int me = domain.comm().rank();
  const std::size_t walls = world.walls.size();
  // As the last redistribution would have placed each unit on this grid: owners and ghost
  // holders from the positions of the neighbour build. A clump's sub-spheres follow each other
  // in its owner's file.
  std::vector<Arrival> in, unit;
  std::vector<Vec3> x;
  std::vector<int> holders;
  for (const std::vector<char>& bytes : records)
    for (ByteReader r(bytes); !r.done();) {
      unit.clear();
      x.clear();
      do {
        x.push_back(r.get<Vec3>());
        unit.push_back(read_arrival(r, walls));
        unit.back().neighbor_x = x.back();
      } while (unit.front().h.sphere.sub == 0 && unit.size() < unit.front().body.count &&
               !r.done());
      if (const std::uint32_t sub = unit.front().h.sphere.sub;
          (sub != 0 && sub != kFreeBody) || (sub == 0 && unit.size() != unit.front().body.count))
        throw RunError("checkpoint: a clump without all its sub-spheres");
      const bool owned = domain.unit_ranks(x, holders) == me;
      if (!owned && std::find(holders.begin(), holders.end(), me) == holders.end()) continue;
      for (Arrival& a : unit) {
        a.h.owned = owned;
        in.push_back(std::move(a));
      }
    }
  // The state every rank shares (time, steps, rebuilds, skins, counts, mesh fields); the
  // per-sphere arrays follow from the records.
  RankResume out{shared, {}};
  SolverState& s = out.state;
  const bool rolling = has_rolling_spring(world.rolling);
  s.pair_springs.keeps_rolling = s.wall_springs.keeps_rolling = s.mesh_springs.keeps_rolling =
      rolling;
  NeighborList list;  // the resume constructor builds it again from the positions
  lay_out(in, walls, !world.meshes.empty(), domain, world.particles, world.bodies, s, list);
  out.neighbor_positions.reserve(in.size());
  for (const Arrival& a : in) out.neighbor_positions.push_back(a.neighbor_x);
  list_ghosts(domain, out.neighbor_positions, world.particles, world.bodies);
  return out;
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
