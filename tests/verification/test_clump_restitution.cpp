// SPDX-License-Identifier: MIT
// The contact of a clump's sub-sphere uses the clump's mass as m* (PHYSICS.md A8, A1): a
// dumbbell standing upright, dropped without gravity onto a plane or a floor mesh, touches with
// its lower sphere right below its centre of mass, so the impact is central (no torque) and the
// clump rebounds like one body of mass M with the input restitution, v_out = e v0 (A3).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/bodies.hpp"
#include "mesh_support.hpp"
#include "verification_support.hpp"

namespace chutewear::verification {
namespace {

struct Rebound {
  double speed = 0.0;       ///< separation speed of the clump's centre [m/s]
  double spin = 0.0;        ///< |ω| after the impact [rad/s]
  double mass_ratio = 0.0;  ///< m* the sub-sphere carries / clump mass
  bool completed = false;
};

// Two touching spheres of radius r, stacked along z (the template's long principal axis x is
// turned onto z), the lower one a gap above the floor, falling at v0.
Rebound drop_dumbbell(double restitution, bool mesh, double v0) {
  const ScopedThreads one(1);
  const double r = 0.005, gap = 1e-4, dt = 1e-6;
  World w;
  const Material solid = soft_solid(), liner = soft_liner();
  const MaterialId ball = w.materials.add(solid);
  const MaterialId floor = w.materials.add(liner);
  w.materials.set_interaction(ball, ball, Interaction{0.5, 0.5, 0.0});
  w.materials.set_interaction(ball, floor, Interaction{restitution, 0.5, 0.0});
  w.gravity = {};
  w.rolling = NoRolling{};
  if (mesh) {
    w.meshes.push_back(floor_mesh(0.1, 0.01, floor));
  } else {
    w.walls.push_back(PlaneWall{"floor", {0, 0, 0}, {0, 0, 1}, floor});
  }
  const std::vector<SubSphere> s = {{{0, -r, 0}, r}, {{0, r, 0}, r}};
  w.clump_templates.push_back(make_clump_template("dumbbell", s));
  const Quaternion q = from_axis_angle({0, 1, 0}, std::numbers::pi / 2);
  // Off the grid's vertices and edges, so the mesh contact is a face contact.
  add_clump(w.bodies, w.particles, w.clump_templates[0], 0, {0.0013, 0.0027, 2 * r + gap}, q,
            {0, 0, -v0}, {}, ball, solid.density);
  const Particles& p = w.particles;
  // Upright: one sphere right above the other.
  EXPECT_LT(std::hypot(p.x[0].x - p.x[1].x, p.x[0].y - p.x[1].y), 1e-12);
  EXPECT_NEAR(std::abs(p.x[0].z - p.x[1].z), 2 * r, 1e-12);
  Rebound out;
  out.mass_ratio = p.mass[0] / w.bodies.mass[0];
  Solver solver(w, SolverSettings{dt, 0.002});
  auto touching = [&] {
    const ContactCounts& n = solver.contact_counts();
    return n.particle_wall + n.particle_mesh;
  };
  bool touched = false;
  for (int k = 0; k < 100000; ++k) {
    solver.step();
    if (touching() > 0) {
      EXPECT_EQ(touching(), 1u);  // only the lower sphere, once
      touched = true;
    } else if (touched) {
      out.completed = true;
      break;
    }
  }
  out.speed = w.bodies.v[0].z;
  out.spin = norm(w.bodies.omega[0]);
  return out;
}

// With the tension left in (the default) the β(e) damping reproduces e exactly for the m* it is
// given (Restitution.*WithTension: within 1.7e-3), so 1 % holds only if m* is the clump's mass:
// with the sub-sphere's half of it the damping ratio would drop by √2 and e = 0.5 would come
// out as about 0.62 (e = 0.9 as 0.93).
TEST(ClumpRestitution, UprightDumbbellReboundsWithTheInputRestitution) {
  const double v0 = 1.0;
  for (const bool mesh : {false, true}) {
    for (const double e : {0.5, 0.9}) {
      const Rebound r = drop_dumbbell(e, mesh, v0);
      ASSERT_TRUE(r.completed);
      EXPECT_DOUBLE_EQ(r.mass_ratio, 1.0);  // the sub-sphere carries the clump's mass
      const std::string name =
          std::string(mesh ? "mesh" : "plane") + (e < 0.9 ? "_e05" : "_e09") + "_rebound_error";
      record(name.c_str(), rel_error(r.speed, e * v0));
      EXPECT_NEAR(r.speed / (e * v0), 1.0, 0.01) << (mesh ? "mesh" : "plane") << ", e = " << e;
      // A central impact: nothing sets the dumbbell turning.
      EXPECT_LT(r.spin, 1e-9) << (mesh ? "mesh" : "plane") << ", e = " << e;
    }
  }
}

}  // namespace
}  // namespace chutewear::verification
