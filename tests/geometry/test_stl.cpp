// SPDX-License-Identifier: MIT
// STL reading and writing: round trips, format detection, units and placement, vertex merging on
// the benchmark's chute plate, and an InputError naming the file for every bad file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <utility>

#include "geometry/primitives.hpp"
#include "geometry/stl.hpp"
#include "mesh_checks.hpp"

namespace chutewear {
namespace {

namespace fs = std::filesystem;
using test::expect_input_error;

// A file path unique to the running test (tests may run in parallel processes).
fs::path temp_file(const std::string& stem) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() / "chutewear_geometry_tests";
  fs::create_directories(dir);
  return dir / (std::string(info->name()) + "_" + stem);
}

void write_file(const fs::path& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string read_file(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void expect_same_mesh(const TriangleMesh& a, const TriangleMesh& b) {
  ASSERT_EQ(a.num_triangles(), b.num_triangles());
  EXPECT_EQ(a.num_vertices(), b.num_vertices());
  for (std::uint32_t t = 0; t < a.num_triangles(); ++t) {
    const TriangleId id{t};
    const auto ca = a.corners(id), cb = b.corners(id);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(ca[k], cb[k]) << "triangle " << t << " corner " << k;
      EXPECT_EQ(a.edge_kind(id, k), b.edge_kind(id, k));
    }
  }
  EXPECT_EQ(a.total_area(), b.total_area());
}

// The chute plate of ../shared/bench/chute/gen_chute_stl.py, written the same way: 45°, 24 × 12
// quads, two facets each, every facet with its own three vertices.
std::string chute_plate_ascii(int nu = 24, int nv = 12) {
  const double p0[3] = {0.0, 0.0, 0.30}, du[3] = {0.30, 0.0, -0.30}, dv[3] = {0.0, 0.15, 0.0};
  const double n[3] = {1 / std::sqrt(2.0), 0.0, 1 / std::sqrt(2.0)};
  auto pt = [&](int i, int j) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) p[k] = p0[k] + du[k] * i / nu + dv[k] * j / nv;
    return p;
  };
  std::string out = "solid chute_plate\n";
  char buf[200];
  auto facet = [&](Vec3 p, Vec3 q, Vec3 r) {
    const Vec3 c = cross(q - p, r - p);
    if (c.x * n[0] + c.y * n[1] + c.z * n[2] < 0) std::swap(q, r);
    std::snprintf(buf, sizeof buf, "  facet normal %.6e %.6e %.6e\n    outer loop\n", n[0], n[1],
                  n[2]);
    out += buf;
    for (const Vec3& v : {p, q, r}) {
      std::snprintf(buf, sizeof buf, "      vertex %.9e %.9e %.9e\n", v.x, v.y, v.z);
      out += buf;
    }
    out += "    endloop\n  endfacet\n";
  };
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      facet(pt(i, j), pt(i + 1, j), pt(i + 1, j + 1));
      facet(pt(i, j), pt(i + 1, j + 1), pt(i, j + 1));
    }
  }
  return out + "endsolid chute_plate\n";
}

TEST(Stl, BinaryRoundTripGivesTheSameMesh) {
  PlateSpec s;  // dyadic sizes: every coordinate is exact in float32
  s.length = 0.25;
  s.width = 0.125;
  s.triangle_size = 0.03125;
  const TriangleMesh plate = make_plate(s);
  const fs::path path = temp_file("plate.stl");
  write_stl(path, plate, StlFormat::binary);
  EXPECT_EQ(fs::file_size(path), 84 + 50 * plate.num_triangles());
  EXPECT_NE(read_file(path).rfind("solid", 0), 0u);  // the header does not begin with "solid"
  const TriangleMesh back = read_stl(path);
  EXPECT_EQ(back.name(), "BinaryRoundTripGivesTheSameMesh_plate");
  expect_same_mesh(plate, back);
}

TEST(Stl, AsciiRoundTripGivesTheSameMeshToTheLastBit) {
  PlateSpec s;
  s.length = 0.3;
  s.width = 0.17;
  s.triangle_size = 0.011;
  s.placement.axis = {1, 2, 3};
  s.placement.angle_deg = 33.3;
  s.placement.translation = {0.1, 0.2, 0.3};
  const TriangleMesh plate = make_plate(s);
  const fs::path path = temp_file("plate.stl");
  write_stl(path, plate, StlFormat::ascii);
  StlOptions opt;
  opt.name = "again";
  const TriangleMesh back = read_stl(path, opt);
  EXPECT_EQ(back.name(), "again");
  expect_same_mesh(plate, back);

  // And a box (creases, several planes) through binary: equal to float precision.
  OpenBoxSpec b;
  b.triangle_size = 0.3;
  const TriangleMesh box = make_open_box(b);
  write_stl(path, box);
  const TriangleMesh box_back = read_stl(path);
  ASSERT_EQ(box_back.num_triangles(), box.num_triangles());
  EXPECT_EQ(box_back.num_vertices(), box.num_vertices());
  EXPECT_EQ(box_back.num_boundary_edges(), box.num_boundary_edges());
  EXPECT_NEAR(box_back.total_area(), box.total_area(), 1e-6);
}

