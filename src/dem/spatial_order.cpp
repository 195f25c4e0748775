// SPDX-License-Identifier: MIT
#include "dem/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "dem/parallel.hpp"
#include "dem/parallel_sort.hpp"
#include "dem/permute_in_place.hpp"

namespace chutewear {
namespace {

// Spreads the low 21 bits of v to every third bit (the classic magic-number bit interleave).
std::uint64_t spread_bits(std::uint32_t v) {
  std::uint64_t x = v & 0x1FFFFFu;
  x = (x | x << 32) & 0x1F00000000FFFFull;
  x = (x | x << 16) & 0x1F0000FF0000FFull;
  x = (x | x << 8) & 0x100F00F00F00F00Full;
  x = (x | x << 4) & 0x10C30C30C30C30C3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}

template <class T>
void gather(std::vector<T>& v, const std::vector<std::uint32_t>& old_of_new) {
  thread_local std::vector<bool> done;
  permute_in_place(
      std::span<T>(v), [&](std::size_t s) { return old_of_new[s]; }, done);
}

}  // namespace

std::uint64_t morton_code(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return spread_bits(x) | spread_bits(y) << 1 | spread_bits(z) << 2;
}

namespace {
// 21 bits per axis.
constexpr double kMaxCell = 2097151.0;
}  // namespace

MortonCells morton_cells(const Vec3& lo, const Vec3& hi, double cell) {
  // An empty box (hi < lo) leaves the cell as it is.
  for (int d = 0; d < 3; ++d) cell = std::max(cell, (hi[d] - lo[d]) / kMaxCell);
  return {lo, 1.0 / cell};
}

std::uint64_t MortonCells::code(const Vec3& x) const {
  std::uint32_t c[3];
  for (int d = 0; d < 3; ++d)
    c[d] = static_cast<std::uint32_t>(std::clamp((x[d] - lo[d]) * inv_cell, 0.0, kMaxCell));
  return morton_code(c[0], c[1], c[2]);
}

SphereOrder morton_order(const Particles& p, const Bodies& b, double cell) {
  // The units in the old order, each at the position that places it.
  std::vector<std::uint32_t> first;  // old index of the unit's first sphere
  std::vector<Vec3> at;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    const std::uint32_t body = p.body[i];
    if (body == kFreeBody) {
      first.push_back(i);
      at.push_back(p.x[i]);
    } else if (b.first[body] == i) {
      first.push_back(i);
      at.push_back(b.x[body]);
    }
  }
  Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
          std::numeric_limits<double>::max()};
  Vec3 hi = -lo;
  for (const Vec3& x : at)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], x[d]);
      hi[d] = std::max(hi[d], x[d]);
    }
  const MortonCells cells = morton_cells(lo, hi, cell);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> key(at.size());
  for (std::uint32_t u = 0; u < at.size(); ++u) key[u] = {cells.code(at[u]), u};
  parallel_sort(key, threads_for(key.size()));  // (code, unit): no ties

  SphereOrder o;
  o.old_of_new.reserve(p.size());
  o.new_of_old.resize(p.size());
  o.new_body_of_old.resize(b.size());
  for (const auto& [code, u] : key) {
    const std::uint32_t i = first[u], body = p.body[i];
    const std::uint32_t count = body == kFreeBody ? 1 : b.count[body];
    if (body != kFreeBody) {
      o.new_body_of_old[body] = static_cast<std::uint32_t>(o.old_body_of_new.size());
      o.old_body_of_new.push_back(body);
    }
    for (std::uint32_t s = i; s < i + count; ++s) {
      o.new_of_old[s] = static_cast<std::uint32_t>(o.old_of_new.size());
      o.old_of_new.push_back(s);
    }
  }
  return o;
}

void apply_order(const SphereOrder& o, Particles& p, Bodies& b) {
  std::vector<std::function<void()>> jobs;
  const auto by = [&](auto& v, const std::vector<std::uint32_t>& old_of_new) {
    jobs.emplace_back([&v, &old_of_new] { gather(v, old_of_new); });
  };
  for (auto* v : {&p.x, &p.v, &p.omega, &p.force, &p.torque}) by(*v, o.old_of_new);
  for (auto* v : {&p.radius, &p.mass, &p.inv_mass, &p.inv_inertia}) by(*v, o.old_of_new);
  by(p.id, o.old_of_new);
  by(p.material, o.old_of_new);
  by(p.body, o.old_of_new);
  if (b.size() > 0) {
    for (auto* v : {&b.x, &b.v, &b.angular_momentum, &b.omega, &b.force, &b.torque, &b.inv_inertia})
      by(*v, o.old_body_of_new);
    for (auto* v : {&b.first, &b.count, &b.template_index}) by(*v, o.old_body_of_new);
    by(b.id, o.old_body_of_new);
    by(b.q, o.old_body_of_new);
    by(b.mass, o.old_body_of_new);
  }
  run_each(jobs, threads_for(p.size()));
  for (std::uint32_t& body : p.body)
    if (body != kFreeBody) body = o.new_body_of_old[body];
  for (std::uint32_t& f : b.first) f = o.new_of_old[f];
}

}  // namespace chutewear
