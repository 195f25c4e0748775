// SPDX-License-Identifier: MIT
#include "wear/worn_surface.hpp"

#include <string>

#include "core/error.hpp"

namespace chutewear {

namespace {

TriangleId tri(std::size_t t) {
  return TriangleId(static_cast<std::uint32_t>(t));
}

}  // namespace

std::vector<double> vertex_wear_depths(const TriangleMesh& rest, std::span<const double> depth) {
  if (depth.size() != rest.num_triangles())
    throw RunError("mesh " + rest.name() + ": " + std::to_string(depth.size()) +
                   " triangle depths for " + std::to_string(rest.num_triangles()) + " triangles");
  std::vector<double> worn(rest.num_vertices(), 0.0), area(rest.num_vertices(), 0.0);
  for (std::size_t t = 0; t < rest.num_triangles(); ++t)
    for (const std::uint32_t v : rest.triangle(tri(t))) {
      worn[v] += rest.area(tri(t)) * depth[t];
      area[v] += rest.area(tri(t));
    }
  for (std::size_t v = 0; v < worn.size(); ++v)
    if (area[v] > 0.0) worn[v] /= area[v];
  return worn;
}

double removed_volume(const TriangleMesh& rest, std::span<const double> vertex_depth) {
  double v = 0.0;
  for (std::size_t t = 0; t < rest.num_triangles(); ++t) {
    const Triangle& k = rest.triangle(tri(t));
    v += rest.area(tri(t)) * (vertex_depth[k[0]] + vertex_depth[k[1]] + vertex_depth[k[2]]) / 3.0;
  }
  return v;
}

double archard_volume(const TriangleMesh& rest, std::span<const double> depth) {
  double v = 0.0;
  for (std::size_t t = 0; t < rest.num_triangles(); ++t) v += rest.area(tri(t)) * depth[t];
  return v;
}

Vec3 plate_normal(const TriangleMesh& rest) {
  Vec3 n{};
  for (std::size_t t = 0; t < rest.num_triangles(); ++t)
    n += rest.area(tri(t)) * rest.normal(tri(t));
  return n / norm(n);
}

}  // namespace chutewear
