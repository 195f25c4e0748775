// SPDX-License-Identifier: MIT
#include "dem/domain.hpp"

#include <algorithm>
#include <cstring>
#include <functional>
#include <limits>
#include <utility>

#include "dem/byte_buffer.hpp"
#include "dem/domain_balance.hpp"
#include "dem/spatial_order.hpp"

namespace chutewear {

Domain::Domain(RankComm& comm, DomainGrid grid, double halo, std::uint32_t sort_every,
               std::size_t local_particles, std::uint64_t particles)
    : comm_(comm),
      grid_(std::move(grid)),
      halo_(halo),
      sort_every_(sort_every),
      particles_(particles) {
  key.resize(local_particles);
  for (std::size_t i = 0; i < local_particles; ++i) key[i] = i;
  owned.assign(local_particles, 1);
  for (auto* lists : {&send, &recv, &send_bodies, &recv_bodies})
    lists->resize(static_cast<std::size_t>(comm.size()));
}

int Domain::unit_ranks(std::span<const Vec3> x, std::vector<int>& holders) const {
  const int owner = grid_.owner(x.front());
  // Every box near a sphere of the unit (its own box included), but the owner's: no allocation
  // (the caller's vector) and, for a free sphere, no sort.
  holders.clear();
  for (const Vec3& s : x) grid_.ranks_near(s, halo_, holders);
  if (x.size() > 1) {
    std::sort(holders.begin(), holders.end());
    holders.erase(std::unique(holders.begin(), holders.end()), holders.end());
  }
  holders.erase(std::remove(holders.begin(), holders.end(), owner), holders.end());
  return owner;
}

void Domain::list_ghosts(const Particles& p, const Bodies& b,
                         const std::function<int(const Unit&, std::vector<int>&)>& ranks_of) {
  for (auto* lists : {&send, &recv, &send_bodies, &recv_bodies})
    for (auto& l : *lists) l.clear();
  std::vector<int> holders;
  for (std::uint32_t s = 0; s < p.size();) {
    const Unit u = unit_of(p, b, s);
    const std::uint32_t body = p.body[s];
    const int owner = ranks_of(u, holders);
    const auto add = [&](std::vector<std::vector<std::uint32_t>>& spheres,
                         std::vector<std::vector<std::uint32_t>>& bodies, int rank) {
      for (std::uint32_t k = u.first; k < u.first + u.count; ++k)
        spheres[static_cast<std::size_t>(rank)].push_back(k);
      if (body != kFreeBody) bodies[static_cast<std::size_t>(rank)].push_back(body);
    };
    if (!owned[s])
      add(recv, recv_bodies, owner);
    else
      for (const int g : holders) add(send, send_bodies, g);
    s = u.first + u.count;
  }
}

void Domain::keep_own_part(Particles& p, Bodies& b) {
  // Per sphere: 1 owned here, 0 a ghost here, −1 dropped.
  const int me = comm_.rank();
  std::vector<std::int8_t> here(p.size());
  std::vector<int> holders;
  std::size_t kept = 0;
  for (std::uint32_t s = 0; s < p.size();) {
    const Unit u = unit_of(p, b, s);
    s = u.first + u.count;
    const int owner = unit_ranks(std::span(p.x).subspan(u.first, u.count), holders);
    const bool held = owner == me || std::find(holders.begin(), holders.end(), me) != holders.end();
    std::fill_n(here.begin() + u.first, u.count, held ? owner == me : -1);
    if (held) kept += u.count;
  }
  // Laid out anew rather than erased in place, so that the dropped spheres' memory goes.
  Particles mine;
  mine.next_id = p.next_id;
  mine.reserve(kept);
  Bodies my_bodies;
  my_bodies.next_id = b.next_id;
  kept = 0;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    if (here[i] < 0) continue;
    const std::uint32_t body = p.body[i];
    if (body != kFreeBody && b.first[body] == i)
      append_body(my_bodies, body_state(b, body), static_cast<std::uint32_t>(mine.size()));
    append_sphere(mine, sphere_state(p, b, i, key[i]),
                  body == kFreeBody ? kFreeBody : static_cast<std::uint32_t>(my_bodies.size() - 1));
    key[kept] = key[i];
    owned[kept++] = static_cast<std::uint8_t>(here[i]);
  }
  key.resize(kept);
  key.shrink_to_fit();
  owned.resize(kept);
  owned.shrink_to_fit();
  p = std::move(mine);
  b = std::move(my_bodies);
  list_ghosts(p, b, [&](const Unit& u, std::vector<int>& ranks) {
    return unit_ranks(std::span(p.x).subspan(u.first, u.count), ranks);
  });
}

