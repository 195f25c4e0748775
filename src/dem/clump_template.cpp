// SPDX-License-Identifier: MIT
#include "dem/clump_template.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <utility>

#include "core/error.hpp"

namespace chutewear {
namespace {

// Zeroth, first and second moments of a volume about a reference point o:
// m0 = ∫ dV, m1 = ∫ r dV, m2 = ∫ r rᵀ dV with r = x − o.
struct RawMoments {
  double m0 = 0.0;
  Vec3 m1;
  Mat3 m2;
};

std::string describe(const Vec3& v) {
  std::ostringstream s;
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}

bool is_finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Drops every sphere that lies wholly inside another one (of two identical spheres the later
// one): it adds nothing to the union, and without it a nested pair does not force the
// quadrature path.
std::vector<SubSphere> drop_contained(std::span<const SubSphere> s) {
  std::vector<SubSphere> kept;
  for (std::size_t i = 0; i < s.size(); ++i) {
    bool inside = false;
    for (std::size_t j = 0; j < s.size() && !inside; ++j) {
      if (j == i) continue;
      const bool bigger_or_earlier = s[j].radius > s[i].radius || j < i;
      inside = bigger_or_earlier && norm(s[i].centre - s[j].centre) + s[i].radius <= s[j].radius;
    }
    if (!inside) kept.push_back(s[i]);
  }
  return kept;
}

bool any_overlap(const std::vector<SubSphere>& s) {
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j)
      if (norm(s[i].centre - s[j].centre) < s[i].radius + s[j].radius) return true;
  return false;
}

// Disjoint balls: V = 4/3 π r³, ∫ r rᵀ about the own centre = V r²/5 · 1, shifted to o by the
// parallel-axis (Steiner) term V d dᵀ.
RawMoments analytic_moments(const std::vector<SubSphere>& s, const Vec3& o) {
  RawMoments m;
  for (const SubSphere& b : s) {
    const double v = 4.0 / 3.0 * std::numbers::pi * b.radius * b.radius * b.radius;
    const Vec3 d = b.centre - o;
    m.m0 += v;
    m.m1 += v * d;
    m.m2 = m.m2 + (v * b.radius * b.radius / 5.0) * Mat3::identity() + v * outer(d, d);
  }
  return m;
}

// Column quadrature of the union. The (x, y) plane is cut into square cells of side h; through
// each cell's midpoint runs a line parallel to z whose intersection with the union is a set of
// intervals, found exactly (each ball gives [cz − s, cz + s], s = √(r² − ρ²); overlapping ones
// are merged). Along z the moments 1, z, z² are integrated exactly on those intervals; across
// (x, y) the midpoint rule weights every column by h². Only the 2-D rule adds error (largest at
// the silhouette, where the chord length has a square-root edge).
RawMoments column_moments(const std::vector<SubSphere>& s, const Vec3& lo, const Vec3& hi,
                          int resolution, const Vec3& o) {
  const Vec3 ext = hi - lo;
  const double h = std::max({ext.x, ext.y, ext.z}) / resolution;
  const int nx = std::max(1, static_cast<int>(std::ceil(ext.x / h)));
  const int ny = std::max(1, static_cast<int>(std::ceil(ext.y / h)));
  const double x0 = 0.5 * (lo.x + hi.x) - 0.5 * nx * h;
  const double y0 = 0.5 * (lo.y + hi.y) - 0.5 * ny * h;
  const double area = h * h;

  RawMoments total;
  std::vector<std::size_t> row_spheres;
  std::vector<std::pair<double, double>> iv;
  for (int ix = 0; ix < nx; ++ix) {
    const double x = x0 + (ix + 0.5) * h;
    row_spheres.clear();
    for (std::size_t k = 0; k < s.size(); ++k)
      if (std::abs(x - s[k].centre.x) < s[k].radius) row_spheres.push_back(k);
    // Per-row sums keep the summation short (round-off) before they join the total.
    double l_sum = 0, lx = 0, ly = 0, z1 = 0, lxx = 0, lyy = 0, z2 = 0, lxy = 0, xz1 = 0, yz1 = 0;
    for (int iy = 0; iy < ny; ++iy) {
      const double y = y0 + (iy + 0.5) * h;
      iv.clear();
      for (std::size_t k : row_spheres) {
        const double dx = x - s[k].centre.x, dy = y - s[k].centre.y;
        const double q = s[k].radius * s[k].radius - dx * dx - dy * dy;
        if (q <= 0.0) continue;
        const double half = std::sqrt(q);
        iv.emplace_back(s[k].centre.z - o.z - half, s[k].centre.z - o.z + half);
      }
      if (iv.empty()) continue;
      std::sort(iv.begin(), iv.end());
      double len = 0.0, zm1 = 0.0, zm2 = 0.0;
      double a = iv[0].first, b = iv[0].second;
      auto close = [&](double a_, double b_) {
        len += b_ - a_;
        zm1 += 0.5 * (b_ * b_ - a_ * a_);
        zm2 += (b_ * b_ * b_ - a_ * a_ * a_) / 3.0;
      };
      for (std::size_t k = 1; k < iv.size(); ++k) {
        if (iv[k].first <= b) {
          b = std::max(b, iv[k].second);
        } else {
          close(a, b);
          a = iv[k].first;
          b = iv[k].second;
        }
      }
      close(a, b);
      const double xr = x - o.x, yr = y - o.y;
      l_sum += len;
      lx += xr * len;
      ly += yr * len;
      z1 += zm1;
      lxx += xr * xr * len;
      lyy += yr * yr * len;
      z2 += zm2;
      lxy += xr * yr * len;
      xz1 += xr * zm1;
      yz1 += yr * zm1;
    }
    total.m0 += area * l_sum;
    total.m1 += area * Vec3{lx, ly, z1};
    Mat3 m2;
    m2.m[0][0] = lxx;
    m2.m[1][1] = lyy;
    m2.m[2][2] = z2;
    m2.m[0][1] = m2.m[1][0] = lxy;
    m2.m[0][2] = m2.m[2][0] = xz1;
    m2.m[1][2] = m2.m[2][1] = yz1;
    total.m2 = total.m2 + area * m2;
  }
  return total;
}

// The principal axes of a symmetric tensor: eigenvalues ascending and a proper rotation whose
// columns are the eigenvectors, with deterministic signs.
std::pair<Vec3, Mat3> principal_axes(const Mat3& inertia) {
  Eigen::Matrix3d a;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a(i, j) = inertia.m[i][j];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(a);
  const Eigen::Vector3d ev = es.eigenvalues();  // ascending
  Vec3 axes[3];
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d e = es.eigenvectors().col(k);
    Vec3 v{e(0), e(1), e(2)};
    int big = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(v[i]) > std::abs(v[big])) big = i;
    if (v[big] < 0.0) v = -v;
    axes[k] = v;
  }
  axes[2] = cross(axes[0], axes[1]);
  return {Vec3{ev(0), ev(1), ev(2)}, Mat3::from_columns(axes[0], axes[1], axes[2])};
}

}  // namespace

