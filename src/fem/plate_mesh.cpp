// SPDX-License-Identifier: MIT
#include "fem/plate_mesh.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>

namespace chutewear::fem {
namespace {

// Coordinates of the lattice planes along one axis: `step` sub-steps per element (2 for the
// quadratic element's mid-nodes), elements of the given sizes.
std::vector<double> lattice(const std::vector<double>& element_sizes, int step) {
  std::vector<double> x = {0.0};
  for (double h : element_sizes) {
    const double start = x.back();
    for (int s = 1; s <= step; ++s) x.push_back(start + s * h / step);
  }
  return x;
}

}  // namespace

std::array<int, 2> default_in_plane_elements(double length, double width) {
  if (!(length > 0) || !(width > 0)) throw InputError("plate: length and width must be > 0");
  const double size = std::min(length, width) / kElementsAcrossShortestSide;
  // 1e-9: a side that is a whole number of elements long is not rounded up by one.
  auto count = [&](double side) { return static_cast<int>(std::ceil(side / size - 1e-9)); };
  return {count(length), count(width)};
}

Mesh generate_plate_mesh(const PlateSpec& spec) {
  if (!(spec.length > 0) || !(spec.width > 0))
    throw InputError("plate: length and width must be > 0");
  if (spec.elements_x < 1 || spec.elements_y < 1)
    throw InputError("plate: element counts must be >= 1");
  if (spec.layers.empty()) throw InputError("plate: needs at least one layer");
  if (spec.type != ElementType::Hex20 && spec.type != ElementType::Hex8)
    throw InputError("plate: the structured generator builds hex20 or hex8 elements");
  const int step = spec.type == ElementType::Hex20 ? 2 : 1;

  std::vector<double> hx(spec.elements_x, spec.length / spec.elements_x);
  std::vector<double> hy(spec.elements_y, spec.width / spec.elements_y);
  std::vector<double> hz;
  std::vector<int> layer_of_element_z;
  for (size_t l = 0; l < spec.layers.size(); ++l) {
    const PlateLayer& layer = spec.layers[l];
    if (!(layer.thickness > 0) || layer.elements < 1)
      throw InputError("plate: each layer needs thickness > 0 and elements >= 1");
    for (int k = 0; k < layer.elements; ++k) {
      hz.push_back(layer.thickness / layer.elements);
      layer_of_element_z.push_back(static_cast<int>(l));
    }
  }
  const std::vector<double> xs = lattice(hx, step), ys = lattice(hy, step), zs = lattice(hz, step);
  const int nx = static_cast<int>(xs.size()), ny = static_cast<int>(ys.size()),
            nz = static_cast<int>(zs.size());

  // 1. Nodes on the lattice; a quadratic serendipity hex has no face or body centre nodes, so a
  //    lattice point carries a node only if at most one of its indices is odd.
  Mesh mesh;
  mesh.type = spec.type;
  std::vector<int> id(static_cast<size_t>(nx) * ny * nz, -1);
  auto at = [&](int i, int j, int k) -> int& {
    return id[(static_cast<size_t>(k) * ny + j) * nx + i];
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (step == 2 && (i % 2) + (j % 2) + (k % 2) > 1) continue;
        at(i, j, k) = static_cast<int>(mesh.nodes.size());
        mesh.nodes.emplace_back(xs[i], ys[j], zs[k]);
      }

  // 2. Elements: the natural coordinates of each local node give its lattice offset.
  const auto natural = node_natural_coordinates(spec.type);
  const int ez_count = static_cast<int>(hz.size());
  for (int ez = 0; ez < ez_count; ++ez)
    for (int ey = 0; ey < spec.elements_y; ++ey)
      for (int ex = 0; ex < spec.elements_x; ++ex) {
        for (const Eigen::Vector3d& c : natural) {
          const int i = step * ex + static_cast<int>(std::lround((c.x() + 1) * step / 2));
          const int j = step * ey + static_cast<int>(std::lround((c.y() + 1) * step / 2));
          const int k = step * ez + static_cast<int>(std::lround((c.z() + 1) * step / 2));
          mesh.connectivity.push_back(at(i, j, k));
        }
        mesh.material.push_back(spec.layers[layer_of_element_z[ez]].material);
      }

  // 3. Boundary face sets (face numbering of fem/element.hpp: 0 zeta=-1, 1 zeta=+1, 2 eta=-1,
  //    3 xi=+1, 4 eta=+1, 5 xi=-1).
  auto element_index = [&](int ex, int ey, int ez) {
    return (ez * spec.elements_y + ey) * spec.elements_x + ex;
  };
  for (int ey = 0; ey < spec.elements_y; ++ey)
    for (int ex = 0; ex < spec.elements_x; ++ex) {
      mesh.face_sets["bottom"].push_back({element_index(ex, ey, 0), 0});
      mesh.face_sets["top"].push_back({element_index(ex, ey, ez_count - 1), 1});
    }
  for (int ez = 0; ez < ez_count; ++ez) {
    for (int ex = 0; ex < spec.elements_x; ++ex) {
      mesh.face_sets["y_min"].push_back({element_index(ex, 0, ez), 2});
      mesh.face_sets["y_max"].push_back({element_index(ex, spec.elements_y - 1, ez), 4});
    }
    for (int ey = 0; ey < spec.elements_y; ++ey) {
      mesh.face_sets["x_max"].push_back({element_index(spec.elements_x - 1, ey, ez), 3});
      mesh.face_sets["x_min"].push_back({element_index(0, ey, ez), 5});
    }
  }

  // 4. Node sets: every face set's nodes, and lines along each side at the bottom, top and the
  //    mid-thickness of the bottom (backing) layer.
  for (const auto& [name, faces] : mesh.face_sets)
    mesh.node_sets[name] = face_set_nodes(mesh, faces);
  const double z_top = zs.back();
  const double z_mid = 0.5 * spec.layers.front().thickness;
  const double tol = 1e-9 * std::max({spec.length, spec.width, z_top});
  for (const char* side : {"x_min", "x_max", "y_min", "y_max"}) {
    const std::vector<int>& side_nodes = mesh.node_sets.at(side);
    for (auto [suffix, z] : {std::pair{".mid", z_mid}, {".bottom", 0.0}, {".top", z_top}}) {
      std::vector<int> line;
      for (int n : side_nodes)
        if (std::abs(mesh.nodes[n].z() - z) < tol) line.push_back(n);
      if (!line.empty()) mesh.node_sets[std::string(side) + suffix] = std::move(line);
    }
  }
  std::vector<int> all(mesh.nodes.size());
  std::iota(all.begin(), all.end(), 0);
  mesh.node_sets["all"] = std::move(all);
  return mesh;
}

}  // namespace chutewear::fem
