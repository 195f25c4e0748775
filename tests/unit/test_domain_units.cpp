// SPDX-License-Identifier: MIT
// Clumps in a decomposed run (dem/domain.hpp): a unit (free sphere or whole clump) is owned by
// the box of its first sphere and held whole by every rank near one of its spheres; the global
// Morton keys of the units are the serial sort's order (spatial_order.hpp).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "dem/bodies.hpp"
#include "dem/clump_template.hpp"
#include "dem/domain.hpp"
#include "dem/solo_comm.hpp"
#include "dem/spatial_order.hpp"

namespace chutewear {
namespace {

// Two unit boxes along x, cut at x = 1; halo 0.1.
Domain two_boxes(SoloComm& solo) {
  return Domain(solo, make_domain_grid({0, 0, 0}, {2, 1, 1}, {2, 1, 1}), 0.1, 0, 0, 0);
}

TEST(DomainUnits, AFreeSphereIsOwnedByItsBoxAndHeldWithinTheHalo) {
  SoloComm solo;
  const Domain d = two_boxes(solo);
  std::vector<int> holders;
  const std::vector<Vec3> deep{{0.5, 0.5, 0.5}}, near_cut{{0.95, 0.5, 0.5}};
  EXPECT_EQ(d.unit_ranks(deep, holders), 0);
  EXPECT_TRUE(holders.empty());
  EXPECT_EQ(d.unit_ranks(near_cut, holders), 0);
  EXPECT_EQ(holders, std::vector<int>{1});
}

TEST(DomainUnits, AClumpIsOwnedByItsFirstSubSpheresBoxAndHeldWhole) {
  SoloComm solo;
  const Domain d = two_boxes(solo);
  std::vector<int> holders;
  // Its first sub-sphere deep in box 1, the last across the cut and farther than the halo
  // from box 1's side: box 1 owns it all, box 0 holds it all.
  const std::vector<Vec3> across{{1.5, 0.5, 0.5}, {1.2, 0.5, 0.5}, {0.8, 0.5, 0.5}};
  EXPECT_EQ(d.unit_ranks(across, holders), 1);
  EXPECT_EQ(holders, std::vector<int>{0});
  // Wholly inside box 0, away from the cut: nobody else holds it.
  const std::vector<Vec3> inside{{0.3, 0.5, 0.5}, {0.5, 0.5, 0.5}};
  EXPECT_EQ(d.unit_ranks(inside, holders), 0);
  EXPECT_TRUE(holders.empty());
}

// Free spheres and dumbbells at random: the keys the decomposition gives (one rank owning all,
// keys 0, 1, … in storage order) are the new places of the serial sort, the sub-spheres of a
// clump consecutive.
TEST(DomainUnits, MortonKeysAreTheSerialSortsOrderWithClumpsWhole) {
  Particles p;
  Bodies b;
  const SubSphere halves[] = {{{0.0, 0.0, -0.002}, 0.002}, {{0.0, 0.0, 0.002}, 0.002}};
  const ClumpTemplate dumbbell = make_clump_template("dumbbell", halves);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 0.1);
  for (int k = 0; k < 200; ++k) {
    const Vec3 x{u(rng), u(rng), u(rng)};
    if (k % 3 == 0)
      add_clump(b, p, dumbbell, 0, x, Quaternion{}, {}, {}, MaterialId(0), 1000.0);
    else
      p.add(ParticleSpec{x, {}, {}, 0.002, MaterialId(0)}, 1000.0);
  }
  const double cell = 0.01;
  SoloComm solo;
  Domain d(solo, DomainGrid{}, 0.0, 8, p.size(), p.size());
  const std::vector<std::uint64_t> keys = d.morton_keys(p, b, cell);
  const SphereOrder o = morton_order(p, b, cell);
  ASSERT_EQ(keys.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(keys[i], o.new_of_old[i]) << i;
}

}  // namespace
}  // namespace chutewear
