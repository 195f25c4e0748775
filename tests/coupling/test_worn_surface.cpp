// SPDX-License-Identifier: MIT
// The worn surface (wear/worn_surface.hpp): moving each vertex along the plate's inward normal
// by the area-weighted depth of its triangles removes exactly the Archard volume Σ A_t h_t,
// measured here independently as the volume of the solid between the rest and the moved
// surface (three tetrahedra per triangle prism), on an irregular, inclined mesh with random
// depths, over several updates.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "geometry/primitives.hpp"
#include "record.hpp"
#include "wear/worn_surface.hpp"

namespace chutewear {
namespace {

// A 1 m × 0.6 m plate of 50 mm cells, inclined 30° about y, its interior vertices jittered in
// the plane by up to 30 % of a cell so the triangle areas differ (up to a factor of ~3).
TriangleMesh irregular_inclined_plate() {
  PlateSpec spec;
  spec.length = 1.0;
  spec.width = 0.6;
  spec.triangle_size = 0.05;
  const TriangleMesh flat = make_plate(spec);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.015, 0.015);
  std::vector<Vec3> v(flat.vertices().begin(), flat.vertices().end());
  for (Vec3& p : v)
    if (std::abs(std::abs(p.x) - 0.5) > 1e-9 && std::abs(std::abs(p.y) - 0.3) > 1e-9) {
      p.x += jitter(rng);
      p.y += jitter(rng);
    }
  RigidTransform tilt;
  tilt.axis = {0, 1, 0};
  tilt.angle_deg = 30.0;
  for (Vec3& p : v) p = tilt.apply(p);
  return build_mesh("liner", v, {flat.triangles().begin(), flat.triangles().end()});
}

double tetrahedron_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return std::abs(dot(b - a, cross(c - a, d - a))) / 6.0;
}

// The solid between triangle abc and its copy a'b'c' moved along −n: a prism, cut into the
// tetrahedra (a b c a'), (b c a' b'), (c a' b' c').
double swept_volume(const TriangleMesh& rest, const std::vector<Vec3>& moved) {
  double volume = 0.0;
  for (std::size_t t = 0; t < rest.num_triangles(); ++t) {
    const auto [i, j, k] = rest.triangle(TriangleId(static_cast<std::uint32_t>(t)));
    const auto x = rest.vertices();
    volume += tetrahedron_volume(x[i], x[j], x[k], moved[i]) +
              tetrahedron_volume(x[j], x[k], moved[i], moved[j]) +
              tetrahedron_volume(x[k], moved[i], moved[j], moved[k]);
  }
  return volume;
}

TEST(WornSurface, RemovedVolumeEqualsTheArchardVolume) {
  const TriangleMesh rest = irregular_inclined_plate();
  const Vec3 n = plate_normal(rest);
  std::mt19937 rng(11);
  // Depths of up to 2 mm per update, concentrated on a band (a groove) plus scatter.
  std::uniform_real_distribution<double> scatter(0.0, 2e-4);
  std::vector<double> depth(rest.num_triangles(), 0.0);
  for (int update = 0; update < 5; ++update) {
    for (std::size_t t = 0; t < depth.size(); ++t) {
      const auto c = rest.corners(TriangleId(static_cast<std::uint32_t>(t)));
      const double along = dot((c[0] + c[1] + c[2]) / 3.0, Vec3{1, 0, 0});
      depth[t] += scatter(rng) + 2e-3 * std::exp(-std::pow(along / 0.1, 2));
    }
    const std::vector<double> d = vertex_wear_depths(rest, depth);
    std::vector<Vec3> moved(rest.vertices().begin(), rest.vertices().end());
    for (std::size_t v = 0; v < moved.size(); ++v) moved[v] -= d[v] * n;
    const double archard = archard_volume(rest, depth);
    // Round-off of ~1e3 terms of relative size 1e-16: 1e-9 is the bound, far above it.
    EXPECT_NEAR(swept_volume(rest, moved) / archard, 1.0, 1e-9) << "update " << update;
    EXPECT_NEAR(removed_volume(rest, d) / archard, 1.0, 1e-9) << "update " << update;
    test::record("swept_over_archard_minus_1_update_" + std::to_string(update),
                 swept_volume(rest, moved) / archard - 1.0);
  }
}

TEST(WornSurface, UniformDepthMovesEveryVertexByIt) {
  const TriangleMesh rest = irregular_inclined_plate();
  const std::vector<double> d =
      vertex_wear_depths(rest, std::vector<double>(rest.num_triangles(), 3e-3));
  // Σ A h / Σ A of equal h: exact but for the rounding of the two sums (a vertex has up to
  // ~8 triangles: a few ulps, and FMA contraction differs between builds), so 1e-14 relative.
  for (double x : d) EXPECT_NEAR(x, 3e-3, 3e-3 * 1e-14);
}

TEST(WornSurface, WrongCountThrowsRunError) {
  const TriangleMesh rest = irregular_inclined_plate();
  EXPECT_THROW(vertex_wear_depths(rest, std::vector<double>(3, 0.0)), RunError);
}

}  // namespace
}  // namespace chutewear
