// SPDX-License-Identifier: MIT
// Every shape is a set of planar quad grids (split into two triangles each) and, for a disc
// without a hole, a fan. Seam vertices are computed by the same expression on both sides, so
// build_mesh merges them exactly and the mesh is connected.
#include "geometry/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "core/memory_budget.hpp"

namespace chutewear {
namespace {

constexpr double kMaxCells = 5e7;

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// Collects triangles, each oriented so its normal has a positive component along a wanted
// direction (the side the particles are on).
class Builder {
 public:
  void triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& wanted) {
    const auto i = static_cast<std::uint32_t>(vertices_.size());
    vertices_.insert(vertices_.end(), {a, b, c});
    if (dot(cross(b - a, c - a), wanted) >= 0.0) {
      triangles_.push_back({i, i + 1, i + 2});
    } else {
      triangles_.push_back({i, i + 2, i + 1});
    }
  }
  // A planar quad p00, p10, p11, p01 (in order around it), split along p00–p11.
  void quad(const Vec3& p00, const Vec3& p10, const Vec3& p11, const Vec3& p01,
            const Vec3& wanted) {
    triangle(p00, p10, p11, wanted);
    triangle(p00, p11, p01, wanted);
  }
  TriangleMesh build(const std::string& what, const std::string& name,
                     const RigidTransform& placement) {
    try {
      for (Vec3& v : vertices_) v = placement.apply(v);
    } catch (const InputError& e) {
      throw InputError(what + " '" + name + "': placement: " + e.what());
    }
    MeshOptions options;
    options.source = what + " '" + name + "'";
    return build_mesh(name, std::move(vertices_), std::move(triangles_), options);
  }

 private:
  std::vector<Vec3> vertices_;
  std::vector<Triangle> triangles_;
};

// (1 − s) a + s b: exact at s = 0 and s = 1, so seams shared by two grids match bit for bit.
Vec3 lerp(const Vec3& a, const Vec3& b, double s) {
  return (1.0 - s) * a + s * b;
}

void require_positive(const std::string& what, const std::string& name, const char* key, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw InputError(what + " '" + name + "': " + key + " must be a finite number > 0, got " +
                     fmt(v));
  }
}

void require_count(const std::string& what, const std::string& name, const char* key, int v,
                   int min) {
  if (v < min) {
    throw InputError(what + " '" + name + "': " + key + " must be at least " + std::to_string(min) +
                     ", got " + fmt(v));
  }
}

// Cells needed so that none is longer than `size`.
int cells(const std::string& what, const std::string& name, double length, double size) {
  const double n = std::ceil(length / size - 1e-9);
  if (n > kMaxCells) {
    throw InputError(what + " '" + name + "': triangle_size " + fmt(size) + " m is too small for " +
                     fmt(length) + " m (over " + std::to_string(static_cast<long long>(kMaxCells)) +
                     " cells)");
  }
  return std::max(1, static_cast<int>(n));
}

// Refuses a mesh of `triangles` triangles that the triangle ids (32-bit) or the machine's
// memory cannot hold, before any is built (segment counts may multiply to 1e10).
void require_buildable(const std::string& what, const std::string& name, double triangles) {
  const std::string head = what + " '" + name + "': " + fmt(triangles) + " triangles ";
  if (triangles > 4294967295.0)
    throw InputError(head + "are more than a mesh can number (2^32 - 1); use fewer segments");
  if (const auto short_of = memory_shortfall(triangles * kBytesPerTriangle, "the mesh"))
    throw InputError(head + *short_of + "; use fewer segments or larger triangles");
}

// A bilinear grid over the planar quad (b0, b1, t1, t0): u from the b edge to the t edge (nu
// cells), v from the 0 side to the 1 side (nv cells).
void add_grid(Builder& out, const Vec3& b0, const Vec3& b1, const Vec3& t1, const Vec3& t0, int nu,
              int nv, const Vec3& wanted) {
  auto point = [&](int i, int j) {
    const double u = static_cast<double>(i) / nu, v = static_cast<double>(j) / nv;
    return lerp(lerp(b0, b1, v), lerp(t0, t1, v), u);
  };
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      out.quad(point(i, j), point(i, j + 1), point(i + 1, j + 1), point(i + 1, j), wanted);
    }
  }
}

// Point on a ring of radius r at height z, angle 2π j / n (j taken mod n, so the seam closes).
Vec3 ring(double r, double z, int j, int n) {
  const double theta = 2.0 * std::numbers::pi * static_cast<double>(j % n) / n;
  return {r * std::cos(theta), r * std::sin(theta), z};
}

