// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>

#include "dem/time_step.hpp"

namespace chutewear {
namespace {

TEST(TimeStep, RayleighTimeOfTheSettleBenchmark) {
  // ../shared/bench/settle/in.settle quotes T_R = 2.63e-4 s for r = 2 mm, ρ = 1500, G = 1 MPa,
  // ν = 0.3 (LIGGGHTS fix check/timestep/gran); the formula gives 2.6294e-4 s.
  const Material bead{"bead", 1500.0, 2.6e6, 0.3};
  EXPECT_NEAR(rayleigh_time(0.002, bead), 2.63e-4, 0.005e-4);
}

TEST(TimeStep, HertzTimeMatchesTheClosedForm) {
  // t_c = 2.9432 δmax / v with δmax = (15 m* v² / (16 E* √R*))^{2/5} (PHYSICS.md C2).
  const double m = 2e-4, r = 0.002, e = 1e7, v = 1.5;
  const double d_max = std::pow(15.0 * m * v * v / (16.0 * e * std::sqrt(r)), 0.4);
  EXPECT_NEAR(hertz_contact_time(m, r, e, v), 2.9432 * d_max / v, 1e-3 * 2.9432 * d_max / v);
}

TEST(TimeStep, EstimateTakesTheShortestPairIncludingWalls) {
  World w;
  const MaterialId soft = w.materials.add({"soft", 1000, 1e6, 0.3});
  const MaterialId hard = w.materials.add({"hard", 7800, 2e11, 0.3});
  w.materials.set_interaction(soft, soft, {0.5, 0.5, 0.0});
  w.materials.set_interaction(soft, hard, {0.5, 0.5, 0.0});
  w.particles.add({{0, 0, 0.01}, {}, {}, 0.001, soft}, 1000);
  w.particles.add({{0, 0, 0.02}, {}, {}, 0.003, soft}, 1000);
  w.walls.push_back({"floor", {0, 0, 0}, {0, 0, 1}, hard});
  const TimeStepReport rep = estimate_time_steps(w, 2.0);
  EXPECT_NEAR(rep.rayleigh, rayleigh_time(0.001, w.materials[soft]), 1e-15);
  EXPECT_EQ(rep.shortest_pair, "soft–hard (wall)");
  const double m = w.particles.mass[0];
  EXPECT_DOUBLE_EQ(rep.contact_time,
                   hertz_contact_time(m, 0.001, w.materials.pair(soft, hard).e_eff, 2.0));
  // Free fall from 2 cm onto the floor: √(2 g h).
  EXPECT_NEAR(default_impact_velocity(w), std::sqrt(2 * 9.81 * 0.02), 1e-12);
}

}  // namespace
}  // namespace chutewear
