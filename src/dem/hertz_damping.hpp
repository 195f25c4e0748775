// SPDX-License-Identifier: MIT
// The normal damping that gives a wanted coefficient of restitution to a Hertz contact whose
// force may not pull: the dashpot 2ζ √(Sn m*) of Thornton, Cummins & Cleary (2013, Powder
// Technol. 233:30–46, §2.2 and Appendix B) with ζ found by integrating the impact instead of
// their fit (docs/physics.md, "Normal damping").
#pragma once

namespace chutewear {

/// The coefficient of restitution of a head-on Hertz impact with the normal force
/// Fn = max(0, 4/3 E*√R* δ^{3/2} − 2ζ √(Sn m*) vn), Sn = 2E*√(R*δ) (PHYSICS.md A2, A3): the
/// separation speed over the approach speed, reached when the force vanishes. Scaling δ by
/// δ0 = (15 m* v0² / (16 E*√R*))^{2/5} and t by δ0/v0 turns the impact into
///   x'' = −max(0, 5/4 x^{3/2} + 2ζ √(15/8) x^{1/4} x'),  x(0) = 0, x'(0) = 1,
/// free of E*, R*, m* and the approach speed v0: e depends on ζ alone. Integrated here with
/// step-doubling RK4 to ~1e-10 in e (a few hundred steps). ζ ≥ 0; ζ = 0 gives 1.
double no_tension_restitution(double zeta);

/// The ζ ≥ 0 for which no_tension_restitution(ζ) = e, for e in (0, 1], to ~1e-10 in e
/// (regula falsi on the monotone e(ζ), 5–8 integrations). A few milliseconds: call it once
/// per material pair.
/// ζ = 1.776 at e = 0.05, 0.668 at 0.2, 0.233 at 0.5, 0.0313 at 0.9; 0 at e = 1.
double no_tension_damping_ratio(double restitution);

}  // namespace chutewear