double sign(NormalSide side) {
  return side == NormalSide::inside ? 1.0 : -1.0;
}

// A surface of revolution made of quads between consecutive rings (radius r(i), height z(i)),
// normals towards the axis (inside) or away from it.
template <class Radius, class Height>
void add_revolution(Builder& out, Radius r, Height z, int rings, int segments, NormalSide side) {
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const Vec3 p00 = ring(r(i), z(i), j, segments), p10 = ring(r(i), z(i), j + 1, segments);
      const Vec3 p11 = ring(r(i + 1), z(i + 1), j + 1, segments);
      const Vec3 p01 = ring(r(i + 1), z(i + 1), j, segments);
      const Vec3 mid = 0.25 * (p00 + p10 + p11 + p01);
      out.quad(p00, p10, p11, p01, sign(side) * Vec3{-mid.x, -mid.y, 0.0});
    }
  }
}

}  // namespace

TriangleMesh make_plate(const PlateSpec& s) {
  const std::string what = "plate";
  require_positive(what, s.name, "length", s.length);
  require_positive(what, s.name, "width", s.width);
  require_positive(what, s.name, "triangle_size", s.triangle_size);
  const int nx = cells(what, s.name, s.length, s.triangle_size);
  const int ny = cells(what, s.name, s.width, s.triangle_size);
  if (static_cast<double>(nx) * ny > kMaxCells) {
    throw InputError(what + " '" + s.name + "': triangle_size too small (over 5e7 cells)");
  }
  require_buildable(what, s.name, 2.0 * nx * ny);
  Builder out;
  add_grid(out, {0, 0, 0}, {0, s.width, 0}, {s.length, s.width, 0}, {s.length, 0, 0}, nx, ny,
           {0, 0, 1});
  return out.build(what, s.name, s.placement);
}

TriangleMesh make_open_box(const OpenBoxSpec& s) {
  const std::string what = "box";
  require_positive(what, s.name, "length", s.length);
  require_positive(what, s.name, "width", s.width);
  require_positive(what, s.name, "height", s.height);
  require_positive(what, s.name, "triangle_size", s.triangle_size);
  const int nx = cells(what, s.name, s.length, s.triangle_size);
  const int ny = cells(what, s.name, s.width, s.triangle_size);
  const int nz = cells(what, s.name, s.height, s.triangle_size);
  const double x = s.length / 2, y = s.width / 2, h = s.height;
  const Vec3 f00{-x, -y, 0}, f10{x, -y, 0}, f11{x, y, 0}, f01{-x, y, 0};
  const Vec3 up{0, 0, h};
  const double k = sign(s.normals);
  require_buildable(what, s.name, 2.0 * (double(nx) * ny + 2.0 * nz * (double(nx) + ny)));
  Builder out;
  add_grid(out, f00, f01, f11, f10, nx, ny, k * Vec3{0, 0, 1});             // floor
  add_grid(out, f00, f10, f10 + up, f00 + up, nz, nx, k * Vec3{0, 1, 0});   // y = −width/2
  add_grid(out, f01, f11, f11 + up, f01 + up, nz, nx, k * Vec3{0, -1, 0});  // y = +width/2
  add_grid(out, f00, f01, f01 + up, f00 + up, nz, ny, k * Vec3{1, 0, 0});   // x = −length/2
  add_grid(out, f10, f11, f11 + up, f10 + up, nz, ny, k * Vec3{-1, 0, 0});  // x = +length/2
  return out.build(what, s.name, s.placement);
}

