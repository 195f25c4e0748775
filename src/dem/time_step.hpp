// SPDX-License-Identifier: MIT
// Time-step estimates (PHYSICS.md A6).
#pragma once

#include <string>

#include "dem/world.hpp"

namespace chutewear {

/// Rayleigh time T_R = π R √(ρ/G) / (0.1631 ν + 0.8766) (EDEM "estimate simulation time";
/// LIGGGHTS fix check/timestep/gran) [s].
double rayleigh_time(double radius, const Material& m);

/// Hertz contact duration of an elastic impact at relative speed v:
/// t_H = 2.868 (m*² / (R* E*² v))^{1/5} (PHYSICS.md C2; the exact constant
/// is 2.9432·(15/16)^{2/5}).
double hertz_contact_time(double m_eff, double r_eff, double e_eff, double v);

/// The time-step figures of a world, for the summary and the step-size warning.
struct TimeStepReport {
  double rayleigh = 0.0;         ///< smallest Rayleigh time over all particles [s]
  double contact_time = 0.0;     ///< shortest Hertz contact time over present pairs [s]
  double impact_velocity = 0.0;  ///< speed used for contact_time [m/s]
  std::string shortest_pair;     ///< e.g. "glass–steel (wall)"
};

/// Evaluates both estimates. `impact_velocity` is the relative speed assumed for the Hertz time.
TimeStepReport estimate_time_steps(const World& world, double impact_velocity);

/// A characteristic impact speed when the case gives none: the largest initial speed plus the
/// free-fall speed over the height of the particle cloud and walls along gravity [m/s].
double default_impact_velocity(const World& world);

}  // namespace chutewear
