// SPDX-License-Identifier: MIT
#include "io/transfer_chute_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <optional>
#include <sstream>

#include "dem/clump_template.hpp"
#include "dem/material_presets.hpp"
#include "dem/time_step.hpp"
#include "io/belt_capacity.hpp"
#include "io/transfer_chute_params.hpp"
#include "io/yaml_text.hpp"

namespace chutewear {

namespace {

constexpr double kGravity = 9.81;  // m/s²
constexpr double kDeg = std::numbers::pi / 180.0;
// The stream must meet the chute at least this much steeper than the plate [degrees], or it
// grazes it and, steeper still, passes under its upper edge.
constexpr double kMinImpactAngleDeg = 2.0;
// Solid fraction of a loose bed of lumps: coal's 850 kg/m³ bulk (REAL-FLOW.md; CEMA table 3-3:
// bituminous coal 720–860 kg/m³) over its 1500 kg/m³ lumps.
constexpr double kBedSolidFraction = 850.0 / 1500.0;
// Sub-sphere steps per second of wall time on 2 cores for clump flows on the chute, measured on
// the default case (docs/performance.md, "The transfer chute default case"); the automatic
// coarse-graining factor uses it to keep the run within its budget.
constexpr double kParticleStepsPerSecond = 5e6;
// A lump may be at most this share of the belt's usable width and of the chute's width: a
// coarser bed has too few lumps across to form a trough profile or a sliding layer.
constexpr double kMaxLumpShareOfWidth = 1.0 / 8.0;
// Downward speed of the lumps the belt-bed inlet places [m/s].
constexpr double kInletFallSpeed = 1.5;
// The time-step rule the expanded case uses (docs/case-format.md, time_step).
constexpr double kRayleighFraction = 0.15;

// The particle at scale s: a preset clump's template scaled (dem/clump_template.hpp), or a
// sphere.
struct Lump {
  std::size_t spheres = 1;       ///< sub-spheres
  double volume = 0.0;           ///< m³
  double bounding_radius = 0.0;  ///< m
  double smallest_radius = 0.0;  ///< m, of the sub-spheres
};

Lump lump_at(const TransferChuteParams& p, const std::optional<ClumpTemplate>& clump, double s) {
  if (clump) {
    const ClumpTemplate t = scaled_clump_template(*clump, s);
    return {t.spheres.size(), t.volume, t.bounding_radius, t.min_sub_radius};
  }
  const double r = p.sphere_radius * s;
  return {1, 4.0 / 3.0 * std::numbers::pi * r * r * r, r, r};
}

// The particle material's constants the scenario needs.
struct Bulk {
  double density = 0.0, shear_modulus = 0.0, poisson = 0.0, belt_friction = 0.0;
};

Bulk bulk_of(const TransferChuteParams& p) {
  if (p.custom) {
    const CustomMaterial& c = p.custom_material;
    return {c.density, c.shear_modulus, c.poisson_ratio, c.wall_sliding_friction};
  }
  const BulkMaterialPreset b = bulk_material_preset(p.material);
  return {b.material.density, b.material.shear_modulus(), b.material.poisson_ratio,
          b.particle_geometry.sliding_friction};
}

// The expanded case's time step for the smallest sub-sphere (dem/time_step.hpp).
double time_step(const Bulk& b, double radius) {
  const Material m{"bulk", b.density, 2.0 * b.shear_modulus * (1.0 + b.poisson), b.poisson};
  return kRayleighFraction * rayleigh_time(radius, m);
}

std::string vec(double x, double y, double z) {
  std::ostringstream s;
  s << '[' << yaml_number(x) << ", " << yaml_number(y) << ", " << yaml_number(z) << ']';
  return s.str();
}

// Where the stream goes and when it arrives.
struct Layout {
  double belt_length = 0.0;  ///< m
  double run = 0.0;          ///< from the inlet to the head pulley [m]
  double release = 0.0;      ///< speed the lumps leave the pulley at [m/s]
  double impact_x = 0.0, impact_speed = 0.0, arrival = 0.0, steady_from = 0.0;
  double residence = 0.0;  ///< s a lump spends in the domain
};

}  // namespace

std::string expand_scenario(const YamlNode& root) {
  const TransferChuteParams p = read_transfer_chute_params(root);
  const bool bed = p.inlet == FeedInlet::belt_bed;
  const Bulk bulk = bulk_of(p);

  // Capacity of the belt's cross-section (io/belt_capacity.hpp).
  const BeltSection section{p.belt_width, p.belt_shape == "flat" ? 0.0 : p.trough_angle,
                            p.surcharge_angle};
  const BeltLoading loading = belt_loading(section);
  const double bulk_density =
      p.bulk_density > 0.0 ? p.bulk_density : kBedSolidFraction * bulk.density;
  const double capacity = belt_capacity(loading, p.belt_speed, bulk_density);
  const double throughput = p.throughput > 0.0 ? p.throughput : p.fill * capacity;
  if (throughput > 2.0 * capacity) {
    std::ostringstream msg;
    msg << std::setprecision(4) << "feed: the throughput " << throughput * 3.6
        << " t/h is more than twice the belt's capacity " << capacity * 3.6
        << " t/h (ISO 5048 cross-section " << loading.area() << " m² at " << p.belt_speed
        << " m/s, bulk density " << bulk_density
        << " kg/m³): the material would not stay on the belt";
    root["feed"].fail(msg.str());
  }

  // The stream leaves the head pulley horizontally (v² > g R: at the top tangent point, CEMA
  // 7th ed. ch. 12) at its release speed u and falls freely: after dropping H it is at
  // x = u √(2H/g), descending at β = atan(√(2gH) / v) below the horizontal.
  const double v = p.belt_speed, h = p.drop_height, alpha = p.chute_angle;
  const double beta = std::atan(std::sqrt(2.0 * kGravity * h) / v) / kDeg;
  if (beta < alpha + kMinImpactAngleDeg) {
    const double need =
        std::pow(v * std::tan((alpha + kMinImpactAngleDeg) * kDeg), 2) / (2.0 * kGravity);
    std::ostringstream msg;
    msg << "chute.angle " << alpha << "° is steeper than the stream where it lands (" << beta
        << "° below the horizontal at belt speed " << v << " m/s and drop height " << h
        << " m): the stream would graze the chute or pass under it; raise chute.drop_height to "
        << std::setprecision(3) << need << " m or more, or lower the angle";
    (root.find("chute") ? root["chute"] : root).fail(msg.str());
  }

  Layout g;
  const double mu = bulk.belt_friction;
  // Hopper feed: the lumps land without forward speed and slide on the belt at μ g until they
  // reach v, so on a run L they leave at u = min(v, √(2 μ g L)). The belt-bed inlet places them
  // at belt speed just above the trough, falling into it, 0.6–0.8 m before the pulley.
  g.belt_length = p.belt_length > 0.0 ? p.belt_length : (bed ? 0.8 : 1.0);
  const double inlet_length = bed ? std::min(0.3, 0.4 * g.belt_length) : 0.0;
  g.run = bed ? g.belt_length - 0.02 - 0.5 * inlet_length : g.belt_length - 0.2;
  g.release = bed ? v : std::min(v, std::sqrt(2.0 * mu * kGravity * g.run));
  g.impact_x = g.release * std::sqrt(2.0 * h / kGravity);
  g.impact_speed = std::sqrt(v * v + 2.0 * kGravity * h);
  const double flight = std::sqrt(2.0 * h / kGravity);
  const double on_chute = p.chute_length / g.impact_speed;
  if (bed) {
    g.arrival = 0.05 + g.run / v + flight;  // 0.05 s: the fall into the trough
  } else {
    const double fall = std::sqrt(2.0 * 0.31 / kGravity);  // from the hopper's factory
    const double accel_len = v * v / (2.0 * mu * kGravity);
    const double on_belt = g.run < accel_len ? std::sqrt(2.0 * g.run / (mu * kGravity))
                                             : v / (mu * kGravity) + (g.run - accel_len) / v;
    g.arrival = fall + on_belt + flight;
  }
  g.residence = g.arrival + on_chute;
  // Wear is fitted once the stream covers the chute and the bed on it has formed: the
  // arrival, twice the time to cross the chute, and 0.1 s.
  g.steady_from = p.steady_from >= 0.0 ? p.steady_from : g.arrival + 2.0 * on_chute + 0.1;
  if (g.steady_from >= p.end_time) {
    std::ostringstream msg;
    msg << "end_time " << p.end_time << " s ends before the flow on the chute is steady (from "
        << std::setprecision(3) << g.steady_from << " s: the stream arrives at about " << g.arrival
        << " s); give a longer end_time";
    (root.find("end_time") ? root["end_time"] : root).fail(msg.str());
  }

  // Coarse graining (docs/transfer-chute.md, "Particle upscaling"): lumps s× larger, s³ fewer,
  // the same density, moduli, friction and restitution (Bierwisch et al. 2009). Automatic s:
  // the smallest of a ladder of factors whose estimated run fits the wall-time budget.
  const double usable = loading.usable_width;
  const double max_lump = kMaxLumpShareOfWidth * std::min(usable, p.chute_width);
  std::optional<ClumpTemplate> clump;
  if (!p.clump.empty())
    clump = make_clump_template("lump", bulk_material_preset(p.clump).shape, InertiaOptions{});
  auto cost = [&](double s) {
    const Lump l = lump_at(p, clump, s);
    const double in_domain =
        throughput * g.residence / (bulk.density * l.volume) * static_cast<double>(l.spheres);
    const double steps =
        std::min(p.end_time, g.steady_from + 1.0) / time_step(bulk, l.smallest_radius);
    return in_domain * steps / kParticleStepsPerSecond;
  };
  double s = p.coarse_graining;
  if (s == 0.0) {
    s = 1.0;
    for (double f :
         {1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0}) {
      s = f;
      if (cost(f) <= p.wall_time_budget ||
          2.0 * lump_at(p, clump, f * 1.2).bounding_radius > max_lump)
        break;
    }
  }
  const Lump lump = lump_at(p, clump, s);
  if (2.0 * lump.bounding_radius > max_lump) {
    std::ostringstream msg;
    msg << std::setprecision(3) << "coarse_graining.factor " << s << " makes a lump "
        << 2000.0 * lump.bounding_radius << " mm across, more than 1/8 of the belt's usable width ("
        << 1000.0 * usable << " mm) or of the chute's width (" << 1000.0 * p.chute_width
        << " mm): too few lumps across the stream; use a factor of at most "
        << s * max_lump / (2.0 * lump.bounding_radius);
    const auto gnode = root.find("coarse_graining");
    (gnode && gnode->find("factor") ? (*gnode)["factor"] : root).fail(msg.str());
  }
  const double estimate = cost(s);

  const double r_pulley = 0.5 * p.pulley_diameter, b = p.belt_width;
  const double ca = std::cos(alpha * kDeg), sa = std::sin(alpha * kDeg);
  // The chute plate is centred on the landing point, sloping down along +x.
  const double chute_x0 = g.impact_x - 0.5 * p.chute_length * ca;
  const double chute_z0 = -h + 0.5 * p.chute_length * sa;
  const double chute_low = -h - 0.5 * p.chute_length * sa;

  std::ostringstream y;
  y << std::setprecision(4);
  y << "# Generated by chutewear from the transfer_chute scenario " << root.file() << "\n"
    << "# (docs/transfer-chute.md). World frame: x along the belt travel, y across, z up; the\n"
    << "# belt surface leaves the head pulley at the origin. The stream lands "
    << yaml_number(g.impact_x) << " m ahead\n# and " << yaml_number(h) << " m below it at "
    << yaml_number(g.impact_speed) << " m/s (released at " << yaml_number(g.release)
    << " m/s of the belt's " << yaml_number(v) << " m/s); the chute is centred there.\n"
    << "# Belt: ISO 5048 cross-section " << loading.area() << " m² (usable width " << usable
    << " m, centre roll " << loading.centre_roll << " m, surcharge " << p.surcharge_angle
    << "°), capacity " << capacity * 3.6 << " t/h = " << capacity << " kg/s at bulk density "
    << bulk_density << " kg/m³;\n# fed " << throughput * 3.6 << " t/h ("
    << 100.0 * throughput / capacity << " % of capacity) through the "
    << (bed ? "belt-bed inlet" : "feed hopper") << ".\n"
    << "# Coarse graining: lumps scaled by s = " << s << " (" << 2000.0 * lump.bounding_radius
    << " mm across, " << lump.spheres << " sub-spheres; estimated " << std::llround(estimate)
    << " s of wall time on 2 cores"
    << (p.coarse_graining == 0.0
            ? ", chosen for the budget of " + yaml_number(p.wall_time_budget) + " s"
            : "")
    << ").\n"
    << "name: " << p.name << "\n"
    << "materials:\n";
  const std::string& mat = p.material;
  if (!p.custom) {
    y << "  - {preset: " << mat << "}\n";
  } else {
    const CustomMaterial& c = p.custom_material;
    y << "  - {name: " << c.name << ", density: " << yaml_number(c.density)
      << ", shear_modulus: " << yaml_number(c.shear_modulus)
      << ", poisson_ratio: " << yaml_number(c.poisson_ratio) << "}\n";
  }
  y << "  - {preset: steel}\n  - {preset: belt}\n";
  if (p.custom) {
    // A custom material has no preset pairs: its interactions with itself, the steel and the
    // belt (the wall values for both geometries, as the presets do, docs/materials.md).
    const CustomMaterial& c = p.custom_material;
    const std::string e = yaml_number(c.restitution);
    y << "interactions:\n"
      << "  - {materials: [" << mat << ", " << mat << "], restitution: " << e
      << ", sliding_friction: " << yaml_number(c.sliding_friction)
      << ", rolling_friction: " << yaml_number(c.rolling_friction) << "}\n";
    for (const char* wall : {"steel", "belt"})
      y << "  - {materials: [" << mat << ", " << wall << "], restitution: " << e
        << ", sliding_friction: " << yaml_number(c.wall_sliding_friction)
        << ", rolling_friction: " << yaml_number(c.wall_rolling_friction)
        << ", archard_coefficient: " << yaml_number(c.archard_coefficient) << "}\n";
  }
  if (clump)
    y << "clumps:\n  - {name: lump, preset: " << p.clump << ", scale: " << yaml_number(s) << "}\n";
  y << "time_step: {rayleigh_fraction: " << yaml_number(kRayleighFraction)
    << ", impact_velocity: " << yaml_number(1.1 * g.impact_speed) << "}\n"
    << "end_time: " << yaml_number(p.end_time) << "\n"
    << "factories:\n  - name: feed\n";
  if (bed) {
    // The loaded belt's bed: a box over the usable width whose floor clears the wings; the
    // lumps start at belt speed and 1.5 m/s downwards and land in the trough, as from a loading
    // chute. Fresh volume leaves the box through its front (belt speed) and its floor (the
    // fall), b (H v + L w); the box is tall enough that the throughput needs no more than 7 %
    // of that volume as solid (random insertion of lumps jams at a few tens of per cent).
    const double clear = loading.belt_height(0.5 * usable, section.trough_angle);
    const double w = kInletFallSpeed, solid = 0.07;
    const double height =
        std::max(4.0 * lump.bounding_radius,
                 (throughput / (bulk.density * solid * usable) - inlet_length * w) / v);
    const double x0 = -g.belt_length + 0.02;
    y << "    region: {box: {min: " << vec(x0, -0.5 * usable, clear + 0.005)
      << ", max: " << vec(x0 + inlet_length, 0.5 * usable, clear + 0.005 + height) << "}}\n"
      << "    insert_every: 0.01\n"
      << "    velocity: " << vec(v, 0, -w) << "\n";
  } else {
    const double hopper_x = -g.belt_length + 0.2, gap = 0.06, hopper_h = 0.25;
    y << "    region: {box: {min: " << vec(hopper_x - 0.1, -0.1, gap + hopper_h - 0.08)
      << ", max: " << vec(hopper_x + 0.1, 0.1, gap + hopper_h - 0.02) << "}}\n"
      << "    velocity: [0, 0, -1]\n";
  }
  y << "    material: " << mat << "\n";
  if (clump)
    y << "    clump: lump\n";
  else
    y << "    radius: " << yaml_number(lump.bounding_radius) << "\n";
  y << "    mass_rate: " << yaml_number(throughput) << "\n"
    << "    seed: " << p.seed << "\n"
    << "outflows:\n  - {name: exit, beyond_plane: {point: " << vec(0, 0, chute_low - 0.1)
    << ", normal: [0, 0, -1]}}\n"
    << "walls:\n";
  const std::string belt_motion = "surface_velocity: " + vec(v, 0, 0);
  const std::string L = yaml_number(g.belt_length);
  if (p.belt_shape == "flat") {
    y << "  - {kind: plate, name: belt, material: belt, length: " << L
      << ", width: " << yaml_number(b) << ", triangle_size: 0.05, " << belt_motion
      << ",\n     placement: {translate: " << vec(-g.belt_length, -0.5 * b, 0) << "}}\n";
    // Skirt boards along both edges keep the flat bed on the belt.
    const double skirt = std::max(0.08, 2.5 * loading.area() / usable);
    y << "  - {kind: plate, name: skirt_left, material: steel, length: " << L
      << ", width: " << yaml_number(skirt) << ", triangle_size: 0.05,\n     placement: {translate: "
      << vec(-g.belt_length, -0.5 * b, skirt) << ", axis: [1, 0, 0], angle_deg: -90}}\n"
      << "  - {kind: plate, name: skirt_right, material: steel, length: " << L
      << ", width: " << yaml_number(skirt)
      << ", triangle_size: 0.05,\n     placement: {translate: " << vec(-g.belt_length, 0.5 * b, 0)
      << ", axis: [1, 0, 0], angle_deg: 90}}\n";
  } else {
    // Three-roll trough: the centre roll's length l3 flat and two wings at the trough angle
    // (the arc-shaped bed of the paper's Figure 5; roll lengths as in io/belt_capacity.hpp).
    const double l3 = loading.centre_roll, wing = 0.5 * (b - l3), lam = p.trough_angle * kDeg;
    y << "  - {kind: plate, name: belt, material: belt, length: " << L
      << ", width: " << yaml_number(l3) << ", triangle_size: 0.05, " << belt_motion
      << ",\n     placement: {translate: " << vec(-g.belt_length, -0.5 * l3, 0) << "}}\n"
      << "  - {kind: plate, name: belt_wing_right, material: belt, length: " << L
      << ", width: " << yaml_number(wing) << ", triangle_size: 0.05, " << belt_motion
      << ",\n     placement: {translate: " << vec(-g.belt_length, 0.5 * l3, 0)
      << ", axis: [1, 0, 0], angle_deg: " << yaml_number(p.trough_angle) << "}}\n"
      << "  - {kind: plate, name: belt_wing_left, material: belt, length: " << L
      << ", width: " << yaml_number(wing) << ", triangle_size: 0.05, " << belt_motion
      << ",\n     placement: {translate: "
      << vec(-g.belt_length, -0.5 * l3 - wing * std::cos(lam), wing * std::sin(lam))
      << ", axis: [1, 0, 0], angle_deg: " << yaml_number(-p.trough_angle) << "}}\n";
  }
  y << "  - {kind: cylinder, name: head_pulley, material: belt, radius: " << yaml_number(r_pulley)
    << ", height: " << yaml_number(b) << ", segments: 32, normals: outside,\n"
    << "     placement: {translate: " << vec(0, -0.5 * b, -r_pulley)
    << ", axis: [1, 0, 0], angle_deg: -90},\n"
    << "     surface_rotation: {axis_point: " << vec(0, 0, -r_pulley)
    << ", axis: [0, 1, 0], angular_speed: " << yaml_number(v / r_pulley) << "}}\n";
  if (!bed) {
    // Feed hopper over the belt's tail, its outlet 6 cm above the belt.
    const double hopper_x = -g.belt_length + 0.2;
    y << "  - {kind: hopper, name: hopper, material: steel, top_length: 0.35, top_width: "
      << yaml_number(std::min(0.35, 0.9 * b))
      << ",\n     outlet_length: 0.2, outlet_width: " << yaml_number(std::min(0.25, 0.65 * b))
      << ", height: 0.25, triangle_size: 0.05,\n     placement: {translate: "
      << vec(hopper_x, 0, 0.06) << "}}\n";
  }
  y << "  - {kind: plate, name: chute, material: steel, length: " << yaml_number(p.chute_length)
    << ", width: " << yaml_number(p.chute_width)
    << ", triangle_size: " << yaml_number(p.triangle_size)
    << ",\n     placement: {translate: " << vec(chute_x0, -0.5 * p.chute_width, chute_z0)
    << ", axis: [0, 1, 0], angle_deg: " << yaml_number(alpha) << "}}\n"
    << "chute:\n  mesh: chute\n"
    << "  plate: {thickness: " << yaml_number(p.plate_thickness)
    << ", youngs_modulus: " << yaml_number(p.youngs_modulus) << "}\n"
    << "  liner: {thickness: " << yaml_number(p.liner_thickness)
    << ", youngs_modulus: " << yaml_number(p.youngs_modulus) << "}\n"
    << "  supports: " << p.supports << "\n"
    << "  steady_from: " << yaml_number(g.steady_from) << "   # the stream arrives at about "
    << yaml_number(g.arrival) << " s\n"
    << "  steady_error: " << yaml_number(p.steady_error) << "\n"
    << "  duty: {hours_per_year: " << yaml_number(p.hours_per_year)
    << ", throughput: " << yaml_number(throughput) << ", belt_capacity: " << yaml_number(capacity)
    << ", coarse_graining: " << yaml_number(s) << "}\n"
    << "  coupling: {mode: " << p.coupling_mode
    << ", interval: " << yaml_number(p.coupling_interval)
    << ", tolerance: " << yaml_number(p.tolerance) << ", max_iterations: " << p.max_iterations
    << "}\n"
    << "wear:\n  averaging_window: " << yaml_number(p.coupling_interval) << "\n"
    << "outputs:\n  every: " << yaml_number(p.frame_every)
    << "\n  timeseries_every: " << yaml_number(std::min(0.02, p.frame_every)) << "\n";
  return y.str();
}

}  // namespace chutewear