TriangleMesh make_hopper(const RectangularHopperSpec& s) {
  const std::string what = "hopper";
  require_positive(what, s.name, "top_length", s.top_length);
  require_positive(what, s.name, "top_width", s.top_width);
  require_positive(what, s.name, "outlet_length", s.outlet_length);
  require_positive(what, s.name, "outlet_width", s.outlet_width);
  require_positive(what, s.name, "height", s.height);
  require_positive(what, s.name, "triangle_size", s.triangle_size);
  if (s.outlet_length > s.top_length || s.outlet_width > s.top_width) {
    throw InputError(what + " '" + s.name + "': the outlet must not be larger than the top");
  }
  const double ox = s.outlet_length / 2, oy = s.outlet_width / 2;
  const double tx = s.top_length / 2, ty = s.top_width / 2, h = s.height;
  const Vec3 b[4] = {{-ox, -oy, 0}, {ox, -oy, 0}, {ox, oy, 0}, {-ox, oy, 0}};
  const Vec3 t[4] = {{-tx, -ty, h}, {tx, -ty, h}, {tx, ty, h}, {-tx, ty, h}};
  const double slant_x = std::hypot(h, ty - oy), slant_y = std::hypot(h, tx - ox);
  const int nu = cells(what, s.name, std::max(slant_x, slant_y), s.triangle_size);
  const int nx = cells(what, s.name, s.top_length, s.triangle_size);
  const int ny = cells(what, s.name, s.top_width, s.triangle_size);
  const double k = sign(s.normals);
  require_buildable(what, s.name, 2.0 * nu * (2.0 * nx + 2.0 * ny));
  Builder out;
  for (int w = 0; w < 4; ++w) {
    const int w1 = (w + 1) % 4;
    const Vec3 mid = 0.25 * (b[w] + b[w1] + t[w] + t[w1]);
    add_grid(out, b[w], b[w1], t[w1], t[w], nu, w % 2 == 0 ? nx : ny,
             k * Vec3{-mid.x, -mid.y, 0.0});
  }
  return out.build(what, s.name, s.placement);
}

TriangleMesh make_hopper(const ConicalHopperSpec& s) {
  const std::string what = "hopper";
  require_positive(what, s.name, "top_radius", s.top_radius);
  require_positive(what, s.name, "outlet_radius", s.outlet_radius);
  require_positive(what, s.name, "height", s.height);
  require_count(what, s.name, "segments", s.segments, 3);
  require_count(what, s.name, "slant_segments", s.slant_segments, 1);
  if (s.outlet_radius > s.top_radius) {
    throw InputError(what + " '" + s.name + "': outlet_radius must not exceed top_radius");
  }
  require_buildable(what, s.name, 2.0 * s.slant_segments * double(s.segments));
  Builder out;
  const int n = s.slant_segments;
  add_revolution(
      out,
      [&](int i) {
        return i == n ? s.top_radius : s.outlet_radius + (s.top_radius - s.outlet_radius) * i / n;
      },
      [&](int i) { return i == n ? s.height : s.height * i / n; }, n, s.segments, s.normals);
  return out.build(what, s.name, s.placement);
}

TriangleMesh make_cylinder(const CylinderSpec& s) {
  const std::string what = "cylinder";
  require_positive(what, s.name, "radius", s.radius);
  require_positive(what, s.name, "height", s.height);
  require_count(what, s.name, "segments", s.segments, 3);
  require_count(what, s.name, "axial_segments", s.axial_segments, 1);
  require_buildable(what, s.name, 2.0 * s.axial_segments * double(s.segments));
  Builder out;
  const int n = s.axial_segments;
  add_revolution(
      out, [&](int) { return s.radius; },
      [&](int i) { return i == n ? s.height : s.height * i / n; }, n, s.segments, s.normals);
  return out.build(what, s.name, s.placement);
}

TriangleMesh make_disc(const DiscSpec& s) {
  const std::string what = "disc";
  require_positive(what, s.name, "radius", s.radius);
  require_count(what, s.name, "segments", s.segments, 3);
  require_count(what, s.name, "radial_segments", s.radial_segments, 1);
  if (!(s.hole_radius >= 0.0) || !(s.hole_radius < s.radius)) {
    throw InputError(what + " '" + s.name + "': hole_radius must be >= 0 and < radius");
  }
  require_buildable(what, s.name, 2.0 * s.radial_segments * double(s.segments));
  const int n = s.radial_segments, m = s.segments;
  auto r = [&](int i) {
    return i == n ? s.radius : s.hole_radius + (s.radius - s.hole_radius) * i / n;
  };
  const Vec3 up{0, 0, 1};
  Builder out;
  // Without a hole the innermost ring is a fan around the centre.
  const int first = s.hole_radius > 0.0 ? 0 : 1;
  if (first == 1) {
    for (int j = 0; j < m; ++j)
      out.triangle({0, 0, 0}, ring(r(1), 0, j, m), ring(r(1), 0, j + 1, m), up);
  }
  for (int i = first; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      out.quad(ring(r(i), 0, j, m), ring(r(i), 0, j + 1, m), ring(r(i + 1), 0, j + 1, m),
               ring(r(i + 1), 0, j, m), up);
    }
  }
  return out.build(what, s.name, s.placement);
}

}  // namespace chutewear
