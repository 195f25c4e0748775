// SPDX-License-Identifier: MIT
#include "dem/mesh_wall.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace chutewear {

MeshWall::MeshWall(TriangleMesh mesh, MaterialId material, RigidMotion motion,
                   SurfaceMotion surface)
    : mesh_(std::move(mesh)), material_(material), motion_(motion), surface_(surface) {
  reference_.assign(mesh_.vertices().begin(), mesh_.vertices().end());
  if (norm2(surface_.belt_velocity) > 0.0) {
    face_belt_velocity_.resize(mesh_.num_triangles());
    for (std::size_t t = 0; t < mesh_.num_triangles(); ++t)
      face_belt_velocity_[t] = surface_.belt_velocity_on(mesh_.normal(TriangleId(t)));
  }
  for (const Vec3& x : mesh_.vertices()) {
    const Vec3 r = x - motion_.axis_point;
    axis_reach_ = std::max(axis_reach_, norm(r - dot(r, motion_.axis) * motion_.axis));
    const Vec3 s = x - surface_.spin_point;
    spin_reach_ = std::max(spin_reach_, norm(s - dot(s, surface_.spin_axis) * surface_.spin_axis));
  }
}

double MeshWall::max_displacement(double t0, double t1) const {
  return norm(motion_.velocity) * std::abs(t1 - t0) +
         std::abs(motion_.angle(t1) - motion_.angle(t0)) * axis_reach_ +
         deformation_travel_ * std::abs(ramp_fraction(t1) - ramp_fraction(t0)) +
         (deformation_.from.empty() ? 0.0 : kDeformationLag);
}

double MeshWall::ramp_fraction(double t) const {
  if (deformation_.from.empty()) return 0.0;
  return std::clamp((t - deformation_.t0) / (deformation_.t1 - deformation_.t0), 0.0, 1.0);
}

void MeshWall::set_deformation(MeshDeformation deformation) {
  const std::size_t nv = mesh_.num_vertices();
  if (deformation.from.size() != nv || deformation.to.size() != nv ||
      !(deformation.t1 > deformation.t0))
    throw RunError("mesh " + name() + ": a deformation needs one displacement per vertex (" +
                   std::to_string(nv) + ") and t1 > t0");
  deformation_travel_ = 0.0;
  for (std::size_t v = 0; v < nv; ++v)
    deformation_travel_ =
        std::max(deformation_travel_, norm(deformation.to[v] - deformation.from[v]));
  deformation_ = std::move(deformation);
  applied_fraction_ = -1.0;
}

void MeshWall::deform_to(double t) {
  if (deformation_.from.empty()) return;
  const double s = ramp_fraction(t);
  const bool at_end = s == 0.0 || s == 1.0;
  if (s == applied_fraction_ ||
      (!at_end && applied_fraction_ >= 0.0 &&
       deformation_travel_ * std::abs(s - applied_fraction_) < kDeformationLag))
    return;
  applied_fraction_ = s;
  place_vertices(s);
}

void MeshWall::place_vertices(double s) {
  std::vector<Vec3> x = reference_;
  if (!deformation_.from.empty())
    for (std::size_t v = 0; v < x.size(); ++v)
      x[v] = reference_[v] + deformation_.from[v] + s * (deformation_.to[v] - deformation_.from[v]);
  for (std::size_t v = 0; v < wear_.size(); ++v) x[v] += wear_[v];
  mesh_.move_vertices(x);
}

void MeshWall::set_wear(std::vector<Vec3> offsets) {
  if (offsets.size() != mesh_.num_vertices())
    throw RunError("mesh " + name() + ": wear needs one offset per vertex (" +
                   std::to_string(mesh_.num_vertices()) + ")");
  wear_ = std::move(offsets);
  place_vertices(applied_fraction_ < 0.0 ? 0.0 : applied_fraction_);
}

Vec3 MeshWall::deformation_velocity(TriangleId t, const Vec3& x, double time) const {
  const MeshDeformation& d = deformation_;
  if (d.from.empty() || time <= d.t0 || time >= d.t1) return {};
  // Barycentric coordinates of x (on the triangle's plane) from the sub-triangle areas.
  const auto [a, b, c] = mesh_.corners(t);
  const Vec3 n = cross(b - a, c - a);
  const double n2 = norm2(n);
  const double wa = dot(cross(c - b, x - b), n) / n2, wb = dot(cross(a - c, x - c), n) / n2;
  const auto& tri = mesh_.triangle(t);
  const double rate = 1.0 / (d.t1 - d.t0);
  auto vertex_rate = [&](std::uint32_t v) { return rate * (d.to[v] - d.from[v]); };
  return wa * vertex_rate(tri[0]) + wb * vertex_rate(tri[1]) +
         (1.0 - wa - wb) * vertex_rate(tri[2]);
}

double MeshWall::max_surface_speed() const {
  return norm(motion_.velocity) + std::abs(motion_.angular_speed) * axis_reach_ +
         norm(surface_.belt_velocity) + std::abs(surface_.spin_rate) * spin_reach_;
}

}  // namespace chutewear
