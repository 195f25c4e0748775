// SPDX-License-Identifier: MIT
#include "dem/material_presets.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace chutewear {
namespace {

// E from the paper's shear modulus G and Poisson ratio ν: G = E / (2 (1 + ν)), inverted.
double youngs_from_shear(double shear_modulus, double poisson) {
  return 2.0 * shear_modulus * (1.0 + poisson);
}

// Scales a design (any unit) so that its largest extent max_ij |ci − cj| + ri + rj equals
// `length` [m]; the shapes below are drawn in millimetres at roughly the right size.
std::vector<SubSphere> scaled_to_length(std::vector<SubSphere> design, double length) {
  double extent = 0.0;
  for (const SubSphere& a : design)
    for (const SubSphere& b : design)
      extent = std::max(extent, norm(a.centre - b.centre) + a.radius + b.radius);
  const double s = length / extent;
  for (SubSphere& b : design) {
    b.centre *= s;
    b.radius *= s;
  }
  return design;
}

// Soybean, 4 mm (Figure 4a): a slightly oblate, mildly triaxial ellipsoid 4.0 × 3.8 × 3.2 mm
// (semi-axes 2.0, 1.9, 1.6 mm). A central sphere fills the thickness; pairs on the x and y
// axes reach the ends of the long and middle axes with radii below the ellipsoid's curvature
// radii there (c²/a = 1.28 mm, c²/b = 1.35 mm) so they stay inside it; four diagonal spheres
// fill the rim between them.
std::vector<SubSphere> soybean_design() {
  return {{{0.0, 0.0, 0.0}, 1.6},    {{0.75, 0.0, 0.0}, 1.25},  {{-0.75, 0.0, 0.0}, 1.25},
          {{0.0, 0.6, 0.0}, 1.3},    {{0.0, -0.6, 0.0}, 1.3},   {{0.5, 0.45, 0.0}, 1.25},
          {{-0.5, 0.45, 0.0}, 1.25}, {{0.5, -0.45, 0.0}, 1.25}, {{-0.5, -0.45, 0.0}, 1.25}};
}

// Coal, 6 mm (Figure 4b): an irregular angular lump. A central sphere and smaller spheres near
// the corners of a skewed box about 4.5 × 3.5 × 2.8 (design units) with one corner chipped
// off; the unequal corner radii and positions give three distinct principal moments and flat
// faces between sharper corners.
std::vector<SubSphere> coal_design() {
  return {{{0.0, 0.0, 0.0}, 1.25},   {{1.3, 0.9, 0.5}, 0.9},     {{1.2, -0.8, 0.6}, 0.8},
          {{-1.4, 0.8, 0.45}, 0.85}, {{-1.1, -1.0, 0.55}, 0.75}, {{1.25, 0.7, -0.55}, 0.8},
          {{-1.3, -0.7, -0.5}, 0.9}, {{0.2, -0.95, -0.6}, 0.7},  {{-0.9, 0.9, -0.6}, 0.7}};
}

// Corn, 5 mm (Figure 4c): a flattened, tooth-shaped kernel, length : width : thickness about
// 1 : 0.66 : 0.38 (dent-corn proportions). All centres lie in the z = 0 plane so the thickness
// is one sphere diameter; two wide rows form the crown (+x) and the body tapers to the tip
// cap (−x).
std::vector<SubSphere> corn_design() {
  return {{{1.5, 0.7, 0.0}, 0.95},    {{1.5, -0.7, 0.0}, 0.95}, {{0.25, 0.55, 0.0}, 0.95},
          {{0.25, -0.55, 0.0}, 0.95}, {{-1.0, 0.0, 0.0}, 0.9},  {{-1.8, 0.0, 0.0}, 0.65}};
}

// Table 4 as printed for coal (no unit in the paper).
constexpr double kCoalTable4 = 8.658e-12;

// Coal's Archard coefficient W [1/Pa] from the wear tester, made on 2026-12-17 with
//   build/chutewear calibrate wear cases/wear-tester/coal.yaml --measured-rate 4.317e-5mm/h
// (the paper's rig: one 150 mm disc at 2000 rpm in 1643 coal spheres of 6 mm, Table 3's coal
// friction; rate window 0.3–0.6 s, steady: halves 0.0420 and 0.0462 mm/h). At W_ref = Table 4's
// 8.658e-12 the deepest ring (the rim) wore 0.04410 mm/h, so W = 8.658e-12 × 4.317e-5 / 0.04410
// = 8.475e-15 1/Pa (calibration.json: 8.47542679744284e-15), 1/1022 of Table 4's value
// (docs/materials.md "The wear coefficient").
constexpr double kCoalCalibrated = 8.475e-15;

// Table 2 (density, ν, G, restitution), Table 3 (calibrated μs and μr, pp and pg), Table 4 (W as
// printed): the preset's W is coal's calibrated value times Table 4's ratio to coal.
BulkMaterialPreset make_bulk(std::string name, double density, double poisson, double shear,
                             double restitution, double mu_s_pp, double mu_r_pp, double mu_s_pg,
                             double mu_r_pg, double table4_wear, double length,
                             std::vector<SubSphere> design) {
  BulkMaterialPreset p;
  p.material = {std::move(name), density, youngs_from_shear(shear, poisson), poisson};
  p.particle_particle = {restitution, mu_s_pp, mu_r_pp};
  p.particle_geometry = {restitution, mu_s_pg, mu_r_pg};
  p.table4_wear_coefficient = table4_wear;
  p.wear_coefficient = kCoalCalibrated * (table4_wear / kCoalTable4);
  p.length = length;
  p.shape = scaled_to_length(std::move(design), length);
  return p;
}

std::string list(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

std::vector<std::string> bulk_material_preset_names() {
  return {"coal", "soybean", "corn"};
}

std::vector<std::string> geometry_material_preset_names() {
  return {"steel", "belt"};
}

std::optional<BulkMaterialPreset> find_bulk_material_preset(std::string_view name) {
  //                      ρ [kg/m³] ν     G [Pa] e    μs,pp μr,pp  μs,pg μr,pg  Table 4   L [m]
  if (name == "coal")
    return make_bulk("coal", 1500.0, 0.3, 1e6, 0.2, 0.42, 0.012, 0.47, 0.018, kCoalTable4, 6e-3,
                     coal_design());
  if (name == "soybean")
    return make_bulk("soybean", 2000.0, 0.25, 1e6, 0.1, 0.34, 0.009, 0.34, 0.015, 5.364e-12, 4e-3,
                     soybean_design());
  if (name == "corn")
    return make_bulk("corn", 780.0, 0.438, 1e6, 0.1, 0.31, 0.008, 0.32, 0.016, 6.254e-12, 5e-3,
                     corn_design());
  return std::nullopt;
}

std::optional<GeometryMaterialPreset> find_geometry_material_preset(std::string_view name) {
  // Table 1: hopper and chute share ν = 0.31, G = 1e6 Pa, ρ = 7800 kg/m³; the belt has
  // ν = 0.49, G = 1e6 Pa, ρ = 2000 kg/m³.
  if (name == "steel")
    return GeometryMaterialPreset{{"steel", 7800.0, youngs_from_shear(1e6, 0.31), 0.31}};
  if (name == "belt")
    return GeometryMaterialPreset{{"belt", 2000.0, youngs_from_shear(1e6, 0.49), 0.49}};
  return std::nullopt;
}

BulkMaterialPreset bulk_material_preset(std::string_view name) {
  if (auto p = find_bulk_material_preset(name)) return *std::move(p);
  throw InputError("unknown bulk material preset '" + std::string(name) +
                   "' (valid: " + list(bulk_material_preset_names()) + ")");
}

GeometryMaterialPreset geometry_material_preset(std::string_view name) {
  if (auto p = find_geometry_material_preset(name)) return *std::move(p);
  throw InputError("unknown geometry material preset '" + std::string(name) +
                   "' (valid: " + list(geometry_material_preset_names()) + ")");
}

ClumpTemplate preset_clump_template(const BulkMaterialPreset& preset,
                                    const InertiaOptions& options) {
  return make_clump_template(preset.material.name, preset.shape, options);
}

}  // namespace chutewear
