// SPDX-License-Identifier: MIT
// The solver's side of a decomposed run (domain.hpp, docs/mpi.md): at every neighbour-list
// rebuild each rank sends each sphere it owns, with all the contact state the solver keeps for
// it, to the ranks that hold it now (its owner, its ghost holders) and did not hold it before; a
// sphere a rank held before and holds still, owned or as a ghost, stays in its arrays, with no
// record. The ranks then lay their spheres out in key order and the rebuild merges the
// histories as it always does.
// A clump goes whole, its body state with its first sub-sphere (Domain::unit_ranks). Contacts
// are counted and the mesh fields summed once, by the owner of the sphere.
#include <algorithm>
#include <cstddef>
#include <functional>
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

// The records received, in flat arrays: record r's plane-wall slots at [r · walls, (r + 1) ·
// walls), its mesh candidates and half-list row from candidate_start[r] and pair_start[r] on,
// its clump's state (a first sub-sphere's) at bodies[body_at[r]]; a redistribution's record also
// has the pairs of the sphere's partners before it in the key order (their rows' entries), from
// incoming_start[r] on, each with the key of that partner.
struct Received {
  std::size_t walls = 0;
  std::vector<SphereHeader> header;
  std::vector<std::uint32_t> body_at;
  std::vector<BodyState> bodies;
  std::vector<WallEntry> wall;
  std::vector<Vec3> mesh_x_at_build;
  std::vector<std::uint32_t> candidate_start{0};
  std::vector<CandidateEntry> candidates;
  std::vector<std::uint32_t> pair_start{0};
  std::vector<PairEntry> pairs;
  std::vector<std::uint32_t> incoming_start{0};
  std::vector<PairEntry> incoming;
  std::vector<Vec3> neighbor_x;  // where the last neighbour list was built (checkpoints only)

  std::size_t size() const { return header.size(); }
  // Appends the record at `r` (Solver::put_record's order), followed by its incoming pairs when
  // `with_incoming` (a redistribution's, not a checkpoint's).
  void read(ByteReader& r, bool with_incoming) {
    const SphereHeader& h = header.emplace_back(r.get<SphereHeader>());
    body_at.push_back(static_cast<std::uint32_t>(bodies.size()));
    if (h.sphere.sub == 0) bodies.push_back(r.get<BodyState>());
    for (std::size_t w = 0; w < walls; ++w) wall.push_back(r.get<WallEntry>());
    mesh_x_at_build.push_back(h.mesh_rows ? r.get<Vec3>() : Vec3{});
    for (std::uint32_t k = 0; k < h.candidates; ++k) candidates.push_back(r.get<CandidateEntry>());
    candidate_start.push_back(static_cast<std::uint32_t>(candidates.size()));
    for (std::uint32_t k = 0; k < h.pairs; ++k) pairs.push_back(r.get<PairEntry>());
    pair_start.push_back(static_cast<std::uint32_t>(pairs.size()));
    if (with_incoming)
      for (auto k = r.get<std::uint32_t>(); k > 0; --k) incoming.push_back(r.get<PairEntry>());
    incoming_start.push_back(static_cast<std::uint32_t>(incoming.size()));
  }
  // Drops the records from n on.
  void truncate(std::size_t n) {
    bodies.resize(body_at[n]);
    candidates.resize(candidate_start[n]);
    pairs.resize(pair_start[n]);
    incoming.resize(incoming_start[n]);
    header.resize(n);
    body_at.resize(n);
    wall.resize(n * walls);
    mesh_x_at_build.resize(n);
    candidate_start.resize(n + 1);
    pair_start.resize(n + 1);
    incoming_start.resize(n + 1);
    neighbor_x.resize(std::min(neighbor_x.size(), n));
  }
};

// A rank's spheres and their contact state before a rebuild, moved aside: the spheres it keeps
// (held before, owned or as a ghost, and after the rebuild too) are laid out from here, without
// a record.
struct Kept {
  Particles p;
  Bodies b;
  std::vector<std::uint64_t> key;  // the new keys
  NeighborList list;
  std::vector<std::uint8_t> pair_touching, wall_touching, mesh_touching;
  ContactSprings pair_springs, wall_springs, mesh_springs;
  MeshCandidates candidates;
  std::vector<Vec3> mesh_x_at_build;
};

