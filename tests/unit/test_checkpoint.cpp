// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <type_traits>

#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "wear/field_table.hpp"

namespace chutewear {
namespace {

Checkpoint sample() {
  Checkpoint c;
  c.case_fingerprint = fingerprint("name: x\n");
  c.dt = 1.5e-5;
  c.particles.add({{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, 0.002, MaterialId(1)}, 2500.0);
  c.particles.add({{-1, 0, 1}, {}, {}, 0.003, MaterialId(0)}, 2500.0);
  c.solver.time = 0.25;
  c.solver.steps = 12345;
  c.solver.counts = {3, 4};
  c.solver.pair_touching = {1, 0};
  c.solver.pair_springs.shear = {{1e-6, 0, 0}, {}};
  c.solver.pair_springs.rolling = {{0, 2e-9, 0}, {}};
  c.neighbor_positions = c.particles.x;
  c.frames_written = 6;
  c.rows_written = 11;
  c.pvd_frames = {{0.0, "particles_00000.vtp"}, {0.05, "particles_00001.vtp"}};
  return c;
}

TEST(Checkpoint, RoundTripsEveryField) {
  const std::string path = testing::TempDir() + "/chw_ckpt_roundtrip.bin";
  const Checkpoint a = sample();
  write_checkpoint(path, a);
  const Checkpoint b = read_checkpoint(path);
  EXPECT_EQ(b.case_fingerprint, a.case_fingerprint);
  EXPECT_EQ(b.dt, a.dt);
  EXPECT_EQ(b.particles.x, a.particles.x);
  EXPECT_EQ(b.particles.omega, a.particles.omega);
  EXPECT_EQ(b.particles.inv_inertia, a.particles.inv_inertia);
  EXPECT_EQ(b.particles.material[0], MaterialId(1));
  EXPECT_EQ(b.solver.steps, 12345u);
  EXPECT_EQ(b.solver.counts.particle_wall, 4u);
  EXPECT_EQ(b.solver.pair_touching, a.solver.pair_touching);
  EXPECT_EQ(b.solver.pair_springs.shear, a.solver.pair_springs.shear);
  EXPECT_EQ(b.solver.pair_springs.rolling, a.solver.pair_springs.rolling);
  EXPECT_EQ(b.pvd_frames, a.pvd_frames);
  EXPECT_EQ(b.rows_written, 11u);
  std::filesystem::remove(path);
}

// Every stored per-triangle field of the field table (wear/field_table.hpp), the wear models'
// volumes included, comes back exactly; fields of a mesh without a model stay empty.
TEST(Checkpoint, FieldTableRoundTrips) {
  const std::string path = testing::TempDir() + "/chw_ckpt_fields.bin";
  Checkpoint a = sample();
  TriangleFields both(3, WearKinds{true, true}), plain(2);
  double x = 0.5;
  auto fill = [&x](TriangleFields& f) {
    for_each_stored_field(f, [&x](auto& member, std::uint32_t) {
      using M = std::decay_t<decltype(member)>;
      if constexpr (std::is_same_v<M, double>) {
        member = x += 1.25;
      } else {
        for (auto& v : member) {
          using E = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<E, Vec3>) {
            x += 1.0;
            v = {x, -x, 2.0 * x};
          } else {
            v = static_cast<E>(x += 1.0);
          }
        }
      }
    });
  };
  fill(both);
  fill(plain);
  a.solver.mesh_fields = {both, plain};
  write_checkpoint(path, a);
  const Checkpoint b = read_checkpoint(path);
  ASSERT_EQ(b.solver.mesh_fields.size(), 2u);
  for (std::size_t m = 0; m < 2; ++m) {
    std::vector<std::string> got, want;
    auto bytes = [](std::vector<std::string>& out) {
      return [&out](const auto& member, std::uint32_t) {
        using M = std::decay_t<decltype(member)>;
        if constexpr (std::is_same_v<M, double>)
          out.emplace_back(reinterpret_cast<const char*>(&member), sizeof member);
        else
          out.emplace_back(reinterpret_cast<const char*>(member.data()),
                           member.size() * sizeof member[0]);
      };
    };
    for_each_stored_field(a.solver.mesh_fields[m], bytes(want));
    for_each_stored_field(b.solver.mesh_fields[m], bytes(got));
    EXPECT_EQ(got, want) << "mesh " << m;
  }
  EXPECT_EQ(b.solver.mesh_fields[0].erosion_volume.size(), 3u);
  EXPECT_TRUE(b.solver.mesh_fields[1].energy_wear_volume.empty());
  std::filesystem::remove(path);
}

// Checkpoints of format versions 9 and 10 still read. Version 10 is version 11 with the
// solver's partner shares (a vector after the pair springs, which the reader skips); version 9
// is version 10 without the wear models' two per-triangle fields (their empty vectors' 8-byte
// counts after last_window_length), whose fields then start empty. Each file is made from a
// version-11 one by editing its bytes, with the version and the hash (FNV-1a, the same as
// fingerprint()) rewritten.
std::string with_version(std::string bytes, std::uint32_t version) {
  bytes.replace(8, sizeof version, reinterpret_cast<const char*>(&version), sizeof version);
  const std::uint64_t h = fingerprint(bytes);
  return bytes.append(reinterpret_cast<const char*>(&h), sizeof h);
}

TEST(Checkpoint, VersionsNineAndTenStillRead) {
  const std::string path = testing::TempDir() + "/chw_ckpt_v9.bin";
  Checkpoint a = sample();
  TriangleFields f(2);
  f.last_window_length = 1234.5678;
  f.wear_volume = {1e-9, 2e-9};
  a.solver.mesh_fields = {f};
  write_checkpoint(path, a);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  bytes.resize(bytes.size() - 8);  // the hash
  // Version 10: two shares (count, then 2 × 48 bytes) behind the rolling springs, whose last
  // element is the sample's {0, 0, 0} after {0, 2e-9, 0}.
  const Vec3 rolling_first = a.solver.pair_springs.rolling[0];
  const std::string springs_end(reinterpret_cast<const char*>(&rolling_first), sizeof(Vec3));
  const auto springs_at = bytes.find(springs_end);
  ASSERT_NE(springs_at, std::string::npos);
  const std::vector<PartnerShare> shares = {{{1, 2, 3}, {4, 5, 6}}, {}};
  const std::uint64_t share_count = shares.size();
  const std::string share_bytes =
      std::string(reinterpret_cast<const char*>(&share_count), sizeof share_count) +
      std::string(reinterpret_cast<const char*>(shares.data()),
                  shares.size() * sizeof(PartnerShare));
  bytes.insert(springs_at + 2 * sizeof(Vec3), share_bytes);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << with_version(bytes, 10);
  const Checkpoint b10 = read_checkpoint(path);
  EXPECT_EQ(b10.solver.pair_springs.rolling, a.solver.pair_springs.rolling);
  EXPECT_EQ(b10.solver.mesh_fields[0].wear_volume, f.wear_volume);
  EXPECT_EQ(b10.neighbor_positions, a.neighbor_positions);
  // Version 9: without the two empty per-triangle vectors.
  const std::string marker(reinterpret_cast<const char*>(&f.last_window_length), sizeof(double));
  const auto at = bytes.find(marker);
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(bytes.substr(at + 8, 16), std::string(16, '\0'));
  bytes.erase(at + 8, 16);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << with_version(bytes, 9);
  const Checkpoint b = read_checkpoint(path);
  ASSERT_EQ(b.solver.mesh_fields.size(), 1u);
  EXPECT_EQ(b.solver.mesh_fields[0].wear_volume, f.wear_volume);
  EXPECT_EQ(b.solver.mesh_fields[0].last_window_length, 1234.5678);
  EXPECT_TRUE(b.solver.mesh_fields[0].erosion_volume.empty());
  EXPECT_EQ(b.neighbor_positions, a.neighbor_positions);  // what follows is read in step
  // Version 8 is refused with the versions this build reads.
  std::ofstream(path, std::ios::binary | std::ios::trunc) << with_version(bytes, 8);
  try {
    read_checkpoint(path);
    ADD_FAILURE() << "version 8 was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("format version 8 (this build reads 9 to 12)"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

TEST(Checkpoint, TruncatedOrForeignFilesAreInputErrors) {
  const std::string path = testing::TempDir() + "/chw_ckpt_truncated.bin";
  write_checkpoint(path, sample());
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 7);
  EXPECT_THROW(read_checkpoint(path), InputError);
  std::ofstream(path) << "not a checkpoint at all";
  EXPECT_THROW(read_checkpoint(path), InputError);
  std::filesystem::remove(path);
  EXPECT_THROW(read_checkpoint(path), InputError);
}

// Any one damaged byte is refused by the checksum (issue 20, item 10): a flipped bit in the
// particles, in the coupling state near the end, and in the stored hash itself.
TEST(Checkpoint, DamagedBytesAreRefused) {
  const std::string path = testing::TempDir() + "/chw_ckpt_damaged.bin";
  write_checkpoint(path, sample());
  const auto size = static_cast<std::streamoff>(std::filesystem::file_size(path));
  for (const std::streamoff at : {std::streamoff{40}, size / 2, size - 20, size - 1}) {
    write_checkpoint(path, sample());
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(at);
    const char byte = static_cast<char>(f.get());
    f.seekp(at);
    f.put(static_cast<char>(byte ^ 0x10));
    f.close();
    try {
      read_checkpoint(path);
      ADD_FAILURE() << "a checkpoint damaged at byte " << at << " was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("damaged"), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove(path);
}

// A decomposed run's manifest and rank files (docs/mpi.md, "Checkpoints") round-trip, and one
// kind is not read as the other.
TEST(Checkpoint, ManifestAndRankFilesRoundTrip) {
  const std::string dir = testing::TempDir();
  const std::string manifest = dir + "/chw_ckpt_manifest.bin", rank = dir + "/chw_ckpt_rank.bin";
  Checkpoint shared = sample();
  shared.particles = Particles{};
  shared.particles.next_id = 77;
  DomainGrid grid;
  grid.n = {2, 1, 2};
  grid.cuts = {std::vector<double>{0.05}, {}, std::vector<double>{0.01}};
  write_checkpoint_manifest(manifest, CheckpointManifest{4, 9, 1100, grid, {5, 6, 7, 8}, shared});
  const CheckpointManifest m = parse_checkpoint_manifest(read_checkpoint_bytes(manifest), manifest);
  EXPECT_EQ(m.ranks, 4u);
  EXPECT_EQ(m.sequence, 9u);
  EXPECT_EQ(m.particles, 1100u);
  EXPECT_EQ(m.grid.n, grid.n);
  EXPECT_EQ(m.grid.cuts, grid.cuts);
  EXPECT_EQ(m.owned_sphere_steps, (std::vector<std::uint64_t>{5, 6, 7, 8}));
  EXPECT_EQ(m.shared.particles.next_id, 77u);
  EXPECT_EQ(m.shared.solver.steps, shared.solver.steps);
  EXPECT_EQ(m.shared.pvd_frames, shared.pvd_frames);
  const RankCheckpoint a{shared.case_fingerprint, 4, 2, 9, 3, {'a', 'b', '\0', 'c'}};
  write_rank_checkpoint(rank, a);
  const RankCheckpoint b = read_rank_checkpoint(rank);
  EXPECT_EQ(b.case_fingerprint, a.case_fingerprint);
  EXPECT_EQ(b.ranks, 4u);
  EXPECT_EQ(b.rank, 2u);
  EXPECT_EQ(b.sequence, 9u);
  EXPECT_EQ(b.particles, 3u);
  EXPECT_EQ(b.records, a.records);
  EXPECT_THROW(read_rank_checkpoint(manifest), InputError);
  EXPECT_THROW(parse_checkpoint_manifest(read_checkpoint_bytes(rank), rank), InputError);
  EXPECT_THROW(read_checkpoint(rank), InputError);
  std::filesystem::remove(manifest);
  std::filesystem::remove(rank);
}

}  // namespace
}  // namespace chutewear
