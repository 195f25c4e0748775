// SPDX-License-Identifier: MIT
// Test 7: the solver's promise (solver.hpp) that results are bitwise the same for any thread
// count: 1 500 spheres (more than kMinParallel, so the loops really fork, and more than
// kMinSorted, so the solver re-sorts them in space) falling into a box with friction and rolling
// friction onto a triangulated belt floor that records wear, stepped once on 1 and once on 2
// OpenMP threads from the same initial state. The same world checks the spatial sort: the
// motion of every sphere (by id) is that of the unsorted run up to rounding, and a solver
// resumed from the state mid-run continues bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <vector>

#include "core/error.hpp"
#include "dem/fill.hpp"
#include "dem/parallel.hpp"
#include "mesh_support.hpp"
#include "verification_support.hpp"

namespace chutewear::verification {
namespace {

struct State {
  std::vector<ParticleId> id;
  std::vector<Vec3> x, v, omega;
  std::uint64_t contacts = 0;               ///< contacts at the end (the run must exercise them)
  std::uint64_t rebuilds = 0;               ///< neighbour-list builds (and history carry-overs)
  std::vector<double> wear, normal_energy;  ///< per floor triangle
};

World falling_spheres() {
  World w;
  const Material solid = soft_solid(), liner = soft_liner();
  const MaterialId ball = w.materials.add(solid);
  const MaterialId box = w.materials.add(liner);
  w.materials.set_interaction(ball, ball, Interaction{0.5, 0.5, 0.05});
  w.materials.set_interaction(ball, box, Interaction{0.4, 0.4, 0.08, 1e-12});
  w.rolling = ConstantTorqueRolling{};
  SurfaceMotion belt;
  belt.belt_velocity = {0.3, 0.1, 0.0};
  w.meshes.push_back(floor_mesh(0.1, 0.004, box, belt));
  w.walls = {
      PlaneWall{"x0", {0, 0, 0}, {1, 0, 0}, box}, PlaneWall{"x1", {0.04, 0, 0}, {-1, 0, 0}, box},
      PlaneWall{"y0", {0, 0, 0}, {0, 1, 0}, box}, PlaneWall{"y1", {0, 0.04, 0}, {0, -1, 0}, box}};
  RandomFill fill;
  fill.box = {{0.002, 0.002, 0.002}, {0.038, 0.038, 0.08}};
  fill.radius_min = 0.001;
  fill.radius_max = 0.0016;
  fill.count = 1500;
  fill.seed = 7;
  fill.velocity = {0.1, -0.05, -1.0};
  fill.material = ball;
  for (const ParticleSpec& sp : generate(fill)) w.particles.add(sp, solid.density);
  return w;
}

// 5 µs is ~25 steps per contact of the smallest spheres at 1 m/s; in 8000 steps (40 ms) even
// the top spheres (thrown down at 1 m/s from 4 cm) land on the floor and on each other.
constexpr double kDt = 5e-6;
constexpr int kSteps = 8000;
// The sort test stops at the first landings: later, rounding differences grow through the
// collisions until spheres take other paths (after 8000 steps: mm apart).
constexpr int kSortedSteps = 3000;

State state_of(const World& w, const Solver& solver) {
  const ContactCounts& c = solver.contact_counts();
  return {w.particles.id,
          w.particles.x,
          w.particles.v,
          w.particles.omega,
          c.particle_particle + c.particle_wall + c.particle_mesh,
          solver.neighbor_rebuilds(),
          solver.mesh_fields(0).wear_volume,
          solver.mesh_fields(0).normal_energy};
}

State run(int threads, std::uint32_t sort_every = SolverSettings{}.sort_every) {
  const ScopedThreads scoped(threads);
  EXPECT_EQ(omp_get_max_threads(), threads);
  World w = falling_spheres();
  Solver solver(w, SolverSettings{kDt, 5e-4, 0.0, sort_every});
  for (int k = 0; k < kSteps; ++k) solver.step();
  return state_of(w, solver);
}

void expect_bitwise_equal(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x) << "particle " << i;
    EXPECT_EQ(a[i].y, b[i].y) << "particle " << i;
    EXPECT_EQ(a[i].z, b[i].z) << "particle " << i;
  }
}

TEST(Threads, OneAndTwoThreadsGiveBitwiseIdenticalResults) {
  const State one = run(1);
  const State two = run(2);
  record("contacts", static_cast<double>(one.contacts));
  record("neighbor_rebuilds", static_cast<double>(one.rebuilds));
  // The run must have exercised contacts and history carry-over across rebuilds.
  EXPECT_GT(one.contacts, 100u);
  static_assert(1500 > kMinParallel);
  EXPECT_GT(one.rebuilds, 2u);
  // Exact equality: no tolerance, this is the determinism contract.
  EXPECT_EQ(one.contacts, two.contacts);
  EXPECT_EQ(one.rebuilds, two.rebuilds);
  expect_bitwise_equal(one.x, two.x);
  expect_bitwise_equal(one.v, two.v);
  expect_bitwise_equal(one.omega, two.omega);
  EXPECT_EQ(one.wear, two.wear);
  EXPECT_EQ(one.normal_energy, two.normal_energy);
  double worn = 0.0;
  for (double q : one.wear) worn += q;
  EXPECT_GT(worn, 0.0);
}

