// SPDX-License-Identifier: MIT
// STL layout: binary = 80-byte header, uint32 triangle count, then per triangle 12 little-endian
// float32 (normal, three vertices) and a uint16 attribute (50 bytes); ASCII = "solid name",
// facets "facet normal nx ny nz / outer loop / vertex x y z (×3) / endloop / endfacet",
// "endsolid" (the format of 3D Systems' StereoLithography Interface Specification, 1989).
#include "geometry/stl.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/memory_budget.hpp"

namespace chutewear {
namespace {

using Facets = std::vector<std::array<Vec3, 3>>;

std::uint32_t read_u32_le(const char* p) {
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  return static_cast<std::uint32_t>(u[0]) | (static_cast<std::uint32_t>(u[1]) << 8) |
         (static_cast<std::uint32_t>(u[2]) << 16) | (static_cast<std::uint32_t>(u[3]) << 24);
}

float read_f32_le(const char* p) {
  const std::uint32_t bits = read_u32_le(p);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

void put_u32_le(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

void put_f32_le(std::string& out, double x) {
  const float f = static_cast<float>(x);
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  put_u32_le(out, bits);
}

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i]))) {
      return false;
    }
  }
  return true;
}

// The mesh name as one line of printable characters, for the STL header and "solid" line.
std::string printable_name(const std::string& name) {
  std::string out = name.empty() ? "mesh" : name;
  for (char& ch : out) {
    if (!std::isprint(static_cast<unsigned char>(ch))) ch = '_';
  }
  return out;
}

// Whitespace-separated tokens with line numbers, for error messages.
class AsciiParser {
 public:
  AsciiParser(std::string_view text, std::string source)
      : text_(text), source_(std::move(source)) {}

  Facets parse() {
    Facets facets;
    skip_space();
    while (pos_ < text_.size()) {
      expect("solid");
      skip_line();
      for (;;) {
        const std::string_view tok = next("'facet' or 'endsolid'");
        if (iequals(tok, "endsolid")) {
          skip_line();
          break;
        }
        if (!iequals(tok, "facet"))
          fail("expected 'facet' or 'endsolid', found '" + std::string(tok) + "'");
        expect("normal");
        for (int i = 0; i < 3; ++i) number();  // the file's normal is not used
        expect("outer");
        expect("loop");
        std::array<Vec3, 3> f;
        for (Vec3& v : f) {
          expect("vertex");
          const int line = line_;
          v = {number(), number(), number()};
          if (!finite(v)) {
            fail_at(line, "triangle " + std::to_string(facets.size()) +
                              " has a non-finite vertex coordinate");
          }
        }
        expect("endloop");
        expect("endfacet");
        facets.push_back(f);
      }
      skip_space();
    }
    return facets;
  }

 private:
  [[noreturn]] void fail_at(int line, const std::string& what) const {
    throw InputError(source_ + ":" + std::to_string(line) + ": " + what);
  }
  [[noreturn]] void fail(const std::string& what) const { fail_at(line_, what); }

  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    skip_space();
  }
  std::string_view next(const char* wanted) {
    skip_space();
    if (pos_ >= text_.size()) fail(std::string("unexpected end of file, expected ") + wanted);
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  void expect(const char* keyword) {
    const std::string want = std::string("'") + keyword + "'";
    const std::string_view tok = next(want.c_str());
    if (!iequals(tok, keyword)) fail("expected " + want + ", found '" + std::string(tok) + "'");
  }
  double number() {
    std::string_view tok = next("a number");
    const std::string_view original = tok;
    if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), value);
    if (ec != std::errc() || end != tok.data() + tok.size()) {
      fail("expected a number, found '" + std::string(original) + "'");
    }
    return value;
  }

  std::string_view text_;
  std::string source_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

Facets parse_binary(const std::string& data, const std::string& source) {
  const std::uint32_t n = read_u32_le(data.data() + 80);
  Facets facets(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const char* p = data.data() + 84 + 50 * static_cast<std::size_t>(i) + 12;
    for (int k = 0; k < 3; ++k) {
      Vec3& v = facets[i][k];
      v = {read_f32_le(p), read_f32_le(p + 4), read_f32_le(p + 8)};
      p += 12;
      if (!finite(v)) {
        throw InputError(source + ": triangle " + std::to_string(i) +
                         " has a non-finite vertex coordinate");
      }
    }
  }
  return facets;
}

// ASCII when it begins with "solid" and a facet or endsolid keyword follows in the first
// kilobytes (a binary header may also begin with "solid").
bool looks_ascii(const std::string& data) {
  std::size_t i = 0;
  while (i < data.size() && std::isspace(static_cast<unsigned char>(data[i]))) ++i;
  if (data.size() - i < 5 || !iequals(std::string_view(data).substr(i, 5), "solid")) return false;
  std::string head = data.substr(0, 4096);
  for (char& ch : head) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return head.find("facet") != std::string::npos || head.find("endsolid") != std::string::npos;
}

}  // namespace

