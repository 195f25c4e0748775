// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "io/checkpoint.hpp"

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
  c.solver.pair_share = {{{1, 2, 3}, {4, 5, 6}}, {}};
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
  EXPECT_EQ(b.solver.pair_share[0].torque, a.solver.pair_share[0].torque);
  EXPECT_EQ(b.pvd_frames, a.pvd_frames);
  EXPECT_EQ(b.rows_written, 11u);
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

}  // namespace
}  // namespace chutewear