void validate_sub_spheres(std::string_view template_name, std::span<const SubSphere> spheres) {
  const std::string who = "clump template '" + std::string(template_name) + "'";
  if (spheres.empty()) throw InputError(who + " has no sub-spheres (needs at least one)");
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const std::string at =
        who + ": sub-sphere " + std::to_string(i + 1) + " of " + std::to_string(spheres.size());
    if (!is_finite(spheres[i].centre))
      throw InputError(at + " has a non-finite centre " + describe(spheres[i].centre));
    const double r = spheres[i].radius;
    if (!std::isfinite(r) || !(r > 0.0)) {
      std::ostringstream s;
      s << at << " has radius " << r << " m (must be finite and > 0)";
      throw InputError(s.str());
    }
  }
}

UnionMoments union_moments(std::span<const SubSphere> spheres, const InertiaOptions& options,
                           std::string_view template_name) {
  validate_sub_spheres(template_name, spheres);
  if (options.resolution < 8 || options.resolution > 20000)
    throw InputError("clump template '" + std::string(template_name) + "': inertia resolution " +
                     std::to_string(options.resolution) + " is outside [8, 20000]");
  const std::vector<SubSphere> kept = drop_contained(spheres);

  Vec3 lo = kept[0].centre, hi = kept[0].centre;
  for (const SubSphere& b : kept)
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], b.centre[i] - b.radius);
      hi[i] = std::max(hi[i], b.centre[i] + b.radius);
    }
  // Moments about the box centre rather than the input origin: smaller lever arms, less
  // cancellation in the shift to the centroid.
  const Vec3 o = 0.5 * (lo + hi);

  UnionMoments out;
  out.exact = !any_overlap(kept);
  const RawMoments m =
      out.exact ? analytic_moments(kept, o) : column_moments(kept, lo, hi, options.resolution, o);
  const Vec3 c = m.m1 / m.m0;
  // Second moments about the centroid, S = m2 − m0 c cᵀ; inertia I = tr(S) 1 − S.
  const Mat3 s = m.m2 - m.m0 * outer(c, c);
  out.volume = m.m0;
  out.centroid = o + c;
  out.inertia = (s.m[0][0] + s.m[1][1] + s.m[2][2]) * Mat3::identity() - s;
  return out;
}

