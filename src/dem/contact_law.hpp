// SPDX-License-Identifier: MIT
// Hertz–Mindlin (no slip) contact with Coulomb sliding and rolling friction, as pure functions
// of an explicit contact frame and the pair's history (STYLE.md §7.1). Used unchanged for
// particle–particle and particle–wall contacts; the caller fills the frame.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <variant>

#include "core/vec3.hpp"
#include "dem/material.hpp"

namespace chutewear {

/// Geometry and kinematics of one contact at the current step. Sign convention (PHYSICS.md):
/// n points from partner j to particle i, overlap > 0 in contact.
struct ContactFrame {
  Vec3 n;                        ///< unit normal, from j to i
  double overlap = 0.0;          ///< δn [m], > 0
  double r_eff = 0.0;            ///< R* [m]; particle–wall: R of the particle (PHYSICS.md A1)
  double m_eff = 0.0;            ///< m* [kg]; particle–wall: m of the particle (PHYSICS.md A1)
  double lever_i = 0.0;          ///< distance from i's centre to the contact point [m]
  double lever_j = 0.0;          ///< same for j; 0 for a wall
  Vec3 v_rel;                    ///< velocity of i's material point at the contact minus j's [m/s]
  Vec3 omega_i;                  ///< angular velocity of i [rad/s]
  Vec3 omega_j;                  ///< angular velocity of j (wall: its rotation rate) [rad/s]
  Vec3 spin_axis_i;              ///< ω_i/|ω_i|, zero when not spinning (constant-torque model)
  Vec3 spin_axis_j;              ///< same for j (walls: zero)
  double rolling_inertia = 0.0;  ///< I_r [kg·m²], used by the EPSD model only
};

/// What a contact remembers between steps. Reset to zero when the contact ends.
struct ContactHistory {
  Vec3 shear;    ///< accumulated tangential displacement ξt [m] (Mindlin spring)
  Vec3 rolling;  ///< EPSD spring torque [N·m]
};

/// The same springs where they are stored (ContactSprings' arrays, dem/contact_springs.hpp):
/// the contact law updates them in place. Every History below is either type.
struct ContactHistoryRef {
  Vec3& shear;
  Vec3& rolling;
};

/// Forces and torques of one contact, and the quantities wall accumulators need.
struct ContactResult {
  Vec3 force;     ///< total force on i [N] (−force acts on j)
  Vec3 torque_i;  ///< torque on i about its centre [N·m]
  Vec3 torque_j;  ///< torque on j about its centre [N·m]
  /// The compressive normal force max(Fn, 0) [N], Fn the damped total (> 0 repulsive): what
  /// the Coulomb cap, the EPSD cap and the wall's wear and energies use. Only `force` carries
  /// the pull of the `edem` damping's tensile end.
  double normal_force = 0.0;
  double elastic_normal_force = 0.0;  ///< the Hertz (spring) part of Fn [N]
  Vec3 tangential_force;              ///< tangential part of `force` [N]
  Vec3 v_tangential;                  ///< tangential relative velocity at the contact [m/s]
  bool sliding = false;               ///< Coulomb limit reached this step
};

/// The normal dashpot and whether the normal force may pull (docs/physics.md, "Normal damping").
enum class NormalDamping : std::uint8_t {
  /// Fn = max(0, …) with the dashpot 2ζ √(Sn m*), ζ solved for e once per pair
  /// (hertz_damping.hpp; Thornton, Cummins & Cleary 2013): the input e, and no pull.
  no_tension,
  /// The dashpot −2√(5/6) β √(Sn m*) of EDEM and LIGGGHTS (PHYSICS.md A3): the input e, but
  /// the force turns tensile at the end of each impact.
  edem,
  /// The same dashpot, Fn clamped at ≥ 0 (LIGGGHTS limitForce): e above the input.
  edem_clamped,
};

/// Options shared by all contacts.
struct ContactOptions {
  NormalDamping normal_damping = NormalDamping::no_tension;
};

/// Rolling models share one call: apply(frame, pair, Fn_elastic, Fn_compressive, kn_secant, dt,
/// history, result) adds their torques to the result. Fn_compressive = max(Fn, 0), Fn the
/// damped total.

/// No rolling resistance.
struct NoRolling {
  static constexpr bool needs_inertia = false;
  static constexpr bool needs_spin_axis = false;
  static constexpr bool has_spring = false;  ///< keeps ContactHistory::rolling
  template <class History>
  void apply(const ContactFrame&, const PairCoefficients&, double, double, double, double, History&,
             ContactResult&) const {}
};

/// EDEM "standard" rolling friction, a constant directional torque (Sakaguchi et al. 1993):
/// τi = −μr Fn Ri ω̂i with Ri the contact lever and ω̂i the body's own angular velocity
/// direction (PHYSICS.md A5). Fn is the elastic Hertz force (never negative, free of the
/// damping noise), as LIGGGHTS' CDT does.
struct ConstantTorqueRolling {
  static constexpr bool needs_inertia = false;
  static constexpr bool needs_spin_axis = true;  // the caller fills spin_axis_i/j once per body
  static constexpr bool has_spring = false;
  template <class History>
  void apply(const ContactFrame& c, const PairCoefficients& p, double fn_elastic, double, double,
             double, History&, ContactResult& r) const {
    const double magnitude = p.mu_r * fn_elastic;
    r.torque_i -= (magnitude * c.lever_i) * c.spin_axis_i;
    r.torque_j -= (magnitude * c.lever_j) * c.spin_axis_j;
  }
};

/// Elastic–plastic spring–dashpot rolling resistance, Ai et al. (2011) "Type C" (EPSD), as in
/// PHYSICS.md A5: kr = 2.25 kn μr² R*², spring torque capped at μr R* |Fn|, viscous term
/// η·2√(Ir kr) only while the spring is not fully mobilised. Torsion about n is removed. The
/// cap takes the compressive force: no rolling resistance while the contact pulls.
struct EpsdRolling {
  static constexpr bool needs_inertia = true;
  static constexpr bool needs_spin_axis = false;
  static constexpr bool has_spring = true;
  double damping_ratio = 0.3;  ///< η_r, dimensionless
  template <class History>
  void apply(const ContactFrame& c, const PairCoefficients& p, double, double fn_compressive,
             double kn_secant, double dt, History& h, ContactResult& r) const {
    const Vec3 w_rel = c.omega_i - c.omega_j;
    const Vec3 w_t = w_rel - dot(w_rel, c.n) * c.n;
    h.rolling -= dot(h.rolling, c.n) * c.n;  // keep the spring in the tangent plane
    const double kr = 2.25 * kn_secant * p.mu_r * p.mu_r * c.r_eff * c.r_eff;
    h.rolling += (kr * dt) * w_t;
    const double m_max = fn_compressive * c.r_eff * p.mu_r;
    Vec3 m = h.rolling;
    const double m_norm = norm(m);
    if (m_norm > m_max) {
      m *= m_max / m_norm;
      h.rolling = m;
    } else {
      m += (damping_ratio * 2.0 * std::sqrt(c.rolling_inertia * kr)) * w_t;
    }
    r.torque_i -= m;
    r.torque_j += m;
  }
};

/// The closed set of rolling models, chosen once per force loop (STYLE.md §7.2).
using RollingModel = std::variant<NoRolling, ConstantTorqueRolling, EpsdRolling>;

/// True when the model keeps a rolling spring in ContactHistory::rolling.
inline bool has_rolling_spring(const RollingModel& model) {
  return std::visit([](const auto& m) { return std::decay_t<decltype(m)>::has_spring; }, model);
}

namespace detail {
inline constexpr double kSqrtFiveSixths = 0.91287092917527685576;  // √(5/6)
}

/// Evaluates one Hertz–Mindlin contact and updates its history.
/// Normal: Fn = 4/3 E* √R* δ^{3/2} − γn vn, Sn = 2E*√(R*δ) (PHYSICS.md A2), with
/// γn = 2ζ √(Sn m*) and Fn ≥ 0 (no_tension; Thornton, Cummins & Cleary 2013) or
/// γn = −2√(5/6) β √(Sn m*) (edem, edem_clamped: PHYSICS.md A3, EDEM Hertz–Mindlin page).
/// Tangential: Ft = −St ξt − γt vt, γt = −2√(5/6) β √(St m*), St = 8G*√(R*δ),
/// |Ft| ≤ μs max(Fn, 0) for the total (spring + dashpot): no friction while the force pulls;
/// at the limit the spring is reset to −Ft/St (PHYSICS.md A4). ξt is rotated into the current
/// tangent plane keeping its length (LAMMPS' choice; plain projection would silently shrink it as
/// the contact rolls).
/// `sqrt_rd` is √(R* δn), which a caller evaluating many contacts may compute for several at
/// once; the overload below computes it.
template <class Rolling, class History>
[[gnu::always_inline]] inline ContactResult evaluate_contact(const ContactFrame& c, double sqrt_rd,
                                                             const PairCoefficients& p,
                                                             const ContactOptions& opt,
                                                             const Rolling& rolling, double dt,
                                                             History& h) {
  ContactResult r;
  const double kn_secant = (4.0 / 3.0) * p.e_eff * sqrt_rd;
  const double fn_elastic = kn_secant * c.overlap;
  const double sn = 2.0 * p.e_eff * sqrt_rd;
  const double st = 8.0 * p.g_eff * sqrt_rd;
  const double vn = dot(c.v_rel, c.n);
  const double damping_factor = -2.0 * detail::kSqrtFiveSixths * p.beta;  // ≥ 0, EDEM's
  const double normal_factor =
      opt.normal_damping == NormalDamping::no_tension ? 2.0 * p.no_tension_damping : damping_factor;
  const double sqrt_sn_m = std::sqrt(sn * c.m_eff);
  double fn = fn_elastic - normal_factor * sqrt_sn_m * vn;
  const double fn_compressive = std::max(fn, 0.0);
  if (opt.normal_damping != NormalDamping::edem) fn = fn_compressive;
  r.normal_force = fn_compressive;
  r.elastic_normal_force = fn_elastic;

  const Vec3 vt = c.v_rel - vn * c.n;
  r.v_tangential = vt;
  const double shear_len2 = norm2(h.shear);
  if (shear_len2 > 0.0) {
    Vec3 in_plane = h.shear - dot(h.shear, c.n) * c.n;
    const double in_plane_len2 = norm2(in_plane);
    if (in_plane_len2 > 0.0) in_plane *= std::sqrt(shear_len2 / in_plane_len2);
    h.shear = in_plane;
  }
  h.shear += dt * vt;
  // Spring and dashpot act in parallel; the slider caps their sum at μs max(Fn, 0) (a strict
  // Coulomb limit, which a pulling contact cannot mobilise). At the cap the spring is reset to
  // the capped force, −Ft/St (PHYSICS.md A4).
  // √(St m*) = √(Sn m*)·√(4G*/E*): one square root less per contact.
  Vec3 ft = -st * h.shear - (damping_factor * sqrt_sn_m * p.tangential_damping_scale) * vt;
  const double ft_max = p.mu_s * fn_compressive;
  const double ft_len2 = norm2(ft);
  if (ft_len2 > ft_max * ft_max) {
    // ft_max/|Ft| and 1/St from one division.
    const double ft_len = std::sqrt(ft_len2);
    const double inv_len_st = 1.0 / (ft_len * st);
    ft *= ft_max * st * inv_len_st;
    h.shear = ft * (-ft_len * inv_len_st);
    r.sliding = true;
  }
  r.tangential_force = ft;
  r.force = fn * c.n + ft;
  // Torques of the tangential force about each centre: the contact point lies at −lever_i·n
  // from i and at +lever_j·n from j (PHYSICS.md A4 step 4).
  const Vec3 n_x_ft = cross(c.n, ft);
  r.torque_i = -c.lever_i * n_x_ft;
  r.torque_j = -c.lever_j * n_x_ft;
  rolling.apply(c, p, fn_elastic, fn_compressive, kn_secant, dt, h, r);
  return r;
}

/// The same contact, √(R* δn) from the frame.
template <class Rolling, class History>
[[gnu::always_inline]] inline ContactResult evaluate_contact(const ContactFrame& c,
                                                             const PairCoefficients& p,
                                                             const ContactOptions& opt,
                                                             const Rolling& rolling, double dt,
                                                             History& h) {
  return evaluate_contact(c, std::sqrt(c.r_eff * c.overlap), p, opt, rolling, dt, h);
}

}  // namespace chutewear
