// SPDX-License-Identifier: MIT
// Everything a DEM run simulates, as plain data; the case reader builds it, the solver steps it.
#pragma once

#include <vector>

#include "dem/contact_law.hpp"
#include "dem/material.hpp"
#include "dem/particles.hpp"
#include "dem/plane_wall.hpp"

namespace chutewear {

/// Particles, walls, materials and the contact model of one simulation.
struct World {
  MaterialTable materials;
  Particles particles;
  std::vector<PlaneWall> walls;
  Vec3 gravity{0.0, 0.0, -9.81};  ///< m/s²
  ContactOptions contact;
  RollingModel rolling = ConstantTorqueRolling{};
};

}  // namespace chutewear
