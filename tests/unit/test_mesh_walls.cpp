// SPDX-License-Identifier: MIT
// Mesh-wall building blocks: the pose of a moving mesh, belt velocities per face, the
// candidate-triangle list against brute force, and the per-triangle accumulators.
#include <gtest/gtest.h>

#include <numbers>

#include "dem/fill.hpp"
#include "dem/mesh_candidates.hpp"
#include "geometry/primitives.hpp"
#include "wear/triangle_fields.hpp"

namespace chutewear {
namespace {

RigidMotion turning_and_moving() {
  RigidMotion m;
  m.velocity = {0.3, -0.1, 0.2};
  m.axis_point = {0.1, 0.2, 0.0};
  m.axis = Vec3{1, 2, 2} / 3.0;
  m.angular_speed = 4.0;
  m.ramp_time = 0.5;
  return m;
}

TEST(MeshPose, RampedAngleAndRoundTrip) {
  const RigidMotion m = turning_and_moving();
  // Ramp: θ = ω t² / (2T) while t < T, then ω (t − T/2); the rate is continuous at T.
  EXPECT_DOUBLE_EQ(m.angle(0.25), 4.0 * 0.0625 / 1.0);
  EXPECT_DOUBLE_EQ(m.angle(1.0), 4.0 * 0.75);
  EXPECT_DOUBLE_EQ(m.rate(0.25), 2.0);
  const MeshPose pose(m, 1.3);
  const Vec3 x{0.4, -0.2, 0.7};
  EXPECT_LT(norm(pose.to_body(pose.to_world(x)) - x), 1e-15);
  // The axis point moves with the translation only; a point's distance to the axis is kept.
  EXPECT_LT(norm(pose.to_world(m.axis_point) - (m.axis_point + 1.3 * m.velocity)), 1e-15);
  const Vec3 r = x - m.axis_point, rw = pose.to_world(x) - pose.to_world(m.axis_point);
  EXPECT_NEAR(norm(r - dot(r, m.axis) * m.axis), norm(rw - dot(rw, m.axis) * m.axis), 1e-15);
  // Velocity of the material point = d/dt of its world position (central difference).
  const double h = 1e-6;
  const Vec3 fd = (MeshPose(m, 1.3 + h).to_world(x) - MeshPose(m, 1.3 - h).to_world(x)) / (2 * h);
  EXPECT_LT(norm(pose.velocity_at(pose.to_world(x)) - fd), 1e-8);
}

TEST(MeshWall, BeltVelocityIsTangentialWithTheBeltSpeedOnEveryFace) {
  CylinderSpec c;
  c.radius = 0.2;
  c.height = 0.5;
  c.segments = 24;
  c.normals = NormalSide::outside;
  SurfaceMotion belt;
  belt.belt_velocity = {0.0, 0.0, 2.0};  // along the roller's axis
  const MeshWall along(make_cylinder(c), MaterialId(0), {}, belt);
  belt.belt_velocity = {2.0, 0.0, 0.0};  // across it: zero where a face is normal to x
  const MeshWall across(make_cylinder(c), MaterialId(0), {}, belt);
  for (std::size_t t = 0; t < along.mesh().num_triangles(); ++t) {
    const auto id = TriangleId(t);
    const Vec3 n = along.mesh().normal(id);
    const Vec3 va = along.surface_velocity(id, {}), vc = across.surface_velocity(id, {});
    EXPECT_NEAR(norm(va), 2.0, 1e-12);
    EXPECT_NEAR(dot(va, n), 0.0, 1e-12);
    EXPECT_NEAR(dot(vc, n), 0.0, 1e-12);
    EXPECT_TRUE(norm(vc) < 1e-12 || std::abs(norm(vc) - 2.0) < 1e-12);
  }
}

TEST(MeshCandidates, MatchBruteForceForMovingMeshes) {
  ConicalHopperSpec h;
  h.top_radius = 0.1;
  h.outlet_radius = 0.02;
  h.height = 0.12;
  h.segments = 20;
  h.slant_segments = 4;
  DiscSpec d;
  d.radius = 0.08;
  d.radial_segments = 5;
  d.placement.translation = {0.0, 0.0, -0.02};
  std::vector<MeshWall> meshes;
  meshes.emplace_back(make_hopper(h), MaterialId(0), turning_and_moving());
  meshes.emplace_back(make_disc(d), MaterialId(0));
  RandomFill fill;
  fill.box = {{-0.1, -0.1, -0.04}, {0.15, 0.1, 0.15}};
  fill.radius_min = 0.002;
  fill.radius_max = 0.006;
  fill.count = 1500;
  fill.seed = 11;
  std::vector<Vec3> x;
  std::vector<double> r;
  for (const ParticleSpec& s : generate(fill)) {
    x.push_back(s.position);
    r.push_back(s.radius);
  }
  // One finder throughout, as the solver keeps it: its grids must follow the rigid motion
  // (they need not change), a deformation of the disc (they must) and a larger particle.
  MeshCandidateFinder finder;
  const auto check = [&](double t) {
    MeshCandidates grid;
    finder.build(meshes, t, x, r, 0.003, grid);
    const MeshCandidates brute = brute_force_mesh_candidates(meshes, t, x, r, 0.003);
    EXPECT_EQ(grid.row_start, brute.row_start) << "t = " << t;
    EXPECT_EQ(grid.ref, brute.ref) << "t = " << t;
    EXPECT_GT(grid.size(), 100u);
    return grid.size();
  };
  check(0.0);
  const std::size_t before = check(0.7);
  // The disc rises by 3 cm (far more than an elastic deformation, so the old grid would miss).
  MeshDeformation lift;
  lift.from.assign(meshes[1].mesh().num_vertices(), Vec3{});
  lift.to.assign(lift.from.size(), Vec3{0.0, 0.0, 0.03});
  lift.t0 = 0.7;
  lift.t1 = 0.8;
  meshes[1].set_deformation(lift);
  meshes[1].deform_to(0.8);
  EXPECT_NE(check(0.8), before);
  r[0] = 0.02;  // a larger particle: a larger reach
  check(0.8);
}

TEST(TriangleFields, WindowMeansPeaksAndImpacts) {
  PlateSpec p;
  p.length = p.width = 1.0;
  p.triangle_size = 1.0;  // two triangles of 0.5 m²
  const TriangleMesh mesh = make_plate(p);
  TriangleFields f(mesh.num_triangles());
  const double dt = 0.1;
  // Step 1: 10 N down on triangle 0, an impact at 2 m/s; step 2: 30 N and 4 N sideways.
  f.add(0, {0, 0, -10}, {1e-9, 0.5, 0.25}, 2.0);
  f.end_triangle_step(mesh, 0, dt);
  f.end_step(dt, false);
  f.add(0, {4, 0, -30}, {1e-9, 0.5, 0.25}, -1.0);
  f.end_triangle_step(mesh, 0, dt);
  f.end_step(dt, true);
  EXPECT_DOUBLE_EQ(f.wear_volume[0], 2e-9);
  EXPECT_EQ(f.impacts[0], 1u);
  EXPECT_DOUBLE_EQ(f.impact_speed_sum[0], 2.0);
  EXPECT_DOUBLE_EQ(f.peak_pressure[0], 30.0 / 0.5);
  // Window mean force (2 N + 0 + ...) / 0.2 s: (0.4 N·s, 0, −4 N·s) / 0.2 s.
  EXPECT_NEAR(f.window_mean_force[0].z, -20.0, 1e-12);
  const Traction tr = traction(f.window_mean_force[0], mesh.normal(TriangleId(0)), 0.5);
  EXPECT_NEAR(tr.pressure, 40.0, 1e-12);
  EXPECT_NEAR(tr.shear, 4.0, 1e-12);
  EXPECT_EQ(f.window_impulse[0], Vec3{});
  EXPECT_EQ(f.wear_volume[1], 0.0);
  const MeshTotals s = totals(f, mesh);
  EXPECT_DOUBLE_EQ(s.max_wear_depth, 2e-9 / 0.5);
  EXPECT_NEAR(s.mean_force.z, -20.0, 1e-12);
}

}  // namespace
}  // namespace chutewear
