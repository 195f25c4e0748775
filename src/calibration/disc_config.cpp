// SPDX-License-Identifier: MIT
#include "calibration/disc_config.hpp"

#include <array>
#include <filesystem>
#include <map>

#include "core/error.hpp"

namespace chutewear {
namespace {

constexpr const char* kNames[] = {"mu_s_pp", "mu_r_pp", "mu_s_pg", "mu_r_pg"};

}  // namespace

ParameterRange table2_range(const std::string& material, const std::string& name) {
  // Ye et al. 2021, Table 2 (rows μs,pp, μr,pp, μs,pg, μr,pg; "bean" is the soybean).
  static const std::map<std::string, std::array<std::pair<double, double>, 4>> table{
      {"coal", {{{0.4, 0.8}, {0.01, 0.04}, {0.3, 0.6}, {0.01, 0.03}}}},
      {"soybean", {{{0.3, 0.7}, {0.01, 0.06}, {0.3, 0.5}, {0.01, 0.05}}}},
      {"corn", {{{0.2, 0.5}, {0.02, 0.04}, {0.2, 0.5}, {0.01, 0.02}}}}};
  const auto& row = table.at(material);
  for (std::size_t k = 0; k < 4; ++k)
    if (name == kNames[k]) return {name, row[k].first, row[k].second};
  throw InputError("unknown coefficient " + name);
}

double& coefficient(FrictionCoefficients& f, const std::string& name) {
  if (name == "mu_s_pp") return f.mu_s_pp;
  if (name == "mu_r_pp") return f.mu_r_pp;
  if (name == "mu_s_pg") return f.mu_s_pg;
  if (name == "mu_r_pg") return f.mu_r_pg;
  throw InputError("unknown coefficient " + name);
}

DiscCalibration read_disc_calibration(const std::string& path, bool need_measured) {
  const YamlNode root = YamlNode::load_file(path);
  root.check(root.is_map() && root.has("scenario") && root["scenario"].text() == "disc_tester",
             "calibrate disc needs a file with scenario: disc_tester");
  DiscCalibration c;
  c.file = path;
  c.rig = read_disc_tester(root);
  const auto block = root.find("calibration");
  if (!block && need_measured) root.fail("no calibration block (it names the measured profile)");
  const YamlNode cal = block ? *block : YamlNode::load_string("{}", path);
  cal.allow_only({"measured", "parameters", "samples", "refinements", "seed", "workers"});
  if (const auto m = cal.find("measured")) {
    std::filesystem::path file = m->text();
    if (file.is_relative()) file = std::filesystem::path(path).parent_path() / file;
    c.measured_path = file.string();
    if (need_measured) try {
        c.measured = read_profile_csv(c.measured_path);
      } catch (const InputError& e) {
        m->fail(e.what());
      }
  } else if (need_measured) {
    cal.fail("calibration.measured: the measured profile CSV (r,h[,sigma] in m) is required");
  }
  if (const auto list = cal.find("parameters")) {
    list->allow_only({"mu_s_pp", "mu_r_pp", "mu_s_pg", "mu_r_pg"});
    for (const char* name : kNames) {
      const auto r = list->find(name);
      if (!r) continue;
      r->check(r->is_sequence() && r->elements().size() == 2, "expected a range [low, high]");
      const double lo = r->elements()[0].non_negative(), hi = r->elements()[1].non_negative();
      r->check(lo < hi, "the range must have low < high");
      c.parameters.push_back({name, lo, hi});
    }
    list->check(!c.parameters.empty(), "name at least one coefficient to search");
  } else {
    for (const char* name : kNames)
      c.parameters.push_back(table2_range(c.rig.grains.material, name));
  }
  const int d = static_cast<int>(c.parameters.size());
  c.search.samples = 4 * d;
  if (const auto v = cal.find("samples")) {
    v->check(v->count() >= static_cast<std::uint64_t>(2 * d + 2) && v->count() <= 10000,
             "must be an integer in [" + std::to_string(2 * d + 2) +
                 ", 10000] (the surrogate needs 2 × parameters + 1 runs and one to spare)");
    c.search.samples = static_cast<int>(v->count());
  }
  if (const auto v = cal.find("refinements")) {
    v->check(v->count() <= 100, "must be an integer in [0, 100]");
    c.search.refinements = static_cast<int>(v->count());
  }
  if (const auto v = cal.find("seed")) c.search.seed = v->count();
  if (const auto v = cal.find("workers")) {
    v->check(v->count() >= 1 && v->count() <= 256, "must be an integer in [1, 256]");
    c.workers = static_cast<int>(v->count());
  }
  c.search.batch = c.workers;
  return c;
}

FrictionCoefficients coefficients_at(const DiscCalibration& c, const std::vector<double>& u) {
  FrictionCoefficients f = c.rig.grains.coefficients;
  for (std::size_t k = 0; k < c.parameters.size(); ++k) {
    const ParameterRange& p = c.parameters[k];
    coefficient(f, p.name) = p.lo + u[k] * (p.hi - p.lo);
  }
  return f;
}

}  // namespace chutewear