// The largest distance between the same sphere's vectors in two runs, spheres matched by id.
double largest_difference(const State& a, const State& b, std::vector<Vec3> State::*field) {
  std::map<std::uint64_t, Vec3> by_id;
  for (std::size_t i = 0; i < b.id.size(); ++i) by_id[value(b.id[i])] = (b.*field)[i];
  double largest = 0.0;
  for (std::size_t i = 0; i < a.id.size(); ++i)
    largest = std::max(largest, norm((a.*field)[i] - by_id.at(value(a.id[i]))));
  return largest;
}

TEST(SpatialSort, SortedStorageMovesEverySphereAsTheInsertionOrderDoes) {
  World sorted_world = falling_spheres(), unsorted_world = falling_spheres();
  Solver sorted(sorted_world, SolverSettings{kDt, 5e-4, 0.0, 1});  // re-sorted at every rebuild
  Solver unsorted(unsorted_world, SolverSettings{kDt, 5e-4, 0.0, 0});
  for (int k = 0; k < kSortedSteps; ++k) {
    sorted.step();
    unsorted.step();
  }
  const State a = state_of(sorted_world, sorted), b = state_of(unsorted_world, unsorted);
  ASSERT_GT(a.rebuilds, 10u);
  EXPECT_NE(a.id, b.id);  // the storage order did change
  const double dx = largest_difference(a, b, &State::x);
  const double dv = largest_difference(a, b, &State::v);
  record("largest_position_difference", dx);
  record("largest_velocity_difference", dv);
  // Each pair, wall and mesh contact contributes the same force in both runs; only the order
  // of the per-sphere sums differs (a relative 1e-16 per step). Over these 3000 steps (the
  // first landings, 73 contacts at the end) that rounding grew to 3e-14 m and 3e-10 m/s
  // (measured), about tenfold per 250 steps at the end; a tangential spring lost or not
  // turned round at a re-sort changes a contact force by up to 2 μ Fn at once. The bounds
  // leave the rounding 2–3 decades.
  EXPECT_LT(dx, 1e-11);
  EXPECT_LT(dv, 1e-7);
  EXPECT_GT(a.contacts, 50u);
  EXPECT_EQ(a.contacts, b.contacts);
}

TEST(SpatialSort, ASolverResumedFromItsStateContinuesBitForBit) {
  World w = falling_spheres();
  const SolverSettings settings{kDt, 5e-4, 0.0, 1};
  Solver solver(w, settings);
  for (int k = 0; k < kSteps / 2; ++k) solver.step();
  World copy = w;
  Solver resumed(copy, settings, solver.state(), solver.neighbor_positions());
  const std::uint64_t rebuilds_before = solver.neighbor_rebuilds();
  for (int k = 0; k < kSteps / 2; ++k) {
    solver.step();
    resumed.step();
  }
  ASSERT_GT(solver.neighbor_rebuilds(), rebuilds_before + 2);  // re-sorted after the resume
  const State a = state_of(w, solver), b = state_of(copy, resumed);
  EXPECT_EQ(a.id, b.id);
  expect_bitwise_equal(a.x, b.x);
  expect_bitwise_equal(a.v, b.v);
  expect_bitwise_equal(a.omega, b.omega);
  EXPECT_EQ(a.wear, b.wear);
}

// The rolling spring (24 B per contact) is stored only for the model that has one (EPSD,
// contact_springs.hpp): the constant torque keeps none, EPSD one per contact of every kind,
// carried through the re-sorts (sort_every 1) and a resume bit for bit; a state without them
// does not resume an EPSD world.
TEST(SpatialSort, TheRollingSpringIsKeptOnlyForTheModelThatHasOne) {
  World constant = falling_spheres();
  Solver without(constant, SolverSettings{kDt, 5e-4, 0.0, 1});
  World epsd = falling_spheres();
  epsd.rolling = EpsdRolling{};
  const SolverSettings settings{kDt, 5e-4, 0.0, 1};
  Solver with(epsd, settings);
  for (int k = 0; k < kSortedSteps; ++k) {
    without.step();
    with.step();
  }
  const SolverState& a = without.state();
  EXPECT_TRUE(a.pair_springs.rolling.empty());
  EXPECT_TRUE(a.wall_springs.rolling.empty());
  EXPECT_TRUE(a.mesh_springs.rolling.empty());
  EXPECT_EQ(a.wall_springs.shear.size(), 4 * constant.particles.size());
  const SolverState& b = with.state();
  EXPECT_EQ(b.pair_springs.rolling.size(), b.pair_springs.shear.size());
  EXPECT_EQ(b.wall_springs.rolling.size(), 4 * epsd.particles.size());
  EXPECT_EQ(b.mesh_springs.rolling.size(), b.mesh_candidates.size());
  const auto loaded = [](const std::vector<Vec3>& v) {
    return std::count_if(v.begin(), v.end(), [](const Vec3& m) { return norm2(m) > 0.0; });
  };
  EXPECT_GT(loaded(b.pair_springs.rolling), 10);  // the springs are really in use

  World copy = epsd;
  Solver resumed(copy, settings, with.state(), with.neighbor_positions());
  const std::uint64_t rebuilds_before = with.neighbor_rebuilds();
  for (int k = 0; k < kSortedSteps; ++k) {
    with.step();
    resumed.step();
  }
  ASSERT_GT(with.neighbor_rebuilds(), rebuilds_before + 2);  // re-sorted after the resume
  expect_bitwise_equal(epsd.particles.omega, copy.particles.omega);
  expect_bitwise_equal(epsd.particles.x, copy.particles.x);

  SolverState lacking = with.state();
  lacking.wall_springs.rolling.clear();
  World other = epsd;
  EXPECT_THROW(Solver(other, settings, lacking, with.neighbor_positions()), RunError);
}

}  // namespace
}  // namespace chutewear::verification