TEST(Stl, BinaryFileWhoseHeaderStartsWithSolidIsReadAsBinary) {
  std::string bytes = "solid this header fools naive readers";
  bytes.resize(80, ' ');
  const std::uint32_t n = 1;
  bytes.append(reinterpret_cast<const char*>(&n), 4);  // the test machines are little-endian
  const float tri[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
  bytes.append(reinterpret_cast<const char*>(tri), sizeof tri);
  bytes.append(2, '\0');
  const fs::path path = temp_file("solid_binary.stl");
  write_file(path, bytes);
  const TriangleMesh m = read_stl(path);
  ASSERT_EQ(m.num_triangles(), 1u);
  EXPECT_EQ(m.normal(TriangleId(0)), (Vec3{0, 0, 1}));
  EXPECT_DOUBLE_EQ(m.area(TriangleId(0)), 0.5);
}

TEST(Stl, ScaleThenRotateThenTranslate) {
  const fs::path path = temp_file("mm.stl");
  write_file(path,
             "solid mm\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1000 0 0\n"
             "   vertex 0 1000 0\n  endloop\n endfacet\nendsolid mm\n");
  StlOptions opt;
  opt.scale = 0.001;
  opt.transform.axis = {0, 0, 1};
  opt.transform.angle_deg = 90.0;
  opt.transform.translation = {1, 2, 3};
  const TriangleMesh m = read_stl(path, opt);
  const auto c = m.corners(TriangleId(0));
  EXPECT_NEAR(norm(c[0] - Vec3{1, 2, 3}), 0.0, 1e-15);
  EXPECT_NEAR(norm(c[1] - Vec3{1, 3, 3}), 0.0, 1e-15);  // (1, 0, 0) turned to (0, 1, 0)
  EXPECT_NEAR(norm(c[2] - Vec3{0, 2, 3}), 0.0, 1e-15);
  EXPECT_NEAR(m.area(TriangleId(0)), 0.5, 1e-15);
}

TEST(Stl, KeywordsAreCaseInsensitiveAndSeveralSolidsAreRead) {
  const fs::path path = temp_file("two.stl");
  write_file(path,
             "SOLID a\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 1 0 0\nVERTEX 0 1 0\n"
             "ENDLOOP\nENDFACET\nENDSOLID a\nsolid b\nfacet normal 0 0 0\nouter loop\n"
             "vertex 0 0 1\nvertex +1 0 1\nvertex 0 1e0 1\nendloop\nendfacet\nendsolid\n");
  EXPECT_EQ(read_stl(path).num_triangles(), 2u);
}

TEST(Stl, DuplicatedVerticesOfTheChutePlateAreMerged) {
  const fs::path path = temp_file("chute_plate.stl");
  write_file(path, chute_plate_ascii());
  const TriangleMesh m = read_stl(path);
  EXPECT_EQ(m.name(), "DuplicatedVerticesOfTheChutePlateAreMerged_chute_plate");
  EXPECT_EQ(m.num_triangles(), 576u);
  EXPECT_EQ(m.num_vertices(), 25u * 13u);  // from 3 × 576 = 1728 in the file
  EXPECT_EQ(m.num_boundary_edges(), 2u * (24u + 12u));
  EXPECT_TRUE(m.is_consistently_oriented());
  EXPECT_NEAR(m.total_area(), 0.3 * std::sqrt(2.0) * 0.15, 1e-9);
  const Vec3 n{std::sqrt(0.5), 0, std::sqrt(0.5)};
  std::size_t coplanar = 0;
  for (std::uint32_t t = 0; t < m.num_triangles(); ++t) {
    EXPECT_NEAR(norm(m.normal(TriangleId(t)) - n), 0.0, 1e-8);
    for (int k = 0; k < 3; ++k) coplanar += m.edge_kind(TriangleId(t), k) == EdgeKind::coplanar;
  }
  EXPECT_EQ(coplanar, 3u * 576u - 72u);
  test::expect_ownership_invariants(m);
  // A sphere over every vertex of the merged plate touches it once.
  for (const Vec3& v : m.vertices()) {
    EXPECT_EQ(test::all_contacts(m, v + 0.004 * n, 0.005).size(), 1u);
  }
}

TEST(Stl, WritingWhereNoFileCanBeMadeIsARunError) {
  PlateSpec s;
  s.name = "two\nlines";  // written as one printable line
  const TriangleMesh plate = make_plate(s);
  const fs::path nowhere = temp_file("no_such_dir") / "plate.stl";
  EXPECT_THROW(write_stl(nowhere, plate), RunError);
  const fs::path ok = temp_file("plate.stl");
  write_stl(ok, plate, StlFormat::ascii);
  EXPECT_EQ(read_file(ok).rfind("solid two_lines\n", 0), 0u);
  EXPECT_EQ(read_stl(ok).num_triangles(), plate.num_triangles());
}

TEST(Stl, BadFilesGiveAnInputErrorNamingTheFile) {
  // Missing.
  const fs::path missing = temp_file("missing.stl");
  fs::remove(missing);
  expect_input_error([&] { read_stl(missing); }, {missing.string(), "not found"});
  // Empty.
  const fs::path empty = temp_file("empty.stl");
  write_file(empty, "");
  expect_input_error([&] { read_stl(empty); }, {empty.string(), "empty"});
  // Truncated binary: 10 bytes cut off the end.
  PlateSpec s;
  s.triangle_size = 0.5;
  const fs::path cut = temp_file("cut.stl");
  write_stl(cut, make_plate(s));
  std::string bytes = read_file(cut);
  write_file(cut, bytes.substr(0, bytes.size() - 10));
  expect_input_error([&] { read_stl(cut); }, {cut.string(), "truncated", "8 triangles"});
  // Binary header with zero triangles.
  const fs::path none = temp_file("none.stl");
  write_file(none, std::string(84, '\0'));
  expect_input_error([&] { read_stl(none); }, {none.string(), "no triangles"});
  // Too short to be anything.
  const fs::path tiny = temp_file("tiny.stl");
  write_file(tiny, "abc");
  expect_input_error([&] { read_stl(tiny); }, {tiny.string(), "not an STL"});
  // NaN in a binary file: the first x coordinate of the second facet (triangle 1).
  const fs::path nan_bin = temp_file("nan.stl");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(bytes.data() + 84 + 50 + 12, &nan, 4);
  write_file(nan_bin, bytes);
  expect_input_error([&] { read_stl(nan_bin); }, {nan_bin.string(), "triangle 1", "non-finite"});

  const std::string head = "solid t\n facet normal 0 0 1\n  outer loop\n";
  const std::string tail = "  endloop\n endfacet\nendsolid t\n";
  auto ascii_case = [&](const std::string& stem, const std::string& text,
                        const std::vector<std::string>& parts) {
    const fs::path path = temp_file(stem);
    write_file(path, text);
    std::vector<std::string> all = parts;
    all.push_back(path.string());
    expect_input_error([&] { read_stl(path); }, all);
  };
  ascii_case("nan_ascii.stl", head + "vertex 0 0 0\nvertex nan 0 0\nvertex 0 1 0\n" + tail,
             {":5:", "triangle 0", "non-finite"});
  ascii_case("inf_ascii.stl", head + "vertex 0 0 0\nvertex 1 0 0\nvertex 0 inf 0\n" + tail,
             {"non-finite"});
  ascii_case("degenerate.stl", head + "vertex 0 0 0\nvertex 1 0 0\nvertex 2 0 0\n" + tail,
             {"triangle 0", "degenerate"});
  ascii_case("no_loop.stl", "solid t\n facet normal 0 0 1\n  vertex 0 0 0\n" + tail,
             {":3:", "expected 'outer'", "'vertex'"});
  ascii_case("bad_number.stl", head + "vertex 0 0 0\nvertex 1 zero 0\nvertex 0 1 0\n" + tail,
             {":5:", "expected a number", "'zero'"});
  ascii_case("short_vertex.stl", head + "vertex 0 0 0\nvertex 1 0\nvertex 0 1 0\n" + tail,
             {":6:", "expected a number", "'vertex'"});
  ascii_case("eof.stl", head + "vertex 0 0 0\nvertex 1 0 0\n", {"unexpected end of file"});
  ascii_case("no_facets.stl", "solid t\nendsolid t\n", {"no triangles"});
  ascii_case("junk.stl", "solid t\n facet normal 0 0 1\n" + std::string(100, 'x') + "\n",
             {"expected 'outer'"});
  // Bad options name the file too.
  StlOptions bad;
  bad.scale = 0.0;
  expect_input_error([&] { read_stl(empty, bad); }, {empty.string(), "scale"});
  bad.scale = 1.0;
  bad.transform.angle_deg = 10.0;
  bad.transform.axis = {0, 0, 0};
  expect_input_error([&] { read_stl(empty, bad); }, {empty.string(), "axis"});
}

}  // namespace
}  // namespace chutewear