ClumpTemplate make_clump_template(std::string name, std::span<const SubSphere> spheres,
                                  const InertiaOptions& options) {
  const UnionMoments um = union_moments(spheres, options, name);
  const auto [moments, axes] = principal_axes(um.inertia);

  ClumpTemplate t;
  t.name = std::move(name);
  t.volume = um.volume;
  t.principal_moments = moments;
  t.centre_of_mass_input = um.centroid;
  t.principal_to_input = from_matrix(axes);
  t.exact = um.exact;
  // x_principal = Rᵀ (x_input − c): the columns of R are the principal axes in the input frame.
  const Mat3 to_principal = transpose(axes);
  t.min_sub_radius = spheres[0].radius;
  for (const SubSphere& b : spheres) {
    const SubSphere p{to_principal * (b.centre - um.centroid), b.radius};
    t.spheres.push_back(p);
    t.bounding_radius = std::max(t.bounding_radius, norm(p.centre) + p.radius);
    t.min_sub_radius = std::min(t.min_sub_radius, b.radius);
  }
  for (std::size_t i = 0; i < spheres.size(); ++i)
    for (std::size_t j = i; j < spheres.size(); ++j)
      t.max_length = std::max(t.max_length, norm(spheres[i].centre - spheres[j].centre) +
                                                spheres[i].radius + spheres[j].radius);
  t.equivalent_diameter = std::cbrt(6.0 * t.volume / std::numbers::pi);
  return t;
}

ClumpTemplate scaled_clump_template(const ClumpTemplate& tmpl, double factor) {
  if (!std::isfinite(factor) || !(factor > 0.0)) {
    std::ostringstream s;
    s << "clump template '" << tmpl.name << "': scale " << factor << " must be finite and > 0";
    throw InputError(s.str());
  }
  // A similarity x → s x maps every sub-sphere (centre and radius) to its image, so the union
  // maps to its image: ∫ dV gains s³, ∫ r rᵀ dV gains s⁵, and the principal axes stay.
  ClumpTemplate t = tmpl;
  for (SubSphere& b : t.spheres) {
    b.centre *= factor;
    b.radius *= factor;
  }
  t.volume *= factor * factor * factor;
  t.principal_moments *= factor * factor * factor * factor * factor;
  t.centre_of_mass_input *= factor;
  t.equivalent_diameter *= factor;
  t.bounding_radius *= factor;
  t.max_length *= factor;
  t.min_sub_radius *= factor;
  return t;
}

}  // namespace chutewear
