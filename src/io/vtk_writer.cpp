// SPDX-License-Identifier: MIT
#include "io/vtk_writer.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "core/error.hpp"

namespace chutewear {
namespace {

// One data array of the appended section: its XML header and its bytes.
struct Block {
  std::string xml;
  std::string bytes;
};

template <class T>
std::string raw_bytes(const std::vector<T>& v) {
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& a : v) {
    out.push_back(a.x);
    out.push_back(a.y);
    out.push_back(a.z);
  }
  return out;
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& text) {
  write_file_atomically(path, [&text](std::ostream& out) {
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  });
}

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw RunError(tmp + ": cannot open for writing");
    write(out);
    out.flush();
    if (!out) throw RunError(tmp + ": write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw RunError(path + ": cannot rename from " + tmp + ": " + ec.message());
}

void write_particles_vtp(const std::string& path, const Particles& p) {
  const std::size_t n = p.size();
  std::vector<std::int64_t> ids(n), offsets(n), connectivity(n);
  std::vector<std::int32_t> material(n);
  for (std::size_t i = 0; i < n; ++i) {
    ids[i] = static_cast<std::int64_t>(value(p.id[i]));
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
    material[i] = static_cast<std::int32_t>(index(p.material[i]));
  }
  std::vector<Block> point_data = {
      {R"(<DataArray type="Int64" Name="id" format="appended")", raw_bytes(ids)},
      {R"(<DataArray type="Float64" Name="radius" format="appended")", raw_bytes(p.radius)},
      {R"(<DataArray type="Int32" Name="material" format="appended")", raw_bytes(material)},
      {R"(<DataArray type="Float64" Name="velocity" NumberOfComponents="3" format="appended")",
       raw_bytes(flatten(p.v))},
      {R"(<DataArray type="Float64" Name="angular_velocity" NumberOfComponents="3" format="appended")",
       raw_bytes(flatten(p.omega))},
      {R"(<DataArray type="Float64" Name="force" NumberOfComponents="3" format="appended")",
       raw_bytes(flatten(p.force))},
  };
  const Block points{
      R"(<DataArray type="Float64" Name="position" NumberOfComponents="3" format="appended")",
      raw_bytes(flatten(p.x))};
  const Block conn{R"(<DataArray type="Int64" Name="connectivity" format="appended")",
                   raw_bytes(connectivity)};
  const Block offs{R"(<DataArray type="Int64" Name="offsets" format="appended")",
                   raw_bytes(offsets)};

  std::ostringstream xml;
  std::string appended;
  auto emit = [&](const Block& b) {
    xml << "        " << b.xml << " offset=\"" << appended.size() << "\"/>\n";
    const std::uint64_t size = b.bytes.size();
    appended.append(reinterpret_cast<const char*>(&size), sizeof size);
    appended += b.bytes;
  };
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n"
      << "  <PolyData>\n"
      << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
      << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
      << "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  for (const Block& b : point_data) emit(b);
  xml << "      </PointData>\n      <Points>\n";
  emit(points);
  xml << "      </Points>\n      <Verts>\n";
  emit(conn);
  emit(offs);
  xml << "      </Verts>\n    </Piece>\n  </PolyData>\n"
      << "  <AppendedData encoding=\"raw\">\n_";
  std::string text = xml.str();
  text += appended;
  text += "\n  </AppendedData>\n</VTKFile>\n";
  write_file_atomically(path, text);
}

void PvdSeries::add(double time, const std::string& file) {
  frames_.emplace_back(time, file);
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (const auto& [t, f] : frames_)
    xml << "    <DataSet timestep=\"" << std::setprecision(12) << t
        << "\" group=\"\" part=\"0\" file=\"" << f << "\"/>\n";
  xml << "  </Collection>\n</VTKFile>\n";
  write_file_atomically(path_, xml.str());
}

}  // namespace chutewear
