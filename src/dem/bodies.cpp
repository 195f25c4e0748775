// SPDX-License-Identifier: MIT
#include "dem/bodies.hpp"

#include <algorithm>

#include "dem/rigid_body.hpp"

namespace chutewear {

BodyState body_state(const Bodies& b, std::size_t k) {
  return {b.id[k],
          b.x[k],
          b.v[k],
          b.q[k],
          b.angular_momentum[k],
          b.omega[k],
          b.force[k],
          b.torque[k],
          b.mass[k],
          b.inv_inertia[k],
          b.count[k],
          b.template_index[k]};
}

void append_body(Bodies& b, const BodyState& s, std::uint32_t first) {
  b.id.push_back(s.id);
  b.x.push_back(s.x);
  b.v.push_back(s.v);
  b.q.push_back(s.q);
  b.angular_momentum.push_back(s.angular_momentum);
  b.omega.push_back(s.omega);
  b.force.push_back(s.force);
  b.torque.push_back(s.torque);
  b.mass.push_back(s.mass);
  b.inv_inertia.push_back(s.inv_inertia);
  b.first.push_back(first);
  b.count.push_back(s.count);
  b.template_index.push_back(s.template_index);
}

void add_clump(Bodies& bodies, Particles& particles, const ClumpTemplate& tmpl,
               std::uint32_t template_index, const Vec3& x, const Quaternion& q, const Vec3& v,
               const Vec3& omega, MaterialId material, double density) {
  const std::uint32_t b = static_cast<std::uint32_t>(bodies.size());
  const double mass = tmpl.mass(density);
  const Vec3 inertia = tmpl.principal_inertia(density);
  append_body(bodies,
              {bodies.next_id++,
               x,
               v,
               q,
               angular_momentum_world(q, omega, inertia),
               omega,
               {},
               {},
               mass,
               Vec3{1.0 / inertia.x, 1.0 / inertia.y, 1.0 / inertia.z},
               static_cast<std::uint32_t>(tmpl.spheres.size()),
               template_index},
              static_cast<std::uint32_t>(particles.size()));
  for (const SubSphere& s : tmpl.spheres) {
    particles.add(ParticleSpec{x + rotate(q, s.centre), v, omega, s.radius, material}, density);
    const std::size_t i = particles.size() - 1;
    particles.mass[i] = mass;
    particles.inv_mass[i] = 0.0;
    particles.inv_inertia[i] = 0.0;
    particles.body[i] = b;
  }
  place_sub_spheres(bodies, b, tmpl, particles);
}

void place_sub_spheres(const Bodies& bodies, std::size_t b, const ClumpTemplate& tmpl,
                       Particles& particles) {
  const Vec3 x = bodies.x[b], v = bodies.v[b], w = bodies.omega[b];
  // The orientation's matrix once, then a product per sub-sphere (fewer operations than a
  // quaternion rotation each).
  const Mat3 rotation = to_matrix(bodies.q[b]);
  for (std::uint32_t k = 0; k < bodies.count[b]; ++k) {
    const std::size_t i = bodies.first[b] + k;
    const Vec3 r = rotation * tmpl.spheres[k].centre;
    particles.x[i] = x + r;
    particles.v[i] = v + cross(w, r);
    particles.omega[i] = w;
  }
}

std::vector<std::uint32_t> whole_clumps(std::span<const std::uint32_t> spheres,
                                        const Bodies& bodies, const Particles& particles) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i : spheres) {
    const std::uint32_t b = particles.body[i];
    if (b == kFreeBody) {
      out.push_back(i);
      continue;
    }
    for (std::uint32_t k = 0; k < bodies.count[b]; ++k) out.push_back(bodies.first[b] + k);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void remove_bodies_of(std::span<const std::uint32_t> spheres, Bodies& bodies,
                      Particles& particles) {
  if (bodies.size() == 0) return;
  std::vector<char> gone(bodies.size(), 0);
  for (std::uint32_t i : spheres)
    if (particles.body[i] != kFreeBody) gone[particles.body[i]] = 1;
  // New body numbers, and each kept body's first sphere after the deletion.
  std::vector<std::uint32_t> new_body(bodies.size(), kFreeBody);
  Bodies kept;
  kept.next_id = bodies.next_id;
  std::size_t removed_before = 0, k = 0;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    while (k < spheres.size() && spheres[k] < bodies.first[b]) {
      ++k;
      ++removed_before;
    }
    if (gone[b]) continue;
    new_body[b] = static_cast<std::uint32_t>(kept.size());
    append_body(kept, body_state(bodies, b),
                static_cast<std::uint32_t>(bodies.first[b] - removed_before));
  }
  for (std::uint32_t& b : particles.body)
    if (b != kFreeBody) b = new_body[b];
  bodies = std::move(kept);
}

}  // namespace chutewear