// Where the sphere of a slot of the new layout comes from: record `from` of the Received, or
// index `from` of the Kept spheres.
struct Slot {
  std::uint64_t key;
  std::uint32_t from;
  std::uint8_t kept;
  std::uint8_t owned;
};

ContactHistory negated(const ContactHistory& h) {
  return {-h.shear, -h.rolling};
}

// Lays the spheres of `slots` (the kept ones first) out in key order: the particles `p` and clumps
// `b` (their next_id kept), the domain's keys and ownership, and in `s` their plane-wall, pair
// and mesh-candidate state; the pair list as `list` (rows and partners, sorted). A received
// sphere's pairs came from its previous owner, whose copy of every pair of the sphere is right
// (all its partners are local there): its row, and the entries of the kept partners before it
// (a received partner's row has the pair). A kept sphere's row holds every pair with a kept
// partner, rightly: the rank held both ends since the pair's list was built, so it listed the
// pair and evaluated it each step from the owners' values, as the owner did. A pair whose ends
// swapped in a new Morton order is seen from the other end, where its springs point the other
// way (as in sort_particles).
void lay_out(std::vector<Slot>& slots, const Kept& kept, const Received& in, bool mesh_rows,
             Domain& dom, Particles& p, Bodies& b, SolverState& s, NeighborList& list) {
  // The kept spheres come first, in key order unless a Morton sort gave new keys; the received
  // ones are few: sort them and merge.
  const auto key_order = [](const Slot& x, const Slot& y) { return x.key < y.key; };
  const auto received =
      std::partition_point(slots.begin(), slots.end(), [](const Slot& t) { return t.kept; });
  if (!std::is_sorted(slots.begin(), received, key_order))
    std::sort(slots.begin(), received, key_order);
  std::sort(received, slots.end(), key_order);
  std::inplace_merge(slots.begin(), received, slots.end(), key_order);
  const std::size_t m = slots.size(), walls = in.walls, n_kept = kept.p.size();
  for (std::size_t k = 1; k < m; ++k)
    if (slots[k].key == slots[k - 1].key)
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
    const Slot& t = slots[k];
    const SphereState sphere =
        t.kept ? sphere_state(kept.p, kept.b, t.from, t.key) : in.header[t.from].sphere;
    if (sphere.sub == 0)
      append_body(b,
                  t.kept ? body_state(kept.b, kept.p.body[t.from]) : in.bodies[in.body_at[t.from]],
                  static_cast<std::uint32_t>(k));
    append_sphere(p, sphere,
                  sphere.sub == kFreeBody ? kFreeBody : static_cast<std::uint32_t>(b.size() - 1));
    dom.key[k] = t.key;
    dom.owned[k] = t.owned;
    for (std::size_t w = 0; w < walls; ++w) {
      if (t.kept) {
        s.wall_touching[w * m + k] = kept.wall_touching[w * n_kept + t.from];
        s.wall_springs.set(w * m + k, kept.wall_springs.get(w * n_kept + t.from));
      } else {
        const WallEntry& e = in.wall[t.from * walls + w];
        s.wall_touching[w * m + k] = e.touching;
        s.wall_springs.set(w * m + k, e.springs);
      }
    }
  }

  // The new slot of each kept sphere (a partner of a kept row), −1 where it went: their keys in
  // key order (so already, but after a Morton sort) merged with the new ones.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> by_key(n_kept);
  for (std::size_t j = 0; j < n_kept; ++j) by_key[j] = {kept.key[j], static_cast<std::uint32_t>(j)};
  if (!std::is_sorted(by_key.begin(), by_key.end())) std::sort(by_key.begin(), by_key.end());
  std::vector<std::int64_t> slot_of_kept(n_kept, -1);
  for (std::size_t j = 0, k = 0; j < n_kept; ++j) {
    while (k < m && dom.key[k] < by_key[j].first) ++k;
    if (k < m && dom.key[k] == by_key[j].first)
      slot_of_kept[by_key[j].second] = static_cast<std::int64_t>(k);
  }
  // The new slot of each received pair's partner, −1 where it is not here (an incoming pair's:
  // where it is not a kept sphere).
  const auto slot_of_key = [&](std::uint64_t key) -> std::int64_t {
    const auto it = std::lower_bound(dom.key.begin(), dom.key.end(), key);
    return it != dom.key.end() && *it == key ? it - dom.key.begin() : -1;
  };
  std::vector<std::int64_t> slot_of_partner(in.pairs.size());
  for (std::size_t e = 0; e < in.pairs.size(); ++e)
    slot_of_partner[e] = slot_of_key(in.pairs[e].partner);
  std::vector<std::int64_t> slot_of_incoming(in.incoming.size());
  for (std::size_t e = 0; e < in.incoming.size(); ++e) {
    const std::int64_t k = slot_of_key(in.incoming[e].partner);
    slot_of_incoming[e] = k >= 0 && slots[static_cast<std::size_t>(k)].kept ? k : -1;
  }
  // The pairs (i < j) of the new rows: counted per row, placed, then each row sorted by partner
  // (a pair comes once: from a kept row when both ends are kept, else from the row or the
  // incoming pairs of the one received end, or from the row of the first of two received ends;
  // so the rows are those of a sort of all pairs).
  struct LocalPair {
    std::uint32_t i, j;
    std::uint8_t touching;
    ContactHistory springs;
  };
  const auto each_pair = [&](auto&& take) {
    // The pair of row `row` with `other`, its springs as that row holds them.
    const auto add = [&](std::int64_t row, std::int64_t other, std::uint8_t touching,
                         const ContactHistory& springs) {
      if (row < 0 || other < 0) return;
      const auto a = static_cast<std::uint32_t>(row), b = static_cast<std::uint32_t>(other);
      take(a < b ? LocalPair{a, b, touching, springs}
                 : LocalPair{b, a, touching, negated(springs)});
    };
    for (std::size_t k = 0; k < m; ++k) {
      const Slot& t = slots[k];
      const auto a = static_cast<std::int64_t>(k);
      if (t.kept) {
        if (kept.list.row_start.empty()) continue;
        for (std::uint32_t e = kept.list.row_start[t.from]; e < kept.list.row_start[t.from + 1];
             ++e)
          add(a, slot_of_kept[kept.list.partner[e]], kept.pair_touching[e],
              kept.pair_springs.get(e));
      } else {
        for (std::uint32_t e = in.pair_start[t.from]; e < in.pair_start[t.from + 1]; ++e)
          add(a, slot_of_partner[e], in.pairs[e].touching, in.pairs[e].springs);
        for (std::uint32_t e = in.incoming_start[t.from]; e < in.incoming_start[t.from + 1]; ++e)
          add(slot_of_incoming[e], a, in.incoming[e].touching, in.incoming[e].springs);
      }
    }
  };
  list = NeighborList{};
  list.row_start.assign(m + 1, 0);
  each_pair([&](const LocalPair& e) { ++list.row_start[e.i + 1]; });
  for (std::size_t k = 0; k < m; ++k) list.row_start[k + 1] += list.row_start[k];
  const std::uint32_t count = list.row_start[m];
  list.partner.resize(count);
  s.pair_springs.assign(count, s.pair_springs.keeps_rolling);
  s.pair_touching.resize(count);
  {
    std::vector<std::uint32_t> next(list.row_start.begin(), list.row_start.end() - 1);
    each_pair([&](const LocalPair& e) {
      const std::uint32_t at = next[e.i]++;
      list.partner[at] = e.j;
      s.pair_touching[at] = e.touching;
      s.pair_springs.set(at, e.springs);
    });
  }
  // Each row by partner, its state along (rows are short: an insertion sort).
  for (std::size_t k = 0; k < m; ++k)
    for (std::uint32_t e = list.row_start[k] + 1; e < list.row_start[k + 1]; ++e)
      for (std::uint32_t f = e; f > list.row_start[k] && list.partner[f - 1] > list.partner[f];
           --f) {
        std::swap(list.partner[f - 1], list.partner[f]);
        std::swap(s.pair_touching[f - 1], s.pair_touching[f]);
        const ContactHistory h = s.pair_springs.get(f - 1);
        s.pair_springs.set(f - 1, s.pair_springs.get(f));
        s.pair_springs.set(f, h);
      }

  // Mesh candidates: each sphere's row as its owner had it (built at the same time, for the
  // same position and skin, it is the row this rank would build).
  if (!mesh_rows) return;
  MeshCandidates c;
  c.row_start.assign(1, 0);
  s.mesh_springs.assign(0, s.mesh_springs.keeps_rolling);
  s.mesh_touching.clear();
  s.mesh_x_at_build.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    const Slot& t = slots[k];
    if (t.kept) {
      for (std::uint32_t e = kept.candidates.row_start[t.from];
           e < kept.candidates.row_start[t.from + 1]; ++e) {
        c.ref.push_back(kept.candidates.ref[e]);
        s.mesh_springs.push_back(kept.mesh_springs.get(e));
        s.mesh_touching.push_back(kept.mesh_touching[e]);
      }
      s.mesh_x_at_build[k] = kept.mesh_x_at_build[t.from];
    } else {
      for (std::uint32_t e = in.candidate_start[t.from]; e < in.candidate_start[t.from + 1]; ++e) {
        c.ref.push_back(in.candidates[e].ref);
        s.mesh_springs.push_back(in.candidates[e].springs);
        s.mesh_touching.push_back(in.candidates[e].touching);
      }
      s.mesh_x_at_build[k] = in.mesh_x_at_build[t.from];
    }
    c.row_start.push_back(static_cast<std::uint32_t>(c.ref.size()));
  }
  s.mesh_candidates = std::move(c);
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
  // Which ranks held each sphere before: a ghost's owner sent it each step (recv), an owned
  // sphere went to its ghost holders (send, per sphere in rank order).
  const std::size_t n = p.size();
  std::vector<std::uint8_t> ghost_before(n, 0);
  for (const std::vector<std::uint32_t>& l : dom.recv)
    for (const std::uint32_t i : l) ghost_before[i] = 1;
  std::vector<std::uint32_t> held_start(n + 1, 0);
  for (const std::vector<std::uint32_t>& l : dom.send)
    for (const std::uint32_t i : l) ++held_start[i + 1];
  for (std::size_t i = 0; i < n; ++i) held_start[i + 1] += held_start[i];
  std::vector<int> held_by(held_start[n]);
  {
    std::vector<std::uint32_t> next(held_start.begin(), held_start.end() - 1);
    for (std::size_t d = 0; d < dom.send.size(); ++d)
      for (const std::uint32_t i : dom.send[d]) held_by[next[i]++] = static_cast<int>(d);
  }
  // Records go to the ranks that hold an owned unit now and did not before; the units this rank
  // held and holds still stay in its arrays.
  const int me = comm.rank();
  struct Outgoing {
    int rank;
    Unit unit;
    bool owner;
  };
  std::vector<Outgoing> outgoing;
  std::vector<std::uint8_t> travels(n, 0);
  std::vector<Slot> slots;
  std::vector<int> targets;
  // A kept unit's owner, holder count and holders at known[ranks_at[its old first index]] on,
  // for the ghost lists after the layout.
  std::vector<std::uint32_t> ranks_at(n, 0);
  std::vector<int> known;
  for (std::size_t first = 0; first < n;) {
    const Unit u = unit_of(p, bodies, first);
    first = u.first + u.count;
    const bool mine = dom.owned[u.first] != 0;
    if (!mine && !ghost_before[u.first]) continue;  // a factory's copy on a rank that drops it
    const int owner = dom.unit_ranks(std::span(p.x).subspan(u.first, u.count), targets);
    targets.push_back(owner);
    const auto held_before = [&](int t) {
      return std::find(held_by.begin() + held_start[u.first],
                       held_by.begin() + held_start[u.first + 1],
                       t) != held_by.begin() + held_start[u.first + 1];
    };
    for (const int t : targets) {
      if (t == me) {
        for (std::uint32_t i = u.first; i < u.first + u.count; ++i)
          slots.push_back({key[i], i, 1, t == owner});
        ranks_at[u.first] = static_cast<std::uint32_t>(known.size());
        known.push_back(owner);
        known.push_back(static_cast<int>(targets.size() - 1));
        known.insert(known.end(), targets.begin(), targets.end() - 1);
      } else if (mine && !held_before(t)) {
        outgoing.push_back({t, u, t == owner});
        std::fill(travels.begin() + u.first, travels.begin() + u.first + u.count, 1);
      }
    }
  }
  // The entries of the travelling spheres' partners before them (their rows' pairs with them),
  // by one pass over the rows: per travelling sphere j, in_row and in_entry from in_start[j].
  std::vector<std::uint32_t> in_start(n + 1, 0), in_row, in_entry;
  if (!outgoing.empty() && !list_.row_start.empty()) {
    for (const std::uint32_t j : list_.partner)
      if (travels[j]) ++in_start[j + 1];
    for (std::size_t i = 0; i < n; ++i) in_start[i + 1] += in_start[i];
    in_row.resize(in_start[n]);
    in_entry.resize(in_start[n]);
    std::vector<std::uint32_t> next(in_start.begin(), in_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t e = list_.row_start[i]; e < list_.row_start[i + 1]; ++e)
        if (const std::uint32_t j = list_.partner[e]; travels[j]) {
          in_row[next[j]] = static_cast<std::uint32_t>(i);
          in_entry[next[j]++] = e;
        }
  }
  std::vector<std::vector<char>> to(static_cast<std::size_t>(comm.size()));
  for (const Outgoing& o : outgoing) {
    std::vector<char>& out = to[static_cast<std::size_t>(o.rank)];
    for (std::uint32_t i = o.unit.first; i < o.unit.first + o.unit.count; ++i) {
      const std::size_t at = out.size();
      put_record(out, i, key);
      out[at + offsetof(SphereHeader, owned)] = static_cast<char>(o.owner);
      put(out, in_start[i + 1] - in_start[i]);
      for (std::uint32_t e = in_start[i]; e < in_start[i + 1]; ++e)
        put(out, PairEntry{key[in_row[e]], state_.pair_touching[in_entry[e]],
                           state_.pair_springs.get(in_entry[e])});
    }
  }
  const std::vector<std::vector<char>> from = comm.exchange(to);
  Received in;
  in.walls = world_.walls.size();
  for (const std::vector<char>& bytes : from)
    for (ByteReader r(bytes); !r.done();) {
      in.read(r, true);
      slots.push_back({in.header.back().sphere.key, static_cast<std::uint32_t>(in.size() - 1), 0,
                       in.header.back().owned});
    }
  Kept kept{std::move(world_.particles),
            std::move(world_.bodies),
            std::move(key),
            std::move(list_),
            std::move(state_.pair_touching),
            std::move(state_.wall_touching),
            std::move(state_.mesh_touching),
            std::move(state_.pair_springs),
            std::move(state_.wall_springs),
            std::move(state_.mesh_springs),
            std::move(state_.mesh_candidates),
            std::move(state_.mesh_x_at_build)};
  // The old pair list in the new numbering, for the rebuild's merge.
  lay_out(slots, kept, in, !kept.candidates.row_start.empty(), dom, world_.particles, world_.bodies,
          state_, list_);
  if (!state_.mesh_candidates.row_start.empty()) {
    mesh_records_.resize(state_.mesh_candidates.size());
    index_candidates_by_triangle();
  }
  // The kept units' ranks were worked out above, from the same positions.
  dom.list_ghosts(world_.particles, world_.bodies, [&](const Unit& u, std::vector<int>& holders) {
    const Slot& t = slots[u.first];
    if (!t.kept)
      return dom.unit_ranks(std::span(world_.particles.x).subspan(u.first, u.count), holders);
    const auto at = known.begin() + ranks_at[t.from];
    holders.assign(at + 2, at + 2 + at[1]);
    return at[0];
  });
  dom.account_load(state_.steps);
}

