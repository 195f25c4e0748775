// SPDX-License-Identifier: MIT
// Structured hexahedral mesh of a rectangular chute plate, optionally a liner on a backing plate.
#pragma once

#include "fem/mesh.hpp"

#include <array>
#include <vector>

namespace chutewear::fem {

/// One layer of the plate through its thickness (bottom to top), fully bonded to its neighbours.
struct PlateLayer {
  double thickness = 0.01;  ///< m, > 0
  int elements = 2;         ///< elements through this layer's thickness, >= 1
  int material = 0;         ///< index into the model's material list
};

/// A rectangular plate x in [0, length], y in [0, width], z from 0 (bottom) to the summed layer
/// thickness (top, the surface the bulk material runs on).
struct PlateSpec {
  double length = 1.5;                    ///< m along x, > 0
  double width = 1.0;                     ///< m along y, > 0
  int elements_x = 30;                    ///< elements along x, >= 1
  int elements_y = 20;                    ///< elements along y, >= 1
  std::vector<PlateLayer> layers = {{}};  ///< backing plate first, then an optional liner
  ElementType type = ElementType::Hex20;  ///< Hex20 (recommended) or Hex8
};

/// Hex20 elements across the shortest side of a plate in its default mesh (docs/fem.md, "Default
/// mesh"): the fewest that keep the centre deflection and centre stresses of issue 20's clamped
/// 1000 x 400 x 10 mm plates within 2 % of the converged values (docs/validation-fem.md).
inline constexpr int kElementsAcrossShortestSide = 20;
/// Hex20 elements through the thickness in the default mesh.
inline constexpr int kDefaultElementsThrough = 2;

/// In-plane element counts {along length, along width} of the default mesh: elements as square
/// as the sides allow, kElementsAcrossShortestSide across the shorter side.
std::array<int, 2> default_in_plane_elements(double length, double width);

/// Builds the mesh. Named sets:
/// - face sets and node sets "top", "bottom", "x_min", "x_max", "y_min", "y_max";
/// - line node sets "<side>.mid" (mid-thickness of the bottom layer, the hinge line of a simply
///   supported edge), "<side>.bottom" and "<side>.top" for each side, where they hold nodes;
/// - node set "all" (every node).
/// Throws chutewear::InputError on a non-positive size or count, or a type that is not a
/// hexahedron.
Mesh generate_plate_mesh(const PlateSpec& spec);

}  // namespace chutewear::fem
