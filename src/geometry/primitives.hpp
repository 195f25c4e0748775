// SPDX-License-Identifier: MIT
// Wall meshes built in code. Each is described in local coordinates, then moved by its placement
// (a rigid transform, so orientation and areas are kept). Normals point to the side the particles
// are on; docs/geometry.md lists each shape's local frame, normals and exact area.
#pragma once

#include <string>

#include "geometry/rigid_transform.hpp"
#include "geometry/triangle_mesh.hpp"

namespace chutewear {

/// Which side of a shell the particles are on (the side the normals point to).
enum class NormalSide { inside, outside };

/// Flat rectangle x ∈ [0, length], y ∈ [0, width], z = 0, normal +z, a grid of
/// ⌈length/triangle_size⌉ × ⌈width/triangle_size⌉ cells, each split into two triangles.
struct PlateSpec {
  double length = 1.0;         ///< along local x [m]
  double width = 1.0;          ///< along local y [m]
  double triangle_size = 1.0;  ///< target cell edge [m]; cells are at most this long
  RigidTransform placement;    ///< local → world
  std::string name = "plate";  ///< mesh name (outputs, messages)
};

/// Box without a lid: floor z = 0 over x ∈ [−length/2, length/2], y ∈ [−width/2, width/2], four
/// walls up to z = height, open top. Normals inside by default (particles in the box).
struct OpenBoxSpec {
  double length = 1.0;                      ///< along local x [m]
  double width = 1.0;                       ///< along local y [m]
  double height = 1.0;                      ///< along local z [m]
  double triangle_size = 1.0;               ///< target cell edge [m]
  NormalSide normals = NormalSide::inside;  ///< side the particles are on
  RigidTransform placement;                 ///< local → world
  std::string name = "box";                 ///< mesh name (outputs, messages)
};

/// Rectangular hopper (a frustum of a pyramid, open at both ends): outlet
/// outlet_length × outlet_width at z = 0, top opening top_length × top_width at z = height,
/// both centred on the z axis. Normals inside by default.
struct RectangularHopperSpec {
  double top_length = 1.0;                  ///< top opening along local x [m]
  double top_width = 1.0;                   ///< top opening along local y [m]
  double outlet_length = 0.2;               ///< outlet along local x [m], ≤ top_length
  double outlet_width = 0.2;                ///< outlet along local y [m], ≤ top_width
  double height = 1.0;                      ///< [m]
  double triangle_size = 1.0;               ///< target cell edge [m]
  NormalSide normals = NormalSide::inside;  ///< side the particles are on
  RigidTransform placement;                 ///< local → world
  std::string name = "hopper";              ///< mesh name (outputs, messages)
};

/// Conical hopper (a frustum of a regular `segments`-gon pyramid approximating the cone, open at
/// both ends): outlet radius at z = 0, top radius at z = height, axis = local z; the polygon
/// vertices lie on the circles. Normals inside by default.
struct ConicalHopperSpec {
  double top_radius = 0.5;                  ///< [m]
  double outlet_radius = 0.1;               ///< [m], 0 < outlet_radius ≤ top_radius
  double height = 1.0;                      ///< [m]
  int segments = 32;                        ///< around the axis, ≥ 3
  int slant_segments = 1;                   ///< rings of quads from outlet to top, ≥ 1
  NormalSide normals = NormalSide::inside;  ///< side the particles are on
  RigidTransform placement;                 ///< local → world
  std::string name = "hopper";              ///< mesh name (outputs, messages)
};

/// Open cylinder (a regular `segments`-gon prism, vertices on the circle), axis = local z,
/// z ∈ [0, height]. Normals inside by default (a drum or bin); outside for a roller.
struct CylinderSpec {
  double radius = 0.5;                      ///< [m]
  double height = 1.0;                      ///< [m]
  int segments = 32;                        ///< around the axis, ≥ 3
  int axial_segments = 1;                   ///< rings of quads along the axis, ≥ 1
  NormalSide normals = NormalSide::inside;  ///< side the particles are on
  RigidTransform placement;                 ///< local → world
  std::string name = "cylinder";            ///< mesh name (outputs, messages)
};

/// Flat disc (a regular `segments`-gon, vertices on the circle) in z = 0 centred on the origin,
/// normal +z, optionally with a concentric hole.
struct DiscSpec {
  double radius = 0.5;        ///< [m]
  double hole_radius = 0.0;   ///< [m], 0 (no hole) ≤ hole_radius < radius
  int segments = 32;          ///< around the centre, ≥ 3
  int radial_segments = 1;    ///< rings from the centre (or hole) to the rim, ≥ 1
  RigidTransform placement;   ///< local → world
  std::string name = "disc";  ///< mesh name (outputs, messages)
};

/// The plate mesh. Throws InputError on a non-positive or non-finite size, or too many cells.
TriangleMesh make_plate(const PlateSpec& spec);
/// The open-box mesh. Throws InputError on bad sizes.
TriangleMesh make_open_box(const OpenBoxSpec& spec);
/// The rectangular hopper mesh. Throws InputError on bad sizes or an outlet wider than the top.
TriangleMesh make_hopper(const RectangularHopperSpec& spec);
/// The conical hopper mesh. Throws InputError on bad sizes or counts.
TriangleMesh make_hopper(const ConicalHopperSpec& spec);
/// The open cylinder mesh. Throws InputError on bad sizes or counts.
TriangleMesh make_cylinder(const CylinderSpec& spec);
/// The disc mesh. Throws InputError on bad sizes or counts.
TriangleMesh make_disc(const DiscSpec& spec);

}  // namespace chutewear