std::vector<char> Solver::owned_records() const {
  std::vector<char> out;
  owned_records(0, world_.particles.size(), out);
  return out;
}

void Solver::owned_records(std::size_t first, std::size_t last, std::vector<char>& out) const {
  for (std::size_t i = first; i < last; ++i)
    if (domain_->owned[i]) {
      put(out, list_.x_at_build[i]);
      put_record(out, i, domain_->key);
    }
}

RankResume resume_rank(World& world, Domain& domain, const SolverState& shared,
                       std::span<const std::vector<char>> records) {
  const int me = domain.comm().rank();
  // As the last redistribution would have placed each unit on this grid: owners and ghost
  // holders from the positions of the neighbour build. A clump's sub-spheres follow each other
  // in its owner's file.
  Received in;
  in.walls = world.walls.size();
  std::vector<Slot> slots;
  std::vector<int> holders;
  for (const std::vector<char>& bytes : records)
    for (ByteReader r(bytes); !r.done();) {
      const std::size_t first = in.size();
      do {
        in.neighbor_x.push_back(r.get<Vec3>());
        in.read(r, false);
      } while (in.header[first].sphere.sub == 0 &&
               in.size() - first < in.bodies[in.body_at[first]].count && !r.done());
      if (const std::uint32_t sub = in.header[first].sphere.sub;
          (sub != 0 && sub != kFreeBody) ||
          (sub == 0 && in.size() - first != in.bodies[in.body_at[first]].count))
        throw RunError("checkpoint: a clump without all its sub-spheres");
      const bool owned = domain.unit_ranks(std::span(in.neighbor_x).subspan(first), holders) == me;
      if (!owned && std::find(holders.begin(), holders.end(), me) == holders.end()) {
        in.truncate(first);
        continue;
      }
      for (std::size_t k = first; k < in.size(); ++k)
        slots.push_back({in.header[k].sphere.key, static_cast<std::uint32_t>(k), 0, owned});
    }
  // The state every rank shares (time, steps, rebuilds, skins, counts, mesh fields); the
  // per-sphere arrays follow from the records.
  RankResume out{shared, {}};
  SolverState& s = out.state;
  const bool rolling = has_rolling_spring(world.rolling);
  s.pair_springs.keeps_rolling = s.wall_springs.keeps_rolling = s.mesh_springs.keeps_rolling =
      rolling;
  NeighborList list;  // the resume constructor builds it again from the positions
  lay_out(slots, Kept{}, in, !world.meshes.empty(), domain, world.particles, world.bodies, s, list);
  out.neighbor_positions.reserve(slots.size());
  for (const Slot& t : slots) out.neighbor_positions.push_back(in.neighbor_x[t.from]);
  domain.list_ghosts(world.particles, world.bodies, [&](const Unit& u, std::vector<int>& holders) {
    return domain.unit_ranks(std::span(out.neighbor_positions).subspan(u.first, u.count), holders);
  });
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
  // Placed by triangle (a counting sort), then each triangle's few by key (each rank's shares
  // are in its key order already).
  std::vector<std::uint32_t> start(triangle_offset_.back() + 1, 0);
  for (ByteReader r(all); !r.done();) ++start[r.get<TriangleShare>().triangle + 1];
  for (std::size_t t = 1; t < start.size(); ++t) start[t] += start[t - 1];
  std::vector<TriangleShare> shares(start.back());
  {
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (ByteReader r(all); !r.done();) {
      const auto share = r.get<TriangleShare>();
      shares[next[share.triangle]++] = share;
    }
  }
  for (std::size_t t = 0; t + 1 < start.size(); ++t)
    if (start[t + 1] - start[t] > 1)
      std::sort(shares.begin() + start[t], shares.begin() + start[t + 1],
                [](const TriangleShare& a, const TriangleShare& b) { return a.key < b.key; });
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
