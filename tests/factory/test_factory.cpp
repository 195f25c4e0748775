// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dem/factory.hpp"
#include "dem/fill.hpp"
#include "dem/plane_wall.hpp"
#include "test_helpers.hpp"

namespace chutewear {
namespace {

using test::expect_input_error;

constexpr double kRho = 2500.0;

/// Particles the test "simulates": they fall at a constant speed and are dropped below z_drop.
struct FallingBed {
  std::vector<Vec3> x;
  std::vector<double> r;
  double speed = 1.0;  ///< m/s, downwards
  double z_drop = 0.5;

  void add(const InsertionBatch& b) {
    for (const Insertion& p : b.particles) {
      x.push_back(p.position);
      r.push_back(p.radius);
    }
  }
  void step(double dt) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      x[i].z -= speed * dt;
      if (x[i].z < z_drop) continue;
      x[k] = x[i];
      r[k] = r[i];
      ++k;
    }
    x.resize(k);
    r.resize(k);
  }
};

FactorySpec feed_spec() {
  FactorySpec s;
  s.name = "feed";
  s.region = Box{{0, 0, 1.0}, {0.2, 0.2, 1.05}};
  s.sizes = UniformSize{0.004, 0.006};
  s.density = kRho;
  s.velocity = {0, 0, -1};
  s.velocity_spread = {0.1, 0.1, 0.0};
  s.seed = 17;
  s.mass_rate = 2.0;
  s.start_time = 0.5;
  s.end_time = 5.5;
  s.insert_every = 0.01;
  return s;
}

TEST(ParticleFactory, DeliversTheMassFlowRateOverALongWindow) {
  ParticleFactory f(feed_spec());
  FallingBed bed;
  const double dt = 5e-4, half = 0.5 * f.sizes().max_mass();
  double t = 0.0, mass_at_1_5 = -1.0, worst_lead_lag = 0.0;
  std::uint64_t events = 0;
  while (t < 6.0) {
    const bool due = f.is_due(t);
    const InsertionBatch b = f.insert(t, bed.x, bed.r);
    ASSERT_EQ(due, f.state().events > events);
    events = f.state().events;
    if (due) {
      ASSERT_FALSE(b.shortfall) << "t = " << t;
      // The half-particle rule: placed mass within half a particle of rate × elapsed time.
      worst_lead_lag = std::max(worst_lead_lag, std::abs(f.mass_budget(t)));
      ASSERT_LE(std::abs(f.mass_budget(t)), half * (1 + 1e-12)) << "t = " << t;
    }
    if (t < 0.5 || t > 5.5 + 1e-9) {
      ASSERT_TRUE(b.particles.empty()) << "t = " << t;
    }
    for (const Insertion& p : b.particles) {
      ASSERT_NEAR(p.velocity.x, 0.0, 0.1);
      ASSERT_NEAR(p.velocity.y, 0.0, 0.1);
      ASSERT_EQ(p.velocity.z, -1.0);
    }
    bed.add(b);
    bed.step(dt);
    if (mass_at_1_5 < 0 && t >= 1.5 - 1e-9) mass_at_1_5 = f.state().placed_mass;
    t += dt;
  }
  const double total = f.state().placed_mass;
  const double rate_long = total / 5.0;
  const double rate_late = (total - mass_at_1_5) / 4.0;
  std::cout << "placed " << f.state().placed_count << " particles, " << total
            << " kg over 5 s: " << rate_long << " kg/s overall, " << rate_late
            << " kg/s over 1.5–5.5 s (target 2); worst |budget| " << worst_lead_lag
            << " kg, half the largest particle " << half << " kg; " << f.state().events
            << " events\n";
  EXPECT_NEAR(rate_long, 2.0, 0.02 * 2.0);
  EXPECT_NEAR(rate_late, 2.0, 0.02 * 2.0);
  // Stronger: the total is exact to half a particle (≈ 0.01 % of 10 kg here).
  EXPECT_NEAR(total, 10.0, half * (1 + 1e-12));
  EXPECT_FALSE(f.has_shortfall());
  EXPECT_TRUE(f.shortfall_message(6.0).empty());
  EXPECT_TRUE(f.state().finished);
  EXPECT_FALSE(f.is_due(7.0));
}

