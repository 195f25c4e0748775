// SPDX-License-Identifier: MIT
// Format: magic "CHWCKPT", a format version, then each field as raw little-endian bytes,
// vectors as (uint64 count, elements), and last the FNV-1a 64-bit hash of all bytes before it.
// Only plain-old-data element types are written.
#include "io/checkpoint.hpp"

#include <array>
#include <cstring>
#include <fstream>
#include <sstream>
#include <type_traits>
#include <utility>

#include "core/error.hpp"
#include "io/vtk_writer.hpp"
#include "wear/field_table.hpp"

namespace chutewear {
namespace {

constexpr char kMagic[8] = "CHWCKPT";
constexpr char kManifestMagic[8] = "CHWCKMF";  // a decomposed run's manifest
constexpr char kRankMagic[8] = "CHWCKRK";      // and a rank's file
// Version 11 no longer holds the solver's partner shares (rewritten before they are read).
constexpr std::uint32_t kNoSharesVersion = 11;
// Version 12's decomposed sphere records carry their clump (a serial checkpoint is unchanged).
constexpr std::uint32_t kClumpRecordsVersion = 12;
constexpr std::uint32_t kVersion = kClumpRecordsVersion;
// The oldest version still read: version 9 lacks only the per-triangle fields added since
// (field_table.hpp), which then start empty (a case without those wear models).
constexpr std::uint32_t kOldestVersion = 9;

// FNV-1a, 64 bits (Fowler, Noll & Vo; IETF draft-eastlake-fnv): each step h ← (h ⊕ byte) · p
// is a bijection of h for a given byte, and a changed byte changes that step's result, so any
// one damaged byte (or run of damaged bytes inside one 8-byte word of input) changes the hash.
class Fnv1a {
 public:
  void add(const char* data, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
      h_ = (h_ ^ static_cast<unsigned char>(data[i])) * 1099511628211ull;
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};

template <class Archive, class F>
void triangle_fields(Archive& a, F& f, std::uint32_t version);

// Writes fields as raw bytes. The overloads mirror Reader's, so one field list (fields()
// below) defines the format for both directions.
class Writer {
 public:
  explicit Writer(std::ostream& out) : out_(out) {}
  static constexpr std::uint32_t version = kVersion;
  template <class T>
  void operator()(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void operator()(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    (*this)(static_cast<std::uint64_t>(v.size()));
    put(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void operator()(const PvdSeries::Frames& frames) {
    (*this)(static_cast<std::uint64_t>(frames.size()));
    for (const auto& [t, f] : frames) {
      (*this)(t);
      (*this)(static_cast<std::uint64_t>(f.size()));
      put(f.data(), f.size());
    }
  }
  void operator()(const std::vector<TriangleFields>& meshes) {
    (*this)(static_cast<std::uint64_t>(meshes.size()));
    for (const TriangleFields& f : meshes) triangle_fields(*this, f, kVersion);
  }
  /// Bytes as they are (a vector's elements, after its size written apart).
  void raw(std::span<const char> bytes) { put(bytes.data(), bytes.size()); }
  /// Appends the hash of everything written so far (not itself hashed).
  void finish() {
    const std::uint64_t h = hash_.value();
    out_.write(reinterpret_cast<const char*>(&h), sizeof h);
  }

 private:
  void put(const char* data, std::size_t n) {
    hash_.add(data, n);
    out_.write(data, static_cast<std::streamsize>(n));
  }
  std::ostream& out_;
  Fnv1a hash_;
};

class Reader {
 public:
  Reader(std::string bytes, std::string path) : bytes_(std::move(bytes)), path_(std::move(path)) {}
  std::uint32_t version = kVersion;  ///< of the checkpoint being read
  template <class T>
  void operator()(T& v) {
    take(&v, sizeof v);
  }
  template <class T>
  void operator()(std::vector<T>& v) {
    v.resize(count(sizeof(T)));
    take(v.data(), v.size() * sizeof(T));
  }
  void operator()(PvdSeries::Frames& frames) {
    frames.resize(count(sizeof(double) + sizeof(std::uint64_t)));
    for (auto& [t, f] : frames) {
      (*this)(t);
      f.resize(count(1));
      take(f.data(), f.size());
    }
  }
  void operator()(std::vector<TriangleFields>& meshes) {
    meshes.resize(count(sizeof(std::uint64_t)));
    for (TriangleFields& f : meshes) triangle_fields(*this, f, version);
  }
  bool at_end() const { return at_ == bytes_.size(); }
  /// Drops the trailing hash; false unless it is that of all bytes before it.
  bool strip_checksum() {
    std::uint64_t stored = 0;
    if (bytes_.size() - at_ < sizeof stored) return false;
    const std::size_t end = bytes_.size() - sizeof stored;
    std::memcpy(&stored, bytes_.data() + end, sizeof stored);
    Fnv1a hash;
    hash.add(bytes_.data(), end);
    bytes_.resize(end);
    return hash.value() == stored;
  }
  [[noreturn]] void truncated() const {
    throw InputError(path_ + ": the checkpoint is truncated or corrupt");
  }

 private:
  // Reads an element count and checks that that many elements of `size` bytes can follow.
  std::size_t count(std::size_t size) {
    std::uint64_t n = 0;
    (*this)(n);
    if (n > (bytes_.size() - at_) / size) truncated();
    return static_cast<std::size_t>(n);
  }
  void take(void* dst, std::size_t n) {
    if (n == 0) return;  // an empty vector's data() may be null, which memcpy must not get
    if (n > bytes_.size() - at_) truncated();
    std::memcpy(dst, bytes_.data() + at_, n);
    at_ += n;
  }
  std::string bytes_;
  std::string path_;
  std::size_t at_ = 0;
};

// The per-triangle fields of one mesh, in the field table's order; those added after
// `version` are not in the file.
template <class Archive, class F>
void triangle_fields(Archive& a, F& f, std::uint32_t version) {
  for_each_stored_field(f, [&](auto& member, std::uint32_t since) {
    if (since <= version) a(member);
  });
}

// The format: every field of a checkpoint in order (after the magic and the version).
template <class Archive, class C>
void fields(Archive& a, C& c) {
  a(c.case_fingerprint);
  a(c.dt);
  auto& p = c.particles;
  a(p.id);
  a(p.x);
  a(p.v);
  a(p.omega);
  a(p.force);
  a(p.torque);
  a(p.radius);
  a(p.mass);
  a(p.inv_mass);
  a(p.inv_inertia);
  a(p.material);
  a(p.next_id);
  a(p.body);
  auto& b = c.bodies;
  a(b.id);
  a(b.x);
  a(b.v);
  a(b.q);
  a(b.angular_momentum);
  a(b.omega);
  a(b.force);
  a(b.torque);
  a(b.mass);
  a(b.inv_inertia);
  a(b.first);
  a(b.count);
  a(b.template_index);
  a(b.next_id);
  auto& s = c.solver;
  a(s.time);
  a(s.steps);
  a(s.rebuilds);
  a(s.skin);
  a(s.mesh_skin);
  a(s.counts);
  a(s.pair_touching);
  a(s.pair_springs.shear);
  a(s.pair_springs.rolling);
  if (a.version < kNoSharesVersion) {
    std::vector<PartnerShare> discarded;  // versions 9–10 (the solver starts them at +0)
    a(discarded);
  }
  a(s.wall_touching);
  a(s.wall_springs.shear);
  a(s.wall_springs.rolling);
  a(s.mesh_candidates.row_start);
  a(s.mesh_candidates.ref);
  a(s.mesh_x_at_build);
  a(s.mesh_build_time);
  a(s.mesh_touching);
  a(s.mesh_springs.shear);
  a(s.mesh_springs.rolling);
  a(s.mesh_fields);
  a(c.neighbor_positions);
  auto& src = c.sources;
  a(src.factories);
  a(src.outflows);
  a(src.fed_count);
  a(src.fed_mass);
  a(src.removed_count);
  a(src.removed_mass);
  a(src.next_outflow_check);
  a(c.frames_written);
  a(c.rows_written);
  a(c.pvd_frames);
  auto& k = c.coupling;
  a(k.interval);
  a(k.iteration);
  a(k.interval_start_step);
  a(k.ramp_from);
  a(k.ramp_to);
  a(k.ramp_t0);
  a(k.ramp_t1);
  a(k.impulse_at_start);
  a(k.impulse_at_window_start);
  a(k.window_start_time);
  a(k.passes);
  a(k.unconverged);
  a(k.max_displacement);
  a(k.max_von_mises);
  a(k.fem_frames);
  auto& l = k.liner;
  a(l.open);
  a(l.worn_through);
  a(l.epochs);
  a(l.epoch_start);
  a(l.volume_at_start);
  a(l.depth);
  a(l.operating);
  a(l.initial_rate);
  a(l.min_factor);
  a(l.max_factor);
  a(l.deepest);
  a(l.frames);
}

}  // namespace

std::uint64_t fingerprint(const std::string& text) {
  Fnv1a h;
  h.add(text.data(), text.size());
  return h.value();
}

void write_checkpoint(const std::string& path, const CheckpointView& c) {
  write_file_atomically(path, [&c](std::ostream& out) {
    Writer w(out);
    w(kMagic);
    w(kVersion);
    fields(w, c);
    w.finish();
  });
}

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  write_checkpoint(path, CheckpointView{c.case_fingerprint, c.dt, c.particles, c.bodies, c.solver,
                                        c.neighbor_positions, c.sources, c.frames_written,
                                        c.rows_written, c.pvd_frames, c.coupling});
}

void write_checkpoint_manifest(const std::string& path, const CheckpointManifest& m) {
  write_file_atomically(path, [&m](std::ostream& out) {
    Writer w(out);
    w(kManifestMagic);
    w(kVersion);
    w(m.ranks);
    w(m.sequence);
    w(m.particles);
    w(m.grid.n);
    for (const std::vector<double>& cuts : m.grid.cuts) w(cuts);
    w(m.owned_sphere_steps);
    fields(w, m.shared);
    w.finish();
  });
}

void write_rank_checkpoint(const std::string& path, const RankCheckpoint& r) {
  bool given = false;
  write_rank_checkpoint(path, r, {r.records.size(), [&](std::span<const char>& block) {
                                    block = r.records;
                                    return !std::exchange(given, true);
                                  }});
}

void write_rank_checkpoint(const std::string& path, const RankCheckpoint& r,
                           const RecordBlocks& blocks) {
  write_file_atomically(path, [&](std::ostream& out) {
    Writer w(out);
    w(kRankMagic);
    w(kVersion);
    w(r.case_fingerprint);
    w(r.ranks);
    w(r.rank);
    w(r.sequence);
    w(r.particles);
    // As w(records) writes a vector: its size, then its bytes.
    w(blocks.bytes);
    std::uint64_t written = 0;
    for (std::span<const char> block; blocks.next(block);) {
      w.raw(block);
      written += block.size();
    }
    if (written != blocks.bytes)
      throw RunError(path + ": the records made " + std::to_string(written) + " bytes, not " +
                     std::to_string(blocks.bytes));
    w.finish();
  });
}

std::string read_checkpoint_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": no checkpoint to resume from");
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

namespace {

// A reader of `bytes` past the magic and the format version (checked, with the checksum).
// Decomposed runs' files are read in this build's version only.
Reader open_checkpoint(std::string bytes, const std::string& path, const char (&magic)[8],
                       const char* what, std::uint32_t oldest) {
  Reader r(std::move(bytes), path);
  std::array<char, sizeof kMagic> found{};
  r(found);
  if (std::memcmp(found.data(), magic, sizeof kMagic) != 0)
    throw InputError(path + ": not " + what);
  std::uint32_t version = 0;
  r(version);
  if (version < oldest || version > kVersion)
    throw InputError(path + ": checkpoint of format version " + std::to_string(version) +
                     " (this build reads " + std::to_string(oldest) + " to " +
                     std::to_string(kVersion) + "); rerun from the start");
  r.version = version;
  if (!r.strip_checksum())
    throw InputError(path +
                     ": the checkpoint is damaged (its checksum does not match its content); "
                     "it cannot be resumed: run the case afresh");
  return r;
}

}  // namespace

Checkpoint read_checkpoint(const std::string& path) {
  Reader r = open_checkpoint(read_checkpoint_bytes(path), path, kMagic, "a chutewear checkpoint",
                             kOldestVersion);
  Checkpoint c;
  fields(r, c);
  if (!r.at_end()) r.truncated();
  const Particles& p = c.particles;
  for (std::size_t size :
       {p.id.size(), p.v.size(), p.omega.size(), p.force.size(), p.torque.size(), p.radius.size(),
        p.mass.size(), p.inv_mass.size(), p.inv_inertia.size(), p.material.size(), p.body.size()})
    if (size != p.x.size()) r.truncated();
  return c;
}

CheckpointManifest parse_checkpoint_manifest(std::string bytes, const std::string& path) {
  Reader r = open_checkpoint(std::move(bytes), path, kManifestMagic,
                             "the manifest of a decomposed run's checkpoint", kVersion);
  CheckpointManifest m;
  r(m.ranks);
  r(m.sequence);
  r(m.particles);
  r(m.grid.n);
  for (std::vector<double>& cuts : m.grid.cuts) r(cuts);
  r(m.owned_sphere_steps);
  fields(r, m.shared);
  if (!r.at_end()) r.truncated();
  return m;
}

RankCheckpoint read_rank_checkpoint(const std::string& path) {
  Reader r = open_checkpoint(read_checkpoint_bytes(path), path, kRankMagic,
                             "a rank's file of a decomposed run's checkpoint", kVersion);
  RankCheckpoint c;
  r(c.case_fingerprint);
  r(c.ranks);
  r(c.rank);
  r(c.sequence);
  r(c.particles);
  r(c.records);
  if (!r.at_end()) r.truncated();
  return c;
}

}  // namespace chutewear
