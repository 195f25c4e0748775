// SPDX-License-Identifier: MIT
// The ranks of a decomposed `mpirun chutewear run` (dem/rank_comm.hpp) over MPI: a Cartesian
// communicator of all ranks (MPI_Dims_create, MPI_Cart_create without reordering).
#pragma once

#include <memory>

#include "dem/rank_comm.hpp"

namespace chutewear::app {

/// The number of ranks mpirun started (its environment), 1 when not started by mpirun.
int mpi_ranks_from_environment();

/// The MPI session of a decomposed run: initialised on construction, finalised on
/// destruction. Throws InputError when this build has no MPI.
class MpiRankComm final : public RankComm {
 public:
  MpiRankComm();
  ~MpiRankComm() override;
  MpiRankComm(const MpiRankComm&) = delete;
  MpiRankComm& operator=(const MpiRankComm&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  bool any(bool local) override;
  double max(double local) override;
  double min(double local) override;
  void sum(std::span<std::uint64_t> values) override;
  std::vector<std::vector<char>> exchange(const std::vector<std::vector<char>>& to) override;
  void exchange_sized(const std::vector<std::vector<char>>& to,
                      std::vector<std::vector<char>>& from) override;
  std::vector<char> all_gather(const std::vector<char>& local) override;
  std::vector<char> gather(const std::vector<char>& local) override;
  void grid_shape(int dims[3]) override;
  /// Ends every rank with `code` (a failure on one rank, where the others may wait).
  [[noreturn]] void abort(int code);

 private:
  struct State;
  std::unique_ptr<State> state_;
  int rank_ = 0, size_ = 1;
};

}  // namespace chutewear::app