TEST(ParticleFactory, EventsFollowInsertEveryAndTheEndTime) {
  FactorySpec s = feed_spec();
  s.start_time = 0.1;
  s.end_time = 0.3;
  s.insert_every = 0.05;
  ParticleFactory f(s);
  std::vector<double> event_times;
  FallingBed bed;
  for (double t = 0.0; t < 0.4; t += 0.01) {
    const std::uint64_t before = f.state().events;
    bed.add(f.insert(t, bed.x, bed.r));
    if (f.state().events > before) event_times.push_back(t);
  }
  const double expected[] = {0.1, 0.15, 0.2, 0.25, 0.3};
  ASSERT_EQ(event_times.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(event_times[k], expected[k], 1e-9);
  EXPECT_NEAR(f.state().placed_mass, 2.0 * 0.2, 0.5 * f.sizes().max_mass());
}

/// Pairs (i ≥ first_new, j < i) closer than the sum of radii plus the gap (less a rounding
/// margin), by brute force.
int overlapping_pairs(const std::vector<Vec3>& x, const std::vector<double>& r, double gap,
                      std::size_t first_new) {
  int n = 0;
  for (std::size_t i = first_new; i < x.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const double d = r[i] + r[j] + gap;
      if (norm(x[i] - x[j]) < d - 1e-12) ++n;
    }
  return n;
}

TEST(ParticleFactory, InsertsWithoutOverlapsAgainstExistingParticlesWallsAndEachOther) {
  // Existing particles: a random fill in the lower half of the region.
  RandomFill fill;
  fill.box = {{0, 0, 0}, {0.1, 0.1, 0.05}};
  fill.radius_min = 0.004;
  fill.radius_max = 0.006;
  fill.count = 150;
  std::vector<Vec3> x;
  std::vector<double> r;
  for (const ParticleSpec& p : generate(fill)) {
    x.push_back(p.position);
    r.push_back(p.radius);
  }
  // Walls: an inclined plane z = x (particles above it) and a vertical plane x = 0.08.
  const PlaneWall incline{"incline", {0, 0, 0}, Vec3{-1, 0, 1} / std::sqrt(2.0), MaterialId{}};
  const PlaneWall side{"side", {0.08, 0, 0}, {-1, 0, 0}, MaterialId{}};
  const WallOverlapTest walls = [&](const Vec3& c, double rad) {
    return incline.contact(c, rad).overlap > 0.0 || side.contact(c, rad).overlap > 0.0;
  };
  FactorySpec s;
  s.name = "fill";
  s.region = Box{{0, 0, 0}, {0.1, 0.1, 0.1}};
  s.sizes = UniformSize{0.003, 0.005};
  s.density = kRho;
  s.count = 200;
  s.clearance = 0.0005;
  ParticleFactory f(s);
  const std::size_t first_new = x.size();
  const InsertionBatch b = f.insert(0.0, x, r, walls);
  ASSERT_EQ(b.particles.size(), 200u);
  EXPECT_FALSE(b.shortfall);
  EXPECT_TRUE(f.state().finished);
  for (const Insertion& p : b.particles) {
    EXPECT_TRUE(region_contains_sphere(s.region, p.position, p.radius));
    EXPECT_GE(-incline.contact(p.position, p.radius).overlap, s.clearance - 1e-12);
    EXPECT_GE(-side.contact(p.position, p.radius).overlap, s.clearance - 1e-12);
    x.push_back(p.position);
    r.push_back(p.radius);
  }
  // Brute force over every new–existing and new–new pair.
  EXPECT_EQ(overlapping_pairs(x, r, s.clearance, first_new), 0);
  // Nothing more: the count is placed.
  EXPECT_FALSE(f.is_due(1.0));
  EXPECT_TRUE(f.insert(1.0, x, r, walls).particles.empty());
}

TEST(ParticleFactory, AnnulusRegionAtARateWithoutOverlaps) {
  FactorySpec s;
  s.name = "hopper top";
  CylinderRegion c;
  c.centre_x = 0.3;
  c.centre_y = 0.1;
  c.radius = 0.15;
  c.inner_radius = 0.04;
  c.z_min = 2.0;
  c.z_max = 2.04;
  s.region = c;
  DiscreteSizes d;
  d.classes = {{0.003, 0.4, std::nullopt, 0}, {0.005, 0.6, 3e-4, 1}};
  s.sizes = d;
  s.density = kRho;
  s.mass_rate = 1.5;
  s.insert_every = 0.02;
  s.velocity = {0, 0, -0.5};
  ParticleFactory f(s);
  FallingBed bed;
  bed.speed = 0.5;
  bed.z_drop = 1.9;
  std::vector<Vec3> all_x;
  std::vector<double> all_r;
  for (double t = 0.0; t < 2.0; t += 1e-3) {
    const InsertionBatch b = f.insert(t, bed.x, bed.r);
    ASSERT_FALSE(b.shortfall);
    if (!b.particles.empty()) {
      // Brute-force check against what exists at this moment.
      std::vector<Vec3> x = bed.x;
      std::vector<double> r = bed.r;
      const std::size_t first_new = x.size();
      for (const Insertion& p : b.particles) {
        ASSERT_TRUE(region_contains_sphere(s.region, p.position, p.radius));
        ASSERT_TRUE(p.template_index == 0 || p.mass == 3e-4);
        x.push_back(p.position);
        r.push_back(p.radius);
      }
      ASSERT_EQ(overlapping_pairs(x, r, 0.0, first_new), 0) << "t = " << t;
    }
    bed.add(b);
    bed.step(1e-3);
  }
  EXPECT_NEAR(f.achieved_rate(2.0), 1.5, 0.02 * 1.5);
}

TEST(ParticleFactory, SameSeedSameInsertionsAndCheckpointsContinueBitForBit) {
  auto run = [](std::uint64_t seed, int steps, ParticleFactory* resume_into, int split) {
    FactorySpec s = feed_spec();
    s.seed = seed;
    s.start_time = 0.0;
    ParticleFactory f(s);
    FallingBed bed;
    std::vector<Insertion> out;
    for (int k = 0; k < steps; ++k) {
      if (resume_into && k == split) {
        // Continue in a fresh factory from a copy of the state, as a resumed run would.
        resume_into->set_state(f.state());
        f = *resume_into;
      }
      const InsertionBatch b = f.insert(k * 1e-3, bed.x, bed.r);
      out.insert(out.end(), b.particles.begin(), b.particles.end());
      bed.add(b);
      bed.step(1e-3);
    }
    return out;
  };
  const auto a = run(17, 300, nullptr, 0);
  const auto b = run(17, 300, nullptr, 0);
  FactorySpec s = feed_spec();
  s.start_time = 0.0;
  ParticleFactory fresh(s);
  const auto c = run(17, 300, &fresh, 137);
  const auto d = run(18, 300, nullptr, 0);
  ASSERT_GT(a.size(), 100u);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(a[i].position == b[i].position && a[i].velocity == b[i].velocity &&
                a[i].orientation == b[i].orientation && a[i].radius == b[i].radius);
    EXPECT_TRUE(a[i].position == c[i].position && a[i].orientation == c[i].orientation &&
                a[i].radius == c[i].radius);
  }
  EXPECT_FALSE(a[0].position == d[0].position);
}