TriangleMesh read_stl(const std::filesystem::path& path, const StlOptions& options) {
  const std::string source = path.string();
  auto fail = [&](const std::string& what) { throw InputError(source + ": " + what); };
  if (!(options.scale > 0.0) || !std::isfinite(options.scale)) {
    fail("scale must be a finite number > 0");
  }
  try {
    (void)options.transform.apply(Vec3{});
  } catch (const InputError& e) {
    fail(e.what());
  }
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail("STL file not found");
  if (std::filesystem::is_directory(path, ec)) fail("is a directory, not an STL file");
  // A device (/dev/zero) or a pipe never ends. A file is read whole; a binary one's triangles
  // (50 B each in the file) become facets (72 B) and mesh triangles.
  if (!std::filesystem::is_regular_file(path, ec)) fail("not a regular file, not an STL file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot open the STL file");
  const auto bytes = static_cast<double>(std::filesystem::file_size(path, ec));
  char header[84];
  const bool binary =
      in.read(header, sizeof header) && bytes == 84 + 50.0 * read_u32_le(header + 80);
  in.clear();
  in.seekg(0);
  const double triangles = binary ? (bytes - 84) / 50 : 0.0;
  if (const auto short_of =
          memory_shortfall(bytes + triangles * (72.0 + kBytesPerTriangle), "reading the STL file"))
    fail(*short_of);
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) fail("read error");
  if (data.empty()) fail("empty file");

  Facets facets;
  const bool size_matches_binary =
      data.size() >= 84 &&
      data.size() == 84 + 50 * static_cast<std::uint64_t>(read_u32_le(data.data() + 80));
  if (size_matches_binary) {
    facets = parse_binary(data, source);
  } else if (looks_ascii(data)) {
    facets = AsciiParser(data, source).parse();
  } else if (data.size() < 84) {
    fail("not an STL file: " + std::to_string(data.size()) +
         " bytes, too short for binary STL (at least 84) and not ASCII (no 'solid ... facet')");
  } else {
    const std::uint64_t n = read_u32_le(data.data() + 80);
    fail("truncated or corrupt binary STL: the header declares " + std::to_string(n) +
         " triangles, i.e. " + std::to_string(84 + 50 * n) + " bytes, but the file has " +
         std::to_string(data.size()) + " bytes");
  }
  if (facets.empty()) fail("STL file has no triangles");

  for (auto& f : facets) {
    for (Vec3& v : f) v = options.transform.apply(options.scale * v);
  }
  MeshOptions mesh_options = options.mesh;
  mesh_options.source = source;
  std::string name = options.name.empty() ? path.stem().string() : options.name;
  return build_mesh_from_facets(std::move(name), facets, mesh_options);
}

void write_stl(const std::filesystem::path& path, const TriangleMesh& mesh, StlFormat format) {
  std::string out;
  const std::size_t nt = mesh.num_triangles();
  if (format == StlFormat::binary) {
    // The header must not begin with "solid", or naive readers take the file for ASCII.
    std::string header = "chutewear binary STL: " + printable_name(mesh.name());
    header.resize(80, ' ');
    out.reserve(84 + 50 * nt);
    out += header;
    put_u32_le(out, static_cast<std::uint32_t>(nt));
    for (std::size_t t = 0; t < nt; ++t) {
      const TriangleId id{static_cast<std::uint32_t>(t)};
      const Vec3& n = mesh.normal(id);
      put_f32_le(out, n.x);
      put_f32_le(out, n.y);
      put_f32_le(out, n.z);
      for (const Vec3& v : mesh.corners(id)) {
        put_f32_le(out, v.x);
        put_f32_le(out, v.y);
        put_f32_le(out, v.z);
      }
      out.push_back('\0');
      out.push_back('\0');
    }
  } else {
    char buf[160];
    const std::string name = printable_name(mesh.name());
    out += "solid " + name + "\n";
    for (std::size_t t = 0; t < nt; ++t) {
      const TriangleId id{static_cast<std::uint32_t>(t)};
      const Vec3& n = mesh.normal(id);
      std::snprintf(buf, sizeof buf, "  facet normal %.9e %.9e %.9e\n    outer loop\n", n.x, n.y,
                    n.z);
      out += buf;
      for (const Vec3& v : mesh.corners(id)) {
        std::snprintf(buf, sizeof buf, "      vertex %.17g %.17g %.17g\n", v.x, v.y, v.z);
        out += buf;
      }
      out += "    endloop\n  endfacet\n";
    }
    out += "endsolid " + name + "\n";
  }
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(out.data(), static_cast<std::streamsize>(out.size()));
  f.close();
  if (!f) throw RunError(path.string() + ": cannot write the STL file");
}

}  // namespace chutewear
