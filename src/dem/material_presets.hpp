// SPDX-License-Identifier: MIT
// The paper's bulk materials (coal, soybean, corn) and geometry materials (steel, belt) as named
// presets: Ye et al., Processes 2021, 9, 1847, Tables 1–4 and Figure 4. Values and the shape
// choices are documented in docs/materials.md.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dem/clump_template.hpp"
#include "dem/material.hpp"

namespace chutewear {

/// A bulk (particle) material of the paper with its calibrated interactions and shape.
struct BulkMaterialPreset {
  /// Name "coal", "soybean" or "corn"; density [kg/m³] and ν from Table 2, E = 2 G (1 + ν) from
  /// Table 2's shear modulus G, so Material::shear_modulus() returns the paper's G.
  Material material;
  /// Particle–particle: restitution (Table 2), μs,pp and μr,pp (Table 3, calibrated).
  Interaction particle_particle;
  /// Particle–geometry (steel and belt alike: the paper gives one set): restitution (Table 2),
  /// μs,pg and μr,pg (Table 3).
  Interaction particle_geometry;
  /// Archard wear coefficient W [1/Pa = m²/N] against steel (PHYSICS.md B1), consistent with
  /// the paper's wear tester: coal's from `chutewear calibrate wear` on the project's rig
  /// against the measured 4.317e-5 mm/h, soybean's and corn's coal's × Table 4's ratio to coal
  /// (docs/materials.md "The wear coefficient").
  double wear_coefficient = 0.0;
  /// Table 4's value as printed (the paper gives no unit); as W in 1/Pa it wears the wear
  /// tester about 1000 times faster than measured (1022×). A case asks for it with
  /// `wear_coefficient: table4` on the material.
  double table4_wear_coefficient = 0.0;
  /// The particle's length [m] (Figure 4 text): the shape's largest extent equals it.
  double length = 0.0;
  /// The multi-sphere shape [m] in its design frame (longest axis x, thinnest z); pass it to
  /// make_clump_template() for mass properties in the principal frame.
  std::vector<SubSphere> shape;
};

/// A geometry (wall) material of Table 1.
struct GeometryMaterialPreset {
  /// Name "steel" (hopper and chute) or "belt"; density and ν from Table 1, E = 2 G (1 + ν) from
  /// Table 1's shear modulus.
  Material material;
};

/// The bulk preset names, in the paper's order: coal, soybean, corn.
std::vector<std::string> bulk_material_preset_names();
/// The geometry preset names: steel, belt.
std::vector<std::string> geometry_material_preset_names();

/// The bulk preset of that name, or nothing.
std::optional<BulkMaterialPreset> find_bulk_material_preset(std::string_view name);
/// The geometry preset of that name, or nothing.
std::optional<GeometryMaterialPreset> find_geometry_material_preset(std::string_view name);

/// The bulk preset of that name; throws InputError naming it and listing the valid names.
BulkMaterialPreset bulk_material_preset(std::string_view name);
/// The geometry preset of that name; throws InputError naming it and listing the valid names.
GeometryMaterialPreset geometry_material_preset(std::string_view name);

/// The preset's clump template (make_clump_template with the preset's name and shape).
ClumpTemplate preset_clump_template(const BulkMaterialPreset& preset,
                                    const InertiaOptions& options = {});

}  // namespace chutewear
