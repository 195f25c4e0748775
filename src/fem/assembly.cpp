// SPDX-License-Identifier: MIT
#include "fem/assembly.hpp"

#include "fem/element_matrix.hpp"

#include <algorithm>
#include <vector>

namespace chutewear::fem {

SparseMatrix assemble_stiffness(const Mesh& mesh, std::span<const ElasticMaterial> materials) {
  const int n_nodes = static_cast<int>(mesh.nodes.size());
  const int ne = mesh.element_count();

  // 1. Node adjacency: for each node b, the sorted nodes a > b sharing an element with it.
  std::vector<std::vector<int>> upper(n_nodes);
  for (int e = 0; e < ne; ++e) {
    const auto ids = mesh.element(e);
    for (int b : ids)
      for (int a : ids)
        if (a > b) upper[b].push_back(a);
  }
  for (auto& list : upper) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }

  // 2. CSC pattern of the lower triangle. Column 3b+k holds rows 3b+k .. 3b+2 of the diagonal
  //    node block, then the three rows of each neighbour a > b in order.
  const int n_dof = 3 * n_nodes;
  SparseMatrix k(n_dof, n_dof);
  std::vector<int> col_ptr(n_dof + 1, 0);
  for (int b = 0; b < n_nodes; ++b)
    for (int c = 0; c < 3; ++c)
      col_ptr[3 * b + c + 1] = col_ptr[3 * b + c] + (3 - c) + 3 * static_cast<int>(upper[b].size());
  k.resizeNonZeros(col_ptr.back());
  std::copy(col_ptr.begin(), col_ptr.end(), k.outerIndexPtr());
  int* rows = k.innerIndexPtr();
  for (int b = 0; b < n_nodes; ++b)
    for (int c = 0; c < 3; ++c) {
      int p = col_ptr[3 * b + c];
      for (int r = c; r < 3; ++r) rows[p++] = 3 * b + r;
      for (int a : upper[b])
        for (int r = 0; r < 3; ++r) rows[p++] = 3 * a + r;
    }
  double* values = k.valuePtr();
  std::fill(values, values + col_ptr.back(), 0.0);

  // 3. Add each element matrix's lower triangle into the pattern.
  const int nn = mesh.nodes_per_element();
  for (int e = 0; e < ne; ++e) {
    const auto ids = mesh.element(e);
    const Eigen::MatrixXd ke =
        element_stiffness(mesh.type, mesh.element_coordinates(e), materials[mesh.material[e]]);
    for (int lb = 0; lb < nn; ++lb) {
      const int b = ids[lb];
      for (int la = 0; la < nn; ++la) {
        const int a = ids[la];
        if (a < b) continue;
        // Offset of node a's rows inside each column of node b.
        int off = 0;
        if (a > b) {
          const auto it = std::lower_bound(upper[b].begin(), upper[b].end(), a);
          off = 3 * static_cast<int>(it - upper[b].begin());
        }
        for (int c = 0; c < 3; ++c) {
          const int base = col_ptr[3 * b + c];
          for (int r = (a == b ? c : 0); r < 3; ++r) {
            const int pos = a == b ? base + (r - c) : base + (3 - c) + off + r;
            values[pos] += ke(3 * la + r, 3 * lb + c);
          }
        }
      }
    }
  }
  return k;
}

}  // namespace chutewear::fem
