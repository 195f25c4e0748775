// SPDX-License-Identifier: MIT
#include "io/transfer_chute_scenario.hpp"

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "io/yaml_text.hpp"

namespace chutewear {

namespace {

constexpr double kGravity = 9.81;  // m/s²
constexpr double kDeg = std::numbers::pi / 180.0;
// The stream must meet the chute at least this much steeper than the plate [degrees], or it
// grazes it and, steeper still, passes under its upper edge.
constexpr double kMinImpactAngleDeg = 2.0;

// The scenario's parameters with their documented defaults (docs/transfer-chute.md).
struct Params {
  std::string name = "transfer-chute";
  std::string material = "coal";  // a preset name, or "custom" with material_map
  std::string material_map;       // a custom material entry (flow YAML) when given
  std::string clump;              // clump preset of the particles ("" = spheres)
  double sphere_radius = 0.0;     // m, custom spheres
  double belt_width = 0.4, belt_speed = 3.0, belt_length = 1.0;
  std::string belt_shape = "troughed";
  double trough_angle = 20.0, pulley_diameter = 0.25;
  double mass_flow_rate = 0.03;
  std::uint64_t seed = 1;
  double chute_angle = 30.0, drop_height = 1.0, chute_length = 1.0, chute_width = 0.6;
  double triangle_size = 0.025, plate_thickness = 0.008, liner_thickness = 0.010;
  std::string supports = "clamped_edges";
  std::string coupling_mode = "two_way";
  double coupling_interval = 0.05, tolerance = 0.05;
  std::uint64_t max_iterations = 4;
  double end_time = 2.0, steady_from = -1.0, frame_every = 0.05;
  double youngs_modulus = 206e9;
};

void read_params(const YamlNode& root, Params& p) {
  root.allow_only({"scenario", "name", "material", "particle", "belt", "feed", "chute", "coupling",
                   "end_time", "outputs"});
  if (const auto n = root.find("name")) p.name = n->text();
  if (const auto m = root.find("material")) {
    if (m->is_map()) {
      m->check(m->has("name"), "a custom material needs a name");
      p.material = (*m)["name"].text();
      p.material_map = m->flow_text();
    } else {
      p.material = m->text();
      m->check(p.material == "coal" || p.material == "soybean" || p.material == "corn",
               "must be coal, soybean, corn or a custom material map");
    }
  }
  p.clump = p.material_map.empty() ? p.material : "";
  if (const auto n = root.find("particle")) {
    n->allow_only({"clump", "radius"});
    n->check(n->has("clump") != n->has("radius"), "give exactly one of clump and radius");
    if (const auto c = n->find("clump")) {
      p.clump = c->text();
      c->check(p.clump == "coal" || p.clump == "soybean" || p.clump == "corn",
               "must be the clump preset coal, soybean or corn");
    }
    if (const auto r = n->find("radius")) {
      p.sphere_radius = r->positive();
      p.clump.clear();
    }
  }
  if (p.clump.empty() && p.sphere_radius == 0.0)
    root.fail("a custom material needs particle: {clump: PRESET} or particle: {radius: R}");
  if (const auto b = root.find("belt")) {
    b->allow_only({"width", "speed", "length", "shape", "trough_angle", "pulley_diameter"});
    if (const auto v = b->find("width")) p.belt_width = v->positive();
    if (const auto v = b->find("speed")) p.belt_speed = v->positive();
    if (const auto v = b->find("length")) p.belt_length = v->positive();
    if (const auto v = b->find("shape")) {
      p.belt_shape = v->text();
      v->check(p.belt_shape == "flat" || p.belt_shape == "troughed", "must be flat or troughed");
    }
    if (const auto v = b->find("trough_angle")) {
      p.trough_angle = v->positive();
      v->check(p.trough_angle <= 45.0, "must be in (0, 45] degrees");
    }
    if (const auto v = b->find("pulley_diameter")) p.pulley_diameter = v->positive();
    b->check(p.belt_length >= 0.5, "belt.length must be at least 0.5 m (hopper and run-out)");
  }
  if (const auto f = root.find("feed")) {
    f->allow_only({"mass_flow_rate", "seed"});
    if (const auto v = f->find("mass_flow_rate")) p.mass_flow_rate = v->positive();
    if (const auto v = f->find("seed")) p.seed = v->count();
  }
  if (const auto c = root.find("chute")) {
    c->allow_only({"angle", "drop_height", "length", "width", "triangle_size", "plate_thickness",
                   "liner_thickness", "supports", "youngs_modulus", "steady_from"});
    if (const auto v = c->find("angle")) {
      p.chute_angle = v->positive();
      v->check(p.chute_angle < 80.0, "must be in (0, 80) degrees");
    }
    if (const auto v = c->find("drop_height")) p.drop_height = v->positive();
    if (const auto v = c->find("length")) p.chute_length = v->positive();
    if (const auto v = c->find("width")) p.chute_width = v->positive();
    if (const auto v = c->find("triangle_size")) p.triangle_size = v->positive();
    if (const auto v = c->find("plate_thickness")) p.plate_thickness = v->positive();
    if (const auto v = c->find("liner_thickness")) p.liner_thickness = v->non_negative();
    if (const auto v = c->find("supports")) p.supports = v->text();
    if (const auto v = c->find("youngs_modulus")) p.youngs_modulus = v->positive();
    if (const auto v = c->find("steady_from")) p.steady_from = v->non_negative();
  }
  if (const auto c = root.find("coupling")) {
    c->allow_only({"mode", "interval", "tolerance", "max_iterations"});
    if (const auto v = c->find("mode")) p.coupling_mode = v->text();
    if (const auto v = c->find("interval")) p.coupling_interval = v->positive();
    if (const auto v = c->find("tolerance")) p.tolerance = v->positive();
    if (const auto v = c->find("max_iterations")) p.max_iterations = v->count();
  }
  if (const auto v = root.find("end_time")) p.end_time = v->positive();
  if (const auto o = root.find("outputs")) {
    o->allow_only({"every"});
    if (const auto v = o->find("every")) p.frame_every = v->positive();
  }
}

// The particle–geometry sliding friction μs,pg of a preset (the paper's Table 3; the presets
// use it against the belt too, docs/materials.md); 0.4 for a custom material.
double belt_friction(const std::string& preset) {
  if (preset == "coal") return 0.47;
  if (preset == "soybean") return 0.34;
  if (preset == "corn") return 0.32;
  return 0.4;
}

std::string vec(double x, double y, double z) {
  return "[" + yaml_number(x) + ", " + yaml_number(y) + ", " + yaml_number(z) + "]";
}

}  // namespace

std::string expand_scenario(const YamlNode& root) {
  Params p;
  read_params(root, p);

  // The stream leaves the head pulley horizontally (v² > g R: at the top tangent point, CEMA
  // 7th ed. ch. 12) at its release speed u and falls freely: after dropping H it is at
  // x = u √(2H/g). Fed without forward speed, the lumps slide on the belt at μ g until they
  // reach its speed v, so on a run L they leave at u = min(v, √(2 μ g L)) (μ the preset's
  // particle–belt friction; rolling lumps are slower still, docs/transfer-chute.md); the chute
  // is centred on the landing point of u. The steepness check uses v, the shallowest stream:
  // it descends at β = atan(√(2gH) / v) below the horizontal.
  const double v = p.belt_speed, h = p.drop_height, alpha = p.chute_angle;
  const double run = p.belt_length - 0.2;  // from the feed to the head pulley
  const double mu = belt_friction(p.clump.empty() ? p.material : p.clump);
  const double release = std::min(v, std::sqrt(2.0 * mu * kGravity * run));
  const double impact_x = release * std::sqrt(2.0 * h / kGravity);
  const double beta = std::atan(std::sqrt(2.0 * kGravity * h) / v) / kDeg;
  if (beta < alpha + kMinImpactAngleDeg) {
    const double need =
        std::pow(v * std::tan((alpha + kMinImpactAngleDeg) * kDeg), 2) / (2.0 * kGravity);
    std::ostringstream msg;
    msg << "chute.angle " << alpha << "° is steeper than the stream where it lands (" << beta
        << "° below the horizontal at belt speed " << v << " m/s and drop height " << h
        << " m): the stream would graze the chute or pass under it; raise chute.drop_height to "
        << std::setprecision(3) << need << " m or more, or lower the angle";
    root.fail(msg.str());
  }
  const double impact_speed = std::sqrt(v * v + 2.0 * kGravity * h);
  const double r_pulley = 0.5 * p.pulley_diameter, b = p.belt_width;
  const double ca = std::cos(alpha * kDeg), sa = std::sin(alpha * kDeg);
  // The chute plate is centred on the landing point, sloping down along +x.
  const double chute_x0 = impact_x - 0.5 * p.chute_length * ca;
  const double chute_z0 = -h + 0.5 * p.chute_length * sa;
  const double chute_low = -h - 0.5 * p.chute_length * sa;
  // Feed hopper over the belt's tail, its outlet 6 cm above the belt.
  const double hopper_x = -p.belt_length + 0.2, gap = 0.06, hopper_h = 0.25;
  const double outlet_len = 0.2, outlet_wid = std::min(0.25, 0.65 * b);
  const double top_len = 0.35, top_wid = std::min(0.35, 0.9 * b);
  // Arrival at the chute: fall from the feed (≈ 0.3 m), acceleration on the belt to v at
  // μ g or the run to the head, and the flight.
  const double fall = std::sqrt(2.0 * (gap + hopper_h) / kGravity);
  const double accel_len = v * v / (2.0 * mu * kGravity);
  const double on_belt = run < accel_len ? std::sqrt(2.0 * run / (mu * kGravity))
                                         : v / (mu * kGravity) + (run - accel_len) / v;
  const double arrival = fall + on_belt + std::sqrt(2.0 * h / kGravity);
  const double steady_from = p.steady_from >= 0.0 ? p.steady_from : arrival + 0.3;
  if (steady_from >= p.end_time) {
    std::ostringstream msg;
    msg << "end_time " << p.end_time << " s ends before the flow on the chute is steady (from "
        << std::setprecision(3) << steady_from << " s: the stream arrives at about " << arrival
        << " s); give a longer end_time";
    root["end_time"].fail(msg.str());
  }

  std::ostringstream y;
  y << "# Generated by chutewear from the transfer_chute scenario " << root.file() << "\n"
    << "# (docs/transfer-chute.md). World frame: x along the belt travel, y across, z up; the\n"
    << "# belt surface leaves the head pulley at the origin. The stream lands "
    << yaml_number(impact_x) << " m ahead\n# and " << yaml_number(h) << " m below it at "
    << yaml_number(impact_speed) << " m/s (released at " << yaml_number(release)
    << " m/s of the belt's " << yaml_number(v) << " m/s); the chute is centred there.\n"
    << "name: " << p.name << "\n"
    << "materials:\n";
  if (p.material_map.empty())
    y << "  - {preset: " << p.material << "}\n";
  else
    y << "  - " << p.material_map << "\n";
  y << "  - {preset: steel}\n  - {preset: belt}\n";
  if (!p.clump.empty()) y << "clumps:\n  - {name: lump, preset: " << p.clump << "}\n";
  y << "time_step: {rayleigh_fraction: 0.15, impact_velocity: " << yaml_number(1.1 * impact_speed)
    << "}\n"
    << "end_time: " << yaml_number(p.end_time) << "\n"
    << "factories:\n  - name: feed\n"
    << "    region: {box: {min: " << vec(hopper_x - 0.1, -0.1, gap + hopper_h - 0.08)
    << ", max: " << vec(hopper_x + 0.1, 0.1, gap + hopper_h - 0.02) << "}}\n"
    << "    material: " << p.material << "\n";
  if (!p.clump.empty())
    y << "    clump: lump\n";
  else
    y << "    radius: " << yaml_number(p.sphere_radius) << "\n";
  y << "    mass_rate: " << yaml_number(p.mass_flow_rate) << "\n"
    << "    velocity: [0, 0, -1]\n    seed: " << p.seed << "\n"
    << "outflows:\n  - {name: exit, beyond_plane: {point: " << vec(0, 0, chute_low - 0.1)
    << ", normal: [0, 0, -1]}}\n"
    << "walls:\n";
  const std::string belt_motion = "surface_velocity: " + vec(v, 0, 0);
  if (p.belt_shape == "flat") {
    y << "  - {kind: plate, name: belt, material: belt, length: " << yaml_number(p.belt_length)
      << ", width: " << yaml_number(b) << ", triangle_size: 0.05, " << belt_motion
      << ",\n     placement: {translate: " << vec(-p.belt_length, -0.5 * b, 0) << "}}\n";
    // Skirt boards along both edges keep the flat bed on the belt.
    y << "  - {kind: plate, name: skirt_left, material: steel, length: "
      << yaml_number(p.belt_length)
      << ", width: 0.08, triangle_size: 0.05,\n     placement: {translate: "
      << vec(-p.belt_length, -0.5 * b, 0.08) << ", axis: [1, 0, 0], angle_deg: -90}}\n"
      << "  - {kind: plate, name: skirt_right, material: steel, length: "
      << yaml_number(p.belt_length)
      << ", width: 0.08, triangle_size: 0.05,\n     placement: {translate: "
      << vec(-p.belt_length, 0.5 * b, 0) << ", axis: [1, 0, 0], angle_deg: 90}}\n";
  } else {
    // Three-roll trough: a flat centre third and two wings at the trough angle (the arc-shaped
    // bed of the paper's Figure 5).
    const double third = b / 3.0, lam = p.trough_angle * kDeg;
    y << "  - {kind: plate, name: belt, material: belt, length: " << yaml_number(p.belt_length)
      << ", width: " << yaml_number(third) << ", triangle_size: 0.05, " << belt_motion
      << ",\n     placement: {translate: " << vec(-p.belt_length, -0.5 * third, 0) << "}}\n"
      << "  - {kind: plate, name: belt_wing_right, material: belt, length: "
      << yaml_number(p.belt_length) << ", width: " << yaml_number(third)
      << ", triangle_size: 0.05, " << belt_motion
      << ",\n     placement: {translate: " << vec(-p.belt_length, 0.5 * third, 0)
      << ", axis: [1, 0, 0], angle_deg: " << yaml_number(p.trough_angle) << "}}\n"
      << "  - {kind: plate, name: belt_wing_left, material: belt, length: "
      << yaml_number(p.belt_length) << ", width: " << yaml_number(third)
      << ", triangle_size: 0.05, " << belt_motion << ",\n     placement: {translate: "
      << vec(-p.belt_length, -0.5 * third - third * std::cos(lam), third * std::sin(lam))
      << ", axis: [1, 0, 0], angle_deg: " << yaml_number(-p.trough_angle) << "}}\n";
  }
  y << "  - {kind: cylinder, name: head_pulley, material: belt, radius: " << yaml_number(r_pulley)
    << ", height: " << yaml_number(b) << ", segments: 32, normals: outside,\n"
    << "     placement: {translate: " << vec(0, -0.5 * b, -r_pulley)
    << ", axis: [1, 0, 0], angle_deg: -90},\n"
    << "     surface_rotation: {axis_point: " << vec(0, 0, -r_pulley)
    << ", axis: [0, 1, 0], angular_speed: " << yaml_number(v / r_pulley) << "}}\n"
    << "  - {kind: hopper, name: hopper, material: steel, top_length: " << yaml_number(top_len)
    << ", top_width: " << yaml_number(top_wid)
    << ",\n     outlet_length: " << yaml_number(outlet_len)
    << ", outlet_width: " << yaml_number(outlet_wid) << ", height: " << yaml_number(hopper_h)
    << ", triangle_size: 0.05,\n     placement: {translate: " << vec(hopper_x, 0, gap) << "}}\n"
    << "  - {kind: plate, name: chute, material: steel, length: " << yaml_number(p.chute_length)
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
    << "  steady_from: " << yaml_number(steady_from) << "   # the stream arrives at about "
    << yaml_number(arrival) << " s\n"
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
