// SPDX-License-Identifier: MIT
// Format: magic "CHWCKPT", a format version, then each field as raw little-endian bytes,
// vectors as (uint64 count, elements). Only plain-old-data element types are written.
#include "io/checkpoint.hpp"

#include <array>
#include <cstring>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "core/error.hpp"
#include "io/vtk_writer.hpp"

namespace chutewear {
namespace {

constexpr char kMagic[8] = "CHWCKPT";
constexpr std::uint32_t kVersion = 1;

class Writer {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    pod(static_cast<std::uint64_t>(v.size()));
    out_.write(reinterpret_cast<const char*>(v.data()),
               static_cast<std::streamsize>(v.size() * sizeof(T)));
  }
  void str(const std::string& s) {
    pod(static_cast<std::uint64_t>(s.size()));
    out_ << s;
  }
  std::string bytes() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

class Reader {
 public:
  Reader(std::string bytes, std::string path) : bytes_(std::move(bytes)), path_(std::move(path)) {}
  template <class T>
  T pod() {
    T v;
    take(&v, sizeof v);
    return v;
  }
  template <class T>
  std::vector<T> vec() {
    const auto n = pod<std::uint64_t>();
    if (n > (bytes_.size() - at_) / sizeof(T)) truncated();
    std::vector<T> v(n);
    take(v.data(), n * sizeof(T));
    return v;
  }
  std::string str() {
    const auto n = pod<std::uint64_t>();
    if (n > bytes_.size() - at_) truncated();
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  bool at_end() const { return at_ == bytes_.size(); }
  [[noreturn]] void truncated() const {
    throw InputError(path_ + ": the checkpoint is truncated or corrupt");
  }

 private:
  void take(void* dst, std::size_t n) {
    if (n > bytes_.size() - at_) truncated();
    std::memcpy(dst, bytes_.data() + at_, n);
    at_ += n;
  }
  std::string bytes_;
  std::string path_;
  std::size_t at_ = 0;
};

}  // namespace

std::uint64_t fingerprint(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char ch : text) h = (h ^ ch) * 1099511628211ull;
  return h;
}

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  Writer w;
  w.pod(kMagic);
  w.pod(kVersion);
  w.pod(c.case_fingerprint);
  w.pod(c.dt);
  const Particles& p = c.particles;
  w.vec(p.id);
  w.vec(p.x);
  w.vec(p.v);
  w.vec(p.omega);
  w.vec(p.force);
  w.vec(p.torque);
  w.vec(p.radius);
  w.vec(p.mass);
  w.vec(p.inv_mass);
  w.vec(p.inv_inertia);
  w.vec(p.material);
  const SolverState& s = c.solver;
  w.pod(s.time);
  w.pod(s.steps);
  w.pod(s.rebuilds);
  w.pod(s.counts);
  w.vec(s.pair_touching);
  w.vec(s.pair_history);
  w.vec(s.pair_share);
  w.vec(s.wall_touching);
  w.vec(s.wall_history);
  w.vec(c.neighbor_positions);
  w.pod(c.frames_written);
  w.pod(c.rows_written);
  w.pod(static_cast<std::uint64_t>(c.pvd_frames.size()));
  for (const auto& [t, f] : c.pvd_frames) {
    w.pod(t);
    w.str(f);
  }
  write_file_atomically(path, w.bytes());
}

Checkpoint read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": no checkpoint to resume from");
  std::stringstream buf;
  buf << in.rdbuf();
  Reader r(buf.str(), path);
  char magic[8];
  std::memcpy(magic, r.pod<std::array<char, 8>>().data(), 8);
  if (std::memcmp(magic, kMagic, 8) != 0) throw InputError(path + ": not a chutewear checkpoint");
  if (r.pod<std::uint32_t>() != kVersion)
    throw InputError(path + ": checkpoint of another format version; rerun from the start");
  Checkpoint c;
  c.case_fingerprint = r.pod<std::uint64_t>();
  c.dt = r.pod<double>();
  Particles& p = c.particles;
  p.id = r.vec<ParticleId>();
  p.x = r.vec<Vec3>();
  p.v = r.vec<Vec3>();
  p.omega = r.vec<Vec3>();
  p.force = r.vec<Vec3>();
  p.torque = r.vec<Vec3>();
  p.radius = r.vec<double>();
  p.mass = r.vec<double>();
  p.inv_mass = r.vec<double>();
  p.inv_inertia = r.vec<double>();
  p.material = r.vec<MaterialId>();
  SolverState& s = c.solver;
  s.time = r.pod<double>();
  s.steps = r.pod<std::uint64_t>();
  s.rebuilds = r.pod<std::uint64_t>();
  s.counts = r.pod<ContactCounts>();
  s.pair_touching = r.vec<std::uint8_t>();
  s.pair_history = r.vec<ContactHistory>();
  s.pair_share = r.vec<PartnerShare>();
  s.wall_touching = r.vec<std::uint8_t>();
  s.wall_history = r.vec<ContactHistory>();
  c.neighbor_positions = r.vec<Vec3>();
  c.frames_written = r.pod<std::uint64_t>();
  c.rows_written = r.pod<std::uint64_t>();
  const auto frames = r.pod<std::uint64_t>();
  for (std::uint64_t k = 0; k < frames; ++k) {
    const double t = r.pod<double>();
    c.pvd_frames.emplace_back(t, r.str());
  }
  if (!r.at_end()) r.truncated();
  const std::size_t n = p.x.size();
  for (std::size_t size : {p.id.size(), p.v.size(), p.omega.size(), p.force.size(),
                           p.torque.size(), p.radius.size(), p.mass.size(), p.inv_mass.size(),
                           p.inv_inertia.size(), p.material.size()})
    if (size != n) r.truncated();
  return c;
}

}  // namespace chutewear
