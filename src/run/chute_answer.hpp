// SPDX-License-Identifier: MIT
// The answer for the chute designer: wear, wear rate in the units of the trade (mm/h, mm per
// year at the duty, mm per million tonnes), loads, deformation and the liner life (the "chute"
// block of summary.json, docs/transfer-chute.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/diagnostics.hpp"
#include "dem/solver.hpp"
#include "io/case.hpp"
#include "io/checkpoint.hpp"
#include "run/wear_rate_fit.hpp"

namespace chutewear {

/// When the chute's wear rate is fitted from: the chute block's steady_from, or the second half.
double wear_fit_start(const Case& c);
/// The relative standard error a steady wear rate may have: the chute's steady_error, or 0.15
/// for a run that does not stop at a steady rate.
double wear_fit_tolerance(const Case& c);

/// Fits the chute's wear rate from the run's timeseries so far (run/wear_rate_fit.hpp).
WearRateFit fit_chute_wear_rate(const Case& c, const std::string& out_dir);

/// The "chute" block of summary.json; adds warnings to `diag` (too short for a steady rate, no
/// wear, a throughput above the belt's capacity). `coupling` carries the maximum displacement
/// and von Mises stress; `stopped_steady` says whether the run ended at a steady rate.
nlohmann::json chute_answer(const Case& c, const Solver& solver, const std::string& out_dir,
                            const CouplingState& coupling, bool stopped_steady, Diagnostics& diag);

}  // namespace chutewear