namespace {

constexpr std::size_t kGhostSphereBytes = 5 * sizeof(Vec3);
constexpr std::size_t kGhostBodyBytes = sizeof(Quaternion) + 6 * sizeof(Vec3);

}  // namespace

void Domain::exchange_ghosts(Particles& p, Bodies& b) {
  // Each side knows the sizes from its lists, so the buffers are sized once and no count
  // travels.
  ghosts_out_.resize(send.size());
  ghosts_in_.resize(recv.size());
  for (std::size_t d = 0; d < send.size(); ++d) {
    std::vector<char>& out = ghosts_out_[d];
    out.resize(send[d].size() * kGhostSphereBytes + send_bodies[d].size() * kGhostBodyBytes);
    char* at = out.data();
    const auto write = [&at](const auto& value) {
      std::memcpy(at, &value, sizeof(value));
      at += sizeof(value);
    };
    for (const std::uint32_t i : send[d])
      for (const Vec3& value : {p.x[i], p.v[i], p.omega[i], p.force[i], p.torque[i]}) write(value);
    for (const std::uint32_t k : send_bodies[d]) {
      write(b.q[k]);
      for (const Vec3& value :
           {b.x[k], b.v[k], b.angular_momentum[k], b.omega[k], b.force[k], b.torque[k]})
        write(value);
    }
  }
  for (std::size_t s = 0; s < recv.size(); ++s)
    ghosts_in_[s].resize(recv[s].size() * kGhostSphereBytes +
                         recv_bodies[s].size() * kGhostBodyBytes);
  comm_.exchange_sized(ghosts_out_, ghosts_in_);
  const std::vector<std::vector<char>>& from = ghosts_in_;
  for (std::size_t s = 0; s < recv.size(); ++s) {
    ByteReader in(from[s]);
    for (const std::uint32_t i : recv[s])
      for (Vec3* value : {&p.x[i], &p.v[i], &p.omega[i], &p.force[i], &p.torque[i]})
        *value = in.get<Vec3>();
    for (const std::uint32_t k : recv_bodies[s]) {
      b.q[k] = in.get<Quaternion>();
      for (Vec3* value :
           {&b.x[k], &b.v[k], &b.angular_momentum[k], &b.omega[k], &b.force[k], &b.torque[k]})
        *value = in.get<Vec3>();
    }
  }
}

Unit unit_of(const Particles& p, const Bodies& b, std::size_t i) {
  const std::uint32_t k = p.body[i];
  if (k == kFreeBody) return {static_cast<std::uint32_t>(i), 1};
  return {b.first[k], b.count[k]};
}

SphereState sphere_state(const Particles& p, const Bodies& b, std::size_t i, std::uint64_t key) {
  const std::uint32_t k = p.body[i];
  return {key,
          p.id[i],
          p.x[i],
          p.v[i],
          p.omega[i],
          p.force[i],
          p.torque[i],
          p.radius[i],
          p.mass[i],
          p.inv_mass[i],
          p.inv_inertia[i],
          p.material[i],
          k == kFreeBody ? kFreeBody : static_cast<std::uint32_t>(i - b.first[k])};
}

void append_sphere(Particles& p, const SphereState& s, std::uint32_t body) {
  p.id.push_back(s.id);
  p.x.push_back(s.x);
  p.v.push_back(s.v);
  p.omega.push_back(s.omega);
  p.force.push_back(s.force);
  p.torque.push_back(s.torque);
  p.radius.push_back(s.radius);
  p.mass.push_back(s.mass);
  p.inv_mass.push_back(s.inv_mass);
  p.inv_inertia.push_back(s.inv_inertia);
  p.material.push_back(s.material);
  p.body.push_back(body);
}

