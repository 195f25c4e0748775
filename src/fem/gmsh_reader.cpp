// SPDX-License-Identifier: MIT
#include "fem/gmsh_reader.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>
#include <vector>

namespace chutewear::fem {
namespace {

// Reads whitespace-separated tokens, tracking the line for messages.
class Tokens {
 public:
  Tokens(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_ + ":" + std::to_string(line_) + ": " + what);
  }
  bool next_line(std::string& out) {
    if (!std::getline(in_, out)) return false;
    ++line_;
    if (!out.empty() && out.back() == '\r') out.pop_back();
    return true;
  }
  // Next token, or false at the end of the file.
  bool try_word(std::string& w) {
    while (!(cur_ >> w)) {
      std::string l;
      if (!next_line(l)) return false;
      cur_.clear();
      cur_.str(l);
    }
    return true;
  }
  std::string word() {
    std::string w;
    if (!try_word(w)) fail("unexpected end of file");
    return w;
  }
  // Skips whole lines up to and including `end` (and drops the rest of the current line).
  void skip_to(const std::string& end) {
    cur_.clear();
    cur_.str("");
    std::string l;
    while (next_line(l))
      if (l == end) return;
    fail("missing " + end);
  }
  long long integer() {
    const std::string w = word();
    try {
      size_t used = 0;
      const long long v = std::stoll(w, &used);
      if (used == w.size()) return v;
    } catch (const std::exception&) {
    }
    fail("expected an integer, got '" + w + "'");
  }
  double real() {
    const std::string w = word();
    try {
      size_t used = 0;
      const double v = std::stod(w, &used);
      if (used == w.size()) return v;
    } catch (const std::exception&) {
    }
    fail("expected a number, got '" + w + "'");
  }
  // Rest of the current line (for $PhysicalNames' quoted names).
  std::string rest_of_line() {
    std::string r;
    std::getline(cur_, r);
    return r;
  }
  void expect(const std::string& tag) {
    const std::string w = word();
    if (w != tag) fail("expected " + tag + ", got '" + w + "'");
  }

 private:
  std::istream& in_;
  std::string source_;
  std::istringstream cur_;
  int line_ = 0;
};

int gmsh_node_count(long long type) {
  switch (type) {
    case 1:
      return 2;  // line
    case 2:
      return 3;  // triangle
    case 3:
      return 4;  // quadrangle
    case 4:
      return 4;  // tetrahedron
    case 5:
      return 8;  // hexahedron
    case 8:
      return 3;  // 3-node line
    case 9:
      return 6;  // 6-node triangle
    case 10:
      return 9;  // 9-node quadrangle
    case 11:
      return 10;  // 10-node tetrahedron
    case 15:
      return 1;  // point
    case 16:
      return 8;  // 8-node quadrangle
    case 17:
      return 20;  // 20-node hexahedron
    default:
      return -1;
  }
}

// Gmsh-to-VTK local node order: vtk[k] = gmsh[perm[k]]. Gmsh numbers the 20-node hexahedron's
// edges 0-1, 0-3, 0-4, 1-2, 1-5, 2-3, 2-6, 3-7, 4-5, 4-7, 5-6, 6-7 and the 10-node
// tetrahedron's 0-1, 1-2, 2-0, 3-0, 3-2, 3-1 (manual, "Node ordering"); corners agree with VTK.
const std::array<int, 20> kHex20Perm = {0,  1, 2,  3,  4,  5,  6,  7,  8,  11,
                                        13, 9, 16, 18, 19, 17, 10, 12, 14, 15};
const std::array<int, 10> kTet10Perm = {0, 1, 2, 3, 4, 5, 6, 7, 9, 8};

}  // namespace

