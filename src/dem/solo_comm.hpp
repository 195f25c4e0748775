// SPDX-License-Identifier: MIT
// The ranks of a run on one process: a RankComm of one rank, every collective the identity. It
// lets a serial run read a decomposed run's checkpoint set and a decomposed run read a serial
// run's checkpoint with the decomposition's own code (docs/mpi.md, "Checkpoints and resume").
#pragma once

#include "dem/rank_comm.hpp"

namespace chutewear {

class SoloComm final : public RankComm {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  bool any(bool local) override { return local; }
  double max(double local) override { return local; }
  double min(double local) override { return local; }
  void sum(std::span<std::uint64_t>) override {}
  std::vector<std::vector<char>> exchange(const std::vector<std::vector<char>>& to) override {
    return to;
  }
  void exchange_sized(const std::vector<std::vector<char>>& to,
                      std::vector<std::vector<char>>& from) override {
    from = to;
  }
  std::vector<char> all_gather(const std::vector<char>& local) override { return local; }
  std::vector<char> gather(const std::vector<char>& local) override { return local; }
  void grid_shape(int dims[3]) override { dims[0] = dims[1] = dims[2] = 1; }
};

}  // namespace chutewear