void Domain::gather_particles(const Particles& local, const Bodies& local_bodies, Particles& global,
                              Bodies& global_bodies) {
  // Each owned sphere, a clump's first sub-sphere followed by its clump; rank 0's own spheres
  // are read from its arrays, not copied into the gathered bytes.
  const bool root = comm_.rank() == 0;
  std::vector<char> mine;
  if (!root) {
    mine.reserve(static_cast<std::size_t>(std::count(owned.begin(), owned.end(), 1)) *
                     sizeof(SphereState) +
                 local_bodies.size() * sizeof(BodyState));
    for (std::size_t i = 0; i < local.size(); ++i) {
      if (!owned[i]) continue;
      const SphereState s = sphere_state(local, local_bodies, i, key[i]);
      put(mine, s);
      if (s.sub == 0) put(mine, body_state(local_bodies, local.body[i]));
    }
  }
  const std::vector<char> all = comm_.gather(mine);
  if (!root) return;
  // Each sphere's key and where it is — the offset of its record in the bytes, or with kLocal
  // its index in rank 0's arrays — sorted by key: 16 B a sphere, no copy of a record.
  constexpr std::size_t kLocal = std::size_t{1} << 63;
  std::vector<std::pair<std::uint64_t, std::size_t>> order;
  order.reserve(all.size() / sizeof(SphereState) + local.size());
  for (std::size_t i = 0; i < local.size(); ++i)
    if (owned[i]) order.emplace_back(key[i], kLocal | i);
  for (std::size_t at = 0; at < all.size();) {
    SphereState s;
    std::memcpy(&s, all.data() + at, sizeof s);
    order.emplace_back(s.key, at);
    at += sizeof s + (s.sub == 0 ? sizeof(BodyState) : 0);
  }
  std::sort(order.begin(), order.end());
  const std::uint64_t next_id = global.next_id, next_body_id = global_bodies.next_id;
  global = Particles{};
  global.next_id = next_id;
  global.reserve(order.size());
  global_bodies = Bodies{};
  global_bodies.next_id = next_body_id;
  for (const auto& [k, at] : order) {
    SphereState s;
    BodyState b{};
    if (at & kLocal) {
      const std::size_t i = at & ~kLocal;
      s = sphere_state(local, local_bodies, i, k);
      if (s.sub == 0) b = body_state(local_bodies, local.body[i]);
    } else {
      std::memcpy(&s, all.data() + at, sizeof s);
      if (s.sub == 0) std::memcpy(&b, all.data() + at + sizeof s, sizeof b);
    }
    if (s.sub == 0) append_body(global_bodies, b, static_cast<std::uint32_t>(global.size()));
    append_sphere(
        global, s,
        s.sub == kFreeBody ? kFreeBody : static_cast<std::uint32_t>(global_bodies.size() - 1));
  }
}

std::vector<std::uint64_t> Domain::morton_keys(const Particles& p, const Bodies& b, double cell) {
  // The owned units, each at the position that places it (a clump at its centre of mass) and
  // named by the key of its first sphere; the box of all of them, as the serial sort takes it.
  const auto first_of_unit = [&](std::size_t i) {
    return p.body[i] == kFreeBody || b.first[p.body[i]] == i;
  };
  const auto at = [&](std::size_t i) { return p.body[i] == kFreeBody ? p.x[i] : b.x[p.body[i]]; };
  constexpr double big = std::numeric_limits<double>::max();
  Vec3 lo{big, big, big}, hi = -lo;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (owned[i] && first_of_unit(i))
      for (int d = 0; d < 3; ++d) {
        lo[d] = std::min(lo[d], at(i)[d]);
        hi[d] = std::max(hi[d], at(i)[d]);
      }
  for (int d = 0; d < 3; ++d) {
    lo[d] = comm_.min(lo[d]);
    hi[d] = comm_.max(hi[d]);
  }
  const MortonCells cells = morton_cells(lo, hi, cell);
  // (code, old key, spheres) of every unit, sorted by code then old key: a unit's new first key
  // is the number of spheres before it. Every rank sorts them all (N log N per rank; a
  // distributed sort is left for later, docs/mpi.md).
  struct Entry {
    std::uint64_t code, key, count;
  };
  std::vector<char> mine;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (owned[i] && first_of_unit(i))
      put(mine, Entry{cells.code(at(i)), key[i], unit_of(p, b, i).count});
  const std::vector<char> all = comm_.all_gather(mine);
  std::vector<Entry> order;
  order.reserve(all.size() / sizeof(Entry));
  for (ByteReader in(all); !in.done();) order.push_back(in.get<Entry>());
  std::sort(order.begin(), order.end(), [](const Entry& x, const Entry& y) {
    return x.code != y.code ? x.code < y.code : x.key < y.key;
  });
  // New first key of each unit, looked up by its old first key.
  std::vector<std::pair<std::uint64_t, std::uint64_t>> by_old(order.size());
  std::uint64_t next = 0;
  for (std::size_t u = 0; u < order.size(); ++u) {
    by_old[u] = {order[u].key, next};
    next += order[u].count;
  }
  std::sort(by_old.begin(), by_old.end());
  std::vector<std::uint64_t> fresh(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::uint64_t sub = i - unit_of(p, b, i).first;
    fresh[i] = std::lower_bound(by_old.begin(), by_old.end(),
                                std::pair<std::uint64_t, std::uint64_t>{key[i] - sub, 0})
                   ->second +
               sub;
  }
  return fresh;
}

