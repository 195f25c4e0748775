// SPDX-License-Identifier: MIT
#include "fem/constraints.hpp"

#include "core/error.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace chutewear::fem {

void Constraints::prescribe(int node, int component, double value) {
  const int dof = 3 * node + component;
  const auto [it, inserted] = values_.emplace(dof, value);
  if (!inserted && it->second != value) {
    std::ostringstream msg;
    msg << "node " << node << " component "
        << "xyz"[component] << " is prescribed twice with different values (" << it->second
        << " and " << value << ")";
    throw InputError(msg.str());
  }
}

void Constraints::fix(const std::vector<int>& nodes, std::array<bool, 3> components) {
  for (int n : nodes)
    for (int c = 0; c < 3; ++c)
      if (components[c]) prescribe(n, c, 0.0);
}

std::vector<int> bolt_nodes(const Mesh& mesh, const Eigen::Vector2d& axis, double radius) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& p : mesh.nodes) nearest = std::min(nearest, (p.head<2>() - axis).norm());
  // With radius 0 take the nearest column; the relative tolerance absorbs round-off in the
  // generated coordinates.
  const double r = std::max(radius, nearest) * (1 + 1e-9) + 1e-12;
  std::vector<int> out;
  for (size_t n = 0; n < mesh.nodes.size(); ++n)
    if ((mesh.nodes[n].head<2>() - axis).norm() <= r) out.push_back(static_cast<int>(n));
  return out;
}

int nearest_node(const Mesh& mesh, const Eigen::Vector3d& p) {
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t n = 0; n < mesh.nodes.size(); ++n) {
    const double d = (mesh.nodes[n] - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(n);
    }
  }
  return best;
}

}  // namespace chutewear::fem
