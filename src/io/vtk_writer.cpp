// SPDX-License-Identifier: MIT
#include "io/vtk_writer.hpp"

#include <algorithm>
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

namespace {

// A PolyData file whose cells are either vertices (one per point) or polygons.
struct PolyData {
  std::size_t points = 0, verts = 0, polys = 0;
  Block position;
  Block connectivity, offsets;
  std::vector<Block> point_data, cell_data;
  std::string point_attributes, cell_attributes;  // Scalars="…" Vectors="…"
};

void write_polydata(const std::string& path, const PolyData& d) {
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
      << "    <Piece NumberOfPoints=\"" << d.points << "\" NumberOfVerts=\"" << d.verts
      << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" << d.polys << "\">\n"
      << "      <PointData " << d.point_attributes << ">\n";
  for (const Block& b : d.point_data) emit(b);
  xml << "      </PointData>\n      <CellData " << d.cell_attributes << ">\n";
  for (const Block& b : d.cell_data) emit(b);
  xml << "      </CellData>\n      <Points>\n";
  emit(d.position);
  const char* topology = d.polys > 0 ? "Polys" : "Verts";
  xml << "      </Points>\n      <" << topology << ">\n";
  emit(d.connectivity);
  emit(d.offsets);
  xml << "      </" << topology << ">\n    </Piece>\n  </PolyData>\n"
      << "  <AppendedData encoding=\"raw\">\n_";
  write_file_atomically(path, [&](std::ostream& out) {
    out << xml.str();
    out.write(appended.data(), static_cast<std::streamsize>(appended.size()));
    out << "\n  </AppendedData>\n</VTKFile>\n";
  });
}

Block float64(const char* name, const std::vector<double>& v) {
  return {std::string(R"(<DataArray type="Float64" Name=")") + name + R"(" format="appended")",
          raw_bytes(v)};
}
Block vector3(const char* name, const std::vector<Vec3>& v) {
  return {std::string(R"(<DataArray type="Float64" Name=")") + name +
              R"(" NumberOfComponents="3" format="appended")",
          raw_bytes(flatten(v))};
}
template <class T>
Block integers(const char* type, const char* name, const std::vector<T>& v) {
  return {
      std::string(R"(<DataArray type=")") + type + R"(" Name=")" + name + R"(" format="appended")",
      raw_bytes(v)};
}

// The rows of a particle or body file in ascending id: the solver keeps spheres and bodies in
// a spatial order (spatial_order.hpp), the files list them as they were added.
template <class Key>
std::vector<std::size_t> by_id(std::size_t n, Key key) {
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  return order;
}
template <class T>
std::vector<T> gathered(const std::vector<T>& v, const std::vector<std::size_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t r = 0; r < order.size(); ++r) out[r] = v[order[r]];
  return out;
}

}  // namespace

void write_particles_vtp(const std::string& path, const Particles& p, const Bodies& b) {
  const std::size_t n = p.size();
  const std::vector<std::size_t> order = by_id(n, [&](std::size_t i) { return value(p.id[i]); });
  // A sphere's body is that body's row in the bodies file, which lists them by id too.
  const std::vector<std::size_t> body_order =
      by_id(b.size(), [&](std::size_t k) { return b.id[k]; });
  std::vector<std::int64_t> body_row(b.size());
  for (std::size_t r = 0; r < body_order.size(); ++r)
    body_row[body_order[r]] = static_cast<std::int64_t>(r);
  std::vector<std::int64_t> ids(n), offsets(n), connectivity(n), body(n);
  std::vector<std::int32_t> material(n);
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t i = order[s];
    ids[s] = static_cast<std::int64_t>(value(p.id[i]));
    body[s] = p.body[i] == kFreeBody ? -1 : body_row[p.body[i]];
    connectivity[s] = static_cast<std::int64_t>(s);
    offsets[s] = static_cast<std::int64_t>(s + 1);
    material[s] = static_cast<std::int32_t>(index(p.material[i]));
  }
  PolyData d;
  d.points = d.verts = n;
  d.point_attributes = R"(Scalars="radius" Vectors="velocity")";
  d.point_data = {integers("Int64", "id", ids),
                  float64("radius", gathered(p.radius, order)),
                  integers("Int32", "material", material),
                  vector3("velocity", gathered(p.v, order)),
                  vector3("angular_velocity", gathered(p.omega, order)),
                  vector3("force", gathered(p.force, order)),
                  integers("Int64", "body", body)};
  d.position = vector3("position", gathered(p.x, order));
  d.connectivity = integers("Int64", "connectivity", connectivity);
  d.offsets = integers("Int64", "offsets", offsets);
  write_polydata(path, d);
}

