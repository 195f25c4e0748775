// SPDX-License-Identifier: MIT
#include "calibration/measured_rate.hpp"

#include <charconv>
#include <cmath>
#include <map>

#include "core/error.hpp"

namespace chutewear {
namespace {

// value × factor of its unit; the unit is what follows the number (spaces allowed between).
double with_unit(const std::string& text, const std::string& option,
                 const std::map<std::string, double>& units, const char* internal_unit) {
  std::string units_list;
  for (const auto& [u, f] : units) units_list += (units_list.empty() ? "" : ", ") + u;
  double v = 0.0;
  const char* begin = text.data();
  const auto [end, ec] = std::from_chars(begin, begin + text.size(), v);
  if (ec != std::errc() || !std::isfinite(v))
    throw InputError(option + ": expected a number with a unit (" + units_list + "), got '" + text +
                     "'");
  std::string unit(end, begin + text.size());
  unit.erase(0, unit.find_first_not_of(' '));
  const auto it = units.find(unit);
  if (it == units.end())
    throw InputError(option + ": unknown or missing unit '" + unit + "' (valid: " + units_list +
                     "), got '" + text + "'");
  if (v <= 0.0) throw InputError(option + ": must be > 0, got '" + text + "'");
  // In the internal unit the value must still be a finite, normal number (1e308m/s is not).
  const double internal = v * it->second;
  if (!std::isnormal(internal))
    throw InputError(option + ": out of range (" + number_text(internal) + " " + internal_unit +
                     "), got '" + text + "'");
  return internal;
}

}  // namespace

double parse_wear_rate(const std::string& text, const std::string& option) {
  return with_unit(
      text, option,
      {{"mm/h", 1.0}, {"um/h", 1e-3}, {"m/h", 1e3}, {"m/s", 3.6e6}, {"mm/day", 1.0 / 24.0}},
      "mm/h");
}

double parse_wear_depth(const std::string& text, const std::string& option) {
  return with_unit(text, option, {{"mm", 1.0}, {"um", 1e-3}, {"m", 1e3}}, "mm");
}

double parse_duration_hours(const std::string& text, const std::string& option) {
  return with_unit(text, option, {{"h", 1.0}, {"d", 24.0}, {"s", 1.0 / 3600.0}}, "h");
}

}  // namespace chutewear
