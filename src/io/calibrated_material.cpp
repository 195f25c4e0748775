// SPDX-License-Identifier: MIT
#include "io/calibrated_material.hpp"

#include <filesystem>
#include <map>

#include "core/error.hpp"
#include "dem/material_presets.hpp"

namespace chutewear {
namespace {

// Bounds that catch a wrong file or a unit slip, not physics: Table 2's friction ranges end at
// 0.8 and its rolling ranges at 0.06 (Ye et al. 2021); μs = 2 is a 63° friction angle, beyond
// any dry granular contact; μr = 1 is a rolling torque of the whole radius times Fn. W = 1e-9
// 1/Pa is 1 mm³/(N·m), above the specific wear rates of steels even in abrasion: a larger value
// is most likely a rate in mm³/(N·m) written as 1/Pa.
constexpr double kMaxSliding = 2.0, kMaxRolling = 1.0, kMaxArchard = 1e-9;

struct PairValues {
  double sliding = 0.0, rolling = 0.0;
  std::optional<double> archard;
  std::optional<YamlNode> entry;
};

std::string read_materials(const YamlNode& list) {
  list.check(list.is_sequence(),
             "expected the list [{preset: BULK}, {preset: steel}, "
             "{preset: belt}] that chutewear calibrate writes");
  std::string bulk;
  bool steel = false, belt = false;
  for (const YamlNode& m : list.elements()) {
    m.allow_only({"preset"});
    const YamlNode preset = m["preset"];
    const std::string name = preset.text();
    if (name == "steel" || name == "belt") {
      bool& seen = name == "steel" ? steel : belt;
      preset.check(!seen, "given twice");
      seen = true;
    } else {
      preset.check(bulk.empty() && find_bulk_material_preset(name).has_value(),
                   "must be the one bulk preset (coal, soybean or corn), steel or belt");
      bulk = name;
    }
  }
  list.check(!bulk.empty() && steel && belt, "must list a bulk preset, steel and belt");
  return bulk;
}

CalibratedMaterial parse(const YamlNode& root) {
  root.check(root.is_map(), "expected the materials and interactions keys of a material.yaml");
  root.allow_only({"materials", "interactions"});
  CalibratedMaterial out;
  out.bulk = read_materials(root["materials"]);
  std::map<std::string, PairValues> pairs;  // by the bulk material's partner
  const YamlNode list = root["interactions"];
  list.check(list.is_sequence(), "expected a list of the bulk material's interactions");
  for (const YamlNode& in : list.elements()) {
    in.allow_only({"materials", "sliding_friction", "rolling_friction", "archard_coefficient"});
    const YamlNode names = in["materials"];
    names.check(names.is_sequence() && names.elements().size() == 2,
                "expected a list of two material names");
    const std::string a = names.elements()[0].text(), b = names.elements()[1].text();
    const std::string other = a == out.bulk ? b : a;
    names.check((a == out.bulk || b == out.bulk) &&
                    (other == out.bulk || other == "steel" || other == "belt"),
                "must pair " + out.bulk + " with itself, steel or belt");
    names.check(!pairs.contains(other), "this pair is given twice");
    PairValues& v = pairs[other];
    v.entry = in;
    const YamlNode s = in["sliding_friction"], r = in["rolling_friction"];
    v.sliding = s.non_negative();
    s.check(v.sliding <= kMaxSliding, "must be in [0, 2]");
    v.rolling = r.non_negative();
    r.check(v.rolling <= kMaxRolling, "must be in [0, 1]");
    if (const auto w = in.find("archard_coefficient")) {
      w->check(other == "steel", "goes on the pair with steel (the chute's wear)");
      v.archard = w->positive();
      w->check(*v.archard <= kMaxArchard, "must be in (0, 1e-9] 1/Pa (1e-9 is 1 mm³/(N·m))");
    }
  }
  for (const std::string& other : {out.bulk, std::string("steel"), std::string("belt")})
    list.check(pairs.contains(other), "has no entry for the pair [" + out.bulk + ", " + other +
                                          "] (the calibration writes all three)");
  const PairValues &pp = pairs[out.bulk], &steel = pairs["steel"], &belt = pairs["belt"];
  belt.entry->check(belt.sliding == steel.sliding && belt.rolling == steel.rolling,
                    "the belt's friction must equal the steel's: the calibration has one "
                    "particle–geometry set (Ye et al. 2021, Table 3)");
  out.friction = {pp.sliding, pp.rolling, steel.sliding, steel.rolling};
  out.archard = steel.archard;
  return out;
}

}  // namespace

CalibratedMaterial read_calibrated_material(const YamlNode& key) {
  std::filesystem::path file = key.text();
  if (file.is_relative()) file = std::filesystem::path(key.file()).parent_path() / file;
  key.check(std::filesystem::is_regular_file(file),
            "no such material file (" + file.string() + ", relative to " + key.file() + ")");
  try {
    CalibratedMaterial m = parse(YamlNode::load_file(file.string()));
    m.path = file.string();
    return m;
  } catch (const InputError& e) {
    key.fail("the material file " + key.text() + " is refused: " + e.what());
  }
}

}  // namespace chutewear
