// SPDX-License-Identifier: MIT
// Essential boundary conditions: prescribed displacement components, chosen by node sets.
#pragma once

#include "fem/mesh.hpp"

#include <Eigen/Core>

#include <array>
#include <map>
#include <vector>

namespace chutewear::fem {

/// Prescribed displacement components, keyed by global DOF (3 node + component).
class Constraints {
 public:
  /// Prescribes component c (0 = x, 1 = y, 2 = z) of node `node` to `value` metres. Throws
  /// chutewear::InputError if that DOF already carries a different value.
  void prescribe(int node, int component, double value = 0.0);
  /// Prescribes the components flagged in `components` of every node in `nodes` to zero.
  void fix(const std::vector<int>& nodes, std::array<bool, 3> components = {true, true, true});
  /// The prescribed DOFs and values, sorted by DOF.
  const std::map<int, double>& values() const { return values_; }

 private:
  std::map<int, double> values_;
};

/// Nodes of a bolt: every node whose distance from the bolt axis (parallel to z through `axis`)
/// is at most `radius`; with radius 0, the through-thickness column of nodes nearest the axis.
std::vector<int> bolt_nodes(const Mesh& mesh, const Eigen::Vector2d& axis, double radius);

/// The node nearest to point p (ties broken by the lower index).
int nearest_node(const Mesh& mesh, const Eigen::Vector3d& p);

}  // namespace chutewear::fem
