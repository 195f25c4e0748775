// SPDX-License-Identifier: MIT
#include "io/factory_reader.hpp"

#include <algorithm>
#include <limits>

#include "core/error.hpp"
#include "dem/size_classes.hpp"
#include "io/json_units.hpp"

namespace chutewear {
namespace {

// A node that is only a box.
Box read_box_node(const YamlNode& n) {
  n.allow_only({"min", "max"});
  return read_box(n);
}

using nlohmann::json;

// A pair [a, b] of numbers with a < b.
std::pair<double, double> read_range(const YamlNode& n) {
  const auto e = n.elements();
  n.check(e.size() == 2, "expected [low, high]");
  const double a = e[0].number(), b = e[1].number();
  n.check(a < b, "low must be below high");
  return {a, b};
}

InsertionRegion read_region(const YamlNode& n) {
  n.allow_only({"box", "cylinder"});
  if (n.has("box") == n.has("cylinder")) n.fail("give exactly one of box and cylinder");
  if (const auto b = n.find("box")) return read_box_node(*b);
  const YamlNode c = n["cylinder"];
  c.allow_only({"centre", "radius", "inner_radius", "z"});
  CylinderRegion r;
  const auto centre = c["centre"].elements();
  c["centre"].check(centre.size() == 2, "expected [x, y]");
  r.centre_x = centre[0].number();
  r.centre_y = centre[1].number();
  r.radius = c["radius"].positive();
  if (const auto i = c.find("inner_radius")) r.inner_radius = i->non_negative();
  std::tie(r.z_min, r.z_max) = read_range(c["z"]);
  return r;
}

std::vector<double> read_numbers(const YamlNode& n) {
  std::vector<double> v;
  for (const YamlNode& e : n.elements()) v.push_back(e.number());
  return v;
}

// `size.sieve` or `size.rosin_rammler` as size classes with mass fractions (docs/factories.md);
// the distribution's own checks are reported at its key with the offending value.
std::vector<SizeClassShare> read_graded(const YamlNode& s, json& echo) {
  if (s.has("sieve") == s.has("rosin_rammler"))
    s.fail("give exactly one of sieve and rosin_rammler");
  if (const auto n = s.find("sieve")) {
    n->allow_only({"aperture", "passing", "retained"});
    SieveTable t{read_numbers((*n)["aperture"]), {}, {}};
    if (const auto p = n->find("passing")) t.passing = read_numbers(*p);
    if (const auto r = n->find("retained")) t.retained = read_numbers(*r);
    try {
      return sieve_classes(t);
    } catch (const InputError& e) {
      n->fail(e.what());
    }
  }
  const YamlNode n = s["rosin_rammler"];
  n.allow_only({"d63", "d50", "n", "classes", "d_min", "d_max"});
  if (n.has("d63") == n.has("d50")) n.fail("give exactly one of d63 and d50");
  RosinRammler rr;
  rr.uniformity = n["n"].positive();
  rr.characteristic_size =
      n.has("d63") ? n["d63"].positive()
                   : rosin_rammler_characteristic_from_d50(n["d50"].positive(), rr.uniformity);
  // Without bounds the law is truncated at its 1 % and 99 % passing sizes.
  rr.d_min = n.has("d_min") ? n["d_min"].non_negative() : rosin_rammler_size(rr, 0.01);
  rr.d_max = n.has("d_max") ? n["d_max"].positive() : rosin_rammler_size(rr, 0.99);
  if (const auto k = n.find("classes")) rr.classes = k->count_in(1, 1000);
  echo["rosin_rammler"] = {{"d63", with_unit(rr.characteristic_size, "m")},
                           {"n", rr.uniformity},
                           {"d_min", with_unit(rr.d_min, "m")},
                           {"d_max", with_unit(rr.d_max, "m")},
                           {"mass_outside", 1.0 - rosin_rammler_passing(rr, rr.d_max) +
                                                rosin_rammler_passing(rr, rr.d_min)}};
  try {
    return rosin_rammler_classes(rr);
  } catch (const InputError& e) {
    n.fail(e.what());
  }
}

SizeDistribution read_sizes(const YamlNode& f, json& echo) {
  if (f.has("radius") == f.has("size")) f.fail("give exactly one of radius and size");
  if (const auto r = f.find("radius")) return ConstantSize{r->positive()};
  const YamlNode s = f["size"];
  s.allow_only({"uniform", "classes", "basis", "sieve", "rosin_rammler"});
  if (s.has("sieve") || s.has("rosin_rammler")) {
    if (s.has("uniform") || s.has("classes") || s.has("basis"))
      s.fail("give one of uniform, classes, sieve and rosin_rammler");
    // Spheres: the size is the diameter.
    DiscreteSizes d;
    for (const SizeClassShare& k : read_graded(s, echo)) {
      d.classes.push_back({0.5 * k.size, k.mass_fraction});
      echo["size_classes"].push_back(
          {{"diameter", with_unit(k.size, "m")}, {"mass_fraction", k.mass_fraction}});
    }
    return d;
  }
  if (s.has("uniform") == s.has("classes"))
    s.fail("give exactly one of uniform, classes, sieve and rosin_rammler");
  if (const auto u = s.find("uniform")) {
    if (s.has("basis")) s["basis"].check(false, "basis applies to classes only");
    const auto [lo, hi] = read_range(*u);
    u->check(lo > 0.0, "radii must be > 0");
    return UniformSize{lo, hi};
  }
  DiscreteSizes d;
  for (const YamlNode& c : s["classes"].elements()) {
    c.allow_only({"radius", "share"});
    d.classes.push_back({c["radius"].positive(), c["share"].positive()});
  }
  if (const auto b = s.find("basis")) {
    const std::string v = b->text();
    b->check(v == "mass" || v == "number", "must be mass or number");
    d.basis = v == "mass" ? WeightBasis::mass : WeightBasis::number;
  }
  return d;
}

// A clump factory: the template as it is, or with `size` a sieve table or Rosin–Rammler law
// whose every class is the template scaled to the class's size (appended to `templates`).
SizeDistribution read_clump_sizes(const YamlNode& f, const std::string& factory, double density,
                                  std::vector<ClumpTemplate>& templates, json& echo) {
  if (f.has("radius")) f.fail("give one of radius and clump (size scales the clump)");
  const YamlNode k = f["clump"];
  const std::string name = k.text();
  const auto t = std::find_if(templates.begin(), templates.end(),
                              [&](const ClumpTemplate& c) { return c.name == name; });
  if (t == templates.end()) k.check(false, "no clump template of that name (see clumps)");
  const auto index = static_cast<std::uint32_t>(t - templates.begin());
  if (!f.has("size")) return ConstantSize{t->bounding_radius, t->mass(density), index};
  const YamlNode s = f["size"];
  s.allow_only({"sieve", "rosin_rammler", "measure"});
  // A lump's size is its volume-equivalent diameter, or with `measure: length` its largest
  // extent (the presets' convention: the paper's 6 mm coal is 6 mm long).
  std::string measure = "equivalent_diameter";
  if (const auto m = s.find("measure")) {
    measure = m->text();
    m->check(measure == "equivalent_diameter" || measure == "length",
             "must be equivalent_diameter or length");
  }
  const ClumpTemplate base = *t;  // templates grows below
  const double reference = measure == "length" ? base.max_length : base.equivalent_diameter;
  DiscreteSizes d;
  for (const SizeClassShare& c : read_graded(s, echo)) {
    ClumpTemplate lump = scaled_clump_template(base, c.size / reference);
    lump.name = factory + "/" + name + "/" + std::to_string(d.classes.size());
    d.classes.push_back({lump.bounding_radius, c.mass_fraction, lump.mass(density),
                         static_cast<std::uint32_t>(templates.size())});
    echo["size_classes"].push_back({{"template", lump.name},
                                    {measure, with_unit(c.size, "m")},
                                    {"scale", c.size / reference},
                                    {"mass_fraction", c.mass_fraction},
                                    {"mass", with_unit(lump.mass(density), "kg")}});
    templates.push_back(std::move(lump));
  }
  return d;
}

}  // namespace

Box read_box(const YamlNode& n) {
  Box b{n["min"].position(), n["max"].position()};
  for (int d = 0; d < 3; ++d)
    if (!(b.max[d] > b.min[d])) n["max"].check(false, "must exceed min in every coordinate");
  return b;
}

std::vector<FactorySpec> read_factories(const YamlNode& list, const MaterialTable& materials,
                                        std::vector<ClumpTemplate>& templates,
                                        std::vector<char>& is_clump, json& echo) {
  std::vector<FactorySpec> out;
  for (const YamlNode& f : list.elements()) {
    f.allow_only({"name", "region", "material", "radius", "size", "clump", "mass_rate", "count",
                  "start", "end", "insert_every", "velocity", "velocity_spread", "clearance",
                  "max_attempts", "seed"});
    FactorySpec s;
    s.name = f.has("name") ? f["name"].text() : "factory" + std::to_string(out.size());
    for (const FactorySpec& other : out)
      if (other.name == s.name)
        (f.has("name") ? f["name"] : f).check(false, "two factories have this name");
    s.region = read_region(f["region"]);
    const std::string mat = f["material"].text();
    const auto id = materials.find(mat);
    if (!id) f["material"].check(false, "no material of that name");
    s.material = *id;
    s.density = materials[*id].density;
    is_clump.push_back(f.has("clump"));
    json sizes_echo = json::object();
    s.sizes = f.has("clump") ? read_clump_sizes(f, s.name, s.density, templates, sizes_echo)
                             : read_sizes(f, sizes_echo);
    if (!f.has("mass_rate") && !f.has("count")) f.fail("give mass_rate [kg/s], count, or both");
    if (const auto q = f.find("mass_rate")) s.mass_rate = q->positive();
    if (const auto n = f.find("count")) {
      s.count = n->count();
      n->check(*s.count > 0, "must be ≥ 1");
    }
    if (const auto t = f.find("start")) s.start_time = t->non_negative();
    if (const auto t = f.find("end")) {
      s.end_time = t->number();
      t->check(*s.end_time > s.start_time, "must be after start");
    }
    // Insertion events every 5 ms by default: frequent enough for a smooth stream, rare enough
    // that the grid over the existing particles and the list rebuilds cost little.
    s.insert_every = f.has("insert_every") ? f["insert_every"].positive() : 0.005;
    if (const auto v = f.find("velocity")) s.velocity = v->vec3();
    if (const auto v = f.find("velocity_spread")) s.velocity_spread = v->vec3();
    if (const auto c = f.find("clearance")) s.clearance = c->non_negative();
    if (const auto m = f.find("max_attempts")) {
      const std::uint64_t a = m->count();
      m->check(a >= 1 && a <= 1000000, "must be in [1, 1000000]");
      s.max_attempts = static_cast<std::uint32_t>(a);
    }
    if (const auto r = f.find("seed")) s.seed = r->count();
    try {
      ParticleFactory check(s);  // the factory's own validation, reported at this entry
    } catch (const InputError& e) {
      f.fail(e.what());
    }
    echo.push_back({{"name", s.name},
                    {"material", mat},
                    {"mass_rate_kg_s", s.mass_rate.value_or(0.0)},
                    {"count", s.count.value_or(0)},
                    {"start_s", s.start_time},
                    {"insert_every_s", s.insert_every}});
    if (!sizes_echo.empty()) echo.back()["size"] = sizes_echo;
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<OutflowRegion> read_outflows(const YamlNode& list, json& echo, double& check_interval) {
  std::vector<OutflowRegion> out;
  check_interval = std::numeric_limits<double>::infinity();
  for (const YamlNode& o : list.elements()) {
    o.allow_only({"name", "sink_box", "domain_box", "beyond_plane", "check_every"});
    // Every 5 ms by default: a particle leaving at a few m/s is gone within ~1 cm, and each
    // deletion costs a list rebuild.
    check_interval =
        std::min(check_interval, o.has("check_every") ? o["check_every"].positive() : 0.005);
    const std::string name =
        o.has("name") ? o["name"].text() : "outflow" + std::to_string(out.size());
    for (const OutflowRegion& other : out)
      if (other.name() == name)
        (o.has("name") ? o["name"] : o).check(false, "two outflows have this name");
    const int given = o.has("sink_box") + o.has("domain_box") + o.has("beyond_plane");
    if (given != 1) o.fail("give exactly one of sink_box, domain_box, beyond_plane");
    OutflowShape shape;
    std::string kind;
    if (const auto b = o.find("sink_box")) {
      shape = SinkBox{read_box_node(*b)};
      kind = "sink_box";
    } else if (const auto b = o.find("domain_box")) {
      shape = DomainBox{read_box_node(*b)};
      kind = "domain_box";
    } else {
      const YamlNode p = o["beyond_plane"];
      p.allow_only({"point", "normal"});
      const Vec3 n = p["normal"].vec3();
      p["normal"].check(norm(n) > 0.0, "must not be the zero vector");
      shape = BeyondPlane{p["point"].position(), n};
      kind = "beyond_plane";
    }
    echo.push_back({{"name", name}, {"kind", kind}});
    out.emplace_back(name, shape);
  }
  return out;
}

}  // namespace chutewear
