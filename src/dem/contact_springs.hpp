// SPDX-License-Identifier: MIT
// The springs that contacts carry from step to step, as a structure of arrays: the tangential
// spring of every contact, the rolling spring only where the rolling model has one (EPSD).
#pragma once

#include <cstddef>
#include <vector>

#include "dem/contact_law.hpp"

namespace chutewear {

/// The springs of one kind of contact (pairs of the neighbour list, plane-wall slots, mesh
/// candidates), entry k for contact k. `rolling` is as long as `shear` when the rolling model
/// keeps a spring (Rolling::has_spring) and empty otherwise: the other models never read it,
/// and it would cost 24 B per contact.
struct ContactSprings {
  std::vector<Vec3> shear;    ///< ξt [m]
  std::vector<Vec3> rolling;  ///< EPSD spring torque [N·m], or empty
  bool keeps_rolling = false;

  std::size_t size() const { return shear.size(); }
  /// n empty springs.
  void assign(std::size_t n, bool with_rolling) {
    keeps_rolling = with_rolling;
    shear.assign(n, Vec3{});
    rolling.assign(with_rolling ? n : 0, Vec3{});
  }
  void resize(std::size_t n) {
    shear.resize(n);
    if (keeps_rolling) rolling.resize(n);
  }
  /// The history of contact k as the contact law takes it (no rolling spring: zero).
  ContactHistory get(std::size_t k) const {
    return {shear[k], keeps_rolling ? rolling[k] : Vec3{}};
  }
  /// The springs of contact k in place; without a rolling spring, `scratch` stands in for it
  /// (the models without one never touch it).
  ContactHistoryRef at(std::size_t k, Vec3& scratch) {
    return {shear[k], keeps_rolling ? rolling[k] : scratch};
  }
  void set(std::size_t k, const ContactHistory& h) {
    shear[k] = h.shear;
    if (keeps_rolling) rolling[k] = h.rolling;
  }
  void push_back(const ContactHistory& h) {
    shear.push_back(h.shear);
    if (keeps_rolling) rolling.push_back(h.rolling);
  }
  /// True when the arrays hold n springs of this kind (a checkpoint read back).
  bool fits(std::size_t n) const {
    return shear.size() == n && rolling.size() == (keeps_rolling ? n : 0);
  }
};

}  // namespace chutewear
