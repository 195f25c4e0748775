// SPDX-License-Identifier: MIT
// The paper's materials (Ye et al. 2021, Tables 1–4, Figure 4) as presets.
#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "core/error.hpp"
#include "dem/material_presets.hpp"

namespace chutewear {
namespace {

struct Expected {
  std::string name;
  double density, poisson, restitution, mu_s_pp, mu_r_pp, mu_s_pg, mu_r_pg, wear, length;
};

TEST(MaterialPresets, BulkPresetsCarryThePapersNumbers) {
  // Table 2 (ρ, ν, e), Table 3 (μ), Table 4 (as printed), Figure 4 text (length), typed from
  // the paper.
  const Expected rows[] = {
      {"coal", 1500, 0.3, 0.2, 0.42, 0.012, 0.47, 0.018, 8.658e-12, 6e-3},
      {"soybean", 2000, 0.25, 0.1, 0.34, 0.009, 0.34, 0.015, 5.364e-12, 4e-3},
      {"corn", 780, 0.438, 0.1, 0.31, 0.008, 0.32, 0.016, 6.254e-12, 5e-3},
  };
  for (const Expected& x : rows) {
    const BulkMaterialPreset p = bulk_material_preset(x.name);
    EXPECT_EQ(p.material.name, x.name);
    EXPECT_EQ(p.material.density, x.density);
    EXPECT_EQ(p.material.poisson_ratio, x.poisson);
    // Table 2 gives G = 1e6 Pa for all three; E is derived, G must come back (round-off).
    EXPECT_NEAR(p.material.shear_modulus(), 1e6, 1e-6);
    EXPECT_EQ(p.particle_particle.restitution, x.restitution);
    EXPECT_EQ(p.particle_geometry.restitution, x.restitution);
    EXPECT_EQ(p.particle_particle.sliding_friction, x.mu_s_pp);
    EXPECT_EQ(p.particle_particle.rolling_friction, x.mu_r_pp);
    EXPECT_EQ(p.particle_geometry.sliding_friction, x.mu_s_pg);
    EXPECT_EQ(p.particle_geometry.rolling_friction, x.mu_r_pg);
    EXPECT_EQ(p.table4_wear_coefficient, x.wear);
    EXPECT_EQ(p.length, x.length);
  }
}

TEST(MaterialPresets, WearCoefficientsAreCoalsCalibrationAtTable4sRatios) {
  // Coal: `chutewear calibrate wear cases/wear-tester/coal.yaml --measured-rate 4.317e-5mm/h`
  // (docs/materials.md "The wear coefficient"), typed from its calibration.json.
  const double coal = bulk_material_preset("coal").wear_coefficient;
  EXPECT_EQ(coal, 8.475e-15);
  // Soybean and corn: Table 4's ratios to coal (one product and one quotient: 1e-15).
  EXPECT_NEAR(bulk_material_preset("soybean").wear_coefficient / coal, 5.364 / 8.658, 1e-15);
  EXPECT_NEAR(bulk_material_preset("corn").wear_coefficient / coal, 6.254 / 8.658, 1e-15);
  // Table 4 read as W in 1/Pa is 1022 times the tester's; the calibrated values are in the
  // 1e-15–1e-14 1/Pa that field wear of steel liners under coal implies (REAL-FLOW.md).
  for (const std::string& name : bulk_material_preset_names()) {
    const BulkMaterialPreset p = bulk_material_preset(name);
    EXPECT_NEAR(p.table4_wear_coefficient / p.wear_coefficient, 8.658e-12 / coal, 1e-9);
    EXPECT_GT(p.wear_coefficient, 1e-15);
    EXPECT_LT(p.wear_coefficient, 3e-14);
  }
}

TEST(MaterialPresets, GeometryPresetsFromTable1) {
  const GeometryMaterialPreset steel = geometry_material_preset("steel");
  EXPECT_EQ(steel.material.density, 7800.0);
  EXPECT_EQ(steel.material.poisson_ratio, 0.31);
  EXPECT_NEAR(steel.material.shear_modulus(), 1e6, 1e-6);
  const GeometryMaterialPreset belt = geometry_material_preset("belt");
  EXPECT_EQ(belt.material.density, 2000.0);
  EXPECT_EQ(belt.material.poisson_ratio, 0.49);
  EXPECT_NEAR(belt.material.shear_modulus(), 1e6, 1e-6);
}

TEST(MaterialPresets, UnknownNamesListTheValidOnes) {
  EXPECT_FALSE(find_bulk_material_preset("gravel").has_value());
  EXPECT_FALSE(find_geometry_material_preset("copper").has_value());
  try {
    bulk_material_preset("gravel");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown bulk material preset 'gravel' (valid: coal, soybean, corn)");
  }
  try {
    geometry_material_preset("copper");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown geometry material preset 'copper' (valid: steel, belt)");
  }
}

// Extent of a template along principal axis k: max (c_k + r) − min (c_k − r).
double extent(const ClumpTemplate& t, int k) {
  double lo = 1e300, hi = -1e300;
  for (const SubSphere& b : t.spheres) {
    lo = std::min(lo, b.centre[k] - b.radius);
    hi = std::max(hi, b.centre[k] + b.radius);
  }
  return hi - lo;
}

TEST(MaterialPresets, ShapesMatchTheStatedSizeAndForm) {
  for (const std::string& name : bulk_material_preset_names()) {
    const BulkMaterialPreset p = bulk_material_preset(name);
    const ClumpTemplate t = preset_clump_template(p);
    const ClumpTemplate fine = preset_clump_template(p, {3200});
    const Vec3 i = t.principal_moments;
    std::cout << name << ": " << t.spheres.size() << " spheres, length " << t.max_length * 1e3
              << " mm, extents " << extent(t, 0) * 1e3 << " x " << extent(t, 1) * 1e3 << " x "
              << extent(t, 2) * 1e3 << " mm, d_v " << t.equivalent_diameter * 1e3 << " mm, mass "
              << t.mass(p.material.density) * 1e6 << " mg, I/(m d_v^2) "
              << i.x / (t.volume * t.equivalent_diameter * t.equivalent_diameter) << " "
              << i.y / (t.volume * t.equivalent_diameter * t.equivalent_diameter) << " "
              << i.z / (t.volume * t.equivalent_diameter * t.equivalent_diameter)
              << ", bounding radius " << t.bounding_radius * 1e3 << " mm, r_min "
              << t.min_sub_radius * 1e3 << " mm, volume error vs 3200 "
              << std::abs(t.volume / fine.volume - 1) << "\n";
    // The largest extent is the paper's length (scaled exactly, round-off only).
    EXPECT_NEAR(t.max_length, p.length, 1e-15);
    EXPECT_FALSE(t.exact);  // all three shapes overlap
    // Default resolution against a 3200-column reference: the stated 1e-5.
    EXPECT_LT(std::abs(t.volume / fine.volume - 1), 1e-5);
    for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(i[k] / fine.principal_moments[k] - 1), 1e-5);
    EXPECT_GE(t.bounding_radius, 0.5 * p.length);
    EXPECT_LT(t.equivalent_diameter, p.length);
  }
  // Soybean: slightly oblate, mildly triaxial, 4.0 × 3.8 × 3.2 mm by design.
  const ClumpTemplate soy = preset_clump_template(bulk_material_preset("soybean"));
  EXPECT_NEAR(extent(soy, 0), 4.0e-3, 1e-12);
  EXPECT_NEAR(extent(soy, 1), 3.8e-3, 1e-12);
  EXPECT_NEAR(extent(soy, 2), 3.2e-3, 1e-12);
  // Corn: flat, thickness (along the largest-moment axis) under 0.4 of the length.
  const ClumpTemplate corn = preset_clump_template(bulk_material_preset("corn"));
  EXPECT_LT(extent(corn, 2), 0.4 * 5e-3);
  // Coal: irregular, three clearly distinct principal moments (≥ 5 % apart).
  const ClumpTemplate coal = preset_clump_template(bulk_material_preset("coal"));
  EXPECT_GT(coal.principal_moments.y / coal.principal_moments.x, 1.05);
  EXPECT_GT(coal.principal_moments.z / coal.principal_moments.y, 1.05);
}

}  // namespace
}  // namespace chutewear