// A stop request (Ctrl-C) during an event ends it at once with an empty, cancelled batch and the
// factory's state as before the call, so the event, called again, places exactly what an
// uninterrupted one does (a resumed run stays bit for bit the same).
TEST(ParticleFactory, AStopRequestCancelsTheEventAndLeavesTheStateUnchanged) {
  FactorySpec s = feed_spec();
  s.mass_rate.reset();
  s.end_time.reset();
  s.count = 200;
  s.start_time = 0.0;
  ParticleFactory whole(s), stopped(s);
  const InsertionBatch expected = whole.insert(0.0, {}, {});
  ASSERT_EQ(expected.particles.size(), 200u);
  int asked = 0;
  const InsertionBatch cancelled =
      stopped.insert(0.0, {}, {}, {}, [&asked] { return ++asked > 50; });
  EXPECT_TRUE(cancelled.cancelled);
  EXPECT_TRUE(cancelled.particles.empty());
  EXPECT_EQ(asked, 51);  // asked before every attempt, and stopped at the first "yes"
  EXPECT_EQ(stopped.state().rng, ParticleFactory(s).state().rng);
  EXPECT_EQ(stopped.state().placed_count, 0u);
  EXPECT_EQ(stopped.state().events, 0u);
  const InsertionBatch again = stopped.insert(0.0, {}, {});
  ASSERT_EQ(again.particles.size(), expected.particles.size());
  for (std::size_t i = 0; i < again.particles.size(); ++i)
    EXPECT_TRUE(again.particles[i].position == expected.particles[i].position);
  EXPECT_EQ(stopped.state().rng, whole.state().rng);
}

