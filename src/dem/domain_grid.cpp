// SPDX-License-Identifier: MIT
#include "dem/domain_grid.hpp"

#include <algorithm>
#include <numeric>

namespace chutewear {

int DomainGrid::box(int axis, double coordinate) const {
  const std::vector<double>& c = cuts[static_cast<std::size_t>(axis)];
  // A centre on a cut belongs to the box above it.
  return static_cast<int>(std::upper_bound(c.begin(), c.end(), coordinate) - c.begin());
}

int DomainGrid::owner(const Vec3& x) const {
  return rank_of(box(0, x[0]), box(1, x[1]), box(2, x[2]));
}

void DomainGrid::ranks_near(const Vec3& x, double halo, std::vector<int>& out) const {
  std::array<int, 3> first{}, last{};
  for (int d = 0; d < 3; ++d) {
    first[d] = box(d, x[d] - halo);
    last[d] = box(d, x[d] + halo);
  }
  // Ascending: the loops run in rank order. The box of x lies in the range (box is monotone).
  for (int a = first[0]; a <= last[0]; ++a)
    for (int b = first[1]; b <= last[1]; ++b)
      for (int c = first[2]; c <= last[2]; ++c) out.push_back(rank_of(a, b, c));
}

std::vector<int> DomainGrid::ghost_ranks(const Vec3& x, double halo) const {
  std::vector<int> out;
  ranks_near(x, halo, out);
  out.erase(std::remove(out.begin(), out.end(), owner(x)), out.end());
  return out;
}

DomainGrid make_domain_grid(const Vec3& lo, const Vec3& hi, std::array<int, 3> dims) {
  std::sort(dims.begin(), dims.end(), std::greater<>());
  std::array<int, 3> axes{0, 1, 2};  // longest extent first; ties in axis order
  std::stable_sort(axes.begin(), axes.end(),
                   [&](int a, int b) { return hi[a] - lo[a] > hi[b] - lo[b]; });
  DomainGrid g;
  for (int k = 0; k < 3; ++k) {
    const int axis = axes[k];
    g.n[axis] = dims[k];
    const double width = (hi[axis] - lo[axis]) / dims[k];
    for (int b = 1; b < dims[k]; ++b)
      g.cuts[static_cast<std::size_t>(axis)].push_back(lo[axis] + b * width);
  }
  return g;
}

}  // namespace chutewear