void Domain::rebalance(const Particles& p, std::span<const std::uint32_t> work) {
  constexpr double big = std::numeric_limits<double>::max();
  const std::size_t n = p.size();
  for (int d = 0; d < 3; ++d) {
    if (grid_.n[d] < 2) continue;
    double lo = big, hi = -big;
    for (std::size_t i = 0; i < n; ++i)
      if (work[i] > 0) {
        lo = std::min(lo, p.x[i][d]);
        hi = std::max(hi, p.x[i][d]);
      }
    lo = comm_.min(lo);
    hi = comm_.max(hi);
    if (!(hi > lo)) continue;  // no sphere, or all in one plane: the cuts stay
    // Integer work summed over the ranks: exact in any order, so every rank gets the same cuts.
    std::vector<std::uint64_t> histogram(kBalanceBins, 0);
    const double per_metre = static_cast<double>(kBalanceBins) / (hi - lo);
    for (std::size_t i = 0; i < n; ++i)
      if (work[i] > 0) {
        const auto b = static_cast<std::size_t>((p.x[i][d] - lo) * per_metre);
        histogram[std::min(b, kBalanceBins - 1)] += work[i];
      }
    comm_.sum(histogram);
    grid_.cuts[static_cast<std::size_t>(d)] = balanced_cuts(histogram, lo, hi, grid_.n[d], halo_);
  }
}

void Domain::account_load(std::uint64_t step) {
  owned_sphere_steps_ += owned_now_ * (step - accounted_step_);
  accounted_step_ = step;
  owned_now_ = static_cast<std::uint64_t>(std::count(owned.begin(), owned.end(), 1));
}

void Domain::resume_load(std::uint64_t owned_sphere_steps, std::uint64_t step) {
  owned_sphere_steps_ = owned_sphere_steps;
  accounted_step_ = step;
  owned_now_ = static_cast<std::uint64_t>(std::count(owned.begin(), owned.end(), 1));
}

std::vector<std::uint64_t> Domain::owned_sphere_steps(std::uint64_t step) {
  std::vector<std::uint64_t> per_rank(static_cast<std::size_t>(comm_.size()), 0);
  per_rank[static_cast<std::size_t>(comm_.rank())] =
      owned_sphere_steps_ + owned_now_ * (step - accounted_step_);
  comm_.sum(per_rank);
  return per_rank;
}

std::vector<SphereState> Domain::all_owned(const Particles& p, const Bodies& b,
                                           const std::function<bool(std::size_t)>& pick) {
  std::vector<char> mine;
  for (std::size_t i = 0; i < owned.size(); ++i)
    if (owned[i] && pick(i)) put(mine, sphere_state(p, b, i, key[i]));
  const std::vector<char> all = comm_.all_gather(mine);
  std::vector<SphereState> spheres;
  spheres.reserve(all.size() / sizeof(SphereState));
  for (ByteReader in(all); !in.done();) spheres.push_back(in.get<SphereState>());
  std::sort(spheres.begin(), spheres.end(),
            [](const SphereState& a, const SphereState& b) { return a.key < b.key; });
  return spheres;
}

void Domain::on_appended(std::size_t local_particles) {
  const std::size_t before = key.size();
  const std::uint8_t mine = comm_.rank() == 0;
  for (std::size_t i = before; i < local_particles; ++i) {
    key.push_back(particles_ + (i - before));
    owned.push_back(mine);
  }
  particles_ += local_particles - before;
}

void Domain::on_removed(std::span<const std::uint32_t> indices) {
  std::vector<char> mine;
  for (const std::uint32_t i : indices)
    if (owned[i]) put(mine, key[i]);
  const std::vector<char> all = comm_.all_gather(mine);
  std::vector<std::uint64_t> gone;
  gone.reserve(all.size() / sizeof(std::uint64_t));
  for (ByteReader in(all); !in.done();) gone.push_back(in.get<std::uint64_t>());
  std::sort(gone.begin(), gone.end());
  // The survivors in their order; each key drops by the number of deleted keys below it.
  std::size_t kept = 0;
  for (std::size_t i = 0, k = 0; i < key.size(); ++i) {
    if (k < indices.size() && indices[k] == i) {
      ++k;
      continue;
    }
    const auto below = std::lower_bound(gone.begin(), gone.end(), key[i]) - gone.begin();
    key[kept] = key[i] - static_cast<std::uint64_t>(below);
    owned[kept] = owned[i];
    ++kept;
  }
  key.resize(kept);
  owned.resize(kept);
  particles_ -= gone.size();
  // The ghost lists in the new numbering (the rebuild that follows reads which ranks held each
  // sphere from them); the clump lists are listed anew there.
  for (auto* lists : {&send, &recv})
    for (std::vector<std::uint32_t>& l : *lists) {
      std::size_t at = 0;
      for (const std::uint32_t i : l) {
        const auto below = std::lower_bound(indices.begin(), indices.end(), i);
        if (below != indices.end() && *below == i) continue;
        l[at++] = i - static_cast<std::uint32_t>(below - indices.begin());
      }
      l.resize(at);
    }
}

}  // namespace chutewear