TEST(ParticleFactory, ReportsAShortfallWhenTheRegionIsFull) {
  FactorySpec s;
  s.name = "feed";
  s.region = Box{{0, 0, 0}, {0.04, 0.04, 0.04}};
  s.sizes = ConstantSize{.radius = 0.005};
  s.density = kRho;
  s.mass_rate = 5.0;
  s.insert_every = 0.01;
  s.max_attempts = 500;
  ParticleFactory f(s);
  std::vector<Vec3> x;
  std::vector<double> r;
  bool any_shortfall = false;
  for (int k = 0; k <= 100; ++k) {  // nothing moves away: the box fills up
    const InsertionBatch b = f.insert(k * 0.01, x, r);
    any_shortfall |= b.shortfall;
    for (const Insertion& p : b.particles) {
      x.push_back(p.position);
      r.push_back(p.radius);
    }
  }
  EXPECT_TRUE(any_shortfall);
  EXPECT_TRUE(f.has_shortfall());
  EXPECT_EQ(overlapping_pairs(x, r, 0.0, 0), 0);
  // Random sequential addition of spheres jams at 38 % solids (Cooper 1988, Phys. Rev. A 38,
  // 522); the box holds a few dozen particles, 1 % of the 5 kg the rate asks for.
  const double achieved = f.achieved_rate(1.0);
  EXPECT_LT(achieved, 0.1 * 5.0);
  EXPECT_GT(f.mass_budget(1.0), 4.0);  // the deficit is carried, not forgotten
  const std::string msg = f.shortfall_message(1.0);
  std::cout << msg << "\n";
  EXPECT_NE(msg.find("factory 'feed' placed 0.0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("kg/s of the requested 5 kg/s"), std::string::npos) << msg;
  EXPECT_NE(msg.find("region full — enlarge it or lower the rate"), std::string::npos) << msg;
}

TEST(ParticleFactory, CarriesTheDeficitAndCatchesUpOnceTheRegionFrees) {
  FactorySpec s = feed_spec();
  s.start_time = 0.0;
  s.end_time.reset();
  s.max_attempts = 50;
  ParticleFactory f(s);
  // A big sphere fills the region for the first 0.1 s.
  std::vector<Vec3> x{{0.1, 0.1, 1.025}};
  std::vector<double> r{0.5};
  for (double t = 0.0; t < 0.1; t += 0.01) EXPECT_TRUE(f.insert(t, x, r).particles.empty());
  EXPECT_TRUE(f.has_shortfall());
  EXPECT_GT(f.mass_budget(0.1), 0.18);
  FallingBed bed;
  double last_event = 0.0;
  for (double t = 0.1; t < 0.3; t += 1e-3) {
    const InsertionBatch b = f.insert(t, bed.x, bed.r);
    if (!b.particles.empty()) last_event = t;
    bed.add(b);
    bed.step(1e-3);
  }
  EXPECT_LE(std::abs(f.mass_budget(last_event)), 0.5 * f.sizes().max_mass());
  const std::string msg = f.shortfall_message(last_event);
  EXPECT_NE(msg.find("caught up later"), std::string::npos) << msg;
}

TEST(ParticleFactory, ByCountRetriesWhatDidNotFitAndSaysSo) {
  FactorySpec s;
  s.name = "batch";
  s.region = Box{{0, 0, 0}, {0.04, 0.04, 0.04}};
  s.sizes = ConstantSize{.radius = 0.005};
  s.density = kRho;
  s.count = 100;
  s.insert_every = 0.1;
  s.max_attempts = 200;
  ParticleFactory f(s);
  const InsertionBatch first = f.insert(0.0, {}, {});
  EXPECT_TRUE(first.shortfall);
  EXPECT_LT(first.particles.size(), 100u);
  const std::string msg = f.shortfall_message(0.0);
  EXPECT_NE(msg.find("factory 'batch' placed " + std::to_string(first.particles.size()) +
                     " of the requested 100 particles"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("lower the count"), std::string::npos) << msg;
  // The placed ones are taken away each time: the rest follows at later events.
  std::uint64_t placed = first.particles.size();
  for (int k = 1; k < 20 && !f.state().finished; ++k)
    placed += f.insert(0.1 * k, {}, {}).particles.size();
  EXPECT_EQ(placed, 100u);
  EXPECT_TRUE(f.state().finished);
  EXPECT_NE(f.shortfall_message(2.0).find("caught up later"), std::string::npos);
}

TEST(ParticleFactory, InsertionsCarryTemplateMaterialAndAUnitOrientation) {
  FactorySpec s;
  s.region = Box{{0, 0, 0}, {0.1, 0.1, 0.1}};
  DiscreteSizes d;
  d.basis = WeightBasis::number;
  d.classes = {{0.004, 1.0, 1e-4, 5}, {0.003, 1.0, 5e-5, 9}};
  s.sizes = d;
  s.density = kRho;
  s.material = MaterialId{3};
  s.count = 50;
  ParticleFactory f(s);
  const InsertionBatch b = f.insert(0.0, {}, {});
  ASSERT_EQ(b.particles.size(), 50u);
  double mass = 0;
  for (const Insertion& p : b.particles) {
    EXPECT_TRUE((p.template_index == 5 && p.mass == 1e-4 && p.radius == 0.004) ||
                (p.template_index == 9 && p.mass == 5e-5 && p.radius == 0.003));
    EXPECT_EQ(p.material, MaterialId{3});
    const auto& q = p.orientation;
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-14);
    mass += p.mass;
    const ParticleSpec sp = sphere_spec(p);
    EXPECT_EQ(sp.position, p.position);
    EXPECT_EQ(sp.radius, p.radius);
    EXPECT_EQ(sp.material, MaterialId{3});
  }
  EXPECT_DOUBLE_EQ(b.mass, mass);
  EXPECT_DOUBLE_EQ(f.state().placed_mass, mass);
}

TEST(ParticleFactory, BadSpecsAreInputErrors) {
  const auto with = [](auto change) {
    FactorySpec s = feed_spec();
    change(s);
    return [s] { ParticleFactory f(s); };
  };
  EXPECT_NO_THROW(with([](FactorySpec&) {})());
  expect_input_error(with([](FactorySpec& s) { s.mass_rate = 0.0; }),
                     "factory 'feed': mass_rate must be > 0 kg/s, got 0");
  expect_input_error(with([](FactorySpec& s) { s.mass_rate = -2.0; }), "mass_rate must be > 0");
  expect_input_error(with([](FactorySpec& s) { s.mass_rate.reset(); }),
                     "give count, mass_rate or both");
  expect_input_error(with([](FactorySpec& s) { s.count = 0; }), "count must be ≥ 1");
  expect_input_error(with([](FactorySpec& s) { s.end_time = 0.5; }),
                     "end_time (0.5 s) must be finite and after start_time (0.5 s)");
  expect_input_error(with([](FactorySpec& s) { s.insert_every = -1; }), "insert_every");
  expect_input_error(with([](FactorySpec& s) { s.velocity_spread.y = -0.1; }), "velocity_spread");
  expect_input_error(with([](FactorySpec& s) { s.clearance = -1e-3; }), "clearance");
  expect_input_error(with([](FactorySpec& s) { s.max_attempts = 0; }), "max_attempts");
  expect_input_error(with([](FactorySpec& s) { s.density = -1; }), "density must be > 0");
  expect_input_error(with([](FactorySpec& s) { s.sizes = ConstantSize{.radius = -0.004}; }),
                     "radius must be > 0 m, got -0.004");
  expect_input_error(
      with([](FactorySpec& s) { s.sizes = DiscreteSizes{{{.radius = 0.004, .weight = -1.0}}}; }),
      "classes[0].weight must be > 0");
  expect_input_error(with([](FactorySpec& s) {
                       s.region = Box{{0, 0, 1}, {0.2, 0.2, 1.0}};
                     }),
                     "factory 'feed': region box is empty or inverted in z");
  expect_input_error(with([](FactorySpec& s) { s.sizes = ConstantSize{.radius = 0.03}; }),
                     "smaller than a particle of radius 0.03 m");
}

}  // namespace
}  // namespace chutewear