void write_bodies_vtp(const std::string& path, const Bodies& b) {
  const std::size_t n = b.size();
  const std::vector<std::size_t> order = by_id(n, [&](std::size_t k) { return b.id[k]; });
  std::vector<std::int64_t> ids(n), offsets(n), connectivity(n), templates(n);
  std::vector<double> orientation;
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t k = order[r];
    ids[r] = static_cast<std::int64_t>(b.id[k]);
    connectivity[r] = static_cast<std::int64_t>(r);
    offsets[r] = static_cast<std::int64_t>(r + 1);
    templates[r] = b.template_index[k];
    for (double c : {b.q[k].w, b.q[k].x, b.q[k].y, b.q[k].z}) orientation.push_back(c);
  }
  PolyData d;
  d.points = d.verts = n;
  d.point_attributes = R"(Vectors="velocity")";
  d.point_data = {
      integers("Int64", "id", ids),
      integers("Int64", "template", templates),
      float64("mass", gathered(b.mass, order)),
      vector3("velocity", gathered(b.v, order)),
      vector3("angular_velocity", gathered(b.omega, order)),
      {R"(<DataArray type="Float64" Name="orientation" NumberOfComponents="4" format="appended")",
       raw_bytes(orientation)},
      vector3("force", gathered(b.force, order)),
      vector3("torque", gathered(b.torque, order))};
  d.position = vector3("position", gathered(b.x, order));
  d.connectivity = integers("Int64", "connectivity", connectivity);
  d.offsets = integers("Int64", "offsets", offsets);
  write_polydata(path, d);
}

void write_mesh_vtp(const std::string& path, const MeshWall& wall, const MeshPose& pose,
                    const TriangleFields& f) {
  const TriangleMesh& mesh = wall.mesh();
  const std::size_t nt = mesh.num_triangles();
  std::vector<Vec3> points;
  for (const Vec3& v : mesh.vertices()) points.push_back(pose.to_world(v));
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<double> area(nt), depth(nt), en_area(nt), et_area(nt), p_mean(nt), s_mean(nt),
      p_window(nt), s_window(nt), impact_speed(nt);
  std::vector<Vec3> window_force(nt);
  std::vector<std::int64_t> impacts(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto id = TriangleId(t);
    for (std::uint32_t v : mesh.triangle(id)) connectivity.push_back(v);
    offsets.push_back(static_cast<std::int64_t>(3 * (t + 1)));
    const double a = mesh.area(id);
    area[t] = a;
    depth[t] = f.wear_volume[t] / a;
    en_area[t] = f.normal_energy[t] / a;
    et_area[t] = f.tangential_energy[t] / a;
    if (f.elapsed > 0.0) {
      const Traction m = traction(f.impulse[t] / f.elapsed, mesh.normal(id), a);
      p_mean[t] = m.pressure;
      s_mean[t] = m.shear;
    }
    const Traction w = traction(f.window_mean_force[t], mesh.normal(id), a);
    p_window[t] = w.pressure;
    s_window[t] = w.shear;
    window_force[t] = pose.direction_to_world(f.window_mean_force[t]);
    impacts[t] = static_cast<std::int64_t>(f.impacts[t]);
    impact_speed[t] = f.impacts[t] ? f.impact_speed_sum[t] / f.impacts[t] : 0.0;
  }
  PolyData d;
  d.points = points.size();
  d.polys = nt;
  d.point_attributes = "";
  d.cell_attributes = R"(Scalars="wear_depth")";
  d.cell_data = {float64("wear_depth", depth),
                 float64("wear_volume", f.wear_volume),
                 float64("normal_energy", f.normal_energy),
                 float64("normal_energy_per_area", en_area),
                 float64("tangential_energy", f.tangential_energy),
                 float64("tangential_energy_per_area", et_area),
                 float64("mean_pressure", p_mean),
                 float64("mean_shear", s_mean),
                 float64("window_pressure", p_window),
                 float64("window_shear", s_window),
                 vector3("window_force", window_force),
                 float64("peak_pressure", f.peak_pressure),
                 integers("Int64", "impacts", impacts),
                 float64("mean_impact_speed", impact_speed),
                 float64("area", area)};
  d.position = vector3("position", points);
  d.connectivity = integers("Int64", "connectivity", connectivity);
  d.offsets = integers("Int64", "offsets", offsets);
  write_polydata(path, d);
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
