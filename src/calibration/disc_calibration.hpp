// SPDX-License-Identifier: MIT
// `chutewear calibrate disc`: the search over the disc tester's coefficients, its confirmation
// run and what it writes (docs/calibration.md).
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <string>

#include "calibration/disc_config.hpp"

namespace chutewear {

/// Receives one line of progress (a run finished, a phase started).
using ProgressLog = std::function<void(const std::string&)>;

/// The four coefficients as {"mu_s_pp": …, "mu_r_pp": …, "mu_s_pg": …, "mu_r_pg": …}.
nlohmann::json coefficients_json(const FrictionCoefficients& f);

/// Runs the search of `c` (DEM runs in out_dir/runs/NNN, `c.workers` at a time), then the
/// confirmation run at the last surrogate optimum (out_dir/confirmation, frames kept), and
/// writes out_dir/doe.csv, confirmation_profile.csv, material.yaml and calibration.json (returned).
nlohmann::json calibrate_disc(const DiscCalibration& c, const std::string& out_dir,
                              const ProgressLog& log);

/// Runs the rig at its own coefficients (out_dir/run, frames kept) and writes the steady
/// profile to out_dir/profile.csv (r, h, sigma = the standard error of the time average) and
/// out_dir/profile.json; returns the latter.
nlohmann::json simulate_disc_profile(const DiscCalibration& c, const std::string& out_dir);

}  // namespace chutewear