Mesh read_gmsh(std::istream& in, const std::string& source) {
  Tokens tok(in, source);
  std::map<std::pair<int, int>, std::string> physical_names;         // (dim, tag) -> name
  std::map<std::pair<int, int>, std::vector<int>> entity_physicals;  // (dim, entity) -> tags
  std::unordered_map<long long, int> node_index;
  Mesh mesh;
  bool have_format = false, have_nodes = false, have_elements = false, have_type = false;
  struct BoundaryElement {
    int dim;
    int entity;
    std::vector<int> nodes;
  };
  std::vector<BoundaryElement> boundary;

  std::string w;
  while (tok.try_word(w)) {
    if (w == "$MeshFormat") {
      const std::string version = tok.word();
      const long long file_type = tok.integer();
      tok.integer();  // data size
      if (version.rfind("4.1", 0) != 0)
        tok.fail("MSH version " + version +
                 " is not supported; export MSH 4.1 (gmsh -format msh41)");
      if (file_type != 0) tok.fail("binary MSH is not supported; export ASCII (gmsh -bin 0)");
      tok.expect("$EndMeshFormat");
      have_format = true;
    } else if (w == "$PhysicalNames") {
      const long long n = tok.integer();
      for (long long i = 0; i < n; ++i) {
        const int dim = static_cast<int>(tok.integer());
        const int tag = static_cast<int>(tok.integer());
        std::string name = tok.rest_of_line();
        const auto q0 = name.find('"'), q1 = name.rfind('"');
        if (q0 == std::string::npos || q1 == q0) tok.fail("physical name must be quoted");
        physical_names[{dim, tag}] = name.substr(q0 + 1, q1 - q0 - 1);
      }
      tok.expect("$EndPhysicalNames");
    } else if (w == "$Entities") {
      const long long counts[4] = {tok.integer(), tok.integer(), tok.integer(), tok.integer()};
      for (int dim = 0; dim < 4; ++dim)
        for (long long i = 0; i < counts[dim]; ++i) {
          const int tag = static_cast<int>(tok.integer());
          for (int c = 0; c < (dim == 0 ? 3 : 6); ++c) tok.real();
          const long long np = tok.integer();
          std::vector<int> phys;
          for (long long p = 0; p < np; ++p)
            phys.push_back(static_cast<int>(std::llabs(tok.integer())));
          entity_physicals[{dim, tag}] = phys;
          if (dim > 0) {
            const long long nb = tok.integer();
            for (long long b = 0; b < nb; ++b) tok.integer();
          }
        }
      tok.expect("$EndEntities");
    } else if (w == "$Nodes") {
      const long long blocks = tok.integer();
      const long long total = tok.integer();
      tok.integer();
      tok.integer();
      mesh.nodes.reserve(static_cast<size_t>(total));
      for (long long b = 0; b < blocks; ++b) {
        tok.integer();
        tok.integer();
        const long long parametric = tok.integer();
        const long long n = tok.integer();
        if (parametric != 0)
          tok.fail("parametric nodes are not supported; export without -parametric");
        std::vector<long long> tags(static_cast<size_t>(n));
        for (auto& t : tags) t = tok.integer();
        for (long long t : tags) {
          const double x = tok.real(), y = tok.real(), z = tok.real();
          if (!node_index.emplace(t, static_cast<int>(mesh.nodes.size())).second)
            tok.fail("node " + std::to_string(t) + " is defined twice");
          mesh.nodes.emplace_back(x, y, z);
        }
      }
      tok.expect("$EndNodes");
      have_nodes = true;
    } else if (w == "$Elements") {
      if (!have_nodes) tok.fail("$Elements before $Nodes");
      const long long blocks = tok.integer();
      tok.integer();
      tok.integer();
      tok.integer();
      for (long long b = 0; b < blocks; ++b) {
        const int dim = static_cast<int>(tok.integer());
        const int entity = static_cast<int>(tok.integer());
        const long long type = tok.integer();
        const long long n = tok.integer();
        const int nn = gmsh_node_count(type);
        if (nn < 0) tok.fail("element type " + std::to_string(type) + " is not supported");
        for (long long e = 0; e < n; ++e) {
          tok.integer();  // element tag
          std::vector<int> ids(static_cast<size_t>(nn));
          for (int& id : ids) {
            const long long t = tok.integer();
            const auto it = node_index.find(t);
            if (it == node_index.end())
              tok.fail("element refers to undefined node " + std::to_string(t));
            id = it->second;
          }
          if (dim < 3) {
            boundary.push_back({dim, entity, std::move(ids)});
            continue;
          }
          ElementType et;
          if (type == 4)
            et = ElementType::Tet4;
          else if (type == 11)
            et = ElementType::Tet10;
          else if (type == 5)
            et = ElementType::Hex8;
          else if (type == 17)
            et = ElementType::Hex20;
          else
            tok.fail("volume element type " + std::to_string(type) +
                     " is not supported (use 4-/10-node tetrahedra or 8-/20-node hexahedra)");
          if (have_type && et != mesh.type)
            tok.fail("mixed volume element types are not supported");
          mesh.type = et;
          have_type = true;
          for (int k = 0; k < nn; ++k) {
            const int g = et == ElementType::Hex20   ? kHex20Perm[k]
                          : et == ElementType::Tet10 ? kTet10Perm[k]
                                                     : k;
            mesh.connectivity.push_back(ids[g]);
          }
          mesh.material.push_back(0);
        }
      }
      tok.expect("$EndElements");
      have_elements = true;
    } else if (!w.empty() && w[0] == '$' && w.rfind("$End", 0) != 0) {
      // Sections this reader does not use ($NodeData, $Periodic, ...): skip to their end.
      tok.skip_to("$End" + w.substr(1));
    } else {
      tok.fail("unexpected '" + w + "'");
    }
  }
  if (!have_format) throw InputError(source + ": not a Gmsh MSH file (no $MeshFormat)");
  if (!have_elements || !have_type)
    throw InputError(source + ": no volume elements (tetrahedra or hexahedra)");

  // Physical groups to node sets; physical surfaces also to face sets by matching corner nodes.
  auto group_name = [&](int dim, int tag) {
    const auto it = physical_names.find({dim, tag});
    return it != physical_names.end() ? it->second : std::to_string(tag);
  };
  std::map<std::vector<int>, FaceRef> face_of;
  const int corners = mesh.type == ElementType::Hex8 || mesh.type == ElementType::Hex20 ? 4 : 3;
  for (int e = 0; e < mesh.element_count(); ++e)
    for (int f = 0; f < face_count(mesh.type); ++f) {
      const auto local = face_nodes(mesh.type, f);
      std::vector<int> key;
      for (int c = 0; c < corners; ++c) key.push_back(mesh.element(e)[local[c]]);
      std::sort(key.begin(), key.end());
      face_of[key] = {e, f};
    }
  std::map<std::string, std::set<int>> node_sets;
  for (const BoundaryElement& be : boundary) {
    const auto it = entity_physicals.find({be.dim, be.entity});
    if (it == entity_physicals.end()) continue;
    for (int tag : it->second) {
      const std::string name = group_name(be.dim, tag);
      node_sets[name].insert(be.nodes.begin(), be.nodes.end());
      if (be.dim != 2) continue;
      if (static_cast<int>(be.nodes.size()) < corners) continue;
      std::vector<int> key(be.nodes.begin(), be.nodes.begin() + corners);
      std::sort(key.begin(), key.end());
      const auto face = face_of.find(key);
      if (face == face_of.end())
        throw InputError(source + ": a surface element of physical group '" + name +
                         "' is not a face of any volume element");
      mesh.face_sets[name].push_back(face->second);
    }
  }
  for (auto& [name, nodes] : node_sets)
    mesh.node_sets[name] = std::vector<int>(nodes.begin(), nodes.end());
  return mesh;
}

Mesh read_gmsh_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the mesh file");
  return read_gmsh(in, path);
}

}  // namespace chutewear::fem
